// Internal stages of build_mesh: weld (contacts -> shared vertices), topology (the
// half-edge structure, its exact check, the void faces and their cuts).
#pragma once
#include <cstdint>
#include <vector>

#include "afpack/mesh/contacts.h"

namespace afpack::mesh_detail {

/// Set for the duration of build_mesh when Mesh_params::kernel is exact: every
/// predicate skips its double filter (the cross-check of the filters).
extern thread_local bool exact_only;

// ---- weld ---------------------------------------------------------------------------
struct Welded {
  std::vector<std::uint32_t> rep;          ///< per input vertex: the vertex it is welded to
  std::vector<std::uint32_t> first, verts; ///< welded rings as input-vertex ids (reps), CSR
  std::vector<std::uint32_t> origin_edge;  ///< per welded entry: the input edge (start vertex) it lies on
  std::vector<char> modified;              ///< per ring: changed by a weld
  std::vector<char> used;                  ///< per feature: welded
  std::vector<char> bad;                   ///< per ring: the weld made it degenerate
};
/// Clusters vertex-vertex features (representative: the lowest vertex id, so boundary
/// vertices never move; every member within the tolerance of it, one per ring) and
/// inserts the vertex-edge features into their edges. Features touching a `blocked`
/// ring stay open, but for exact touches whose weld moves nothing (vertices at one
/// point, a vertex exactly on an edge).
Welded weld(const Ring_table& t, const std::vector<Contact_feature>& f, const std::vector<char>& blocked);

// ---- topology -----------------------------------------------------------------------
constexpr int void_side = -1;
inline int outside_of(int boundary_ring) { return -2 - boundary_ring; }

struct Topology {
  std::vector<Vec2> points;                ///< compact points
  std::vector<std::uint32_t> point_of;     ///< input vertex -> compact point (reps only)
  std::vector<std::uint32_t> eu, ev;       ///< edge e: points eu < ev; halfedge 2e: eu->ev, 2e+1: ev->eu
  std::vector<int> owner;                  ///< per halfedge: particle ring (left side), outside_of(r) or void_side
  std::vector<char> bridge;                ///< per edge
  std::vector<std::uint32_t> rot_first, rot, rot_pos;  ///< outgoing halfedges per point, CCW from +x
  std::uint32_t origin(std::uint32_t h) const { return h & 1 ? ev[h >> 1] : eu[h >> 1]; }
  std::uint32_t target(std::uint32_t h) const { return h & 1 ? eu[h >> 1] : ev[h >> 1]; }
  std::uint32_t next(std::uint32_t h) const {  // face on the left
    const std::uint32_t t = h ^ 1u, v = origin(t);
    const std::uint32_t deg = rot_first[v + 1] - rot_first[v], i = rot_pos[t];
    return rot[rot_first[v] + (i + deg - 1) % deg];
  }
};

/// Builds edges and the rotation system from the welded rings (plus bridges, as point
/// pairs). Marks in `bad` every particle ring involved in a conflict: a side claimed
/// twice, two edges leaving a point in the same direction, or a ring whose successor is
/// not the one the rotation system gives (something lies inside its corner).
Topology build_topology(const Ring_table& t, const Welded& w,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bridges, std::vector<char>& bad);

/// Exact check that no two welded edges of nearby rings cross or touch except at
/// shared points. Marks the rings in `bad`.
void check_crossings(const Ring_table& t, const Welded& w, const Topology& topo, const Candidates& c,
                     std::vector<char>& bad);

struct Void_cycles {
  std::vector<std::uint32_t> first{0}, halfedges;  ///< void cells as halfedge cycles (CCW, simple)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bridges;  ///< point pairs added
};
/// Traces the void faces; cuts faces with holes (or pinched at a point) by bridge
/// edges from each hole's extreme points (two per hole, so each piece is simple).
/// Rebuilds `topo` with the bridges. Throws Input_error if a face cannot be cut.
Void_cycles trace_voids(const Ring_table& t, const Welded& w, Topology& topo);

/// Exact orientation of (a, b, c): +1 left turn, -1 right, 0 collinear.
int exact_orientation(Vec2 a, Vec2 b, Vec2 c);

/// Twice the signed area of a point cycle, sign exact.
int cycle_orientation(const std::vector<Vec2>& pts, const std::uint32_t* ids, std::size_t n, double& area);

}  // namespace afpack::mesh_detail
