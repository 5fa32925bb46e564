#include "afpack/geometry/penetration.h"

#include <algorithm>
#include <cmath>

namespace afpack {

namespace {

// The smallest projection overlap over the edge normals of a and b (SAT), stopping as
// soon as it is below `stop` (then some value below stop is returned). walk: in O(n + m)
// instead of O(nm): the outward normals of x's edges turn monotonically (CCW), so y's
// vertex of least projection advances monotonically around y, and x's greatest
// projection on its own edge's normal is at that edge's end points; equal to the scan up
// to rounding (the maxima are taken over fewer, equal-valued points).
long double sat_overlap(Poly_view a, Poly_view b, long double stop, bool walk) {
  long double depth = HUGE_VALL;
  auto axes = [&](Poly_view x, Poly_view y) {
    int j = -1;  // walk: y's vertex of least projection on the previous axis
    for (int i = 0; i < x.n && depth >= stop; ++i) {
      const Vec2 p = x[i], q = x[next_index(i, x.n)];
      const long double ex = (long double)q.x - p.x, ey = (long double)q.y - p.y;
      const long double l = std::sqrt(ex * ex + ey * ey);
      const long double nx = ey / l, ny = -ex / l;
      auto proj = [&](Vec2 v) { return v.x * nx + v.y * ny; };
      long double hx = -HUGE_VALL, ly = HUGE_VALL;
      if (!walk || j < 0) {  // a full scan (walk: the first axis only)
        for (int k = 0; k < x.n && !walk; ++k) hx = std::max(hx, proj(x[k]));
        for (int k = 0; k < y.n; ++k)
          if (proj(y[k]) < ly) ly = proj(y[k]), j = k;
      } else {
        ly = proj(y[j]);
        for (int steps = 0; steps < y.n; ++steps) {
          const int k = next_index(j, y.n);
          const long double lk = proj(y[k]);
          if (!(lk <= ly)) break;
          j = k, ly = lk;
        }
      }
      if (walk) hx = std::max(proj(p), proj(q));
      depth = std::min(depth, hx - ly);
    }
  };
  axes(a, b);
  axes(b, a);
  return depth;
}

// How deep the vertex mean of x (an interior point) lies inside y: its smallest
// distance to y's edge lines (negative outside), in long double; m: largest |coordinate|.
long double mean_depth(Poly_view x, Poly_view y, long double& m) {
  long double px = 0, py = 0;
  for (int k = 0; k < x.n; ++k) px += x[k].x, py += x[k].y;
  px /= x.n, py /= x.n;
  long double d = HUGE_VALL;
  for (int i = 0; i < y.n; ++i) {
    const Vec2 u = y[i], w = y[next_index(i, y.n)];
    const long double ex = (long double)w.x - u.x, ey = (long double)w.y - u.y;
    d = std::min(d, (ex * (py - u.y) - ey * (px - u.x)) / std::sqrt(ex * ex + ey * ey));  // CCW: inside > 0
    m = std::max({m, std::fabs((long double)u.x), std::fabs((long double)u.y)});
  }
  return d;
}

}  // namespace

double penetration_depth(Poly_view a, Poly_view b) {
  return static_cast<double>(std::max(sat_overlap(a, b, -HUGE_VALL, false), 0.0L));
}

bool penetrates_at_least(Poly_view a, Poly_view b, double t) {
  // A point of a at depth d inside b must travel at least d for the two to separate,
  // so the penetration depth is >= d. Taken only with a margin (twice t, plus far
  // more than the rounding of both computations) that keeps the answer the SAT's.
  long double m = 0;
  const long double da = mean_depth(a, b, m), db = mean_depth(b, a, m);
  if (std::max(da, db) >= 2.0L * t + 1e-15L * m) return true;
  // Polygons of many vertices (ellipses) take the O(n + m) walk; few, the plain scan.
  const long double d = sat_overlap(a, b, t, a.n * b.n > 64);
  return std::max(d, 0.0L) >= t;
}

}  // namespace afpack
