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
// to rounding (the maxima are taken over fewer, equal-valued points). In T: long double,
// or double first (penetrates_in_double).
template <class T>
T sat_overlap(Poly_view a, Poly_view b, T stop, bool walk) {
  constexpr T inf = std::numeric_limits<T>::infinity();
  T depth = inf;
  auto axes = [&](Poly_view x, Poly_view y) {
    int j = -1;  // walk: y's vertex of least projection on the previous axis
    for (int i = 0; i < x.n && depth >= stop; ++i) {
      const Vec2 p = x[i], q = x[next_index(i, x.n)];
      const T ex = T(q.x) - p.x, ey = T(q.y) - p.y;
      const T l = std::sqrt(ex * ex + ey * ey);
      const T nx = ey / l, ny = -ex / l;
      auto proj = [&](Vec2 v) { return v.x * nx + v.y * ny; };
      T hx = -inf, ly = inf;
      if (!walk || j < 0) {  // a full scan (walk: the first axis only)
        for (int k = 0; k < x.n && !walk; ++k) hx = std::max(hx, proj(x[k]));
        for (int k = 0; k < y.n; ++k)
          if (const T pk = proj(y[k]); pk < ly) ly = pk, j = k;
      } else {
        ly = proj(y[j]);
        for (int steps = 0; steps < y.n; ++steps) {
          const int k = next_index(j, y.n);
          const T lk = proj(y[k]);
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
// distance to y's edge lines (negative outside), in T; m: largest |coordinate| of y, and
// of what it held.
template <class T>
T mean_depth(Poly_view x, Poly_view y, T& m) {
  T px = 0, py = 0;
  for (int k = 0; k < x.n; ++k) px += x[k].x, py += x[k].y;
  px /= x.n, py /= x.n;
  T d = std::numeric_limits<T>::infinity();
  for (int i = 0; i < y.n; ++i) {
    const Vec2 u = y[i], w = y[next_index(i, y.n)];
    const T ex = T(w.x) - u.x, ey = T(w.y) - u.y;
    d = std::min(d, (ex * (py - u.y) - ey * (px - u.x)) / std::sqrt(ex * ex + ey * ey));  // CCW: inside > 0
    m = std::max({m, std::fabs(T(u.x)), std::fabs(T(u.y))});
  }
  return d;
}


// The two tests of penetrates_at_least below in double, for polygons of few vertices:
// 1 (true) or 0 (false) where every value they rest on clears its threshold by more than
// `margin`, which bounds the difference between the double and the long double values
// many times over; -1 (undecided) otherwise. The long double code then decides, so the
// answer is always its answer. (x87 long double is several times slower than SSE
// double: these tests were a tenth of a gravity packing's thread at 10^5 pentagons.)
int penetrates_in_double(Poly_view a, Poly_view b, double t) {
  double m = 0;
  const double dm = std::max(mean_depth<double>(a, b, m), mean_depth<double>(b, a, m));
  // Each value is a few sums and products of coordinates below m (and a mean of up to
  // n of them): its rounding is below (n + 8) eps m; 8 times that.
  const double margin = 8.0 * (a.n + b.n + 8) * std::numeric_limits<double>::epsilon() * m;
  const double deep = 2.0 * t + 1e-15 * m;
  if (dm >= deep + margin) return 1;
  if (!(dm < deep - margin)) return -1;
  // The SAT's plain scan, stopped once an axis is surely below t.
  const double d = sat_overlap<double>(a, b, t - margin, false);
  if (d < t - margin) return 0;
  return d >= t + margin ? 1 : -1;
}

}  // namespace

double penetration_depth(Poly_view a, Poly_view b) {
  return static_cast<double>(std::max(sat_overlap<long double>(a, b, -HUGE_VALL, false), 0.0L));
}

bool penetrates_at_least(Poly_view a, Poly_view b, double t) {
  if (a.n * b.n <= 64) {
    const int r = penetrates_in_double(a, b, t);
    if (r >= 0) return r == 1;
  }
  // A point of a at depth d inside b must travel at least d for the two to separate,
  // so the penetration depth is >= d. Taken only with a margin (twice t, plus far
  // more than the rounding of both computations) that keeps the answer the SAT's.
  long double m = 0;
  const long double da = mean_depth<long double>(a, b, m), db = mean_depth<long double>(b, a, m);
  if (std::max(da, db) >= 2.0L * t + 1e-15L * m) return true;
  // Polygons of many vertices (ellipses) take the O(n + m) walk; few, the plain scan.
  const long double d = sat_overlap<long double>(a, b, t, a.n * b.n > 64);
  return std::max(d, 0.0L) >= t;
}

}  // namespace afpack
