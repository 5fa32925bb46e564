// Overlap and containment decisions for a candidate particle, shared by all forms.
// A decision that changes the packing is made either by a filter with a proven error
// bound (double arithmetic, Higham's gamma_n) or by the kernel's predicate; in the
// filtered and exact modes the latter is exact. Hand-offs to the exact predicate are
// counted.
#pragma once
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "afpack/core/vec2.h"

namespace afpack::detail {

constexpr double gamma2 = 2 * DBL_EPSILON / (1 - 2 * DBL_EPSILON);

/// Proven separation along the axis u: true only if every point of a projects on u
/// strictly below every point of b, accounting for the rounding of each dot product
/// (|fl(v.u) - v.u| <= gamma2 (|v.x u.x| + |v.y u.y|)).
inline bool separated_along(Poly_view a, Poly_view b, Vec2 u) {
  double amax = -HUGE_VAL, bmin = HUGE_VAL, m = 0;
  for (int i = 0; i < a.n; ++i) {
    amax = std::max(amax, dot(a[i], u));
    m = std::max(m, std::fabs(a[i].x * u.x) + std::fabs(a[i].y * u.y));
  }
  for (int i = 0; i < b.n; ++i) {
    bmin = std::min(bmin, dot(b[i], u));
    m = std::max(m, std::fabs(b[i].x * u.x) + std::fabs(b[i].y * u.y));
  }
  // Each side's extreme carries at most gamma2*m error, and the subtraction one ulp more.
  return bmin - amax > 2.0 * gamma2 * m * (1 + 2 * DBL_EPSILON) + DBL_MIN;
}

/// The bounding box [lo, hi] of polygon a.
inline void bounding_box(Poly_view a, Vec2& lo, Vec2& hi) {
  lo = hi = a[0];
  for (int i = 1; i < a.n; ++i) {
    lo = {std::min(lo.x, a[i].x), std::min(lo.y, a[i].y)};
    hi = {std::max(hi.x, a[i].x), std::max(hi.y, a[i].y)};
  }
}

/// The box [lo, hi] and segment pq's bounding box are more than `margin` apart (margin 0:
/// they meet at most on their boundaries, so a polygon in the box and the segment cannot
/// have interiors that meet). Comparisons of the input doubles only: exact for margin 0.
inline bool box_apart(Vec2 lo, Vec2 hi, Vec2 p, Vec2 q, double margin = 0) {
  return std::max(p.x, q.x) <= lo.x - margin || std::min(p.x, q.x) >= hi.x + margin ||
         std::max(p.y, q.y) <= lo.y - margin || std::min(p.y, q.y) >= hi.y + margin;
}

/// The orientation of p relative to the line s -> s + d, proven in double with the
/// static error bound of Shewchuk's orient2d (3 eps + 16 eps^2; DBL_MIN for underflow):
/// +1 strictly left, -1 strictly right, 0 not proven either way.
inline int proven_orientation(Vec2 s, Vec2 d, Vec2 p) {
  constexpr double k = 3 * DBL_EPSILON + 16 * DBL_EPSILON * DBL_EPSILON;
  const Vec2 w = p - s;
  const double l = d.x * w.y, r = d.y * w.x, det = l - r;
  const double bound = k * (std::fabs(l) + std::fabs(r)) + DBL_MIN;
  return det > bound ? 1 : (det < -bound ? -1 : 0);
}

/// Proven: all vertices of a strictly left of the line s -> e.
inline bool strictly_left_of_line(Poly_view a, Vec2 s, Vec2 e) {
  const Vec2 d = e - s;
  for (int i = 0; i < a.n; ++i)
    if (proven_orientation(s, d, a[i]) <= 0) return false;
  return true;
}

/// The contact state of two convex CCW polygons where double arithmetic proves it, with
/// proven_orientation on every edge-vertex orientation:
/// 0 (separation) if an edge of one has every vertex of the other strictly on its right;
/// 2 (overlap) if a vertex of one is strictly left of every edge of the other (strictly
/// inside it); -1 when neither is proven (touching or nearly: the exact SAT decides).
/// Both are exactly what polygon_contact's SAT finds, so decisions do not change; it
/// only spares the hand-off (bench_box_1e5, filtered: 54 % of hand-offs were separated
/// pairs, 46 % overlapping, none touching).
inline int proven_contact(Poly_view a, Poly_view b) {
  auto orient = [](Poly_view e, int i, Vec2 v) { return proven_orientation(e[i], e[i + 1 == e.n ? 0 : i + 1] - e[i], v); };
  // Each scan stops at the first vertex (edge) that spoils it: most cost O(n + m).
  auto separating_edge = [&](Poly_view e, Poly_view v) {
    for (int i = 0; i < e.n; ++i) {
      int j = 0;
      while (j < v.n && orient(e, i, v[j]) < 0) ++j;
      if (j == v.n) return true;
    }
    return false;
  };
  auto vertex_inside = [&](Poly_view e, Poly_view v) {
    for (int j = 0; j < v.n; ++j) {
      int i = 0;
      while (i < e.n && orient(e, i, v[j]) > 0) ++i;
      if (i == e.n && e.n > 2) return true;
    }
    return false;
  };
  if (separating_edge(a, b) || separating_edge(b, a)) return 0;
  if (vertex_inside(a, b) || vertex_inside(b, a)) return 2;
  return -1;
}

}  // namespace afpack::detail
