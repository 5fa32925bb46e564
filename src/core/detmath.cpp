#include "afpack/core/detmath.h"

#include <cmath>

namespace afpack::detmath {

namespace {
// Cody-Waite splits: the high parts have trailing zero bits so k * hi is exact.
constexpr double ln2_hi = 6.93147180369123816490e-01;
constexpr double ln2_lo = 1.90821492927058770002e-10;
constexpr double pio2_hi = 1.57079632673412561417e+00;
constexpr double pio2_lo = 6.07710050650619224932e-11;
}  // namespace

double exp(double x) {
  if (x > 709.0) return HUGE_VAL;
  if (x < -745.0) return 0.0;
  const double k = std::nearbyint(x * 1.44269504088896340736);
  const double r = (x - k * ln2_hi) - k * ln2_lo;  // |r| <= 0.35
  // Taylor series to r^14: truncation below 1e-18 relative for |r| <= 0.35.
  double term = 1.0, sum = 1.0;
  for (int i = 1; i <= 14; ++i) {
    term = term * r / i;
    sum += term;
  }
  return std::ldexp(sum, static_cast<int>(k));
}

double log(double x) {
  int e = 0;
  double m = std::frexp(x, &e);  // x = m 2^e, m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    --e;
  }
  // log m = 2 atanh(f), f = (m-1)/(m+1), |f| <= 0.1716: series to f^25.
  const double f = (m - 1.0) / (m + 1.0);
  const double f2 = f * f;
  double sum = 0.0;
  for (int i = 25; i >= 1; i -= 2) sum = sum * f2 + 1.0 / i;
  return 2.0 * f * sum + e * ln2_lo + e * ln2_hi;
}

void sincos(double x, double& s, double& c) {
  // Beyond 1e15 a double angle is not known to 0.1 rad, and the two-part reduction
  // below loses all its digits (the series then diverges): reduce by the double 2 pi
  // first (fmod is exact), which gives some angle, the same on every machine.
  if (!(std::fabs(x) < 1e15)) x = std::fmod(x, 2 * pi);
  const double k = std::nearbyint(x * 0.63661977236758134308);  // x / (pi/2)
  const double r = (x - k * pio2_hi) - k * pio2_lo;              // |r| <= pi/4
  const double r2 = r * r;
  // Taylor series; the first omitted terms (r^21/21!, r^22/22!) are below 1e-18.
  double t = r, sum = r;
  for (int n = 3; n <= 19; n += 2) {
    t = -t * r2 / ((n - 1) * n);
    sum += t;
  }
  const double sr = sum;
  t = 1.0;
  sum = 1.0;
  for (int n = 2; n <= 20; n += 2) {
    t = -t * r2 / ((n - 1) * n);
    sum += t;
  }
  const double cr = sum;
  const long q = static_cast<long>(k) & 3;
  switch (q) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

double pow(double x, double y) {
  if (x == 1.0 || y == 0.0) return 1.0;
  return exp(y * log(x));
}

}  // namespace afpack::detmath
