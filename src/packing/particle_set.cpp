#include "afpack/packing/packing.h"

#include <cmath>

#include "afpack/core/memory.h"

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

namespace {
template <class T>
void advise_huge(const std::vector<T>& v) {
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}
}  // namespace

void Particle_set::reserve(std::size_t n, std::size_t nv) {
  verts.reserve(nv);
  first.reserve(n + 1);
  center.reserve(n);
  size.reserve(n);
  angle_deg.reserve(n);
  shape.reserve(n);
  fitted.reserve(n);
  radius.reserve(n);
  advise_huge(verts);
  advise_huge(first);
  advise_huge(center);
  advise_huge(size);
  advise_huge(angle_deg);
}

}  // namespace afpack
