// The packing domain: one or more polygons with holes (a CGAL Polygon_with_holes_2
// list, stored as plain double rings). Validated where it enters; afterwards every
// ring is simple, outer rings are CCW, holes CW, and no ring crosses another.
#pragma once
#include <string>
#include <vector>

#include "afpack/core/vec2.h"

namespace afpack {

using Ring = std::vector<Vec2>;  ///< open ring (first vertex not repeated)

struct Region {
  Ring outer;               ///< CCW
  std::vector<Ring> holes;  ///< CW
};

/// A boundary segment with the domain on its left (outer rings CCW, holes CW).
struct Boundary_segment {
  Vec2 a, b;
  int region = 0;  ///< index into Domain::regions
  int ring = 0;    ///< 0 = outer, k >= 1 = hole k-1
};

struct Domain {
  std::vector<Region> regions;

  /// Normalises orientation, removes duplicate and collinear vertices (exact
  /// predicates), and checks: finite coordinates, >= 3 vertices, simple rings, holes
  /// inside their outer ring, no two rings crossing (touching at vertices is allowed),
  /// non-zero area. Throws Input_error naming `source`, the ring and the vertex.
  void validate(const std::string& source);

  std::vector<Boundary_segment> segments() const;
  double area() const;
  void bbox(Vec2& lo, Vec2& hi) const;
};

/// Exact point-in-closed-domain test (boundary counts as inside).
/// Returns +1 strictly inside, 0 on the boundary, -1 outside.
int domain_side(const Domain& d, Vec2 p);

/// The area of the domain between heights lo and hi along -gravity (the band of a
/// layer): each ring clipped by the two half-planes (Sutherland-Hodgman; a convex clip
/// region gives the exact signed area of ring and band), holes subtracting.
double band_area(const Domain& d, Vec2 gravity, double lo, double hi);

}  // namespace afpack
