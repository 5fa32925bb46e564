// Truncated scalar distributions for particle size and rotation (Xia §3.1: "alpha_n
// and lambda_n follow a pre-defined PDF"; Torres §3.1 fixes the rotation).
#pragma once
#include <string>

#include "afpack/core/rng.h"

namespace afpack {

struct Distribution {
  enum class Kind { fixed, uniform, normal, lognormal };
  Kind kind = Kind::fixed;
  double min = 0, max = 0;  ///< truncation bounds (uniform: its range)
  double a = 0, b = 0;      ///< fixed: a; normal: mean a, std b; lognormal: mu a, sigma b of ln x

  static Distribution fixed(double v) { return {Kind::fixed, v, v, v, 0}; }
  static Distribution uniform(double lo, double hi) { return {Kind::uniform, lo, hi, 0, 0}; }

  /// Throws Input_error naming `field` if the parameters are invalid or the truncation
  /// interval holds (almost) no probability mass, so sampling could not finish.
  void validate(const std::string& field) const;
  /// A draw; truncated kinds use rejection, bounded because validate() checked mass.
  double sample(Rng& rng) const;
  /// Probability mass inside [min, max] (1 for fixed and uniform).
  double mass() const;
  /// The truncated distribution's CDF at x (a step at the value for fixed).
  double cdf(double x) const;
};

}  // namespace afpack
