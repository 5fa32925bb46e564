#include "inner_centre.h"

#include <algorithm>
#include <cmath>

namespace afpack::detail {

double distance_to_boundary(const std::vector<Boundary_segment>& segs, Vec2 p) {
  double best = HUGE_VAL;
  for (const Boundary_segment& b : segs) best = std::min(best, segment_distance(p, b.a, b.b));
  return best;
}

Vec2 inner_centre(const Domain& d) {
  const auto segs = d.segments();
  Vec2 lo, hi;
  d.bbox(lo, hi);
  const Vec2 mid = 0.5 * (lo + hi);
  Vec2 best = lo;
  double bd = -1;
  Vec2 c0 = lo, c1 = hi;
  for (int level = 0; level < 6; ++level) {
    const int n = 48;
    const Vec2 step{(c1.x - c0.x) / n, (c1.y - c0.y) / n};
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Vec2 p{c0.x + i * step.x, c0.y + j * step.y};
        if (domain_side(d, p) <= 0) continue;
        const double dist = distance_to_boundary(segs, p);
        // Ties (a rectangle's whole mid-line) go to the point nearest the bbox centre.
        const bool tie = std::fabs(dist - bd) <= 1e-12 * std::max(1.0, bd);
        if ((!tie && dist > bd) || (tie && norm2(p - mid) < norm2(best - mid))) {
          bd = dist;
          best = p;
        }
      }
    c0 = best - Vec2{2 * step.x, 2 * step.y};
    c1 = best + Vec2{2 * step.x, 2 * step.y};
  }
  return best;
}

}  // namespace afpack::detail
