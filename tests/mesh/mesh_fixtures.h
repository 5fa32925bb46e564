// Packings for the mesh tests: from a scene, or placed by hand.
#pragma once
#include "afpack/mesh/mesh.h"
#include "afpack/packing/packing.h"
#include "afpack/scene/scene.h"

namespace afpack::test {

inline Polygon_list to_list(const Particle_set& ps) {
  Polygon_list l;
  l.verts = ps.verts;
  l.first = ps.first;
  return l;
}
inline Polygon_list packed(const Scene& sc) { return to_list(pack(sc.domain, sc.params).particles); }

inline Ring box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
inline Domain box_domain(double x0, double y0, double x1, double y1) {
  Domain d;
  d.regions.push_back({box(x0, y0, x1, y1), {}});
  d.validate("test");
  return d;
}

}  // namespace afpack::test
