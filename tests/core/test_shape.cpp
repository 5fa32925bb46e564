// Shapes against closed forms: areas of regular polygons, rectangles, the Eq. 11-12
// transform, hull cleaning, the superellipse chord-height bound.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <cmath>
#include <vector>

#include "afpack/core/detmath.h"
#include "afpack/core/error.h"
#include "afpack/core/rng.h"
#include "afpack/core/shape.h"
#include "afpack/geometry/hull.h"

using namespace afpack;

TEST(Shape, RegularPolygonAreaAndCircumradius) {
  for (int n : {3, 4, 5, 6, 7, 8, 64}) {
    const Shape s = make_regular(n);
    ASSERT_EQ(static_cast<int>(s.v.size()), n);
    EXPECT_TRUE(is_strictly_convex_ccw(s.view()));
    EXPECT_NEAR(polygon_area(s.view()), 0.5 * n * std::sin(2 * M_PI / n), 1e-14);
    EXPECT_NEAR(circumradius(s.view()), 1.0, 1e-15);
    const Vec2 c = polygon_centroid(s.view());
    EXPECT_NEAR(c.x, 0, 1e-15);
    EXPECT_NEAR(c.y, 0, 1e-15);
    // The bottom edge is horizontal (unrotated lattices rely on it).
    double ymin = 1;
    for (const Vec2& p : s.v) ymin = std::min(ymin, p.y);
    int on_bottom = 0;
    for (const Vec2& p : s.v) on_bottom += std::fabs(p.y - ymin) < 1e-15;
    EXPECT_EQ(on_bottom, 2) << n;
  }
  EXPECT_THROW(make_regular(2), Input_error);
}

TEST(Shape, RectangleAspect) {
  const Shape s = make_rectangle(3.0);
  ASSERT_EQ(s.v.size(), 4u);
  double w = 0, h = 0;
  for (const Vec2& p : s.v) {
    w = std::max(w, 2 * p.x);
    h = std::max(h, 2 * p.y);
  }
  EXPECT_NEAR(w / h, 3.0, 1e-14);
  EXPECT_NEAR(w * w + h * h, 4.0, 1e-14);  // circumradius 1: half-diagonal 1
  EXPECT_THROW(make_rectangle(0), Input_error);
  EXPECT_THROW(make_rectangle(-1), Input_error);
}

TEST(Shape, UserPointsTakeHullDropDuplicatesAndCollinear) {
  // A square with a duplicate vertex, a collinear midpoint and an interior point.
  const Shape s = make_from_points({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {2, 2}, {0, 2}, {1, 1}}, "shape");
  EXPECT_EQ(s.v.size(), 4u);
  EXPECT_TRUE(is_strictly_convex_ccw(s.view()));
  EXPECT_NEAR(polygon_area(s.view()), 2.0, 1e-14);  // unit circumradius square
  EXPECT_THROW(make_from_points({{0, 0}, {1, 1}, {2, 2}}, "shape"), Input_error);
  EXPECT_THROW(make_from_points({{0, 0}, {0, 0}, {0, 0}}, "shape"), Input_error);
  EXPECT_THROW(make_from_points({{0, 0}, {1, NAN}, {0, 1}}, "shape"), Input_error);
}

TEST(Shape, RandomConvexIsConvexAndReproducible) {
  Rng r1(9), r2(9);
  for (int i = 0; i < 200; ++i) {
    const int k = 3 + i % 10;
    const Shape a = make_random_convex(k, r1), b = make_random_convex(k, r2);
    ASSERT_TRUE(is_strictly_convex_ccw(a.view()));
    ASSERT_LE(static_cast<int>(a.v.size()), k);
    ASSERT_EQ(a.v.size(), b.v.size());
    for (std::size_t j = 0; j < a.v.size(); ++j) ASSERT_TRUE(a.v[j] == b.v[j]);
    EXPECT_NEAR(circumradius(a.view()), 1.0, 1e-14);
  }
}

TEST(Shape, SuperellipseChordHeightBound) {
  for (double m : {1.0, 2.0, 4.0, 10.0}) {
    const double a = 2.0, b = 1.0, tol = 1e-3;
    const Shape s = make_superellipse(a, b, m, tol, 0);
    ASSERT_TRUE(is_strictly_convex_ccw(s.view()));
    // Map the unit-circumradius polygon back to curve coordinates: its extreme-x
    // vertices are the curve points (+-a, 0), which fixes the scale and the translation.
    Vec2 lo = s.v[0], hi = s.v[0];
    for (const Vec2& p : s.v) {
      if (p.x < lo.x) lo = p;
      if (p.x > hi.x) hi = p;
    }
    const double k = 2 * a / (hi.x - lo.x);
    const Vec2 o{0.5 * (hi.x + lo.x), 0.5 * (hi.y + lo.y)};
    auto curve = [&](Vec2 p) { return k * (p - o); };
    // Every vertex is on the curve; every curve point is within tol*max(a,b) of the polygon.
    for (const Vec2& p : s.v) {
      const Vec2 q = curve(p);
      const double f = std::pow(std::fabs(q.x / a), m) + std::pow(std::fabs(q.y / b), m);
      EXPECT_NEAR(f, 1.0, 1e-9) << "m=" << m;
    }
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
      const double t = 2 * M_PI * i / 20000;
      auto sp = [&](double u) { return std::copysign(std::pow(std::fabs(u), 2 / m), u); };
      const Vec2 q{a * sp(std::cos(t)), b * sp(std::sin(t))};
      double d = HUGE_VAL;  // distance to the polygon boundary
      for (std::size_t j = 0; j < s.v.size(); ++j) {
        const Vec2 p0 = curve(s.v[j]), p1 = curve(s.v[(j + 1) % s.v.size()]);
        const Vec2 e = p1 - p0;
        const double t01 = std::clamp(dot(q - p0, e) / norm2(e), 0.0, 1.0);
        d = std::min(d, norm(q - (p0 + t01 * e)));
      }
      worst = std::max(worst, d);
    }
    EXPECT_LE(worst, tol * a * 1.01) << "m=" << m;
  }
  EXPECT_THROW(make_superellipse(1, 1, 0.5, 1e-3, 0), Input_error);
  EXPECT_EQ(make_superellipse(1, 1, 2, 0, 24).v.size(), 24u);
}

