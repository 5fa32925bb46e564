// The packing domain of a boundary finer than the particles (domain/simplify.h): a
// subset of the domain, within the tolerance of it both ways, made of the domain's own
// vertices in their order, and no coarser than the chord rule allows on a fine circle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "afpack/core/rng.h"
#include "afpack/core/shape.h"
#include "afpack/domain/locator.h"
#include "afpack/domain/simplify.h"

using namespace afpack;

namespace {

Ring circle_ring(Vec2 c, double r, int k, bool ccw, const std::function<double(double)>& wiggle = nullptr) {
  Ring out;
  for (int i = 0; i < k; ++i) {
    const double t = 2 * M_PI * (ccw ? i : k - i) / k, rr = wiggle ? r * (1 + wiggle(t)) : r;
    out.push_back(c + Vec2{rr * std::cos(t), rr * std::sin(t)});
  }
  return out;
}

std::vector<const Ring*> rings_of(const Domain& d) {
  std::vector<const Ring*> out;
  for (const Region& g : d.regions) {
    out.push_back(&g.outer);
    for (const Ring& h : g.holes) out.push_back(&h);
  }
  return out;
}

// Every check of the header's promise on d simplified with (tol, max_len). Distances and
// sides by Domain_locator (the same as scans of every segment: test_domain.cpp).
Simplified_domain check(const Domain& d, double tol, double max_len, Rng& rng) {
  const Simplified_domain s = simplify_boundary(d, tol, max_len);
  if (s.dropped == 0) return s;
  const Domain& e = s.domain;
  const Domain_locator ld(d, max_len), le(e, max_len);
  const auto orig = rings_of(d), simp = rings_of(e);
  EXPECT_EQ(orig.size(), simp.size());
  long dropped = 0;
  for (std::size_t q = 0; q < orig.size() && q < simp.size(); ++q) {
    // The ring's vertices are the domain's, in its order, vertex 0 first, and corners
    // within tol of the domain's boundary.
    const Ring &R = *orig[q], &S = *simp[q];
    std::size_t j = 0;
    for (std::size_t i = 0; i < R.size() && j < S.size(); ++i) {
      while (j < S.size() && !(R[i] == S[j]) && ld.distance(S[j], HUGE_VAL) <= tol * (1 + 1e-9) && ld.side(S[j]) == 1)
        ++j;  // a corner, inside the domain
      j += j < S.size() && R[i] == S[j];
    }
    while (j < S.size() && ld.distance(S[j], HUGE_VAL) <= tol * (1 + 1e-9) && ld.side(S[j]) == 1) ++j;
    EXPECT_EQ(j, S.size()) << "ring " << q << ": not the domain's vertices in order and corners within tol";
    EXPECT_TRUE(S[0] == R[0]);
    EXPECT_GE(S.size(), 3u);
    dropped += static_cast<long>(R.size() - S.size());
    // Every dropped vertex within tol of the packing domain's boundary.
    for (const Vec2& v : R) EXPECT_LE(le.distance(v, HUGE_VAL), tol * (1 + 1e-9) + 1e-12 * norm(v));
  }
  EXPECT_EQ(dropped, s.dropped);
  EXPECT_LE(s.max_deviation, tol);
  EXPECT_LE(e.area(), d.area());
  // Points just inside the packing domain along its chords, and random ones, are inside
  // the domain (exact point location); the chords are within tol of its boundary.
  for (const Boundary_segment& b : e.segments()) {
    const Vec2 t = b.b - b.a, n{-t.y, t.x};
    for (int k = 1; k < 8; ++k) {
      const Vec2 p = b.a + (k / 8.0) * t;
      EXPECT_LE(ld.distance(p, HUGE_VAL), tol * (1 + 1e-9) + 1e-12 * norm(p));
      const Vec2 in = p + 1e-7 * n;
      if (le.side(in) == 1) {
        EXPECT_EQ(ld.side(in), 1) << in.x << " " << in.y;
      }
    }
  }
  Vec2 lo, hi;
  d.bbox(lo, hi);
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p{lo.x + (hi.x - lo.x) * rng.uniform01(), lo.y + (hi.y - lo.y) * rng.uniform01()};
    if (le.side(p) >= 0) {
      EXPECT_GE(ld.side(p), 0) << p.x << " " << p.y;
    }
  }
  return s;
}

}  // namespace

