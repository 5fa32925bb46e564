#include "afpack/packing/packing.h"

#include <cmath>

namespace afpack {

void Particle_set::add(Poly_view p, Vec2 c, double s, double angle, int shp, bool fit, double r) {
  if (first.empty()) first.push_back(0);
  verts.insert(verts.end(), p.p, p.p + p.n);
  first.push_back(static_cast<std::uint32_t>(verts.size()));
  center.push_back(c);
  size.push_back(s);
  angle_deg.push_back(angle);
  shape.push_back(static_cast<std::uint16_t>(shp));
  fitted.push_back(fit ? 1 : 0);
  // Stored as float to save memory, rounded up: the broad phase must never see a disc
  // smaller than the particle (a float rounded to nearest can lose 6e-8 of it).
  float rf = static_cast<float>(r);
  if (static_cast<double>(rf) < r) rf = std::nextafter(rf, HUGE_VALF);
  radius.push_back(rf);
}

void Particle_set::reserve(std::size_t n, std::size_t nv) {
  verts.reserve(nv);
  first.reserve(n + 1);
  center.reserve(n);
  size.reserve(n);
  angle_deg.reserve(n);
  shape.reserve(n);
  fitted.reserve(n);
  radius.reserve(n);
}

}  // namespace afpack
