// Penetration depth of two overlapping convex polygons (minimum translation distance):
// the smallest projection overlap over the edge normals of both, i.e. over the edges
// of A (-) B. Long double; a magnitude for reports and rounding triage, never a
// decision on whether two particles overlap (the exact predicates make that).
#pragma once
#include "afpack/core/vec2.h"

namespace afpack {

double penetration_depth(Poly_view a, Poly_view b);
/// penetration_depth(a, b) >= t (t > 0), the same answer (up to rounding) sooner: a
/// deep overlap is seen from one interior point, a shallow one stops the SAT at its
/// first small axis, and polygons of many vertices take an O(n + m) walk.
bool penetrates_at_least(Poly_view a, Poly_view b, double t);

}  // namespace afpack
