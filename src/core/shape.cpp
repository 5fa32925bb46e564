#include "afpack/core/shape.h"

#include <algorithm>
#include <cmath>

#include "afpack/core/detmath.h"
#include "afpack/core/error.h"
#include "afpack/geometry/hull.h"

namespace afpack {

namespace {

// Recentre at the area centroid, scale to circumradius 1, then take the exact hull of
// the rounded coordinates so the stored polygon is strictly convex as written.
Shape finalize(std::vector<Vec2> pts, const std::string& field) {
  std::vector<Vec2> h = convex_hull_exact(pts);
  if (h.size() < 3) throw Input_error(field + ": polygon is degenerate (fewer than 3 non-collinear vertices)");
  const Vec2 c = polygon_centroid({h.data(), static_cast<int>(h.size())});
  double r = 0;
  for (Vec2& p : h) {
    p = p - c;
    r = std::max(r, norm(p));
  }
  if (!(r > 0) || !std::isfinite(r)) throw Input_error(field + ": polygon is degenerate (zero size)");
  for (Vec2& p : h) p = (1.0 / r) * p;
  Shape s;
  s.v = convex_hull_exact(h);
  if (s.v.size() < 3 || !(polygon_area(s.view()) > 1e-12))
    throw Input_error(field + ": polygon is degenerate (zero area)");
  return s;
}

Vec2 unit(double angle) {
  double s, c;
  detmath::sincos(angle, s, c);
  return {c, s};
}

}  // namespace

double polygon_area(Poly_view p) {
  // About the first vertex: the products stay the size of the polygon, not of its
  // position (tiny particles at 1e6 summed to areas off by 1e-4 from the origin's).
  if (p.n < 3) return 0;
  const Vec2 o = p[0];
  double a = 0;
  for (int i = 1; i + 1 < p.n; ++i) a += cross(p[i] - o, p[i + 1] - o);
  return 0.5 * a;
}

Vec2 polygon_centroid(Poly_view p) {
  // Shift to the first vertex first: keeps the cross products small far from the origin.
  const Vec2 o = p[0];
  double a = 0, cx = 0, cy = 0;
  for (int i = 0; i < p.n; ++i) {
    const Vec2 u = p[i] - o, w = p[next_index(i, p.n)] - o;
    const double k = cross(u, w);
    a += k;
    cx += (u.x + w.x) * k;
    cy += (u.y + w.y) * k;
  }
  if (a == 0) return o;
  return {o.x + cx / (3 * a), o.y + cy / (3 * a)};
}

double circumradius(Poly_view p) {
  double r2 = 0;
  for (int i = 0; i < p.n; ++i) r2 = std::max(r2, norm2(p[i]));
  return std::sqrt(r2);
}

Shape make_regular(int n) {
  if (n < 3) throw Input_error("regular polygon: vertices must be >= 3");
  std::vector<Vec2> pts;
  // First vertex at -pi/2 - pi/n puts edge 0 horizontal at the bottom.
  for (int k = 0; k < n; ++k) pts.push_back(unit(-detmath::pi / 2 - detmath::pi / n + 2 * detmath::pi * k / n));
  return finalize(pts, "regular polygon");
}

Shape make_rectangle(double aspect) {
  if (!(aspect > 0) || !std::isfinite(aspect)) throw Input_error("rectangle: aspect must be a finite number > 0");
  const double w = aspect, h = 1.0;
  return finalize({{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}}, "rectangle");
}

Shape make_from_points(const std::vector<Vec2>& pts, const std::string& field) {
  for (const Vec2& p : pts)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Input_error(field + ": coordinates must be finite");
  return finalize(pts, field);
}

Shape make_random_convex(int k, Rng& rng) {
  if (k < 3) throw Input_error("random_convex: vertex count must be >= 3");
  std::vector<double> ang(k);
  std::vector<Vec2> pts(k);
  for (int attempt = 0;; ++attempt) {
    for (double& a : ang) a = 2 * detmath::pi * rng.uniform01();
    std::sort(ang.begin(), ang.end());
    for (int i = 0; i < k; ++i) pts[i] = unit(ang[i]);
    const double area = polygon_area({pts.data(), k});
    // 5% of the circle's area; k >= 3 random points reach it with probability > 0.9.
    if (area >= 0.05 * detmath::pi && convex_hull_exact(pts).size() >= 3) break;
    if (attempt > 10000) throw Input_error("random_convex: could not draw a non-degenerate polygon");
  }
  return finalize(pts, "random_convex");
}

Shape make_jittered_regular(int n, double jitter_deg, Rng& rng) {
  if (n < 3) throw Input_error("regular: vertex count must be >= 3");
  if (!(jitter_deg >= 0) || !(jitter_deg < 180.0 / n))
    throw Input_error("regular: jitter must be >= 0 and < 180 / vertices degrees (" + std::to_string(180.0 / n) + ")");
  std::vector<Vec2> pts(n);
  const double t0 = 2 * detmath::pi * rng.uniform01(), v = jitter_deg * detmath::pi / 180;
  for (int i = 0; i < n; ++i) pts[i] = unit(t0 + 2 * detmath::pi * i / n + v * (2 * rng.uniform01() - 1));
  return finalize(pts, "regular");
}

Shape make_superellipse(double a, double b, double m, double tol, int vertices) {
  if (!(a > 0 && b > 0) || !std::isfinite(a) || !std::isfinite(b))
    throw Input_error("superellipse: semi-axes must be finite and > 0");
  if (!(m >= 1) || !std::isfinite(m)) throw Input_error("superellipse: exponent m must be >= 1 (m < 1 is concave)");
  const double scale = std::max(a, b);
  auto at = [&](double t) {
    double s, c;
    detmath::sincos(t, s, c);
    auto sp = [&](double u) {  // sign(u) |u|^(2/m)
      if (u == 0) return 0.0;
      const double r = detmath::pow(std::fabs(u), 2.0 / m);
      return u < 0 ? -r : r;
    };
    return Vec2{a * sp(c), b * sp(s)};
  };
  std::vector<Vec2> pts;
  if (vertices > 0) {
    if (vertices < 3) throw Input_error("superellipse: vertices must be >= 3");
    for (int k = 0; k < vertices; ++k) pts.push_back(at(2 * detmath::pi * k / vertices));
    return finalize(pts, "superellipse");
  }
  if (!(tol > 0) || !(tol < 0.5)) throw Input_error("superellipse: tolerance must be in (0, 0.5)");
  // Adaptive sampling (Han, Feng & Owen 2006): split a parameter interval while the
  // curve's midpoint lies farther than tol from the chord.
  const double htol = tol * scale;
  // Sample the first quadrant (u in [0, pi/2], with its end points exactly (a,0) and
  // (0,b)) and mirror it: the polygon is then exactly symmetric, which an unrounded
  // 2*pi parametrisation is not (cos(pi/2) != 0 in double, and |.|^(2/m) magnifies it).
  const double half_pi = detmath::pi / 2;
  auto q1 = [&](double u) {
    if (u <= 0) return Vec2{a, 0};
    if (u >= half_pi) return Vec2{0, b};
    return at(u);
  };
  struct Span { double t0, t1; int depth; };
  std::vector<Span> stack{{0, half_pi, 0}};
  std::vector<Vec2> quad;  // first-quadrant samples from (a,0), excluding (0,b)
  while (!stack.empty()) {
    Span sp = stack.back();
    stack.pop_back();
    const double tm = 0.5 * (sp.t0 + sp.t1);
    const Vec2 p0 = q1(sp.t0), p1 = q1(sp.t1), pm = q1(tm);
    const Vec2 d = p1 - p0;
    const double len = norm(d);
    const double h = len > 0 ? std::fabs(cross(d, pm - p0)) / len : norm(pm - p0);
    if (h > htol && sp.depth < 16) {  // 2^16 spans per quadrant bound the work
      stack.push_back({tm, sp.t1, sp.depth + 1});  // LIFO: left half first
      stack.push_back({sp.t0, tm, sp.depth + 1});
    } else {
      quad.push_back(p0);
    }
  }
  const int k = static_cast<int>(quad.size());
  for (int i = 0; i < k; ++i) pts.push_back(quad[i]);
  pts.push_back({0, b});
  for (int i = k - 1; i >= 1; --i) pts.push_back({-quad[i].x, quad[i].y});
  pts.push_back({-a, 0});
  for (int i = 1; i < k; ++i) pts.push_back({-quad[i].x, -quad[i].y});
  pts.push_back({0, -b});
  for (int i = k - 1; i >= 1; --i) pts.push_back({quad[i].x, -quad[i].y});
  return finalize(pts, "superellipse");
}

void transform_shape(const Shape& ref, double alpha, double l1, double l2, std::vector<Vec2>& out) {
  double s, c;
  detmath::sincos(alpha, s, c);
  scale_rotate(ref, s, c, l1, l2, out);
}

void scale_rotate(const Shape& ref, double s, double c, double l1, double l2, std::vector<Vec2>& out) {
  out.resize(ref.v.size());
  for (std::size_t i = 0; i < ref.v.size(); ++i) {
    const double x = l1 * ref.v[i].x, y = l2 * ref.v[i].y;  // U_n (Eq. 12)
    out[i] = {c * x - s * y, s * x + c * y};               // R_n (Eq. 11)
  }
}

}  // namespace afpack

