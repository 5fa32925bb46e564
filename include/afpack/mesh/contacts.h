// Contacts between particles and with the domain boundary, decided on the stored
// doubles by exact predicates behind a proven double filter, so that the same packing
// gives the same contacts whatever kernel mode produced it.
#pragma once
#include <cstdint>
#include <vector>

#include "afpack/core/vec2.h"

namespace afpack {

enum class Contact_type : std::uint8_t { vertex_edge = 0, vertex_vertex = 1, edge_edge = 2 };
const char* to_string(Contact_type t);

struct Contact {
  int i = 0, j = 0;   ///< particles, i < j; j = -1 for the domain boundary
  Contact_type type = Contact_type::vertex_edge;
  Vec2 a, b;          ///< contact point (a == b) or the shared segment
  Vec2 normal;        ///< unit, from i towards j (towards the boundary for j = -1)
  double gap = 0;     ///< smallest distance between the two, as stored (>= 0)
  bool welded = true; ///< false: left open (counted in Mesh::open_contacts)
};

/// One contact feature: vertex v (global index) within the tolerance of vertex w
/// (vertex-vertex) or of the interior of the edge starting at vertex w (vertex-edge).
struct Contact_feature {
  std::uint32_t v = 0, w = 0;
  int ring_v = 0, ring_w = 0;  ///< rings of v and w
  bool vertex_vertex = false;
  double dist = 0;
};

/// All rings (boundary rings first, then particles) as one vertex array.
struct Ring_table {
  std::vector<Vec2> pos;
  std::vector<std::uint32_t> first{0};  ///< ring r: [first[r], first[r+1])
  std::vector<int> ring_of;             ///< per vertex
  std::vector<double> tol;              ///< per ring: absolute weld tolerance (boundary: +inf)
  double wall_tol = 0;                  ///< particle-boundary contacts: up to max(tol of the particle, this)
  int boundary_rings = 0;
  std::size_t rings() const { return first.size() - 1; }
  std::uint32_t next(std::uint32_t v) const {
    const int r = ring_of[v];
    return v + 1 == first[r + 1] ? first[r] : v + 1;
  }
  std::uint32_t prev(std::uint32_t v) const {
    const int r = ring_of[v];
    return v == first[r] ? first[r + 1] - 1 : v - 1;
  }
};

/// Pairs whose boxes, grown by the tolerances, meet: particle rings (a < b), and
/// boundary segments (by start vertex) with particle rings.
struct Candidates {
  std::vector<std::pair<int, int>> rings;
  std::vector<std::pair<std::uint32_t, int>> segments;
};
/// `grow` scales the tolerances (2 finds every pair that welding could make overlap).
Candidates candidate_pairs(const Ring_table& t, double grow);

/// Contact features of every candidate, sorted and unique. A vertex-edge feature needs
/// the vertex's projection strictly inside the edge; nearer an end point, the feature
/// is vertex-vertex. Threshold: squared distance <= (min of the two tolerances)^2 as a
/// double, decided exactly.
std::vector<Contact_feature> find_features(const Ring_table& t, const Candidates& c);

}  // namespace afpack
