// Definitions of the kernel-templated locus; included only by instantiate_*.cpp.
#pragma once
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/enum.h>

#include "afpack/geometry/locus.h"

namespace afpack::detail {

// Epeck's own approximation kernel (Issue 12: exact mode's interval-first placement).
// Its arithmetic needs the rounding mode set upwards, which Rounding_for<K> does for the
// span of a kernel call; double code between calls keeps rounding to nearest, as it does
// under Epeck (whose lazy constructions protect each call the same way).
using Interval_kernel = CGAL::Simple_cartesian<CGAL::Interval_nt<false>>;
template <class K>
struct Rounding_for {
  Rounding_for() {}  // other kernels: nothing to set (user-provided: no unused-variable warning)
};
template <>
struct Rounding_for<Interval_kernel> : CGAL::Protect_FPU_rounding<true> {};

// Half-plane index of a direction: 0 for angles in [0, pi), 1 for [pi, 2 pi).
template <class K>
int half_turn(const typename K::Vector_2& v) {
  // Each sign is taken only where Epeck takes it, and converted to a certain value there
  // (the interval kernel of exact mode's first attempt throws if it cannot decide).
  const CGAL::Sign sy = CGAL::sign(v.y());
  if (sy != CGAL::ZERO) return sy == CGAL::POSITIVE ? 0 : 1;
  return CGAL::Sign(CGAL::sign(v.x())) == CGAL::POSITIVE ? 0 : 1;
}

// -1 if u's angle in [0, 2 pi) is smaller than v's, +1 if larger, 0 if equal.
template <class K>
int compare_angle(const typename K::Vector_2& u, const typename K::Vector_2& v) {
  const int hu = half_turn<K>(u), hv = half_turn<K>(v);
  if (hu != hv) return hu < hv ? -1 : 1;
  // As points (the origin, u, v): the same determinant, exactly, but Epick filters the
  // three-point form statically and the two-vector form with a rounding-mode switch.
  const typename K::Point_2 o = CGAL::ORIGIN;
  const CGAL::Orientation r = K().orientation_2_object()(o, o + u, o + v);
  return r == CGAL::LEFT_TURN ? -1 : (r == CGAL::RIGHT_TURN ? 1 : 0);
}

// Index of the lowest vertex, leftmost among equals, of the polygon s * p (s = +1 or
// -1, exact in double): the merge starts there, so both edge sequences run through
// angles [0, 2 pi) in order. The vertices are doubles in every kernel, so comparing the
// doubles is exact (Epick's compare_yx_2 has no static filter: a rounding-mode switch
// per call, 4 % of a filtered run).
inline int lowest_vertex(Poly_view p, double s) {
  int best = 0;
  for (int i = 1; i < p.n; ++i) {
    const double y = s * p[i].y, yb = s * p[best].y;
    if (y < yb || (y == yb && s * p[i].x < s * p[best].x)) best = i;
  }
  return best;
}

}  // namespace afpack::detail

namespace afpack::detail {

// -B as kernel points with its lowest vertex: prepared once per particle shape and
// shared by the two loci of a placement.
template <class K>
struct Negated_shape {
  std::vector<typename K::Point_2> p;
  int lowest = 0;
  void prepare(Poly_view b) {
    p.clear();
    for (int j = 0; j < b.n; ++j) p.emplace_back(-b[j].x, -b[j].y);  // -B: still CCW (rotation by pi)
    lowest = lowest_vertex(b, -1);
  }
};

// The edge merge of Alg. 1 (A a polygon) and Alg. 2 (A a segment, a 2-gon).
template <class K>
void merge_locus(Poly_view a, const Negated_shape<K>& nb, std::vector<typename K::Point_2>& out) {
  using P = typename K::Point_2;
  using V = typename K::Vector_2;
  const Rounding_for<K> rounding;  // no double arithmetic below: one scope for the merge
  // A's vertices as kernel points: made on the fly where a point is two doubles (a hole
  // piece's locus is built per candidate: 64 copies each), copied once where making one
  // costs (Epeck's lazy points, the interval kernel).
  constexpr bool plain = std::is_same<typename K::FT, double>::value;
  thread_local std::vector<P> pa;  // reused capacity: no allocation in the hot path
  if (!plain) {
    pa.clear();
    for (int i = 0; i < a.n; ++i) pa.emplace_back(a[i].x, a[i].y);
  }
  auto vertex_a = [&](int k) -> P {
    if constexpr (plain) return P(a[k].x, a[k].y);
    else return pa[k];
  };
  const std::vector<P>& pb = nb.p;
  const int n = a.n, m = static_cast<int>(pb.size());
  const int ia = lowest_vertex(a, 1), ib = nb.lowest;
  auto vec = K().construct_vector_2_object();
  auto add = K().construct_translated_point_2_object();
  const P origin = CGAL::ORIGIN;
  // At most n + m vertices, written in place: push_back's capacity test per vertex was
  // not inlined (300 fine curved holes, loci of 70 vertices: the merges' instructions
  // 150 M -> 105 M).
  out.resize(static_cast<std::size_t>(n + m));
  std::size_t k = 0;
  int i = 0, j = 0;
  P pi = vertex_a(ia % n);
  while (i < n || j < m) {
    const P& pj = pb[wrap_index(ib + j, m)];
    out[k++] = add(pi, vec(origin, pj));
    int take;  // -1: edge of A, +1: edge of B, 0: both (parallel, same direction)
    P next = pi;
    if (i == n) take = 1;
    else {
      next = vertex_a(wrap_index(ia + i + 1, n));
      if (j == m) take = -1;
      else {
        const V ea = vec(pi, next);
        const V eb = vec(pj, pb[wrap_index(ib + j + 1, m)]);
        take = compare_angle<K>(ea, eb);
      }
    }
    if (take <= 0) ++i, pi = next;
    if (take >= 0) ++j;
  }
  out.resize(k);
}

}  // namespace afpack::detail

namespace afpack {

template <class K>
void minkowski_locus(Poly_view a, Poly_view b, std::vector<typename K::Point_2>& out) {
  thread_local detail::Negated_shape<K> nb;
  nb.prepare(b);
  detail::merge_locus<K>(a, nb, out);
}

}  // namespace afpack