namespace afpack {

double principal_angle_deg(Poly_view p) {
  const Vec2 c = polygon_centroid(p);
  double ixx = 0, iyy = 0, ixy = 0;  // second moments about c, by triangles (c, p_i, p_i+1)
  for (int i = 0; i < p.n; ++i) {
    const Vec2 a = p[i] - c, b = p[next_index(i, p.n)] - c;
    const double cr = cross(a, b);
    ixx += cr * (a.y * a.y + a.y * b.y + b.y * b.y) / 12;
    iyy += cr * (a.x * a.x + a.x * b.x + b.x * b.x) / 12;
    ixy += cr * (a.x * b.y + 2 * a.x * a.y + 2 * b.x * b.y + b.x * a.y) / 24;
  }
  // Isotropic to rounding (regular polygons): no axis.
  if (std::abs(iyy - ixx) + std::abs(2 * ixy) <= 1e-9 * (std::abs(ixx) + std::abs(iyy))) return -1;
  double ang = 0.5 * std::atan2(2 * ixy, iyy - ixx) * 180 / M_PI;
  if (ang < 0) ang += 180;
  return ang >= 180 ? ang - 180 : ang;
}

double inradius_about(Poly_view v, Vec2 c) {
  double d = HUGE_VAL;
  for (int i = 0; i < v.n; ++i) {
    const Vec2 a = v[i], t = v[next_index(i, v.n)] - a;
    d = std::min(d, cross(t, c - a) / norm(t));
  }
  return d;
}

}  // namespace afpack
