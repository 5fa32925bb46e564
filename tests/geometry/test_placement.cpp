// Placement (Alg. 3) for the three cases of Fig. 4, with the exact contact states as
// the oracle: the new particle touches both elements exactly (exact mode) or within
// 1e-12 of its size (fast mode), overlaps neither, and sits on the right-hand side.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "afpack/core/shape.h"
#include "afpack/geometry/contact.h"
#include "afpack/geometry/hull.h"
#include "afpack/geometry/kernels.h"
#include "afpack/geometry/locus.h"
#include "afpack/geometry/placement.h"
#include "gjk_oracle.h"

using namespace afpack;
using EK = Exact_kernel;

namespace {

std::vector<Vec2> instance(const Shape& s, double size, double angle, Vec2 at) {
  std::vector<Vec2> v;
  transform_shape(s, angle, size, size, v);
  for (Vec2& p : v) p = p + at;
  return v;
}
Poly_view pv(const std::vector<Vec2>& v) { return {v.data(), static_cast<int>(v.size())}; }

// Exact translate of the offsets by an exact point.
std::vector<EK::Point_2> translate(const std::vector<Vec2>& off, const EK::Point_2& c) {
  std::vector<EK::Point_2> r;
  for (const Vec2& o : off) r.emplace_back(c.x() + o.x, c.y() + o.y);
  return r;
}
std::vector<EK::Point_2> exact_pts(const std::vector<Vec2>& v) {
  std::vector<EK::Point_2> r;
  for (const Vec2& q : v) r.emplace_back(q.x, q.y);
  return r;
}

Contact_state exact_state(const std::vector<EK::Point_2>& a, const std::vector<Vec2>& b) {
  const auto pb = exact_pts(b);
  return polygon_contact<EK>(a.data(), (int)a.size(), pb.data(), (int)pb.size());
}

}  // namespace

TEST(Placement, TwoPolygonsExactTouchOnTheRightSide) {  // Fig. 4A
  Rng rng(21);
  int placed = 0;
  for (int i = 0; i < 200; ++i) {
    const auto pd = instance(make_random_convex(3 + (int)rng.below(8), rng), 1.0, 6.28 * rng.uniform01(), {0, 0});
    const Vec2 ce{1.2 + rng.uniform01(), 2 * rng.uniform01() - 1};
    const auto pe = instance(make_random_convex(3 + (int)rng.below(8), rng), 0.8 + 0.4 * rng.uniform01(), 6.28 * rng.uniform01(), ce);
    const auto pn = instance(make_random_convex(3 + (int)rng.below(8), rng), 0.5 + rng.uniform01(), 6.28 * rng.uniform01(), {0, 0});
    const auto hd = convex_hull_exact(pd), he = convex_hull_exact(pe), hn = convex_hull_exact(pn);
    if (polygon_contact<EK>(pv(hd), pv(he)) == Contact_state::overlap) continue;
    Placement_scratch<EK> scratch;
    const auto c = place<EK>(Element::polygon(pv(hd), {0, 0}), Element::polygon(pv(he), ce), pv(hn), scratch);
    if (!c) continue;
    ++placed;
    const auto n = translate(hn, *c);
    EXPECT_EQ(exact_state(n, hd), Contact_state::touch);
    EXPECT_EQ(exact_state(n, he), Contact_state::touch);
    EXPECT_EQ(CGAL::orientation(EK::Point_2(0, 0), EK::Point_2(ce.x, ce.y), *c), CGAL::RIGHT_TURN);

    // Fast mode: the rounded particle is within 1e-12 of size of touching both.
    Placement_scratch<Fast_kernel> fs;
    const auto cf = place<Fast_kernel>(Element::polygon(pv(hd), {0, 0}), Element::polygon(pv(he), ce), pv(hn), fs);
    ASSERT_TRUE(cf.has_value());
    oracle::Pair p1{{}, hd, ""}, p2{{}, he, ""};
    for (const Vec2& o : hn) p1.a.push_back({cf->x() + o.x, cf->y() + o.y});
    p2.a = p1.a;
    const double size = circumradius(pv(hn));
    EXPECT_LE(std::fabs(oracle::exact_truth(p1).signed_gap), 1e-12 * size);
    EXPECT_LE(std::fabs(oracle::exact_truth(p2).signed_gap), 1e-12 * size);
  }
  EXPECT_GT(placed, 100);
}

