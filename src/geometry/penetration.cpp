#include "afpack/geometry/penetration.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

namespace {

// The two tests of penetrates_at_least below in double, for polygons of few vertices:
// 1 (true) or 0 (false) where every value they rest on clears its threshold by more than
// `margin`, which bounds the difference between the double and the long double values
// many times over; -1 (undecided) otherwise. The long double code then decides, so the
// answer is always its answer. (x87 long double is several times slower than SSE
// double: these tests were a tenth of a gravity packing's thread at 10^5 pentagons.)
int penetrates_in_double(Poly_view a, Poly_view b, double t) {
  double m = 0, ca[2] = {0, 0}, cb[2] = {0, 0};
  for (int k = 0; k < a.n; ++k) m = std::max({m, std::fabs(a[k].x), std::fabs(a[k].y)}), ca[0] += a[k].x, ca[1] += a[k].y;
  for (int k = 0; k < b.n; ++k) m = std::max({m, std::fabs(b[k].x), std::fabs(b[k].y)}), cb[0] += b[k].x, cb[1] += b[k].y;
  // Each value is a few sums and products of coordinates below m (and a mean of up to
  // n of them): its rounding is below (n + 8) eps m; 8 times that.
  const double margin = 8.0 * (a.n + b.n + 8) * std::numeric_limits<double>::epsilon() * m;
  // The interior-point test (mean_depth): the vertex mean of x at depth d inside y.
  auto depth = [](const double* c, int n, Poly_view y) {
    const double px = c[0] / n, py = c[1] / n;
    double d = HUGE_VAL;
    for (int i = 0; i < y.n; ++i) {
      const Vec2 u = y[i], w = y[next_index(i, y.n)];
      const double ex = w.x - u.x, ey = w.y - u.y;
      d = std::min(d, (ex * (py - u.y) - ey * (px - u.x)) / std::sqrt(ex * ex + ey * ey));
    }
    return d;
  };
  const double deep = 2.0 * t + 1e-15 * m, dm = std::max(depth(ca, a.n, b), depth(cb, b.n, a));
  if (dm >= deep + margin) return 1;
  if (!(dm < deep - margin)) return -1;
  // The SAT (sat_overlap, the plain scan): the answer is whether every axis overlaps by t.
  bool all_deep = true;
  for (int pass = 0; pass < 2; ++pass) {
    const Poly_view x = pass ? b : a, y = pass ? a : b;
    for (int i = 0; i < x.n; ++i) {
      const Vec2 p = x[i], q = x[next_index(i, x.n)];
      const double ex = q.x - p.x, ey = q.y - p.y, l = std::sqrt(ex * ex + ey * ey);
      const double nx = ey / l, ny = -ex / l;
      double hx = -HUGE_VAL, ly = HUGE_VAL;
      for (int k = 0; k < x.n; ++k) hx = std::max(hx, x[k].x * nx + x[k].y * ny);
      for (int k = 0; k < y.n; ++k) ly = std::min(ly, y[k].x * nx + y[k].y * ny);
      const double o = hx - ly;
      if (o < t - margin) return 0;  // this axis alone keeps the depth below t
      if (!(o >= t + margin)) all_deep = false;
    }
  }
  return all_deep ? 1 : -1;
}

}  // namespace

bool penetrates_at_least(Poly_view a, Poly_view b, double t) {
  if (a.n * b.n <= 64) {
    const int r = penetrates_in_double(a, b, t);
    if (r >= 0) return r == 1;
  }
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
