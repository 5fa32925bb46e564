#include "afpack/geometry/penetration.h"

#include <algorithm>
#include <cmath>

namespace afpack {

double penetration_depth(Poly_view a, Poly_view b) {
  long double depth = HUGE_VALL;
  auto axes = [&](Poly_view x, Poly_view y) {
    for (int i = 0; i < x.n; ++i) {
      const long double ex = (long double)x[(i + 1) % x.n].x - x[i].x, ey = (long double)x[(i + 1) % x.n].y - x[i].y;
      const long double l = std::sqrt(ex * ex + ey * ey);
      const long double nx = ey / l, ny = -ex / l;
      long double hx = -HUGE_VALL, ly = HUGE_VALL;
      for (int k = 0; k < x.n; ++k) hx = std::max(hx, x[k].x * nx + x[k].y * ny);
      for (int k = 0; k < y.n; ++k) ly = std::min(ly, y[k].x * nx + y[k].y * ny);
      depth = std::min(depth, hx - ly);
    }
  };
  axes(a, b);
  axes(b, a);
  return static_cast<double>(std::max(depth, 0.0L));
}

}  // namespace afpack
