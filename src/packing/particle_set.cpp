#include "afpack/packing/packing.h"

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
  radius.push_back(static_cast<float>(r));
}

}  // namespace afpack
