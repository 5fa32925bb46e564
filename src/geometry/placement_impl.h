// Definitions of the kernel-templated placement (Alg. 3); included only by instantiate_*.cpp.
#pragma once
#include <CGAL/enum.h>
#include <CGAL/intersections.h>

#include <algorithm>

#include "afpack/geometry/placement.h"
#include "locus_impl.h"

namespace afpack::detail {

inline Vec2 nearest_on_segment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double l2 = norm2(d);
  double t = l2 > 0 ? dot(p - a, d) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return a + t * d;
}

// All points of the intersection of two closed convex polygon boundaries; a shared
// collinear piece contributes its two endpoints. Bounding boxes prune edge pairs in
// double; the intersection test itself is the kernel's (exact under Epick/Epeck).
// With a side line (a -> b), only edges reaching its closed right side are tested:
// candidates strictly left of it are discarded anyway (Alg. 3, step 3).
template <class K>
void boundary_intersections(const std::vector<typename K::Point_2>& l1, const std::vector<typename K::Point_2>& l2,
                            std::vector<typename K::Point_2>& out, const typename K::Point_2* side_a = nullptr,
                            const typename K::Point_2* side_b = nullptr) {
  using P = typename K::Point_2;
  using S = typename K::Segment_2;
  out.clear();
  const int n = static_cast<int>(l1.size()), m = static_cast<int>(l2.size());
  auto orient = K().orientation_2_object();
  // keep[i]: edge i (from vertex i to i+1) has an endpoint on the closed right side.
  thread_local std::vector<char> left1, left2;
  auto mark = [&](const std::vector<P>& l, std::vector<char>& left) {
    left.assign(l.size(), 0);
    if (side_a)
      for (std::size_t i = 0; i < l.size(); ++i) left[i] = orient(*side_a, *side_b, l[i]) == CGAL::LEFT_TURN;
  };
  mark(l1, left1);
  mark(l2, left2);
  thread_local std::vector<CGAL::Bbox_2> box2;
  box2.clear();
  for (int j = 0; j < m; ++j) box2.push_back(l2[j].bbox() + l2[(j + 1) % m].bbox());
  auto do_int = K().do_intersect_2_object();
  auto inter = K().intersect_2_object();
  for (int i = 0; i < n; ++i) {
    const int i1 = (i + 1) % n;
    if (left1[i] && left1[i1]) continue;
    const P& p0 = l1[i];
    const P& p1 = l1[i1];
    const CGAL::Bbox_2 b1 = p0.bbox() + p1.bbox();
    const S s1(p0, p1);
    for (int j = 0; j < m; ++j) {
      const int j1 = (j + 1) % m;
      if ((left2[j] && left2[j1]) || !CGAL::do_overlap(b1, box2[j])) continue;
      const S s2(l2[j], l2[j1]);
      if (!do_int(s1, s2)) continue;
      const auto r = inter(s1, s2);
      if (!r) continue;
      if (const P* pt = boost::get<P>(&*r)) out.push_back(*pt);
      else if (const S* sg = boost::get<S>(&*r)) {
        out.push_back(sg->source());
        out.push_back(sg->target());
      }
    }
  }
}

}  // namespace afpack::detail

namespace afpack {

template <class K>
std::optional<typename K::Point_2> place(const Element& d, const Element& e, Poly_view shape,
                                         Placement_scratch<K>& scratch) {
  using P = typename K::Point_2;
  const bool dseg = d.kind == Element::Kind::segment, eseg = e.kind == Element::Kind::segment;
  Vec2 rd = d.ref, re = e.ref;
  if (dseg && !eseg) rd = detail::nearest_on_segment(d.poly[0], d.poly[1], re);
  if (eseg && !dseg) re = detail::nearest_on_segment(e.poly[0], e.poly[1], rd);
  const bool side_rule = !(dseg && eseg) && !(rd == re);
  const P prd(rd.x, rd.y), pre(re.x, re.y);
  minkowski_locus<K>(d.poly, shape, scratch.locus_d);
  minkowski_locus<K>(e.poly, shape, scratch.locus_e);
  detail::boundary_intersections<K>(scratch.locus_d, scratch.locus_e, scratch.candidates, side_rule ? &prd : nullptr,
                                    side_rule ? &pre : nullptr);
  auto orient = K().orientation_2_object();
  auto inner = [&](const Element& el, const P& c) {
    if (el.kind != Element::Kind::segment) return true;
    return orient(P(el.poly[0].x, el.poly[0].y), P(el.poly[1].x, el.poly[1].y), c) == CGAL::LEFT_TURN;
  };

  std::optional<P> best;
  double best_score = 0;
  const Vec2 dir = re - rd;
  for (const P& c : scratch.candidates) {
    if (!inner(d, c) || !inner(e, c)) continue;
    if (side_rule && orient(prd, pre, c) != CGAL::RIGHT_TURN) continue;
    // Ranking only (every admissible point is a valid placement): distance to the
    // right of the front line, in double.
    const Vec2 cd{CGAL::to_double(c.x()), CGAL::to_double(c.y())};
    const double score = side_rule ? cross(cd - rd, dir) : 0.0;
    if (!best || score > best_score ||
        (score == best_score && K().compare_xy_2_object()(c, *best) == CGAL::SMALLER)) {
      best = c;
      best_score = score;
    }
  }
  return best;
}

template <class K>
std::optional<typename K::Point_2> place_along_ray(const Element& d, Poly_view shape, Vec2 origin, Vec2 dir,
                                                   Placement_scratch<K>& scratch) {
  using P = typename K::Point_2;
  minkowski_locus<K>(d.poly, shape, scratch.locus_d);
  scratch.locus_e.clear();
  scratch.locus_e.push_back(P(origin.x, origin.y));
  scratch.locus_e.push_back(P(origin.x + dir.x, origin.y + dir.y));
  detail::boundary_intersections<K>(scratch.locus_d, scratch.locus_e, scratch.candidates);
  std::optional<P> best;
  double best_t = 0;
  for (const P& c : scratch.candidates) {
    const double t = (CGAL::to_double(c.x()) - origin.x) * dir.x + (CGAL::to_double(c.y()) - origin.y) * dir.y;
    if (!best || t > best_t) {
      best = c;
      best_t = t;
    }
  }
  return best;
}

}  // namespace afpack