TEST(Placement, PolygonAndWall) {  // Fig. 4B
  const Vec2 wall[2] = {{-5, 0}, {5, 0}};  // domain above (on the left of the wall's direction)
  Rng rng(22);
  for (int i = 0; i < 100; ++i) {
    const Vec2 cd{0, 1.0 + rng.uniform01()};
    const auto pd = convex_hull_exact(instance(make_regular(6), 1.0, 6.28 * rng.uniform01(), cd));
    const auto pn = convex_hull_exact(instance(make_regular(5), 0.7 + 0.5 * rng.uniform01(), 6.28 * rng.uniform01(), {0, 0}));
    Placement_scratch<EK> s;
    const auto c = place<EK>(Element::polygon(pv(pd), cd), Element::segment(wall), pv(pn), s);
    ASSERT_TRUE(c.has_value());
    const auto n = translate(pn, *c);
    EXPECT_EQ(exact_state(n, pd), Contact_state::touch);
    EXPECT_EQ(wall_contact<EK>(n.data(), (int)n.size(), wall[0], wall[1]), Wall_state::touch);
    // Right of cd -> (cd.x, 0), which points down: the right side is -x.
    EXPECT_LT(CGAL::to_double(c->x()), cd.x);
    // Swapping the order swaps the side.
    const auto c2 = place<EK>(Element::segment(wall), Element::polygon(pv(pd), cd), pv(pn), s);
    ASSERT_TRUE(c2.has_value());
    EXPECT_GT(CGAL::to_double(c2->x()), cd.x);
  }
}

TEST(Placement, TwoWallsCorner) {  // Fig. 4C: the first particle of the open form
  const Vec2 bottom[2] = {{0, 0}, {10, 0}}, left[2] = {{0, 10}, {0, 0}};
  const Shape sq = make_regular(4);
  for (double ang : {0.0, 0.3, 0.7854, 1.2}) {
    const auto pn = convex_hull_exact(instance(sq, 1.0, ang, {0, 0}));
    Placement_scratch<EK> s;
    const auto c = place<EK>(Element::segment(bottom), Element::segment(left), pv(pn), s);
    ASSERT_TRUE(c.has_value());
    const auto n = translate(pn, *c);
    EXPECT_EQ(wall_contact<EK>(n.data(), 4, bottom[0], bottom[1]), Wall_state::touch);
    EXPECT_EQ(wall_contact<EK>(n.data(), 4, left[0], left[1]), Wall_state::touch);
    EXPECT_GT(CGAL::to_double(c->x()), 0);
    EXPECT_GT(CGAL::to_double(c->y()), 0);
  }
}

