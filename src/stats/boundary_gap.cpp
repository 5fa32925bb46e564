#include "afpack/stats/boundary_gap.h"

#include <algorithm>
#include <cmath>

#include "afpack/core/tolerances.h"
#include "afpack/packing/grid.h"

namespace afpack {

namespace {
double point_polygon_distance(Vec2 p, Poly_view v) {
  bool inside = true;
  double best = HUGE_VAL;
  for (int i = 0; i < v.n; ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.n];
    if (cross(b - a, p - a) < 0) inside = false;
    best = std::min(best, segment_distance(p, a, b));
  }
  return inside ? 0.0 : best;
}
}  // namespace

Boundary_gap boundary_gap(const Domain& d, const Particle_set& ps) {
  Boundary_gap g;
  const std::size_t n = ps.count();
  if (n == 0) return g;
  double smin = HUGE_VAL, smean = 0, rmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    smin = std::min(smin, ps.size[i]);
    smean += ps.size[i];
    rmax = std::max<double>(rmax, ps.radius[i]);
  }
  smean /= n;
  Vec2 lo, hi;
  d.bbox(lo, hi);
  Particle_grid grid;
  grid.init(lo, hi, 2 * rmax, std::max<std::int64_t>(1 << 16, 4 * (std::int64_t)n));
  for (std::size_t i = 0; i < n; ++i) grid.insert(static_cast<int>(i), ps.center[i]);
  const double cap = 4 * rmax;  // farther than this counts as cap
  double sum = 0;
  for (const Boundary_segment& s : d.segments()) {
    const double len = norm(s.b - s.a);
    const int k = std::max(1, static_cast<int>(std::ceil(len / (0.25 * smin))));
    for (int i = 0; i < k; ++i) {
      const Vec2 p = s.a + ((i + 0.5) / k) * (s.b - s.a);
      // Nearest particle: within rmax first (most samples have one), then within cap.
      // A particle whose disc is no nearer than the best so far cannot be nearer: the
      // minimum is the same as over all of them.
      double best = cap;
      auto nearer = [&](int j) {
        if (norm(p - ps.center[j]) - ps.radius[j] >= best) return;
        best = std::min(best, point_polygon_distance(p, ps.poly(j)));
      };
      grid.query(p, 2 * rmax, nearer);
      if (best > rmax) grid.query(p, cap + rmax, nearer);
      sum += best;
      g.max = std::max(g.max, best);
      ++g.samples;
    }
  }
  g.mean = sum / g.samples / smean;
  g.max /= smean;
  // Fitted particles that really touch a boundary line (Alg. 4 output).
  long fitted = 0, touching = 0;
  const auto segs = d.segments();
  // Only a segment within 1e-9 of its size of one of its vertices makes a particle
  // touch, and its vertices lie within rmax of its centre: the segments binned near the
  // centre (all within the old filter below) decide it, not a scan of all of them.
  std::vector<std::pair<Vec2, Vec2>> ends;
  for (const Boundary_segment& s : segs) ends.push_back({s.a, s.b});
  Segment_grid seg_grid;
  seg_grid.init(lo, hi, 2 * rmax, ends);
  for (std::size_t i = 0; i < n; ++i) {
    if (!ps.fitted[i]) continue;
    ++fitted;
    const Poly_view v = ps.poly(i);
    double best = HUGE_VAL;
    seg_grid.query(ps.center[i], 2 * rmax, [&](int k) {
      const Boundary_segment& s = segs[k];
      if (norm(s.a - ps.center[i]) > 2 * rmax + norm(s.b - s.a)) return;
      best = std::min(best, polygon_segment_gap(v, s.a, s.b));
    });
    if (best <= tol::touch_report * ps.size[i]) ++touching;
  }
  g.touching_fraction = fitted ? static_cast<double>(touching) / fitted : 1.0;
  return g;
}

}  // namespace afpack
