// Local queries on a validated domain, at a cost independent of the boundary segments
// far from the query: which side of the boundary a point is on (exact), and the
// distance to the nearest boundary segment. Segments are binned in a uniform grid; the
// side of every cell's centre is precomputed by walking each row of centres and
// counting exact crossings, so a query only tests the segments of its own cell.
#pragma once
#include <cstdint>
#include <vector>

#include "afpack/domain/domain.h"
#include "afpack/packing/grid.h"

namespace afpack {

class Domain_locator {
 public:
  /// h: cell side (the packer uses twice the largest particle radius).
  Domain_locator(const Domain& d, double h);

  /// +1 strictly inside, 0 on the boundary, -1 outside: exactly domain_side(d, p).
  int side(Vec2 p) const;
  /// min(limit, the distance from p to the nearest boundary segment): the same double as
  /// a scan of every segment with segment_distance, at a cost that grows with the
  /// segments near p (the grid is searched in rings, nearest first).
  double distance(Vec2 p, double limit) const;
  /// The smallest limit that distance() can always resolve: the domain's diameter.
  double diameter() const { return m_diam; }

  const Domain& domain() const { return m_dom; }
  const std::vector<Boundary_segment>& segments() const { return m_segs; }
  const Segment_grid& grid() const { return m_grid; }
  /// Cell centres whose side the construction had to take from the global test
  /// (domain_side, O(E)): a centre on the boundary, or one every detour to it is
  /// degenerate for.
  int global_centres() const { return m_global_centres; }

 private:
  int crossings(Vec2 u, Vec2 v, const int* cells, int ncells, bool& degenerate) const;
  const Domain& m_dom;
  std::vector<Boundary_segment> m_segs;
  Segment_grid m_grid;
  std::vector<std::int8_t> m_centre;  // side of each cell centre (+1, -1; 0: on the boundary)
  Vec2 m_lo, m_hi;
  double m_diam = 0;
  int m_global_centres = 0;
  mutable std::vector<unsigned> m_seen;  // per segment: dedupe across two cells
  mutable unsigned m_stamp = 0;
};

}  // namespace afpack
