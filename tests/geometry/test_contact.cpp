// Contact states (Eq. 5-10) on constructed cases whose answer is known by hand, and
// exactness under filtered/exact where plain double may err.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "../../src/packing/engine/filters.h"
#include "afpack/core/rng.h"
#include "afpack/core/shape.h"
#include "afpack/geometry/contact.h"
#include "afpack/geometry/hull.h"
#include "afpack/geometry/kernels.h"
#include "afpack/geometry/penetration.h"

using namespace afpack;

namespace {
std::vector<Vec2> box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
Poly_view pv(const std::vector<Vec2>& v) { return {v.data(), static_cast<int>(v.size())}; }

template <class K>
void polygon_cases() {
  const auto a = box(0, 0, 1, 1);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(2, 0, 3, 1))), Contact_state::separation);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(1, 0, 2, 1))), Contact_state::touch);      // shared edge
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(1, 1, 2, 2))), Contact_state::touch);      // shared corner
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(1, 0.25, 2, 0.5))), Contact_state::touch); // partial edge
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(0.5, 0.5, 2, 2))), Contact_state::overlap);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(0.25, 0.25, 0.5, 0.5))), Contact_state::overlap);  // contained
  // Diagonal separation that no axis-aligned test would see: triangles across a slanted gap.
  const std::vector<Vec2> t1{{0, 0}, {1, 0}, {0, 1}}, t2{{1, 0.5}, {1, 1}, {0.5, 1}};
  EXPECT_EQ(polygon_contact<K>(pv(t1), pv(t2)), Contact_state::separation);
  const std::vector<Vec2> t3{{1, 0}, {1, 1}, {0, 1}};  // shares the hypotenuse
  EXPECT_EQ(polygon_contact<K>(pv(t1), pv(t3)), Contact_state::touch);
  // Segments (2-gons): along an edge, crossing, apart, through a vertex.
  EXPECT_EQ(polygon_contact<K>(pv(a), pv({{1, -1}, {1, 2}})), Contact_state::touch);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv({{0.5, -1}, {0.5, 2}})), Contact_state::overlap);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv({{1.5, -1}, {1.5, 2}})), Contact_state::separation);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv({{0, 2}, {2, 0}})), Contact_state::touch);
}

template <class K>
void wall_cases() {
  const Vec2 s{0, 0}, e{10, 0};
  EXPECT_EQ(wall_contact<K>(pv(box(2, 0, 3, 1)), s, e), Wall_state::touch);
  EXPECT_EQ(wall_contact<K>(pv(box(2, 0.5, 3, 1.5)), s, e), Wall_state::separation);
  EXPECT_EQ(wall_contact<K>(pv(box(2, -0.5, 3, 0.5)), s, e), Wall_state::overlap);
  EXPECT_EQ(wall_contact<K>(pv(box(11, -0.5, 12, 0.5)), s, e), Wall_state::inactive);  // Eq. 10 fails
  EXPECT_EQ(wall_contact<K>(pv(box(-2, -0.5, -1, 0.5)), s, e), Wall_state::inactive);
  EXPECT_EQ(wall_contact<K>(pv(box(9.5, 0, 10.5, 1)), s, e), Wall_state::touch);        // straddles the end
  EXPECT_EQ(wall_contact<K>(pv(box(9.5, -1, 10.5, 0)), s, e), Wall_state::overlap);     // outside, on the line
  EXPECT_EQ(wall_contact<K>(pv(box(9.5, -1, 10.5, -0.5)), s, e), Wall_state::overlap);  // wholly outside
  EXPECT_EQ(wall_contact<K>(pv(box(10, 1, 11, 2)), s, e), Wall_state::separation);       // end point in range
}
}  // namespace

TEST(Contact, PolygonStatesAllKernels) {
  polygon_cases<Fast_kernel>();
  polygon_cases<Filtered_kernel>();
  polygon_cases<Exact_kernel>();
}

TEST(Contact, WallStatesWithActiveAreaAllKernels) {
  wall_cases<Fast_kernel>();
  wall_cases<Filtered_kernel>();
  wall_cases<Exact_kernel>();
}

