// The exact verifier must catch each violation kind (and accept touching).
#include <gtest/gtest.h>

#include "afpack/core/shape.h"
#include "afpack/io/outputs.h"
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

// The CLI verifies the in-memory doubles instead of reading its own files back; that is
// sound because the written WKT reads back to exactly those doubles. Checked here once on
// a large packing (1e5 particles) and its domain.
TEST(Verify, WrittenWktReadsBackToTheSameDoubles) {
  Domain d;
  d.regions.push_back({{{0, 0}, {575, 0}, {575, 575}, {0, 575}}, {{{200, 200}, {200, 260}, {260, 260}, {260, 200}}}});
  d.validate("test");
  Pack_params p;
  Shape_spec hex;
  hex.name = "regular6";
  hex.ref = make_regular(6);
  p.particles.shapes.push_back(hex);
  p.method = "open";
  p.kernel = Kernel_mode::fast;
  p.max_particles = 100000;
  const Packing pk = pack(d, p);
  ASSERT_GT(pk.particles.count(), 50000u);
  const std::vector<Ring> back = parse_wkt_particles(particles_wkt(pk.particles), "particles.wkt");
  ASSERT_EQ(back.size(), pk.particles.count());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < back.size(); ++i) {
    const Poly_view v = pk.particles.poly(i);
    ASSERT_EQ(back[i].size(), static_cast<std::size_t>(v.n));
    for (int k = 0; k < v.n; ++k) differ += !(back[i][k] == v[k]);
  }
  EXPECT_EQ(differ, 0u);
  Domain db = parse_wkt_domain(to_wkt(d) + "\n", "domain.wkt");
  db.validate("domain.wkt");
  ASSERT_EQ(db.regions.size(), 1u);
  EXPECT_EQ(db.regions[0].outer.size(), d.regions[0].outer.size());
  for (std::size_t k = 0; k < d.regions[0].outer.size(); ++k) EXPECT_TRUE(db.regions[0].outer[k] == d.regions[0].outer[k]);
  ASSERT_EQ(db.regions[0].holes.size(), 1u);
  for (std::size_t k = 0; k < d.regions[0].holes[0].size(); ++k) EXPECT_TRUE(db.regions[0].holes[0][k] == d.regions[0].holes[0][k]);
}

// A packing large enough for the verifier's two threads (each checks half of the
// particles), with a known answer: 200 x 200 unit squares filling a box touch along 79 600
// edges and at 79 202 corners; a copy of an interior square in each half overlaps exactly
// its original and touches its 8 neighbours; one square lies outside. The notes come in
// index order, as one pass gives them.
TEST(Verify, LargePackingsAreCheckedOnTwoThreadsWithTheKnownAnswer) {
  Domain d = parse_wkt_domain("POLYGON((0 0, 200 0, 200 200, 0 200, 0 0))", "t");
  d.validate("t");
  std::vector<Ring> lattice;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) lattice.push_back(sq(x, y));
  std::vector<Ring> ps(lattice.begin(), lattice.begin() + 300);
  ps.push_back(lattice[250]);  // index 300 (first half): a copy of (50, 1)
  ps.insert(ps.end(), lattice.begin() + 300, lattice.end());
  ps.push_back(lattice[30050]);  // index 40001 (second half): a copy of (50, 150), at index 30051
  ps.push_back(sq(300, 300));    // index 40002: outside
  const Verify_report r = verify_packing(d, ps);
  EXPECT_EQ(r.particles, 40003);
  EXPECT_EQ(r.overlapping_pairs, 2);
  EXPECT_EQ(r.touching_pairs, 79600 + 79202 + 16);
  EXPECT_EQ(r.outside, 1);
  EXPECT_EQ(r.nonconvex, 0);
  EXPECT_DOUBLE_EQ(r.max_penetration, 1.0);
  EXPECT_EQ(r.min_gap, -1);
  const std::vector<std::string> want{"particle 40003 is not inside the domain", "particles 251 and 301 overlap",
                                      "particles 30052 and 40002 overlap"};
  EXPECT_EQ(r.violations, want);
}
