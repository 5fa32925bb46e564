// The exact verifier must catch each violation kind (and accept touching).
#include <gtest/gtest.h>

#include "afpack/io/wkt.h"
#include "afpack/packing/packing.h"

#include <cmath>
#include "afpack/verify/verify.h"

using namespace afpack;

namespace {
Domain box10() {
  Domain d = parse_wkt_domain("POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (6 6, 8 6, 8 8, 6 8, 6 6))", "t");
  d.validate("t");
  return d;
}
Ring sq(double x, double y, double s = 1) { return {{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}}; }
}  // namespace

TEST(Verify, TouchingIsCertified) {
  const auto r = verify_packing(box10(), {sq(0, 0), sq(1, 0), sq(0, 1), sq(9, 9), sq(5, 6)});  // walls + hole edge
  EXPECT_TRUE(r.certified()) << r.to_json();
  EXPECT_EQ(r.touching_pairs, 3);  // two shared edges and the corner (1,1)
}

TEST(Verify, OverlapOutsideAndNonConvexAreCounted) {
  Ring cw = sq(3, 3);
  std::reverse(cw.begin(), cw.end());  // orientation does not matter
  const Ring dart{{1, 5}, {3, 5}, {2, 5.5}, {2, 7}};  // reflex vertex
  const auto r = verify_packing(box10(), {sq(2, 2), sq(2.5, 2.5), sq(9.5, 4), sq(6.5, 6.5, 0.5), cw, dart,
                                          sq(6.5, 7.5), sq(20, 20)});
  EXPECT_EQ(r.overlapping_pairs, 2);  // (2.5,2.5) overlaps (2,2) and (3,3); those two only touch
  EXPECT_EQ(r.outside, 4);            // crosses the wall, inside the hole, crosses the hole, far away
  EXPECT_EQ(r.nonconvex, 1);
  EXPECT_FALSE(r.certified());
}

TEST(ParticleSet, StoredRadiusNeverBelowTheTrueOne) {  // regression: float rounding
  Particle_set ps;
  const Vec2 tri[3] = {{0, 0}, {1, 0}, {0, 1}};
  double r = 0.5;
  for (int i = 0; i < 10000; ++i) {
    r = std::nextafter(r * 1.000123456789, 10.0);
    ps.add({tri, 3}, {0, 0}, 1, 0, 0, false, r);
    ASSERT_GE(static_cast<double>(ps.radius.back()), r) << i;
  }
}
