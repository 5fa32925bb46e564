#include "afpack/geometry/hull.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

namespace afpack {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

std::vector<Vec2> convex_hull_exact(const std::vector<Vec2>& pts) {
  // Points that already form a strictly convex CCW polygon (every generated shape, twice
  // each: 5 % of a gravity packing of jittered pentagons went to the sorts) are their own
  // hull: the same points in the same order, from the one convex_hull_2 starts at (the
  // smallest in x, then y).
  if (pts.size() >= 3 && is_strictly_convex_ccw({pts.data(), static_cast<int>(pts.size())})) {
    std::size_t s = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (pts[i].x < pts[s].x || (pts[i].x == pts[s].x && pts[i].y < pts[s].y)) s = i;
    std::vector<Vec2> r(pts.begin() + static_cast<std::ptrdiff_t>(s), pts.end());
    r.insert(r.end(), pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(s));
    return r;
  }
  std::vector<Epick::Point_2> in, out;
  in.reserve(pts.size());
  for (const Vec2& p : pts) in.emplace_back(p.x, p.y);
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  std::vector<Vec2> r;
  r.reserve(out.size());
  for (const auto& p : out) r.push_back({p.x(), p.y()});
  return r;
}

bool is_strictly_convex_ccw(Poly_view p) {
  if (p.n < 3) return false;
  for (int i = 0; i < p.n; ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % p.n], &c = p[(i + 2) % p.n];
    if (CGAL::orientation(Epick::Point_2(a.x, a.y), Epick::Point_2(b.x, b.y),
                          Epick::Point_2(c.x, c.y)) != CGAL::LEFT_TURN)
      return false;
  }
  // Locally convex everywhere and turning once: total turning must be 2*pi, which for
  // locally left turns means the edge directions wind once (no star polygons).
  int wraps = 0;
  for (int i = 0; i < p.n; ++i) {
    const Vec2 e0 = p[(i + 1) % p.n] - p[i], e1 = p[(i + 2) % p.n] - p[(i + 1) % p.n];
    const bool up0 = e0.y > 0 || (e0.y == 0 && e0.x > 0);
    const bool up1 = e1.y > 0 || (e1.y == 0 && e1.x > 0);
    if (!up0 && up1) ++wraps;
  }
  return wraps == 1;
}

}  // namespace afpack