TEST(Shape, TransformRotatesAndScalesAboutCentroid) {
  const Shape s = make_regular(5);
  std::vector<Vec2> out;
  transform_shape(s, 0.7, 2.0, 2.0, out);
  EXPECT_NEAR(polygon_area({out.data(), 5}), 4 * polygon_area(s.view()), 1e-13);
  EXPECT_NEAR(circumradius({out.data(), 5}), 2.0, 1e-14);
  for (int i = 0; i < 5; ++i) {  // rotation by 0.7 maps vertex angles by +0.7
    const double want = std::atan2(s.v[i].y, s.v[i].x) + 0.7;
    EXPECT_NEAR(std::remainder(std::atan2(out[i].y, out[i].x) - want, 2 * M_PI), 0, 1e-14);
  }
  transform_shape(s, 0.0, 3.0, 0.5, out);  // two factors: area scales by l1*l2
  EXPECT_NEAR(polygon_area({out.data(), 5}), 1.5 * polygon_area(s.view()), 1e-13);
}

// Torres's regular mode: consecutive vertices span 2 pi / n +- 2 v on the generating
// circle, so edge lengths (chords, scaled alike) lie within [sin(pi/n - v), sin(pi/n + v)]
// of each other; v = 0 is the regular polygon; v >= 180 / n is refused.
TEST(Shape, JitteredRegularStaysWithinItsJitter) {
  Rng rng(3);
  for (int n : {5, 7, 20}) {
    const double v = 5 * M_PI / 180;
    const double bound = std::sin(M_PI / n + v) / std::sin(M_PI / n - v);
    double widest = 1;
    for (int k = 0; k < 200; ++k) {
      const Shape s = make_jittered_regular(n, 5, rng);
      ASSERT_EQ(s.v.size(), static_cast<std::size_t>(n));
      double lo = 1e300, hi = 0;
      for (int i = 0; i < n; ++i) {
        const double e = norm(s.v[(i + 1) % n] - s.v[i]);
        lo = std::min(lo, e), hi = std::max(hi, e);
      }
      EXPECT_LE(hi / lo, bound * (1 + 1e-12));
      widest = std::max(widest, hi / lo);
      EXPECT_NEAR(circumradius(s.view()), 1.0, 1e-12);
    }
    EXPECT_GT(widest, 1.0 + 0.3 * (bound - 1));  // the jitter is really there
    const Shape r = make_jittered_regular(n, 0, rng);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(norm(r.v[(i + 1) % n] - r.v[i]), 2 * std::sin(M_PI / n), 1e-12);
  }
  EXPECT_THROW(make_jittered_regular(5, 36, rng), Input_error);
}

// The area of a small polygon far from the origin, against the exact area of the same
// doubles (CGAL Epeck): the shoelace about the origin lost it to cancellation (particles
// of size 1e-3 at 1e6 summed to a density of -2.07 in report.json).
TEST(Shape, AreaFarFromTheOriginIsTheExactAreaOfItsDoubles) {
  Rng rng(11);
  for (const Vec2 off : {Vec2{0, 0}, Vec2{1e6, 1e6}, Vec2{-3e5, 2.5e4}, Vec2{1e8, -1e8}}) {
    for (int k = 0; k < 50; ++k) {
      const int n = 3 + static_cast<int>(rng.uniform01() * 10);
      const double size = std::pow(10.0, -3 + 3 * rng.uniform01());
      std::vector<Vec2> v;
      const Shape s = make_regular(n);
      transform_shape(s, 6.28 * rng.uniform01(), size, size, v);
      for (Vec2& p : v) p = p + off;
      CGAL::Polygon_2<CGAL::Epeck> exact;
      for (const Vec2& p : v) exact.push_back(CGAL::Epeck::Point_2(p.x, p.y));
      const double want = CGAL::to_double(exact.area());
      EXPECT_NEAR(polygon_area({v.data(), n}), want, 1e-9 * want) << "n " << n << " size " << size << " at " << off.x;
    }
  }
}
