#include "afpack/core/distribution.h"

#include <cmath>

#include "afpack/core/detmath.h"
#include "afpack/core/error.h"

namespace afpack {

namespace {
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
constexpr double min_mass = 1e-6;  // below this, rejection sampling would take > 1e6 draws
}  // namespace

double Distribution::mass() const {
  switch (kind) {
    case Kind::fixed:
    case Kind::uniform: return 1.0;
    case Kind::normal: return normal_cdf((max - a) / b) - normal_cdf((min - a) / b);
    case Kind::lognormal:
      if (max <= 0) return 0.0;
      return normal_cdf((std::log(max) - a) / b) -
             (min > 0 ? normal_cdf((std::log(min) - a) / b) : 0.0);
  }
  return 0.0;
}

double Distribution::cdf(double x) const {
  if (x < min) return 0.0;
  if (x >= max) return 1.0;
  switch (kind) {
    case Kind::fixed: return x >= a ? 1.0 : 0.0;
    case Kind::uniform: return (x - min) / (max - min);
    case Kind::normal: return (normal_cdf((x - a) / b) - normal_cdf((min - a) / b)) / mass();
    case Kind::lognormal:
      if (x <= 0) return 0.0;
      return (normal_cdf((std::log(x) - a) / b) - (min > 0 ? normal_cdf((std::log(min) - a) / b) : 0.0)) / mass();
  }
  return 0.0;
}

void Distribution::validate(const std::string& field) const {
  auto fail = [&](const std::string& what) { throw Input_error(field + ": " + what); };
  if (!std::isfinite(min) || !std::isfinite(max) || !std::isfinite(a) || !std::isfinite(b))
    fail("values must be finite numbers");
  if (kind == Kind::fixed) return;
  if (!(min <= max)) fail("min must not exceed max");
  if (kind == Kind::uniform) return;
  if (!(b > 0)) fail(kind == Kind::normal ? "std must be > 0" : "sigma must be > 0");
  if (kind == Kind::lognormal && max <= 0) fail("lognormal needs max > 0");
  if (mass() < min_mass)
    fail("the range [min, max] holds less than 1e-6 of the distribution's mass; widen it");
}

double Distribution::sample(Rng& rng) const {
  switch (kind) {
    case Kind::fixed: return a;
    case Kind::uniform: return min + (max - min) * rng.uniform01();
    case Kind::normal:
    case Kind::lognormal:
      for (;;) {
        const double z = a + b * rng.normal();
        const double x = kind == Kind::normal ? z : detmath::exp(z);
        if (x >= min && x <= max) return x;
      }
  }
  return a;
}

}  // namespace afpack
