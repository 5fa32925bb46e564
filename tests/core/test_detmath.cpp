// detmath against libm: within a few ulps over the ranges the packer uses.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "afpack/core/detmath.h"
#include "afpack/core/rng.h"

using namespace afpack;

namespace {
double ulps(double got, double want) {
  if (got == want) return 0;
  return std::fabs(got - want) / (std::fabs(want) * DBL_EPSILON + DBL_MIN);
}
}  // namespace

TEST(Detmath, ExpLogSinCosMatchLibmWithinFourUlps) {
  Rng rng(7);
  double worst_exp = 0, worst_log = 0, worst_sc = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = -50 + 100 * rng.uniform01();
    worst_exp = std::max(worst_exp, ulps(detmath::exp(x), std::exp(x)));
    const double y = std::ldexp(0.5 + rng.uniform01(), static_cast<int>(rng.below(200)) - 100);
    worst_log = std::max(worst_log, ulps(detmath::log(y), std::log(y)));
    const double a = -20 + 40 * rng.uniform01();
    double s, c;
    detmath::sincos(a, s, c);
    // Absolute error near zeros of sin/cos: compare against 1 (the magnitude scale).
    worst_sc = std::max({worst_sc, std::fabs(s - std::sin(a)) / DBL_EPSILON, std::fabs(c - std::cos(a)) / DBL_EPSILON});
  }
  EXPECT_LE(worst_exp, 4);
  EXPECT_LE(worst_log, 4);
  EXPECT_LE(worst_sc, 4);
}

TEST(Detmath, ExactAtSpecialPoints) {
  EXPECT_EQ(detmath::exp(0.0), 1.0);
  EXPECT_EQ(detmath::log(1.0), 0.0);
  double s, c;
  detmath::sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  EXPECT_NEAR(detmath::log(8.0), 3 * std::log(2.0), 2 * DBL_EPSILON);
}

// A huge angle (a scene's rotation of 1e123 degrees, found by fuzz_scene): its quadrant
// index was beyond long (the sanitized build flagged the cast) and the reduction lost all
// its digits, so the series diverged (sin 1e19 came out 3e37: a particle 1e37 wide). The
// result is an arbitrary angle's, but must be finite, on the unit circle, and the same on
// every run.
TEST(Detmath, SinCosOfHugeAnglesStaysDefined) {
  for (double x : {1e19, -3e20, 7.4e121 * 1.5707963267948966, 1e300}) {
    double s, c, s2, c2;
    detmath::sincos(x, s, c);
    detmath::sincos(x, s2, c2);
    EXPECT_TRUE(std::isfinite(s) && std::isfinite(c)) << x;
    EXPECT_LE(std::fabs(s), 1.0 + 1e-12) << x;
    EXPECT_LE(std::fabs(c), 1.0 + 1e-12) << x;
    EXPECT_EQ(s, s2);
    EXPECT_EQ(c, c2);
  }
}
