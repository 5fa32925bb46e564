// GJK (fast path) against the exact oracle (Epeck do_intersect + exact squared distance)
// on a sample of the tool's pair families: zero disagreements outside the band.
#include <gtest/gtest.h>

#include "afpack/geometry/gjk.h"
#include "gjk_oracle.h"
#include "sanitized.h"

using namespace afpack;

TEST(Gjk, KnownAnswers) {
  const std::vector<Vec2> a{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vec2> b{{3, 0}, {4, 0}, {4, 1}, {3, 1}};
  const std::vector<Vec2> c{{0.5, 0.5}, {2, 0.5}, {2, 2}, {0.5, 2}};
  const std::vector<Vec2> d{{2, 3}, {3, 2}, {3, 3}};  // nearest point (2.5,2.5)... to (1,1)
  auto g = gjk_distance({a.data(), 4}, {b.data(), 4});
  EXPECT_FALSE(g.overlap);
  EXPECT_NEAR(g.distance, 2.0, 1e-15);
  EXPECT_TRUE(gjk_distance({a.data(), 4}, {c.data(), 4}).overlap);
  g = gjk_distance({a.data(), 4}, {d.data(), 3});
  EXPECT_FALSE(g.overlap);
  EXPECT_NEAR(g.distance, std::sqrt(2.0) * 1.5, 1e-15);  // from (1,1) to the edge x+y=5
}

// Under AddressSanitizer, with CGAL's assertions on, the exact oracle runs about 1000x
// slower (250 pairs took 270 s, most of the sanitized CI run): 60 pairs per family there,
// enough to run every path under the sanitizers (the full million is tools/gjk_crosscheck).
constexpr int kSample = afpack::test::kSanitized ? 60 : 2500;

TEST(Gjk, CrosscheckSampleNoDisagreementOutsideBand) {
  Rng rng(31);
  for (const std::string& fam : oracle::pair_families())
    for (bool far : {false, true}) {
      oracle::Crosscheck_counts c;
      for (int i = 0; i < kSample; ++i) oracle::crosscheck(oracle::make_pair(fam, far, rng), c);
      EXPECT_EQ(c.disagree_outside, 0) << fam << (far ? "_far" : "");
      EXPECT_EQ(c.distance_errors, 0) << fam << (far ? "_far" : "");
      if (fam == "random") {
        EXPECT_GT(c.outside_band, kSample * 4 / 5);  // the sample is not vacuous
      }
    }
}