TEST(Placement, TangentLociGiveTheirSinglePoint) {
  // Diamond locus of radius 2 around the origin meets the octagonal locus of the square
  // [3,5]x[0,2] only at its vertex (2,0), which lies right of (0,0) -> (4,1).
  const std::vector<Vec2> diamond{{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const std::vector<Vec2> sq{{3, 0}, {5, 0}, {5, 2}, {3, 2}};
  Placement_scratch<EK> s;
  const auto c = place<EK>(Element::polygon(pv(diamond), {0, 0}), Element::polygon(pv(sq), {4, 1}), pv(diamond), s);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(*c, EK::Point_2(2, 0));
  Placement_scratch<Fast_kernel> f;
  const auto cf = place<Fast_kernel>(Element::polygon(pv(diamond), {0, 0}), Element::polygon(pv(sq), {4, 1}), pv(diamond), f);
  ASSERT_TRUE(cf.has_value());
  EXPECT_EQ(cf->x(), 2.0);
  EXPECT_EQ(cf->y(), 0.0);
}

TEST(Placement, CollinearOverlapPicksTheDocumentedPoint) {
  // Square loci [-2,2]^2 and [2,6]x[-2,2] share the edge x = 2: every point of it
  // touches both squares. The candidates are its end points and the points nearest the
  // references; (2,0) lies on the front line itself (the gap is one particle wide), so
  // the nearest-the-line rule takes it, in either front direction.
  const std::vector<Vec2> sq{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::vector<Vec2> sq4{{3, -1}, {5, -1}, {5, 1}, {3, 1}};
  Placement_scratch<EK> s;
  const auto c = place<EK>(Element::polygon(pv(sq), {0, 0}), Element::polygon(pv(sq4), {4, 0}), pv(sq), s);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(*c, EK::Point_2(2, 0));
  const auto c2 = place<EK>(Element::polygon(pv(sq4), {4, 0}), Element::polygon(pv(sq), {0, 0}), pv(sq), s);
  ASSERT_TRUE(c2.has_value());
  EXPECT_EQ(*c2, EK::Point_2(2, 0));
  // Farther apart (centres 5 apart, loci [-2,2]^2 and [3,7]x[-2,2]) the loci do not
  // meet at all: the squares are too far apart to be bridged by one.
  const std::vector<Vec2> sq5{{4, -1}, {6, -1}, {6, 1}, {4, 1}};
  EXPECT_FALSE(place<EK>(Element::polygon(pv(sq), {0, 0}), Element::polygon(pv(sq5), {5, 0}), pv(sq), s).has_value());
  // A diagonal neighbour at (2,-2): the loci [-2,2]^2 and [0,4]x[-4,0] cross at (2,0)
  // and (0,-2); (0,-2) is right of (0,0) -> (2,-2), (2,0) is left of it.
  const std::vector<Vec2> sqd{{1, -3}, {3, -3}, {3, -1}, {1, -1}};
  const auto c3 = place<EK>(Element::polygon(pv(sq), {0, 0}), Element::polygon(pv(sqd), {2, -2}), pv(sq), s);
  ASSERT_TRUE(c3.has_value());
  EXPECT_EQ(*c3, EK::Point_2(0, -2));
}

TEST(Placement, NoIntersectionMeansNoPlacement) {
  const std::vector<Vec2> sq{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::vector<Vec2> far{{99, -1}, {101, -1}, {101, 1}, {99, 1}};
  Placement_scratch<EK> s;
  EXPECT_FALSE(place<EK>(Element::polygon(pv(sq), {0, 0}), Element::polygon(pv(far), {100, 0}), pv(sq), s));
  Placement_scratch<Filtered_kernel> f;
  EXPECT_FALSE(place<Filtered_kernel>(Element::polygon(pv(sq), {0, 0}), Element::polygon(pv(far), {100, 0}), pv(sq), f));
  // Parallel walls farther apart than the particle: no point touches both.
  const Vec2 w1[2] = {{0, 0}, {10, 0}}, w2[2] = {{10, 5}, {0, 5}};
  EXPECT_FALSE(place<EK>(Element::segment(w1), Element::segment(w2), pv(sq), s));
}

// Exact mode's interval-first placement (Issue 12) must round to the same doubles as
// Epeck throughout, bit for bit, on generic inputs (decided on intervals) and on
// degenerate ones (collinear shared edges of a lattice, tangent loci: Epeck's fallback).
TEST(Placement, IntervalFirstRoundsAsEpeckBitForBit) {
  Rng rng(23);
  Placement_scratch<EK> on, off;
  off.interval_first = false;
  long compared = 0, placed = 0;
  auto check = [&](const Element& d, const Element& e, Poly_view shape) {
    const auto a = place_rounded<EK>(d, e, shape, on);
    const auto b = place_rounded<EK>(d, e, shape, off);
    const auto x = place<EK>(d, e, shape, off);  // the exact point, rounded here
    ++compared;
    ASSERT_EQ(a.has_value(), x.has_value());
    ASSERT_EQ(b.has_value(), x.has_value());
    if (!x) return;
    ++placed;
    const double xx = CGAL::to_double(x->x()), xy = CGAL::to_double(x->y());
    EXPECT_EQ(a->x, xx);  // bitwise: doubles compared with ==, never with a tolerance
    EXPECT_EQ(a->y, xy);
    EXPECT_EQ(b->x, xx);
    EXPECT_EQ(b->y, xy);
  };
  const Vec2 wall[2] = {{-5, 0}, {5, 0}}, left[2] = {{0, 10}, {0, 0}};
  for (int i = 0; i < 300; ++i) {
    const auto pd = convex_hull_exact(instance(make_random_convex(3 + (int)rng.below(8), rng), 1.0, 6.28 * rng.uniform01(), {0, 0}));
    const Vec2 ce{1.2 + rng.uniform01(), 2 * rng.uniform01() - 1};
    const auto pe = convex_hull_exact(
        instance(make_random_convex(3 + (int)rng.below(8), rng), 0.8 + 0.4 * rng.uniform01(), 6.28 * rng.uniform01(), ce));
    const auto pn = convex_hull_exact(
        instance(make_random_convex(3 + (int)rng.below(8), rng), 0.5 + rng.uniform01(), 6.28 * rng.uniform01(), {0, 0}));
    if (polygon_contact<EK>(pv(pd), pv(pe)) == Contact_state::overlap) continue;
    check(Element::polygon(pv(pd), {0, 0}), Element::polygon(pv(pe), ce), pv(pn));
    const Vec2 up{0, 1.5 + rng.uniform01()};
    std::vector<Vec2> pu = pd;
    for (Vec2& q : pu) q = q + up;
    check(Element::polygon(pv(pu), up), Element::segment(wall), pv(pn));
    check(Element::segment(wall), Element::polygon(pv(pu), up), pv(pn));
    check(Element::segment(wall), Element::segment(left), pv(pn));
  }
  const long generic_fallbacks = on.interval_fallbacks;
  // A square lattice, also far from the origin (coordinates rounded off the lattice):
  // the loci share whole edges.
  const Shape sq = make_regular(4);
  for (double off0 : {0.0, 1e7 + 0.1}) {
    for (int i = 0; i < 20; ++i) {
      const double s = 1.0 + 0.05 * i;
      const auto a = convex_hull_exact(instance(sq, s, 0.7853981633974483, {off0, off0}));
      const double w = std::sqrt(2.0) * s;  // side of the square of circumradius s
      const auto b = convex_hull_exact(instance(sq, s, 0.7853981633974483, {off0 + w, off0}));
      const auto n = convex_hull_exact(instance(sq, s, 0.7853981633974483, {0, 0}));
      check(Element::polygon(pv(a), {off0, off0}), Element::polygon(pv(b), {off0 + w, off0}), pv(n));
      check(Element::polygon(pv(b), {off0 + w, off0}), Element::polygon(pv(a), {off0, off0}), pv(n));
    }
  }
  std::printf("interval-first: %ld placements compared, %ld placed, fallbacks %ld generic, %ld lattice\n", compared,
              placed, generic_fallbacks, on.interval_fallbacks - generic_fallbacks);
  EXPECT_GT(placed, 600);
  EXPECT_EQ(on.interval_tries, compared);
  EXPECT_EQ(off.interval_tries, 0);
  EXPECT_LT(generic_fallbacks, compared / 20);  // generic inputs are decided on intervals
  EXPECT_GT(on.interval_fallbacks, generic_fallbacks);  // the lattice needs Epeck: the fallback ran
}

// Issue 12: the scratch keeps the last two loci and reuses one when the next placement
// shares an element (a front update, the next front segment). A placement with a reused
// scratch must equal one with a fresh scratch, bit for bit, in every kernel, also in exact
// mode's interval-first path where a half-built interval locus is abandoned (a square
// lattice, whose shared edges make the intervals undecided).
template <class K>
void reuse_matches_fresh(long& reused) {
  Rng rng(7);
  Placement_scratch<K> kept;
  std::vector<std::vector<Vec2>> polys;
  std::vector<Vec2> refs;
  const Shape sq = make_regular(4);
  const double w = std::sqrt(2.0);
  for (int i = 0; i < 6; ++i) {  // a row of lattice squares, then random neighbours
    const Vec2 c{w * i, 0};
    polys.push_back(convex_hull_exact(instance(sq, 1.0, 0.7853981633974483, c)));
    refs.push_back(c);
  }
  for (int i = 0; i < 6; ++i) {
    const Vec2 c{1.5 * i, 1.6 + 0.3 * rng.uniform01()};
    polys.push_back(convex_hull_exact(instance(make_random_convex(3 + (int)rng.below(7), rng), 0.7, 6.28 * rng.uniform01(), c)));
    refs.push_back(c);
  }
  const Vec2 floor[2] = {{-5, -w / 2}, {20, -w / 2}};
  const auto lattice = convex_hull_exact(instance(sq, 1.0, 0.7853981633974483, {0, 0}));
  const auto other = convex_hull_exact(instance(make_regular(6), 0.6, 0.3, {0, 0}));
  auto element = [&](int k) {
    return k < 0 ? Element::segment(floor) : Element::polygon(pv(polys[k]), refs[k]);
  };
  for (int t = 0; t < 600; ++t) {
    // Consecutive pairs share an element most of the time, as on a front.
    const int a = static_cast<int>(rng.below(13)) - 1, b = static_cast<int>(rng.below(13)) - 1;
    if (a == b) continue;
    const auto& shape = t % 3 == 0 ? other : lattice;
    Placement_scratch<K> fresh;
    for (int rep = 0; rep < 2; ++rep) {
      const auto x = place_rounded<K>(element(a), element(b), pv(shape), kept);
      const auto y = place_rounded<K>(element(a), element(b), pv(shape), fresh);
      ASSERT_EQ(x.has_value(), y.has_value());
      if (x) {
        EXPECT_EQ(x->x, y->x);
        EXPECT_EQ(x->y, y->y);
      }
    }
  }
  reused += kept.loci_reused;
}

TEST(Placement, ReusedLociPlaceAsFreshOnes) {
  long reused = 0;
  reuse_matches_fresh<Fast_kernel>(reused);
  reuse_matches_fresh<Filtered_kernel>(reused);
  reuse_matches_fresh<EK>(reused);
  EXPECT_GT(reused, 1000);
}

// A kernel point as the doubles it rounds to (the loci tests compare point sets so).
template <class P>
std::pair<double, double> approx_key(const P& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

// locus_intersections with a height band (the gravity heuristic's pairs): every point
// the unbanded call reports inside the band is reported, bit for bit, and nothing is
// reported that the unbanded call does not report. Random touching pairs, random bands
// and "down" directions, all three kernels.
template <class K>
void band_keeps_the_band(long& skipped) {
  Rng rng(11);
  std::vector<typename K::Point_2> la, lb, all, banded;
  for (int t = 0; t < 400; ++t) {
    const auto pa = instance(make_random_convex(3 + (int)rng.below(8), rng), 1.0, 6.28 * rng.uniform01(), {0, 0});
    const double d = 0.5 + 1.5 * rng.uniform01(), th = 6.28 * rng.uniform01();
    const auto pb = instance(make_random_convex(3 + (int)rng.below(8), rng), 0.6 + 0.8 * rng.uniform01(),
                             6.28 * rng.uniform01(), {d * std::cos(th), d * std::sin(th)});
    const auto q = instance(make_random_convex(3 + (int)rng.below(8), rng), 0.5 + rng.uniform01(), 6.28 * rng.uniform01(), {0, 0});
    minkowski_locus<K>(pv(pa), pv(q), la);
    minkowski_locus<K>(pv(pb), pv(q), lb);
    locus_intersections<K>(la, lb, all);
    const double g = 6.28 * rng.uniform01();
    Height_band band{{std::cos(g), std::sin(g)}};
    band.lo = -2 + 3 * rng.uniform01();
    band.hi = rng.below(4) == 0 ? HUGE_VAL : band.lo + 2 * rng.uniform01();
    locus_intersections<K>(la, lb, banded, &band);
    std::set<std::pair<double, double>> in_all, in_banded;
    for (const auto& p : all) in_all.insert(approx_key(p));
    for (const auto& p : banded) in_banded.insert(approx_key(p));
    for (const auto& p : in_banded) {
      EXPECT_TRUE(in_all.count(p)) << "trial " << t;
    }
    for (const auto& p : in_all) {
      const double h = p.first * band.up.x + p.second * band.up.y;
      if (h >= band.lo && h <= band.hi) {
        EXPECT_TRUE(in_banded.count(p)) << "trial " << t << ", height " << h;
      }
    }
    skipped += static_cast<long>(in_all.size() - in_banded.size());
  }
}

// Every crossing of two loci, by a scan of all their edge pairs in the same kernel (the
// independent oracle of the box, grow and side filters that skip pairs): a fine 64-gon
// (a hole's piece, 70-vertex loci) against particles near it, away from the origin too
// (the boxes' grow depends on the coordinates' magnitude).
template <class K>
void every_crossing_found(long& points) {
  Rng rng(23);
  std::vector<typename K::Point_2> la, lb, found;
  for (int t = 0; t < 300; ++t) {
    const Vec2 at = rng.below(2) ? Vec2{0, 0} : Vec2{1e4 * rng.uniform01(), -3e3};
    const bool fine = rng.below(2);
    const auto pa = instance(fine ? make_regular(64) : make_random_convex(3 + (int)rng.below(8), rng),
                             fine ? 2.5 : 1.0, 6.28 * rng.uniform01(), at);
    const double d = (fine ? 2.5 : 0.5) + 1.5 * rng.uniform01(), th = 6.28 * rng.uniform01();
    const auto pb = instance(make_random_convex(3 + (int)rng.below(8), rng), 0.6 + 0.8 * rng.uniform01(),
                             6.28 * rng.uniform01(), at + Vec2{d * std::cos(th), d * std::sin(th)});
    const auto q = instance(make_regular(6), 1 + 0.2 * rng.uniform01(), 6.28 * rng.uniform01(), {0, 0});
    minkowski_locus<K>(pv(pa), pv(q), la);
    minkowski_locus<K>(pv(pb), pv(q), lb);
    if (rng.below(2)) std::swap(la, lb);  // the long locus on either side
    locus_intersections<K>(la, lb, found);
    std::set<std::pair<double, double>> got, all;
    for (const auto& p : found) got.insert(approx_key(p));
    const std::size_t n = la.size(), m = lb.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j) {
        const typename K::Segment_2 s1(la[i], la[(i + 1) % n]), s2(lb[j], lb[(j + 1) % m]);
        if (!CGAL::do_intersect(s1, s2)) continue;
        const auto r = CGAL::intersection(s1, s2);
        if (const auto* pt = boost::get<typename K::Point_2>(&*r)) all.insert(approx_key(*pt));
      }
    EXPECT_EQ(got, all) << "trial " << t;
    points += static_cast<long>(all.size());
  }
}

TEST(Placement, LocusIntersectionsAreEveryEdgeCrossing) {
  long points = 0;
  every_crossing_found<Fast_kernel>(points);
  every_crossing_found<Filtered_kernel>(points);
  every_crossing_found<EK>(points);
  EXPECT_GT(points, 1000);  // the loci did cross
}

TEST(Placement, LocusIntersectionsInABandAreThoseOfTheBand) {
  long skipped = 0;
  band_keeps_the_band<Fast_kernel>(skipped);
  band_keeps_the_band<Filtered_kernel>(skipped);
  band_keeps_the_band<EK>(skipped);
  EXPECT_GT(skipped, 100);  // the band did leave points out
}
