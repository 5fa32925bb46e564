// Exact (Epeck) constructions and predicates on convex polygons for the test oracles,
// written from their textbook definitions and independent of afpack's geometry: the
// Minkowski difference as a hull, and interior overlap and containment by the separating
// axis theorem. They replaced CGAL's Minkowski sums and regularized Boolean operations,
// which gave the same answers but were the slowest units of the build (test_locus 103 s
// of GCC and 273 s under the sanitizers, the GJK oracle 76 s there).
#pragma once
#include <CGAL/Polygon_2.h>

#include <vector>

#include "afpack/core/vec2.h"
#include "afpack/geometry/kernels.h"

namespace afpack::oracle {

using EPoint = Exact_kernel::Point_2;
using EPoly = CGAL::Polygon_2<Exact_kernel>;

/// The polygon of these doubles, exactly.
EPoly exact_polygon(const std::vector<Vec2>& v);

/// A (+) (-B) for a convex polygon A (or a segment, its two end points) and a convex B:
/// the convex hull of every a_i - b_j, counter-clockwise, extreme points only.
std::vector<EPoint> minkowski_difference_hull(const std::vector<EPoint>& a, const std::vector<Vec2>& b);

/// The interiors of two convex polygons (either orientation) meet; touching is not
/// overlapping.
bool interiors_overlap(const EPoly& a, const EPoly& b);

/// The closed convex polygon q lies in the closed region bounded by `outer` with `holes`
/// (simple rings, holes disjoint and inside outer).
bool inside_closed_region(const EPoly& q, const EPoly& outer, const std::vector<EPoly>& holes);

}  // namespace afpack::oracle
