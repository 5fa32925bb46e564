// Packings for the mesh tests: from a scene, or placed by hand.
#pragma once
#include <sstream>
#include <string>
#include <vector>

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

/// Unit squares tiling [0, n]^2 exactly.
inline Polygon_list square_lattice(int n) {
  Polygon_list ps;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) ps.add(box(x, y, x + 1, y + 1));
  return ps;
}

/// The numbers of the VTK DataArray after the first occurrence of `key` in `vtu`.
inline std::vector<double> vtu_array(const std::string& vtu, const std::string& key) {
  const auto a = vtu.find(key);
  if (a == std::string::npos) return {};
  const auto b = vtu.find('>', a) + 1, e = vtu.find("</DataArray>", b);
  std::istringstream is(vtu.substr(b, e - b));
  std::vector<double> out;
  double x;
  while (is >> x) out.push_back(x);
  return out;
}

}  // namespace afpack::test
