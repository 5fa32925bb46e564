// Oracle: our O(n+m) locus (Alg. 1-2) against the exact convex hull of all n*m vertex
// differences a_i - b_j on Epeck, which is A (+) (-B) for convex A and B (and, for a
// segment A, the hull of the two translated copies of -B): the same cyclic vertex list.
// Integer-coordinate inputs make every kernel exact, so fast and filtered must then give
// the same vertices as exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exact_convex.h"

#include "afpack/core/shape.h"
#include "afpack/geometry/hull.h"
#include "afpack/geometry/kernels.h"
#include "afpack/geometry/locus.h"

using namespace afpack;
using EK = Exact_kernel;

namespace {

using Ring = std::vector<EK::Point_2>;

Ring oracle_sum(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Ring pa;
  for (const Vec2& w : a) pa.emplace_back(w.x, w.y);
  return oracle::minkowski_difference_hull(pa, b);
}

// Two convex counter-clockwise rings without collinear vertices bound the same region
// exactly when their vertex lists are equal up to the starting vertex.
bool same_region(const Ring& ours, const Ring& oracle) {
  const std::size_t n = oracle.size();
  if (ours.size() != n || n < 3) return false;
  const auto start = std::find(ours.begin(), ours.end(), oracle[0]);
  if (start == ours.end()) return false;
  const std::size_t k = static_cast<std::size_t>(start - ours.begin());
  for (std::size_t i = 0; i < n; ++i)
    if (ours[(k + i) % n] != oracle[i]) return false;
  return true;
}

std::vector<Vec2> random_poly(Rng& rng, double size, Vec2 at) {
  const Shape s = make_random_convex(3 + static_cast<int>(rng.below(14)), rng);
  std::vector<Vec2> v;
  transform_shape(s, 6.283185307179586 * rng.uniform01(), size, size, v);
  for (Vec2& p : v) p = p + at;
  return convex_hull_exact(v);
}

void expect_locus(const std::vector<Vec2>& a, const std::vector<Vec2>& b, const char* what) {
  Ring out;
  minkowski_locus<EK>({a.data(), (int)a.size()}, {b.data(), (int)b.size()}, out);
  EXPECT_TRUE(same_region(out, oracle_sum(a, b))) << what;
  // No collinear vertices in the output.
  const int n = static_cast<int>(out.size());
  for (int i = 0; i < n; ++i)
    ASSERT_EQ(CGAL::orientation(out[i], out[(i + 1) % n], out[(i + 2) % n]), CGAL::LEFT_TURN) << what;
}

}  // namespace

TEST(Locus, RandomConvexPairsMatchMinkowskiSum) {
  Rng rng(11);
  for (int i = 0; i < 150; ++i) {
    const auto a = random_poly(rng, 0.3 + 3 * rng.uniform01(), {10 * rng.uniform01(), -5 * rng.uniform01()});
    const auto b = random_poly(rng, 0.3 + 3 * rng.uniform01(), {0, 0});
    expect_locus(a, b, "random");
  }
}

