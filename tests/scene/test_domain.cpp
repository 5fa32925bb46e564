// Domain validation and WKT: orientation normalised, collinear and duplicate vertices
// removed, round trip of the written WKT is exact; the locator's boundary distance.
#include <gtest/gtest.h>

#include <cmath>

#include "afpack/core/error.h"
#include "afpack/core/rng.h"
#include "afpack/core/shape.h"
#include "afpack/domain/locator.h"
#include "afpack/io/wkt.h"

using namespace afpack;

TEST(Domain, OrientationIsNormalisedAndCollinearVerticesRemoved) {
  // Outer ring CW with a collinear vertex (5 0) and a duplicate; hole CCW.
  Domain d = parse_wkt_domain("POLYGON((0 0, 0 10, 10 10, 10 0, 5 0, 5 0, 0 0), (2 2, 4 2, 4 4, 2 4, 2 2))", "t");
  d.validate("t");
  const Region& g = d.regions[0];
  EXPECT_EQ(g.outer.size(), 4u);
  EXPECT_GT(polygon_area({g.outer.data(), 4}), 0);                  // CCW
  EXPECT_LT(polygon_area({g.holes[0].data(), 4}), 0);               // CW
  EXPECT_NEAR(d.area(), 96.0, 1e-12);
  for (const Boundary_segment& s : d.segments()) {                  // domain on the left
    const Vec2 mid = 0.5 * (s.a + s.b), n{-(s.b - s.a).y, (s.b - s.a).x};
    EXPECT_EQ(domain_side(d, mid + 1e-6 * n), 1);
    EXPECT_EQ(domain_side(d, mid - 1e-6 * n), -1);
    EXPECT_EQ(domain_side(d, mid), 0);
  }
}

TEST(Domain, WktRoundTripIsExact) {
  Domain d;
  d.regions.push_back({{{0.1, 0.2}, {1.0 / 3, 0}, {2, 1e-17}, {0.7, 2.0 / 3}}, {}});
  d.regions.push_back({{{10, 10}, {11, 10}, {11, 11}}, {}});
  d.validate("t");
  Domain back = parse_wkt_domain(to_wkt(d), "t");
  back.validate("t");
  ASSERT_EQ(back.regions.size(), 2u);
  for (std::size_t g = 0; g < 2; ++g) {
    ASSERT_EQ(back.regions[g].outer.size(), d.regions[g].outer.size());
    for (std::size_t i = 0; i < d.regions[g].outer.size(); ++i) EXPECT_TRUE(back.regions[g].outer[i] == d.regions[g].outer[i]);
  }
}

TEST(Domain, TouchingHolesAndHoleTouchingOuterAreValid) {
  // A hole touching the outer ring at one vertex, and two holes touching at a vertex.
  Domain d = parse_wkt_domain(
      "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (0 5, 2 4, 2 6, 0 5), (5 5, 7 4, 7 6, 5 5), (5 5, 3 6, 3 4, 5 5))", "t");
  EXPECT_NO_THROW(d.validate("t"));
}

TEST(Domain, ParticleFileErrorsNameTheLine) {
  try {
    parse_wkt_particles("POLYGON((0 0, 1 0, 1 1, 0 0))\n\nPOLYGON((0 0, 1 0, 1 1))\n", "p.wkt");
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("p.wkt:3:"), std::string::npos) << e.what();
  }
}

// Domain_locator::distance is min(limit, the nearest segment's distance): the same
// double as a scan of every segment, wherever the point (inside, outside, on a segment,
// far off) and whatever the limit. Domains: a jagged ring of 3 000 vertices (dozens of
// segments per cell), a box with 40 fine circular holes, both also 1e6 off the origin.
TEST(DomainLocator, DistanceIsTheNearestSegmentsOverAllOfThem) {
  Rng rng(21);
  auto jagged = [&](Vec2 o) {
    Ring r;
    for (int i = 0; i < 3000; ++i) {
      const double t = 2 * M_PI * i / 3000, rr = 16 * (1 + 0.1 * (2 * rng.uniform01() - 1));
      r.push_back(o + Vec2{rr * std::cos(t), rr * std::sin(t)});
    }
    Domain d;
    d.regions.push_back({r, {}});
    return d;
  };
  auto holes = [&](Vec2 o) {
    Domain d;
    d.regions.push_back({{o, o + Vec2{40, 0}, o + Vec2{40, 40}, o + Vec2{0, 40}}, {}});
    for (int i = 0; i < 40; ++i) {
      const Vec2 c = o + Vec2{5 + 10 * (i % 4) + rng.uniform01(), 2.5 + 4 * (i / 4)};
      Ring h;
      for (int k = 64; k-- > 0;) h.push_back(c + Vec2{1.2 * std::cos(2 * M_PI * k / 64), 1.2 * std::sin(2 * M_PI * k / 64)});
      d.regions[0].holes.push_back(h);
    }
    return d;
  };
  for (Vec2 o : {Vec2{0, 0}, Vec2{1e6, -1e6}})
    for (Domain d : {jagged(o), holes(o)}) {
      d.validate("test");
      Vec2 lo, hi;
      d.bbox(lo, hi);
      const Domain_locator loc(d, 1.0);
      const auto& segs = d.segments();
      auto scan = [&](Vec2 p, double limit) {
        double best = limit;
        for (const auto& s : segs) best = std::min(best, segment_distance(p, s.a, s.b));
        return best;
      };
      long near_hits = 0;
      for (int i = 0; i < 3000; ++i) {
        Vec2 p;
        if (i % 3 == 0) {  // on or just beside a segment
          const auto& s = segs[static_cast<std::size_t>(rng.uniform01() * segs.size()) % segs.size()];
          const Vec2 n{-(s.b - s.a).y, (s.b - s.a).x};
          p = s.a + rng.uniform01() * (s.b - s.a) + (i % 2 ? 1e-9 : 0.0) * n;
        } else {
          p = {lo.x - 5 + (hi.x - lo.x + 10) * rng.uniform01(), lo.y - 5 + (hi.y - lo.y + 10) * rng.uniform01()};
        }
        for (double limit : {HUGE_VAL, 0.05, 0.7, 3.0, 40.0}) {
          const double want = scan(p, limit), got = loc.distance(p, limit);
          ASSERT_EQ(got, want) << "at " << p.x << " " << p.y << " limit " << limit;
          near_hits += want < limit;
        }
      }
      EXPECT_GT(near_hits, 3000);  // most queries found a segment within their limit
    }
}
