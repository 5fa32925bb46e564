// Definitions of the kernel-templated contact states; included only by instantiate_*.cpp.
#pragma once
#include <CGAL/enum.h>

#include <type_traits>
#include <vector>

#include "afpack/geometry/contact.h"

namespace afpack::detail {

// Classifies B against the edge lines of A (CCW, outer side = right):
// 2 = some edge has all of B strictly outside (strict separating axis),
// 1 = some edge has all of B on the closed outer side (weak axis), 0 = neither.
// For a 2-gon both directions p->q and q->p are its edges, so its normal is tested
// both ways, as a segment requires. a(i), b(j): the vertices as kernel points.
template <class K, class A, class B>
int separating_axis(const A& a, int na, const B& b, int nb) {
  auto orient = K().orientation_2_object();
  int best = 0;
  for (int i = 0; i < na; ++i) {
    const auto& p = a(i);
    const auto& q = a(next_index(i, na));
    bool all_strict = true, all_closed = true;
    for (int j = 0; j < nb && all_closed; ++j) {
      const CGAL::Orientation o = orient(p, q, b(j));
      if (o == CGAL::LEFT_TURN) all_closed = all_strict = false;
      else if (o == CGAL::COLLINEAR) all_strict = false;
    }
    if (all_strict) return 2;
    if (all_closed) best = 1;
  }
  return best;
}

// Both SAT passes of polygon_contact (below) over vertex accessors.
template <class K, class A, class B>
Contact_state contact_of(const A& a, int na, const B& b, int nb) {
  const int ab = separating_axis<K>(a, na, b, nb);
  if (ab == 2) return Contact_state::separation;
  const int ba = separating_axis<K>(b, nb, a, na);
  if (ba == 2) return Contact_state::separation;
  if (ab == 1 || ba == 1) {
    // No strict axis: the closed sets meet (A (-) B is a polygon whose edges are the
    // edges of A and -B, so an edge normal separates whenever anything does). A weak
    // axis: the origin is on the boundary of A (-) B, interiors are disjoint.
    return Contact_state::touch;
  }
  return Contact_state::overlap;
}

}  // namespace afpack::detail

namespace afpack {

template <class K>
Contact_state polygon_contact(const typename K::Point_2* a, int na, const typename K::Point_2* b, int nb) {
  auto pa = [a](int i) -> const typename K::Point_2& { return a[i]; };
  auto pb = [b](int j) -> const typename K::Point_2& { return b[j]; };
  return detail::contact_of<K>(pa, na, pb, nb);
}

template <class K>
Contact_state polygon_contact(Poly_view a, Poly_view b) {
  using P = typename K::Point_2;
  // Where a point is two doubles (fast, filtered) it is made on the fly, the same point
  // as a copy; Epeck's lazy points cost to make and are copied once.
  if constexpr (std::is_same<typename K::FT, double>::value) {
    auto pa = [a](int i) { return P(a[i].x, a[i].y); };
    auto pb = [b](int j) { return P(b[j].x, b[j].y); };
    return detail::contact_of<K>(pa, a.n, pb, b.n);
  } else {
    thread_local std::vector<P> pa, pb;
    pa.clear();
    pb.clear();
    for (int i = 0; i < a.n; ++i) pa.emplace_back(a[i].x, a[i].y);
    for (int i = 0; i < b.n; ++i) pb.emplace_back(b[i].x, b[i].y);
    return polygon_contact<K>(pa.data(), a.n, pb.data(), b.n);
  }
}

template <class K>
Wall_state wall_contact(const typename K::Point_2* a, int na, Vec2 ws, Vec2 we) {
  using P = typename K::Point_2;
  const P s(ws.x, ws.y), e(we.x, we.y);
  auto angle = K().angle_2_object();
  auto orient = K().orientation_2_object();
  // Eq. 8-10: A is in the active area iff its projection on W's direction meets [s, e]:
  // some vertex is not behind s (angle(e, s, v) not obtuse) and some not beyond e.
  bool past_start = false, before_end = false;
  for (int i = 0; i < na; ++i) {
    if (angle(e, s, a[i]) != CGAL::OBTUSE) past_start = true;
    if (angle(s, e, a[i]) != CGAL::OBTUSE) before_end = true;
  }
  if (!past_start || !before_end) return Wall_state::inactive;
  // Eq. 6-7: the sign of min_i (v_i - s) . n_W is the worst orientation of the vertices.
  Wall_state st = Wall_state::separation;
  for (int i = 0; i < na; ++i) {
    const CGAL::Orientation o = orient(s, e, a[i]);
    if (o == CGAL::RIGHT_TURN) return Wall_state::overlap;
    if (o == CGAL::COLLINEAR) st = Wall_state::touch;
  }
  return st;
}

template <class K>
Wall_state wall_contact(Poly_view a, Vec2 ws, Vec2 we) {
  using P = typename K::Point_2;
  thread_local std::vector<P> pa;
  pa.clear();
  for (int i = 0; i < a.n; ++i) pa.emplace_back(a[i].x, a[i].y);
  return wall_contact<K>(pa.data(), a.n, ws, we);
}

}  // namespace afpack
