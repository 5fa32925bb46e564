#include "exact_convex.h"

#include <CGAL/convex_hull_2.h>

namespace afpack::oracle {

namespace {

EPoly counter_clockwise(EPoly p) {
  if (p.is_clockwise_oriented()) p.reverse_orientation();
  return p;
}

// Some edge line of the counter-clockwise convex x has every point of `pts` on its closed
// outer side.
template <class It>
bool some_edge_separates(const EPoly& x, It first, It last) {
  for (auto e = x.edges_begin(); e != x.edges_end(); ++e) {
    bool outside = true;
    for (It v = first; v != last && outside; ++v)
      outside = CGAL::orientation(e->source(), e->target(), *v) != CGAL::LEFT_TURN;
    if (outside) return true;
  }
  return false;
}

// Separating axis theorem for a segment and the interior of the counter-clockwise convex
// q: the axes are q's edge normals and the segment's own.
bool segment_meets_interior(const EPoint& s, const EPoint& t, const EPoly& q) {
  const EPoint st[2] = {s, t};
  if (some_edge_separates(q, st, st + 2)) return false;
  bool left = false, right = false;
  for (auto v = q.vertices_begin(); v != q.vertices_end(); ++v) {
    const CGAL::Orientation o = CGAL::orientation(s, t, *v);
    left = left || o == CGAL::LEFT_TURN;
    right = right || o == CGAL::RIGHT_TURN;
  }
  return left && right;
}

bool ring_meets_interior(const EPoly& ring, const EPoly& q) {
  for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e)
    if (segment_meets_interior(e->source(), e->target(), q)) return true;
  return false;
}

}  // namespace

EPoly exact_polygon(const std::vector<Vec2>& v) {
  EPoly p;
  for (const Vec2& q : v) p.push_back(EPoint(q.x, q.y));
  return p;
}

std::vector<EPoint> minkowski_difference_hull(const std::vector<EPoint>& a, const std::vector<Vec2>& b) {
  std::vector<EPoint> pts, hull;
  for (const EPoint& p : a)
    for (const Vec2& o : b) pts.emplace_back(p.x() - o.x, p.y() - o.y);
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  return hull;
}

bool interiors_overlap(const EPoly& a, const EPoly& b) {
  const EPoly ca = counter_clockwise(a), cb = counter_clockwise(b);
  return !some_edge_separates(ca, cb.vertices_begin(), cb.vertices_end()) &&
         !some_edge_separates(cb, ca.vertices_begin(), ca.vertices_end());
}

bool inside_closed_region(const EPoly& q, const EPoly& outer, const std::vector<EPoly>& holes) {
  // No boundary segment meets q's open interior, so that interior (connected) lies wholly
  // inside the region or wholly outside it; one interior point, the vertex mean, decides.
  const EPoly cq = counter_clockwise(q);
  if (ring_meets_interior(outer, cq)) return false;
  for (const EPoly& h : holes)
    if (ring_meets_interior(h, cq)) return false;
  Exact_kernel::FT x = 0, y = 0;
  for (auto v = cq.vertices_begin(); v != cq.vertices_end(); ++v) x += v->x(), y += v->y();
  const EPoint m(x / static_cast<int>(cq.size()), y / static_cast<int>(cq.size()));
  if (outer.bounded_side(m) != CGAL::ON_BOUNDED_SIDE) return false;
  for (const EPoly& h : holes)
    if (h.bounded_side(m) != CGAL::ON_UNBOUNDED_SIDE) return false;
  return true;
}

}  // namespace afpack::oracle