TEST(Locus, SegmentLociMatchHullOfTranslates) {  // Alg. 2
  Rng rng(12);
  for (int i = 0; i < 100; ++i) {
    const std::vector<Vec2> w{{10 * rng.uniform01(), 10 * rng.uniform01()}, {10 * rng.uniform01(), 10 * rng.uniform01()}};
    expect_locus(w, random_poly(rng, 1.0, {0, 0}), "segment");
  }
  // Segments parallel to an edge of B: horizontal and vertical walls with a square.
  const std::vector<Vec2> sq{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  expect_locus({{0, 0}, {10, 0}}, sq, "horizontal wall");
  expect_locus({{0, 10}, {0, 0}}, sq, "vertical wall");
  expect_locus({{10, 0}, {0, 0}}, sq, "reversed wall");
}

TEST(Locus, DegenerateInputs) {
  // Parallel edges everywhere: square with square, hexagon with its mirror.
  const std::vector<Vec2> sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Vec2> sq_c{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  expect_locus(sq, sq_c, "square+square");
  const Shape hex = make_regular(6);
  expect_locus(hex.v, hex.v, "hex+hex");
  // A triangle with a 64-gon, and one polygon 1000 times the other.
  const Shape tri = make_regular(3), g64 = make_regular(64);
  expect_locus(tri.v, g64.v, "tri+64");
  expect_locus(g64.v, tri.v, "64+tri");
  std::vector<Vec2> big;
  transform_shape(make_regular(7), 0.3, 1000, 1000, big);
  expect_locus(convex_hull_exact(big), tri.v, "1000x");
  expect_locus(tri.v, convex_hull_exact(big), "1/1000x");
}

TEST(Locus, AllKernelsAgreeOnIntegerInputs) {
  // With small integer coordinates every sum is exact in double, so the fast and
  // filtered kernels must produce the exact vertex list, in the same order.
  Rng rng(13);
  for (int i = 0; i < 100; ++i) {
    auto ipoly = [&](int k) {
      std::vector<Vec2> pts;
      for (int j = 0; j < k; ++j) pts.push_back({double(rng.below(41)) - 20, double(rng.below(41)) - 20});
      return convex_hull_exact(pts);
    };
    const auto a = ipoly(12), b = ipoly(9);
    if (a.size() < 3 || b.size() < 3) continue;
    std::vector<EK::Point_2> e;
    std::vector<Fast_kernel::Point_2> f;
    std::vector<Filtered_kernel::Point_2> g;
    const Poly_view va{a.data(), (int)a.size()}, vb{b.data(), (int)b.size()};
    minkowski_locus<EK>(va, vb, e);
    minkowski_locus<Fast_kernel>(va, vb, f);
    minkowski_locus<Filtered_kernel>(va, vb, g);
    ASSERT_EQ(e.size(), f.size());
    ASSERT_EQ(e.size(), g.size());
    for (std::size_t j = 0; j < e.size(); ++j) {
      EXPECT_EQ(CGAL::to_double(e[j].x()), f[j].x());
      EXPECT_EQ(CGAL::to_double(e[j].y()), g[j].y());
    }
    EXPECT_TRUE(same_region(e, oracle_sum(a, b)));
  }
}

TEST(Locus, WrongLocusIsCaughtByTheOracle) {
  // The oracle comparison must be able to fail: shift one vertex of a correct locus.
  const Shape hex = make_regular(6);
  std::vector<EK::Point_2> out;
  minkowski_locus<EK>(hex.view(), hex.view(), out);
  out[3] = EK::Point_2(out[3].x() * 1.001, out[3].y() * 1.001);
  EXPECT_FALSE(same_region(out, oracle_sum(hex.v, hex.v)));
}

TEST(Hull, EqualsCgalsHullVertexForVertex) {
  // convex_hull_exact returns a strictly convex CCW input as it is, rotated to CGAL's
  // start: the oracle is CGAL's hull on Epeck (no such shortcut), compared in order.
  Rng rng(2027);
  int own = 0;
  for (int t = 0; t < 3000; ++t) {
    const int n = 3 + static_cast<int>(rng.below(30));
    const double scale = std::pow(10.0, static_cast<double>(rng.below(13)) - 6), t0 = 6.283185307179586 * rng.uniform01();
    const Vec2 at{scale * (rng.uniform01() - 0.5) * 1e3, scale * (rng.uniform01() - 0.5)};
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i) {
      const double a = t0 + 6.283185307179586 * (i + 0.4 * (rng.uniform01() - 0.5)) / n;
      pts.push_back({at.x + scale * std::cos(a), at.y + scale * std::sin(a)});
    }
    if (t % 2 == 0) pts[0].x = pts[n - 1].x;  // ties in x for the start
    switch (t % 5) {
      case 1: std::reverse(pts.begin(), pts.end()); break;                       // clockwise
      case 2: std::swap(pts[0], pts[n / 2]); break;                               // not in order
      case 3: pts.push_back(pts[0]); break;                                       // a duplicate
      case 4: pts.insert(pts.begin() + 1, 0.5 * (pts[0] + pts[1])); break;        // (nearly) collinear
      default: break;
    }
    own += is_strictly_convex_ccw({pts.data(), static_cast<int>(pts.size())});
    std::vector<oracle::EPoint> e;
    for (const Vec2& p : pts) e.emplace_back(p.x, p.y);
    const auto want = oracle::minkowski_difference_hull(e, {Vec2{0, 0}});
    const auto got = convex_hull_exact(pts);
    ASSERT_EQ(got.size(), want.size()) << "case " << t;
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].x, CGAL::to_double(want[i].x())) << "case " << t << " vertex " << i;
      ASSERT_EQ(got[i].y, CGAL::to_double(want[i].y())) << "case " << t << " vertex " << i;
    }
  }
  EXPECT_GT(own, 500);  // the shortcut was taken
}
