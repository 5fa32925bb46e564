#include "afpack/packing/particle_source.h"

#include <algorithm>
#include <cmath>

#include "afpack/core/detmath.h"

namespace afpack {

void Candidate::resize(double s) {
  size = s;
  // The rotation's sine and cosine once per angle: Alg. 4 resizes a candidate at each
  // step, and detmath::sincos is not cheap.
  if (!(trig_angle == angle_deg)) {
    detmath::sincos(angle_deg * (detmath::pi / 180.0), sin_a, cos_a);
    trig_angle = angle_deg;
  }
  scale_rotate(ref, sin_a, cos_a, s, s, offsets);
  radius = circumradius(view());
}

Particle_source::Particle_source(const Particle_params& p, std::uint64_t seed) : m_params(p), m_rng(seed) {
  double total = 0;
  for (const Shape_spec& s : p.shapes) total += s.fraction;
  double acc = 0;
  for (const Shape_spec& s : p.shapes) {
    acc += s.fraction / total;
    m_cdf.push_back(acc);
  }
  if (!m_cdf.empty()) m_cdf.back() = 1.0;
}

void Particle_source::next(Candidate& c) {
  const double u = m_rng.uniform01();
  int k = 0;
  while (k + 1 < static_cast<int>(m_cdf.size()) && u >= m_cdf[k]) ++k;
  const Shape_spec& spec = m_params.shapes[k];
  c.shape = k;
  if (spec.random_min > 0) {
    const int n = spec.random_min + static_cast<int>(m_rng.below(spec.random_max - spec.random_min + 1));
    c.ref = make_random_convex(n, m_rng);
  } else if (spec.jitter >= 0) {
    c.ref = make_jittered_regular(static_cast<int>(spec.ref.v.size()), spec.jitter, m_rng);
  } else {
    c.ref = spec.ref;  // vector assignment reuses capacity
  }
  const double size = (spec.has_size ? spec.size : m_params.size).sample(m_rng);
  c.angle_deg = m_params.rotation.sample(m_rng);
  c.resize(size);
}

double smallest_circumradius(const Particle_params& p) {
  double r = HUGE_VAL;
  for (const Shape_spec& s : p.shapes)
    if (s.fraction > 0) r = std::min(r, s.has_size ? s.size.min : p.size.min);
  return r;
}

double smallest_inradius(const Particle_params& p) {
  double r = HUGE_VAL;
  for (const Shape_spec& s : p.shapes) {
    if (!(s.fraction > 0)) continue;
    const double smin = s.has_size ? s.size.min : p.size.min;
    if (s.random_min > 0 || s.jitter >= 0) continue;  // drawn anew each time: no fixed inradius
    r = std::min(r, inradius_about(s.ref.view()) * smin);
  }
  return r;
}

double Particle_source::max_radius() const {
  double r = m_params.size.max;
  for (const Shape_spec& s : m_params.shapes)
    if (s.has_size) r = std::max(r, s.size.max);
  return r;
}

}  // namespace afpack
