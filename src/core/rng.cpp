#include "afpack/core/rng.h"

#include <cmath>

#include "afpack/core/detmath.h"

namespace afpack {

namespace {
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (auto& s : m_s) s = splitmix64(seed);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
  const std::uint64_t t = m_s[1] << 17;
  m_s[2] ^= m_s[0];
  m_s[3] ^= m_s[1];
  m_s[1] ^= m_s[2];
  m_s[0] ^= m_s[3];
  m_s[2] ^= t;
  m_s[3] = rotl(m_s[3], 45);
  return result;
}

std::uint64_t Rng::below(std::uint64_t n) {
  std::uint64_t mask = n - 1;
  for (int s = 1; s < 64; s <<= 1) mask |= mask >> s;
  for (;;) {
    const std::uint64_t v = next() & mask;
    if (v < n) return v;
  }
}

double Rng::normal() {
  if (m_has_spare) {
    m_has_spare = false;
    return m_spare;
  }
  for (;;) {
    const double u = 2.0 * uniform01() - 1.0, v = 2.0 * uniform01() - 1.0;
    const double s = u * u + v * v;
    if (s <= 0.0 || s >= 1.0) continue;
    const double f = std::sqrt(-2.0 * detmath::log(s) / s);  // sqrt is IEEE exact-rounded
    m_spare = v * f;
    m_has_spare = true;
    return u * f;
  }
}

}  // namespace afpack
