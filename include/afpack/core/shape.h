// Reference particle shapes (Xia §3.1, Fig. 5; Torres §3.1). A Shape holds the vertices
// of a strictly convex polygon, counter-clockwise, relative to its area centroid and
// scaled to circumscribed radius 1, so that "size" is the circumscribed radius.
#pragma once
#include <string>
#include <vector>

#include "afpack/core/rng.h"
#include "afpack/core/vec2.h"

namespace afpack {

struct Shape {
  std::vector<Vec2> v;  ///< CCW, no duplicate or collinear vertices, centroid at origin
  Poly_view view() const { return {v.data(), static_cast<int>(v.size())}; }
};

/// Regular n-gon, n >= 3, with a horizontal bottom edge (so unrotated squares and
/// hexagons tile a box).
Shape make_regular(int n);
/// Axis-aligned rectangle, width / height = aspect > 0.
Shape make_rectangle(double aspect);
/// Convex hull of user points; duplicate and collinear points are dropped. Throws
/// Input_error (naming `field`) if fewer than 3 non-collinear points remain.
Shape make_from_points(const std::vector<Vec2>& pts, const std::string& field);
/// Torres §3.1: k points at random angles on a circle, joined in CCW order. Draws are
/// repeated until the polygon holds at least 5% of the circle's area (no slivers).
Shape make_random_convex(int k, Rng& rng);
/// Torres's regular mode: theta0 uniform, vertex i at theta0 + 2 pi i / n plus a uniform
/// jitter in [-v, v] degrees, on the unit circle; v < 180 / n keeps the vertex order.
/// Recentred and scaled like every Shape (area centroid at the origin, circumradius 1).
Shape make_jittered_regular(int n, double jitter_deg, Rng& rng);
/// Superellipse |x/a|^m + |y/b|^m = 1 (Xia Eq. 14), m >= 1, sampled adaptively until
/// every chord's height is <= tol (relative to the circumscribed radius); or, with
/// vertices > 0, with that many points uniform in the parameter.
Shape make_superellipse(double a, double b, double m, double tol, int vertices);

/// Eq. 11-12: rotate by alpha (radians) and scale by (l1, l2) about the centroid:
/// v' = R(alpha) U(l1, l2) v. The result is stored in `out` (reused, no reallocation
/// when capacity suffices).
void transform_shape(const Shape& ref, double alpha, double l1, double l2, std::vector<Vec2>& out);
/// The same with the rotation given by its sine and cosine (callers that keep them).
void scale_rotate(const Shape& ref, double sin_alpha, double cos_alpha, double l1, double l2, std::vector<Vec2>& out);
/// Circumscribed radius about the origin (Fig. 5, Fig. 13).
double circumradius(Poly_view offsets);
/// Signed area (positive for CCW).
double polygon_area(Poly_view p);
/// Signed distance from c to the nearest edge line of a convex CCW polygon: its inradius
/// about c when c is inside (shapes and offsets are about their reference point, the
/// origin). Two polygons whose discs of these radii overlap by d penetrate by at least d
/// (the depth of convex sets is at least that of sets they contain): the packers'
/// cheapest sufficient overlap test.
double inradius_about(Poly_view p, Vec2 c = {0, 0});
/// Area centroid.
Vec2 polygon_centroid(Poly_view p);
/// Direction of the major principal axis of the second moment of area, degrees in
/// [0, 180); -1 for an isotropic polygon (a regular one: its moments have no axis).
double principal_angle_deg(Poly_view p);

}  // namespace afpack
