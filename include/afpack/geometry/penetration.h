// Penetration depth of two overlapping convex polygons (minimum translation distance):
// the smallest projection overlap over the edge normals of both, i.e. over the edges
// of A (-) B. Long double; a magnitude for reports and rounding triage, never a
// decision on whether two particles overlap (the exact predicates make that).
#pragma once
#include "afpack/core/vec2.h"

namespace afpack {

double penetration_depth(Poly_view a, Poly_view b);

}  // namespace afpack
