#include "gjk_oracle.h"

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "afpack/core/shape.h"
#include "afpack/geometry/gjk.h"
#include "afpack/geometry/hull.h"
#include "afpack/geometry/kernels.h"
#include "afpack/geometry/penetration.h"
#include "exact_convex.h"

namespace afpack::oracle {

namespace {

using EK = Exact_kernel;

std::vector<Vec2> place_shape(const Shape& s, double size, double angle, Vec2 at) {
  std::vector<Vec2> v;
  transform_shape(s, angle, size, size, v);
  for (Vec2& p : v) p = p + at;
  std::vector<Vec2> h = convex_hull_exact(v);  // rounding may break strict convexity
  return h;
}

Vec2 support_point(const std::vector<Vec2>& p, Vec2 u) {
  Vec2 best = p[0];
  for (const Vec2& q : p)
    if (dot(q, u) > dot(best, u)) best = q;
  return best;
}

void shift(std::vector<Vec2>& p, Vec2 t) {
  for (Vec2& q : p) q = q + t;
}

}  // namespace

const std::vector<std::string>& pair_families() {
  static const std::vector<std::string> f{"random", "gap", "parallel", "vertex_on_edge"};
  return f;
}

Pair make_pair(const std::string& family, bool far, Rng& rng) {
  Pair r;
  r.family = family + (far ? "_far" : "");
  const double two_pi = 6.283185307179586;
  if (family == "random" || family == "gap") {
    const Shape sa = make_random_convex(3 + static_cast<int>(rng.below(10)), rng);
    const Shape sb = make_random_convex(3 + static_cast<int>(rng.below(10)), rng);
    const double ra = 0.5 + 1.5 * rng.uniform01(), rb = 0.5 + 1.5 * rng.uniform01();
    r.a = place_shape(sa, ra, two_pi * rng.uniform01(), {0, 0});
    const double th = two_pi * rng.uniform01();
    const Vec2 u{std::cos(th), std::sin(th)};
    r.b = place_shape(sb, rb, two_pi * rng.uniform01(), {0, 0});
    // Put B's extreme point in -u at A's extreme point in u, plus g u: the gap is then
    // g (g > 0) or a penetration of about |g| (g < 0).
    double g;
    if (family == "random") g = (rng.uniform01() - 0.4) * (ra + rb);
    else {
      const double mag = std::pow(10.0, -15.0 + 12.0 * rng.uniform01()) * std::max(ra, rb);
      g = rng.below(2) ? mag : -mag;
    }
    shift(r.b, support_point(r.a, u) - support_point(r.b, -u) + g * u);
  } else if (family == "parallel") {
    // Axis-aligned boxes on a dyadic grid sharing an edge line exactly.
    auto q = [&](double lo, double hi) { return std::ldexp(std::floor(std::ldexp(lo + (hi - lo) * rng.uniform01(), 20)), -20); };
    const double x0 = q(-1, 0), x1 = q(0.1, 1), y0 = q(-1, -0.1), y1 = 0.0;
    r.a = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    const double bx0 = q(-1.5, 0.5), bx1 = bx0 + q(0.1, 1), by1 = q(0.1, 1);
    r.b = {{bx0, 0.0}, {bx1, 0.0}, {bx1, by1}, {bx0, by1}};
    if (rng.below(2)) {  // or a rotated copy with a shared slanted edge line: (1,1) slope
      for (auto* poly : {&r.a, &r.b})
        for (Vec2& p : *poly) p = {p.x - p.y, p.x + p.y};  // exact on the dyadic grid
    }
  } else {  // vertex_on_edge
    const Shape sa = make_random_convex(3 + static_cast<int>(rng.below(10)), rng);
    r.a = place_shape(sa, 1.0, two_pi * rng.uniform01(), {0, 0});
    const int i = static_cast<int>(rng.below(r.a.size()));
    const Vec2 p = r.a[i], qv = r.a[(i + 1) % r.a.size()];
    const Vec2 m{0.5 * (p.x + qv.x), 0.5 * (p.y + qv.y)};
    // B: a triangle with one vertex at m (maybe not exactly on the edge after rounding
    // of m: the exact oracle decides), opening outward.
    const Vec2 e = qv - p;
    const Vec2 n{e.y, -e.x};
    const double s = 0.5 / norm(n);
    r.b = {m, m + s * n + 0.3 * s * e, m + s * n - 0.3 * s * e};
    r.b = convex_hull_exact(r.b);
  }
  if (far) {
    const Vec2 t{1e7 * (1 + rng.uniform01()), -1e7 * (1 + rng.uniform01())};
    shift(r.a, t);
    shift(r.b, t);
  }
  return r;
}

double tolerance_band(const Pair& p) {
  double size = 0, m = 0;
  for (const auto* poly : {&p.a, &p.b}) {
    const Vec2 c = polygon_centroid({poly->data(), static_cast<int>(poly->size())});
    for (const Vec2& q : *poly) {
      size = std::max(size, norm(q - c));
      m = std::max({m, std::fabs(q.x), std::fabs(q.y)});
    }
  }
  return 1e-9 * size + 32 * DBL_EPSILON * m;
}

Exact_truth exact_truth(const Pair& p) {
  const EPoly pa = exact_polygon(p.a), pb = exact_polygon(p.b);
  Exact_truth t;
  t.interiors_overlap = interiors_overlap(pa, pb);
  if (t.interiors_overlap) {
    // Only its magnitude is needed (inside or outside the band); the sign is exact.
    const double depth = penetration_depth({p.a.data(), (int)p.a.size()}, {p.b.data(), (int)p.b.size()});
    t.signed_gap = -std::max(depth, 0.0);
    return t;
  }
  // Exact distance between disjoint convex polygons: attained vertex-to-edge.
  EK::FT best = -1;
  auto scan = [&](const CGAL::Polygon_2<EK>& x, const CGAL::Polygon_2<EK>& y) {
    for (auto v = x.vertices_begin(); v != x.vertices_end(); ++v)
      for (auto e = y.edges_begin(); e != y.edges_end(); ++e) {
        const EK::FT d = CGAL::squared_distance(*v, *e);
        if (best < 0 || d < best) best = d;
      }
  };
  scan(pa, pb);
  scan(pb, pa);
  t.signed_gap = std::sqrt(CGAL::to_double(CGAL::exact(best)));
  return t;
}

void crosscheck(const Pair& p, Crosscheck_counts& c) {
  const Exact_truth t = exact_truth(p);
  const Gjk_result g = gjk_distance({p.a.data(), (int)p.a.size()}, {p.b.data(), (int)p.b.size()});
  const double tau = tolerance_band(p);
  const bool exact_overlap = t.interiors_overlap;
  const bool disagree = g.overlap != exact_overlap;
  ++c.pairs;
  if (std::fabs(t.signed_gap) > tau) {
    ++c.outside_band;
    if (disagree) ++c.disagree_outside;
    if (!exact_overlap) {
      const double err = std::fabs(g.distance - t.signed_gap);
      c.worst_distance_error = std::max(c.worst_distance_error, err / tau);
      if (err > tau) ++c.distance_errors;
    }
  } else if (disagree) {
    ++c.disagree_inside;
  }
}

}  // namespace afpack::oracle
