// Shared by the gravity tests: the scenes and checks.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

#include "afpack/io/outputs.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"

namespace afpack::gravity_fixtures {


inline const char* kShapes = R"j("particles": {"shapes": [{"type": "regular", "vertices": 5, "jitter": 5, "fraction": 0.5},
    {"type": "regular", "vertices": 7, "jitter": 5, "fraction": 0.5}], "size": {"fixed": 5}})j";

inline Scene scene(const std::string& domain, int seed, const std::string& extra = "", const char* kernel = "filtered") {
  return parse_scene("{" + domain + ", " + kShapes + ", \"method\": \"gravity\", \"kernel\": \"" + kernel +
                         "\", \"seed\": " + std::to_string(seed) + extra + "}",
                     "t", "");
}
inline const std::string kBox = R"j("domain": {"type": "rectangle", "width": 40, "height": 40})j";
// Two layers of 20 in kBox: pentagons of size 5, then smaller heptagons.
inline const std::string kTwoLayers = R"j("layers": [
      {"height": 20, "shapes": [{"type": "regular", "vertices": 5, "jitter": 5}], "size": {"fixed": 5}},
      {"height": 20, "shapes": [{"type": "regular", "vertices": 7, "jitter": 5}], "size": {"fixed": 3.5}}])j";
// An L-shaped container with a square hole: concave, holed.
inline const std::string kHoledL =
    R"j("domain": {"wkt": "POLYGON((0 0, 50 0, 50 20, 25 20, 25 45, 0 45, 0 0), (8 8, 16 8, 16 16, 8 16, 8 8))"})j";

inline double line_gap(Poly_view v, Vec2 a, Vec2 b) {
  const Vec2 t = b - a;
  double g = HUGE_VAL;
  for (int k = 0; k < v.n; ++k) g = std::min(g, std::fabs(cross(t, v[k] - a)) / norm(t));
  return g;
}

inline bool certified(const Scene& s, const Packing& pk) {
  return verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "m")).certified();
}

}  // namespace afpack::gravity_fixtures
