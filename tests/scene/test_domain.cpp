// Domain validation and WKT: orientation normalised, collinear and duplicate vertices
// removed, round trip of the written WKT is exact.
#include <gtest/gtest.h>

#include "afpack/core/error.h"
#include "afpack/core/shape.h"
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
