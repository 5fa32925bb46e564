// Exact convex hull of double points (CGAL Epick predicates): extreme points only,
// so duplicates and collinear points are dropped. CCW, from the smallest point in x,
// then y (CGAL::convex_hull_2's order).
#pragma once
#include <vector>

#include "afpack/core/vec2.h"

namespace afpack {

std::vector<Vec2> convex_hull_exact(const std::vector<Vec2>& pts);
/// True if p is strictly convex and CCW, decided with exact orientation predicates.
bool is_strictly_convex_ccw(Poly_view p);

}  // namespace afpack
