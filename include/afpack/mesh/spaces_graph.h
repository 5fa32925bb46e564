// The spaces graph (Torres §3.3): nodes are the particles, the voids and the boundary
// rings; a link joins two nodes that share mesh edges, weighted by the shared length.
// The density heuristic and the pore statistics read it; exports only print it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace afpack {

struct Spaces_graph {
  enum Node_kind : std::uint8_t { particle = 0, void_space = 1, boundary = 2 };
  struct Link {
    int a = 0, b = 0;     ///< node ids, a < b
    double length = 0;    ///< total shared edge length
    int edges = 0;        ///< mesh edges shared
    bool bridge = false;  ///< a void-void cut, not a physical interface
  };
  std::size_t particles = 0, voids = 0, boundaries = 0;
  std::vector<Link> links;                      ///< sorted by (a, b)
  std::vector<std::uint32_t> first, adjacent;   ///< CSR: link indices per node

  std::size_t nodes() const { return particles + voids + boundaries; }
  int particle_node(std::size_t k) const { return static_cast<int>(k); }
  int void_node(std::size_t j) const { return static_cast<int>(particles + j); }
  int boundary_node(std::size_t r) const { return static_cast<int>(particles + voids + r); }
  Node_kind kind(int node) const {
    return static_cast<std::size_t>(node) < particles                ? particle
           : static_cast<std::size_t>(node) < particles + voids ? void_space
                                                                     : boundary;
  }
  /// Builds the links from (node, node, length, bridge) records of every mesh edge.
  struct Edge_record {
    int a, b;
    double length;
    bool bridge;
  };
  void build(std::vector<Edge_record> edges);
};

}  // namespace afpack
