// Gilbert-Johnson-Keerthi distance (Xia Alg. 5; Gilbert, Johnson & Keerthi 1988) in
// plain double: the fast path. Fixed-size simplex, no allocation. Terminates on a
// repeated support pair or no progress, never on a float equality (as Box2D v3).
#pragma once
#include "afpack/core/vec2.h"

namespace afpack {

struct Gjk_result {
  bool overlap = false;  ///< the origin was found inside A (-) B (closed sets meet, to rounding)
  double distance = 0;   ///< separation distance; 0 when overlap
  int iterations = 0;
};

/// a, b: convex CCW polygons (n >= 1) in absolute coordinates.
Gjk_result gjk_distance(Poly_view a, Poly_view b);

}  // namespace afpack