// A regular k-gon: a run of m edges is replaced while its chord is no longer than
// max_len and its middle vertices no farther than tol from it, so about k / m vertices
// stay (a few more where the box test meets the ring's own edges, at its extremes).
TEST(SimplifiedBoundary, AFineCircleKeepsAboutOneVertexPerChord) {
  Rng rng(1);
  for (Vec2 o : {Vec2{0, 0}, Vec2{1e6, -2e5}}) {
    Domain d;
    d.regions.push_back({circle_ring(o, 20, 6000, true), {}});
    d.validate("t");
    const double tol = 8e-4, max_len = 0.8;
    int m = 1;
    while (20 * (1 - std::cos((m + 1) * M_PI / 6000)) <= tol && 40 * std::sin((m + 1) * M_PI / 6000) <= max_len) ++m;
    const Simplified_domain s = check(d, tol, max_len, rng);
    const double kept = static_cast<double>(6000 - s.dropped), ideal = std::ceil(6000.0 / m);
    EXPECT_GE(kept, ideal);
    EXPECT_LE(kept, 1.15 * ideal) << m;
  }
}

// Wiggly and noisy rings (convex and concave stretches), fine round holes (corners only:
// a chord would cut into the hole), fine star holes, two fine circles touching at a
// point, and coarse domains, which stay as they are.
TEST(SimplifiedBoundary, IsASubsetWithinTheToleranceOfRoughRingsAndHoles) {
  Rng rng(7);
  const double tol = 1e-3, max_len = 1;
  long dropped_total = 0;
  for (int trial = 0; trial < 6; ++trial) {
    Domain d;
    const double a = 0.002 * (1 + trial), f = 20 + 7 * trial;
    d.regions.push_back({circle_ring({0, 0}, 16, 4000, true, [&](double t) { return a * std::sin(f * t); }), {}});
    if (trial % 2) {
      Ring noisy = circle_ring({0, 0}, 16, 3000, true);
      for (Vec2& v : noisy) v = (1 + 2e-5 * (2 * rng.uniform01() - 1)) * v;
      d.regions[0].outer = noisy;
    }
    Ring round_hole = circle_ring({-6, 0}, 3, 2000, false);
    d.regions[0].holes.push_back(round_hole);
    d.regions[0].holes.push_back(circle_ring({6, 0}, 3, 3000, false, [&](double t) { return 0.1 * std::sin(5 * t); }));
    d.validate("t");
    const Simplified_domain s = check(d, tol, max_len, rng);
    ASSERT_GT(s.dropped, 0) << trial;
    dropped_total += s.dropped;
    EXPECT_LT(s.domain.regions[0].holes[0].size(), 2000u / 3) << "a round hole's corners";
    EXPECT_LT(s.domain.regions[0].holes[1].size(), 3000u);
  }
  // Two fine circles touching at (20, 0): the shared vertex stays in both.
  Domain two;
  Ring left = circle_ring({0, 0}, 20, 6000, true);
  std::rotate(left.begin(), left.begin() + 29, left.end());  // (20, 0) is not vertex 0, always kept
  two.regions.push_back({left, {}});
  Ring right = circle_ring({40, 0}, 20, 6000, true);
  std::rotate(right.begin(), right.begin() + 3017, right.end());
  two.regions.push_back({right, {}});
  two.validate("t");
  const Simplified_domain s = check(two, tol, max_len, rng);
  ASSERT_GT(s.dropped, 0);
  for (const Region& g : s.domain.regions) {
    bool has = false;
    for (const Vec2& v : g.outer) has = has || norm(v - Vec2{20, 0}) < 1e-9;
    EXPECT_TRUE(has) << "the touching vertex was dropped";
  }
  // Coarse: a box with a 64-gon hole of radius 8 against particles of size 1.
  Domain coarse;
  coarse.regions.push_back({{{0, 0}, {60, 0}, {60, 40}, {0, 40}}, {circle_ring({30, 20}, 8, 64, false)}});
  coarse.validate("t");
  EXPECT_EQ(simplify_boundary(coarse, tol, max_len).dropped, 0);
  EXPECT_EQ(simplify_boundary(two, 0, max_len).dropped, 0);  // off
  EXPECT_GT(dropped_total, 6000);
}