TEST(Contact, ExactKernelsDecideOneUlpFarFromTheOrigin) {
  // A slanted wall at x = 1e7 and a vertex exactly on it, then one ulp below it.
  const double x0 = 1e7;
  const Vec2 s{x0, 0}, e{x0 + 3, 1};
  const std::vector<Vec2> on{{x0 + 0.375, 0.125}, {x0 + 1, 1}, {x0, 1}};
  std::vector<Vec2> below = on;
  below[0].y = std::nextafter(0.125, 0.0);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(k ? wall_contact<Exact_kernel>(pv(on), s, e) : wall_contact<Filtered_kernel>(pv(on), s, e), Wall_state::touch);
    EXPECT_EQ(k ? wall_contact<Exact_kernel>(pv(below), s, e) : wall_contact<Filtered_kernel>(pv(below), s, e),
              Wall_state::overlap);
  }
  // Same for two polygons: a triangle whose vertex sits exactly on the other's slanted edge.
  const std::vector<Vec2> base{{x0, 0}, {x0 + 3, 1}, {x0, 1}};
  const std::vector<Vec2> tip{{x0 + 0.375, 0.125}, {x0 + 2, -1}, {x0 + 3, -1}};
  std::vector<Vec2> tip_in = tip;
  tip_in[0].y = std::nextafter(0.125, 1.0);
  EXPECT_EQ(polygon_contact<Filtered_kernel>(pv(base), pv(tip)), Contact_state::touch);
  EXPECT_EQ(polygon_contact<Exact_kernel>(pv(base), pv(tip)), Contact_state::touch);
  EXPECT_EQ(polygon_contact<Filtered_kernel>(pv(base), pv(tip_in)), Contact_state::overlap);
  EXPECT_EQ(polygon_contact<Exact_kernel>(pv(base), pv(tip_in)), Contact_state::overlap);
}

// The engine's double filter in front of the exact SAT (src/packing/engine/filters.h):
// whatever it proves must be the exact answer (Epeck's polygon_contact), and exact
// touches must never be proven either way. Pairs: random convex polygons, a random
// edge normal and gaps from clear (1e-1) to a few ulps, on either side of contact, at the
// origin and far from it (1e6).
TEST(Contact, ProvenDoubleFilterAgreesWithExactSat) {
  Rng rng(31);
  long proven = 0, undecided = 0, total = 0, touches = 0;
  std::vector<Vec2> a, b;
  for (int it = 0; it < 4000; ++it) {
    const double off = (it % 2) ? 1e6 : 0.0;
    const Shape sa = make_random_convex(3 + (int)rng.below(8), rng), sb = make_random_convex(3 + (int)rng.below(8), rng);
    transform_shape(sa, 6.28 * rng.uniform01(), 1.0, 1.0, a);
    transform_shape(sb, 6.28 * rng.uniform01(), 0.5 + rng.uniform01(), 0.5 + rng.uniform01(), b);
    // u: the outward normal of an edge of a. Moved along u until b's support meets that
    // edge's line, b touches the edge (to rounding) when its extreme vertex falls within it.
    const int e = (int)rng.below((unsigned)a.size());
    const Vec2 ed = a[(e + 1) % a.size()] - a[e];
    const Vec2 u = (1.0 / norm(ed)) * Vec2{ed.y, -ed.x};
    double ha = -HUGE_VAL, lb = HUGE_VAL;
    for (const Vec2& p : a) ha = std::max(ha, dot(p, u));
    for (const Vec2& p : b) lb = std::min(lb, dot(p, u));
    const double gaps[] = {1e-1, 1e-6, 1e-12, 1e-15, 0, -1e-15, -1e-12, -1e-6, -1e-1, -0.5};
    const double t = ha - lb + gaps[it % 10];
    std::vector<Vec2> pa = a, pb = b;
    for (Vec2& p : pa) p = p + Vec2{off, off};
    for (Vec2& p : pb) p = p + Vec2{off + t * u.x, off + t * u.y};
    const Contact_state ex = polygon_contact<Exact_kernel>(pv(pa), pv(pb));
    const int f = detail::proven_contact(pv(pa), pv(pb));
    ++total;
    touches += ex == Contact_state::touch;
    if (f < 0) {
      ++undecided;
      continue;
    }
    ++proven;
    EXPECT_EQ(f, static_cast<int>(ex)) << "iteration " << it;
    EXPECT_NE(ex, Contact_state::touch);
  }
  // Exact touches: a polygon on a dyadic grid (exact arithmetic below) and its point
  // reflection through an edge's midpoint share that edge.
  for (int it = 0; it < 500; ++it) {
    transform_shape(make_random_convex(3 + (int)rng.below(8), rng), 6.28 * rng.uniform01(), 1.0, 1.0, a);
    for (Vec2& p : a) p = Vec2{std::round(p.x * 1024) / 1024 + 1e3 * (it % 2), std::round(p.y * 1024) / 1024};
    if (!is_strictly_convex_ccw(pv(a))) continue;
    const int e = (int)rng.below((unsigned)a.size());
    const Vec2 m2 = a[e] + a[(e + 1) % a.size()];  // twice the midpoint
    b.clear();
    for (const Vec2& p : a) b.push_back(m2 - p);
    const Contact_state ex = polygon_contact<Exact_kernel>(pv(a), pv(b));
    ASSERT_EQ(ex, Contact_state::touch);
    ++touches;
    ++total;
    const int f = detail::proven_contact(pv(a), pv(b));
    EXPECT_LT(f, 0) << "an exact touch was decided in double";
    undecided += f < 0;
  }
  std::printf("proven_contact: %ld of %ld decided in double, %ld left to the exact SAT (%ld exact touches)\n", proven,
              total, undecided, touches);
  EXPECT_GT(proven, total / 2);  // clear cases are decided...
  EXPECT_GT(touches, 300);       // ...and exact touches occur, none of them decided
  EXPECT_GE(undecided, touches);
}

