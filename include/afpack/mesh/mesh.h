// The medium: particles and the voids between them as one conforming polygon mesh
// (Torres et al. §3.3, §6). Contacts within a tolerance are welded into shared
// topology, the voids are traced as faces, void faces with holes are cut by bridge
// edges so that every cell is a simple polygon, and the spaces graph links the cells.
// No CGAL here: the arrangement export lives in mesh/arrangement.h.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "afpack/domain/domain.h"
#include "afpack/geometry/kernel_mode.h"
#include "afpack/mesh/contacts.h"
#include "afpack/mesh/spaces_graph.h"

namespace afpack {

struct Mesh_params {
  /// Contact rule: gap <= weld_tolerance * (the smaller particle's circumradius).
  double weld_tolerance = 1e-9;
  /// Particle-boundary contacts also up to this distance (absolute): afpack pack sets it
  /// to the packing domain's largest departure from the boundary (Pack_stats::
  /// boundary_max_deviation), so that a particle placed against a chord that replaced a
  /// fine stretch of the boundary is welded to that stretch.
  double boundary_gap = 0;
  /// filtered: double filters with exact fallback; exact: exact predicates only (the
  /// filters' cross-check; same mesh, slower). fast is treated as filtered: a mesh is
  /// always decided exactly.
  Kernel_mode kernel = Kernel_mode::filtered;
};

/// Flat polygons (CCW), vertex lists back to back.
struct Polygon_list {
  std::vector<Vec2> verts;
  std::vector<std::uint32_t> first{0};  ///< size count() + 1
  std::size_t count() const { return first.size() - 1; }
  Poly_view poly(std::size_t i) const {
    return {verts.data() + first[i], static_cast<int>(first[i + 1] - first[i])};
  }
  void add(const Ring& r);  ///< appends r, counter-clockwise
};

struct Mesh_times {
  double contacts_s = 0;      ///< broad phase and contact features
  double weld_s = 0;          ///< clusters and edge splits (all rounds)
  double topology_s = 0;      ///< half-edges, rotation system and its exact check
  double check_s = 0;         ///< exact crossing check of welded neighbours
  double voids_s = 0;         ///< void faces and their cuts
  double cells_s = 0, graph_s = 0, contact_list_s = 0, total_s = 0;
};

struct Mesh {
  enum Kind : std::uint8_t { particle = 0, void_cell = 1 };
  std::vector<Vec2> points;                        ///< welded vertices (each an input vertex)
  std::vector<std::uint32_t> cell_first{0}, cell_verts;  ///< cell rings (CCW, simple), CSR
  std::vector<Kind> kind;                          ///< per cell
  std::vector<double> area;                        ///< per cell
  std::size_t particles = 0, voids = 0;            ///< cell k < particles is particle k, then void j
  /// Welded boundary rings (domain on the left), CSR over points, with ring ids
  /// (region, ring) as in Domain::segments().
  std::vector<std::uint32_t> boundary_first{0}, boundary_verts;
  std::vector<std::pair<int, int>> boundary_ring;
  std::vector<Contact> contacts;                   ///< one per touching pair, sorted (i, j)
  Spaces_graph graph;
  long open_contacts = 0;   ///< contacts left unwelded (weld would overlap or degenerate)
  long bridges = 0;         ///< cuts of void faces with holes (Torres's spaces are simple)
  long rollbacks = 0;       ///< rounds that re-opened contacts after the exact check failed
  double max_vertex_move = 0;  ///< largest distance a vertex moved when welded
  double weld_tolerance = 0;   ///< relative, as given
  double tolerance_floor = 0;  ///< absolute floor: 128 ulps of the largest coordinate (rounding repairs)
  Mesh_times times;

  std::size_t cells() const { return kind.size(); }
  std::size_t cell_size(std::size_t c) const { return cell_first[c + 1] - cell_first[c]; }
  const std::uint32_t* cell(std::size_t c) const { return cell_verts.data() + cell_first[c]; }
};

/// Fields computed on a mesh (by effects), written to mesh.vtu as point and cell data.
struct Mesh_fields {
  std::vector<std::pair<std::string, std::vector<double>>> point_scalars;
  std::vector<std::pair<std::string, std::vector<Vec2>>> cell_vectors;
};

/// Meshes a packing of convex particles in a validated domain. The particles must not
/// overlap (certify first). Throws Input_error when a contact cannot be welded into a
/// valid mesh and cannot be left open either (it touches exactly), naming the pair.
Mesh build_mesh(const Domain& domain, const Polygon_list& particles, const Mesh_params& params = {});

/// Every undirected mesh edge once (the cells' and the boundary rings'), sorted (u < v).
std::vector<std::pair<std::uint32_t, std::uint32_t>> mesh_edges(const Mesh& m);

/// Contacts per particle, boundary contacts included (the coordination number).
std::vector<int> coordination(const Mesh& m);

/// Statistics of the mesh as the report's "mesh" object (JSON text).
std::string mesh_report_json(const Mesh& m, const Domain& domain);

}  // namespace afpack
