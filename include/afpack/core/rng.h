// Seeded random numbers that give identical streams on every compiler and standard
// library: xoshiro256** (Blackman & Vigna) seeded by splitmix64, and our own
// distributions, because std:: distributions are implementation-defined.
#pragma once
#include <cstdint>

namespace afpack {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n), n > 0, by rejection on masked bits (unbiased, portable).
  std::uint64_t below(std::uint64_t n);
  /// Standard normal by the Marsaglia polar method on detmath::log.
  double normal();

 private:
  std::uint64_t m_s[4];
  double m_spare = 0;
  bool m_has_spare = false;
};

}  // namespace afpack
