// Distributions: moments against analytic values, truncation, reproducibility, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "afpack/core/distribution.h"
#include "afpack/core/error.h"
#include "afpack/core/rng.h"

using namespace afpack;

namespace {
struct Moments {
  double mean = 0, var = 0, lo = HUGE_VAL, hi = -HUGE_VAL;
};
Moments moments(const Distribution& d, int n, std::uint64_t seed) {
  Rng rng(seed);
  double s = 0, s2 = 0;
  Moments m;
  for (int i = 0; i < n; ++i) {
    const double x = d.sample(rng);
    s += x;
    s2 += x * x;
    m.lo = std::min(m.lo, x);
    m.hi = std::max(m.hi, x);
  }
  m.mean = s / n;
  m.var = s2 / n - m.mean * m.mean;
  return m;
}
}  // namespace

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42), b(42), c(43);
  int same_c = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    same_c += (x == c.next());
  }
  EXPECT_EQ(same_c, 0);
}

TEST(Rng, BelowIsUniformAndInRange) {
  Rng r(5);
  std::vector<int> hist(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const auto v = r.below(7);
    ASSERT_LT(v, 7u);
    ++hist[v];
  }
  for (int h : hist) EXPECT_NEAR(h, 10000, 400);  // > 4 sigma
}

TEST(Distribution, UniformMoments) {
  const Moments m = moments(Distribution::uniform(1.0, 1.2), 200000, 1);
  EXPECT_NEAR(m.mean, 1.1, 0.001);
  EXPECT_NEAR(m.var, 0.04 / 12, 2e-5);
  EXPECT_GE(m.lo, 1.0);
  EXPECT_LT(m.hi, 1.2);
}

TEST(Distribution, NormalMomentsUntruncated) {
  Distribution d{Distribution::Kind::normal, -100, 100, 3.0, 0.5};
  const Moments m = moments(d, 200000, 2);
  EXPECT_NEAR(m.mean, 3.0, 0.005);
  EXPECT_NEAR(std::sqrt(m.var), 0.5, 0.005);
}

TEST(Distribution, TruncatedNormalMeanMatchesAnalytic) {
  // Truncated to [mean, mean + 2 sd]: E = mu + sd (phi(0) - phi(2)) / (Phi(2) - Phi(0)).
  Distribution d{Distribution::Kind::normal, 1.0, 2.0, 1.0, 0.5};
  const Moments m = moments(d, 200000, 3);
  const double phi0 = 1 / std::sqrt(2 * M_PI), phi2 = phi0 * std::exp(-2.0);
  const double want = 1.0 + 0.5 * (phi0 - phi2) / (0.5 * std::erf(2 / std::sqrt(2.0)));
  EXPECT_NEAR(m.mean, want, 0.003);
  EXPECT_GE(m.lo, 1.0);
  EXPECT_LE(m.hi, 2.0);
}

TEST(Distribution, LognormalMedianIsExpMu) {
  Distribution d{Distribution::Kind::lognormal, 0.0, 1e9, 0.2, 0.3};
  Rng rng(4);
  std::vector<double> xs(100001);
  for (double& x : xs) x = d.sample(rng);
  std::nth_element(xs.begin(), xs.begin() + 50000, xs.end());
  EXPECT_NEAR(xs[50000], std::exp(0.2), 0.01);
}

TEST(Distribution, ImpossibleRangesAreRejectedWithFieldName) {
  Distribution bad_order = Distribution::uniform(2, 1);
  EXPECT_THROW(bad_order.validate("particles.size"), Input_error);
  Distribution tail{Distribution::Kind::normal, 50, 60, 0, 1};  // 50 sigma out: no mass
  try {
    tail.validate("particles.size");
    FAIL() << "expected Input_error";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("particles.size"), std::string::npos);
  }
  Distribution no_sigma{Distribution::Kind::lognormal, 1, 2, 0, 0};
  EXPECT_THROW(no_sigma.validate("s"), Input_error);
}
