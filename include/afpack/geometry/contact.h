// Contact states (Xia Eq. 5-10). Decided with the kernel's orientation and angle
// predicates only, so they are exact under Epick and Epeck and plain double under
// Simple_cartesian. Polygon/polygon uses the separating-axis theorem over edge normals,
// which for convex polygons is equivalent to the origin test of Eq. 5 on A (-) B
// (its edges are the edges of A and -B).
#pragma once
#include "afpack/core/vec2.h"

namespace afpack {

enum class Contact_state {
  separation,  ///< closed sets disjoint
  touch,       ///< boundaries meet, interiors disjoint
  overlap      ///< interiors intersect
};

/// Eq. 5 for two convex polygons given as kernel points (CCW; n == 2 is a segment,
/// whose "interior" is its relative interior).
template <class K>
Contact_state polygon_contact(const typename K::Point_2* a, int na, const typename K::Point_2* b, int nb);

/// Same, on stored double coordinates.
template <class K>
Contact_state polygon_contact(Poly_view a, Poly_view b);

/// Eq. 6-10: polygon A against boundary line W = (ws -> we), domain on W's left.
enum class Wall_state {
  inactive,    ///< A is outside W's active area (Eq. 10 fails): W does not decide
  separation,  ///< d(A, W) > 0 (Eq. 7)
  touch,       ///< d(A, W) = 0
  overlap      ///< d(A, W) < 0
};
template <class K>
Wall_state wall_contact(const typename K::Point_2* a, int na, Vec2 ws, Vec2 we);
template <class K>
Wall_state wall_contact(Poly_view a, Vec2 ws, Vec2 we);

}  // namespace afpack
