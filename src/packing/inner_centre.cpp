#include "inner_centre.h"

#include <algorithm>
#include <cmath>

namespace afpack::detail {

Vec2 inner_centre(const Domain_locator& loc) {
  const Domain& d = loc.domain();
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
        // The locator's answers are the global ones (its side exactly domain_side's, its
        // distance the same double as a scan of every segment) at a cost independent of
        // the segments far away: 14 406 samples of a scan each took 7 of 7.4 s on a ring
        // of 30 000 vertices.
        if (loc.side(p) <= 0) continue;
        const double dist = loc.distance(p, HUGE_VAL);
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