// penetrates_at_least (an interior point's depth, the SAT stopping early, and for many
// vertices an O(n + m) walk) against the full O(nm) SAT of penetration_depth: random
// convex polygons of 3-60 vertices overlapping by a random translation, thresholds just
// below, at and above the depth and far from it.
namespace {
// Two random convex polygons of 3 to max_vertices vertices, the second scaled and shifted
// so that they often overlap.
void random_pair(Rng& rng, int max_vertices, std::vector<Vec2>& a, std::vector<Vec2>& b) {
  const Shape sa = make_random_convex(3 + (int)rng.below(max_vertices - 2), rng),
              sb = make_random_convex(3 + (int)rng.below(max_vertices - 2), rng);
  transform_shape(sa, 6.28 * rng.uniform01(), 1.0, 1.0, a);
  transform_shape(sb, 6.28 * rng.uniform01(), 0.3 + rng.uniform01(), 0.3 + rng.uniform01(), b);
  const Vec2 shift{1.6 * rng.uniform01() - 0.8, 1.6 * rng.uniform01() - 0.8};
  for (Vec2& p : b) p = p + shift;
}
}  // namespace

TEST(Penetration, AtLeastAgreesWithTheFullSat) {
  Rng rng(77);
  std::vector<Vec2> a, b;
  long deep = 0;
  for (int it = 0; it < 3000; ++it) {
    random_pair(rng, 60, a, b);
    const double d = penetration_depth(pv(a), pv(b));
    if (!(d > 0)) continue;
    ++deep;
    // Within 1e-13 and 1e-15 of the depth the double tests cannot decide and hand over
    // to the long double SAT (a wrong answer there fails).
    for (double f : {0.01, 0.5, 0.999999, 1 - 1e-13, 1 - 1e-15, 1 + 1e-15, 1 + 1e-13, 1.000001, 2.0}) {
      const double t = f * d;
      EXPECT_EQ(penetrates_at_least(pv(a), pv(b), t), d >= t) << "iteration " << it << " t/d " << f;
      EXPECT_EQ(penetrates_at_least(pv(b), pv(a), t), d >= t) << "iteration " << it << " t/d " << f << " swapped";
    }
  }
  EXPECT_GT(deep, 1000);
}

// inradius_about (core/shape.h) and the claim the packers' cheapest overlap test rests
// on: discs about the two reference points of radii inradius_about that overlap by d
// mean the polygons penetrate by at least d. The radius against CGAL's exact squared
// distances to the edge lines (Epeck), the depth against the full SAT of
// penetration_depth; random convex polygons of 3-40 vertices, reference points inside.
TEST(Penetration, OverlappingInscribedDiscsBoundTheDepth) {
  using E = CGAL::Epeck;
  Rng rng(2026);
  std::vector<Vec2> a, b;
  long overlapping = 0;
  for (int it = 0; it < 3000; ++it) {
    random_pair(rng, 40, a, b);
    // A reference point anywhere inside: a random convex combination of three vertices.
    auto inside = [&](const std::vector<Vec2>& v) {
      double w[3] = {rng.uniform01() + 0.01, rng.uniform01() + 0.01, rng.uniform01() + 0.01};
      const double s = w[0] + w[1] + w[2];
      Vec2 c{0, 0};
      for (int k = 0; k < 3; ++k) c = c + (w[k] / s) * v[rng.below(v.size())];
      return c;
    };
    const Vec2 ca = inside(a), cb = inside(b);
    const double ra = inradius_about(pv(a), ca), rb = inradius_about(pv(b), cb);
    for (const auto& [v, c, r] : {std::tuple{&a, ca, ra}, std::tuple{&b, cb, rb}}) {
      E::FT m = -1;
      const E::Point_2 q(c.x, c.y);
      for (std::size_t i = 0; i < v->size(); ++i) {
        const Vec2 p0 = (*v)[i], p1 = (*v)[(i + 1) % v->size()];
        const E::FT d2 = CGAL::squared_distance(q, E::Line_2(E::Point_2(p0.x, p0.y), E::Point_2(p1.x, p1.y)));
        if (m < 0 || d2 < m) m = d2;
      }
      const double exact = std::sqrt(CGAL::to_double(m));
      EXPECT_NEAR(r, exact, 1e-12 * (1 + exact)) << "iteration " << it;
    }
    const double d = ra + rb - norm(ca - cb);
    if (!(d > 0)) continue;
    ++overlapping;
    EXPECT_GE(penetration_depth(pv(a), pv(b)), d * (1 - 1e-12)) << "iteration " << it;
    EXPECT_TRUE(penetrates_at_least(pv(a), pv(b), 0.5 * d)) << "iteration " << it;
  }
  EXPECT_GT(overlapping, 300);
}
