// Definitions of the kernel-templated placement (Alg. 3); included only by instantiate_*.cpp.
#pragma once
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/enum.h>
#include <CGAL/intersections.h>

#include <algorithm>

#include "afpack/core/tolerances.h"
#include "afpack/geometry/placement.h"
#include "locus_impl.h"

namespace afpack::detail {

// CGAL::to_double as Epeck's Lazy_exact_nt does it: a point interval, or one within
// Lazy's relative precision, gives to_double of the interval. Beyond that Epeck would
// compute the exact value first; the interval attempt gives up instead (the caller
// then repeats the whole computation with Epeck).
inline double approx_double(const CGAL::Interval_nt<false>& x) {
  double r;
  if (CGAL::fit_in_double(x, r)) return r;
  if (CGAL::has_smaller_relative_precision(x, CGAL::Lazy_exact_nt<CGAL::Epeck_ft>::get_relative_precision_of_to_double()))
    return CGAL::to_double(x);
  throw CGAL::Uncertain_conversion_exception("afpack: interval placement needs the exact value");
}
template <class FT>
double approx_double(const FT& x) {
  return CGAL::to_double(x);
}
template <class P>
Vec2 approx_vec(const P& p) {
  return {approx_double(p.x()), approx_double(p.y())};
}

template <class K>
bool compare_xy_smaller(const typename K::Point_2& a, const typename K::Point_2& b) {
  const Rounding_for<K> rounding;
  return bool(K().compare_xy_2_object()(a, b) == CGAL::SMALLER);
}


// Edges a0a1 and b0b1 that are parallel and collinear to within 1e-12 of their length
// (in double) and overlap: appends the overlap's end points, projected on a0a1. Exactly
// collinear pieces are reported by the kernel's intersection as well; duplicates are
// harmless (the selection rule is the same for equal points).
// A shared piece [p, q] of the two loci: every point of it touches both elements. Its
// end points are candidates, and so are its points nearest to the two front references
// (side_a, side_b): beside a particle on a lattice, the solution is inside the piece.
template <class K>
void add_piece(const typename K::Point_2& p, const typename K::Point_2& q, const typename K::Point_2* side_a,
               const typename K::Point_2* side_b, std::vector<typename K::Point_2>& out) {
  out.push_back(p);
  out.push_back(q);
  if (!side_a) return;
  const Vec2 a = approx_vec(p), b = approx_vec(q);
  for (const auto* r : {side_a, side_b}) {
    const Vec2 x = approx_vec(*r);
    const double l2 = norm2(b - a);
    if (!(l2 > 0)) continue;
    const double u = dot(x - a, b - a) / l2;
    if (u > 0 && u < 1) out.push_back(typename K::Point_2(a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)));
  }
}

template <class K>
void near_collinear_overlap(const typename K::Point_2& a0, const typename K::Point_2& a1, const typename K::Point_2& b0,
                            const typename K::Point_2& b1, const typename K::Point_2* side_a,
                            const typename K::Point_2* side_b, std::vector<typename K::Point_2>& out) {
  const Vec2 p = approx_vec(a0), q = approx_vec(a1), u = approx_vec(b0), v = approx_vec(b1);
  const Vec2 t = q - p, w = v - u;
  constexpr double rel2 = tol::collinear_rel * tol::collinear_rel;  // squared tests, no roots
  const double lt2 = norm2(t), lw2 = norm2(w), cw = cross(t, w);
  if (!(lt2 > 0) || !(lw2 > 0) || cw * cw > rel2 * lt2 * lw2) return;  // not parallel
  const double m2 = std::max(lt2, lw2), c0 = cross(t, u - p), c1 = cross(t, v - p);
  if (c0 * c0 > rel2 * lt2 * m2 || c1 * c1 > rel2 * lt2 * m2) return;  // not on one line
  const double s0 = dot(u - p, t) / lt2, s1 = dot(v - p, t) / lt2;
  constexpr double rel = tol::collinear_rel;
  const double lo = std::max(0.0, std::min(s0, s1)), hi = std::min(1.0, std::max(s0, s1));
  if (!(hi - lo > rel)) return;  // no overlap of positive length
  const typename K::Point_2 e0(p.x + lo * t.x, p.y + lo * t.y), e1(p.x + hi * t.x, p.y + hi * t.y);
  add_piece<K>(e0, e1, side_a, side_b, out);
}

// All points of the intersection of two closed convex polygon boundaries; a shared
// collinear piece contributes its two endpoints. Bounding boxes prune edge pairs in
// double; the intersection test itself is the kernel's (exact under Epick/Epeck).
// With a side line (a -> b), only edges reaching its closed right side are tested:
// candidates strictly left of it are discarded anyway (Alg. 3, step 3). With a height
// band, only edges reaching it (see locus_intersections).
template <class K>
void boundary_intersections(const std::vector<typename K::Point_2>& l1, const std::vector<typename K::Point_2>& l2,
                            std::vector<typename K::Point_2>& out, const typename K::Point_2* side_a = nullptr,
                            const typename K::Point_2* side_b = nullptr, const Height_band* band = nullptr) {
  using P = typename K::Point_2;
  using S = typename K::Segment_2;
  out.clear();
  const int n = static_cast<int>(l1.size()), m = static_cast<int>(l2.size());
  auto orient = K().orientation_2_object();
  // Out-codes per vertex (bit 0: strictly left of the side line; 1: below the band;
  // 2: above it): an edge whose two ends share a bit cannot reach what is kept. Computed
  // on first use: most edges of a long locus (a hole's piece) fail the box test first.
  thread_local std::vector<signed char> left1, left2;
  left1.assign(l1.size(), -1);
  left2.assign(l2.size(), -1);
  auto code = [&](const std::vector<P>& l, std::vector<signed char>& left, int i) {
    if (left[i] < 0) {
      signed char c = 0;
      if (side_a) {
        const Rounding_for<K> rounding;
        c = bool(orient(*side_a, *side_b, l[i]) == CGAL::LEFT_TURN);
      }
      if (band) {
        const double h = dot(approx_vec(l[i]), band->up);
        c |= h < band->lo ? 2 : h > band->hi ? 4 : 0;
      }
      left[i] = c;
    }
    return left[i];
  };
  // The edges of l2 that can meet anything, with their boxes, in index order: against a
  // hole piece's long locus most edges lie outside the particle locus's box, and the
  // inner loop then runs over the few left (the pairs tested, and their order, are those
  // of the full scan).
  thread_local std::vector<std::pair<int, CGAL::Bbox_2>> box2;
  box2.clear();
  // Whole-locus boxes: an edge of one locus outside the other's box meets nothing.
  CGAL::Bbox_2 all1 = l1[0].bbox(), all2 = l2[0].bbox();
  for (const P& q : l1) all1 += q.bbox();
  for (const P& q : l2) all2 += q.bbox();
  auto grow = [](const CGAL::Bbox_2& b) {
    const double g =
        tol::collinear_rel * (b.xmax() - b.xmin() + b.ymax() - b.ymin() + std::fabs(b.xmin()) + std::fabs(b.ymin()));
    return CGAL::Bbox_2(b.xmin() - g, b.ymin() - g, b.xmax() + g, b.ymax() + g);
  };
  // No l2 edge's grow exceeds gmax (each term of grow's sum is at most the whole
  // locus's; rounding is monotone): an edge whose box grown by gmax misses all1 misses it
  // grown by its own, which is then not computed (most of a hole piece's 70 edges).
  const double gmax = 2 * tol::collinear_rel *
                      (all2.xmax() - all2.xmin() + all2.ymax() - all2.ymin() +
                       std::max(std::fabs(all2.xmin()), std::fabs(all2.xmax())) +
                       std::max(std::fabs(all2.ymin()), std::fabs(all2.ymax())));
  all1 = grow(all1);
  all2 = grow(all2);
  // Boxes grown by 1e-12 of their size and position, so that nearly collinear edges a
  // few ulps apart still meet the box test.
  for (int j = 0; j < m; ++j) {
    const int j1 = next_index(j, m);
    const CGAL::Bbox_2 e = l2[j].bbox() + l2[j1].bbox();
    if (!CGAL::do_overlap(CGAL::Bbox_2(e.xmin() - gmax, e.ymin() - gmax, e.xmax() + gmax, e.ymax() + gmax), all1))
      continue;
    const CGAL::Bbox_2 b = grow(e);
    // An edge outside the other locus's box, or wholly left of the side line, is skipped.
    if (CGAL::do_overlap(b, all1) && !(code(l2, left2, j) & code(l2, left2, j1))) box2.push_back({j, b});
  }
  if (box2.empty()) return;
  auto do_int = K().do_intersect_2_object();
  auto inter = K().intersect_2_object();
  for (int i = 0; i < n; ++i) {
    const int i1 = next_index(i, n);
    const P& p0 = l1[i];
    const P& p1 = l1[i1];
    const CGAL::Bbox_2 b1 = p0.bbox() + p1.bbox();
    if (!CGAL::do_overlap(b1, all2) || (code(l1, left1, i) & code(l1, left1, i1))) continue;
    const S s1(p0, p1);
    for (const auto& [j, b2] : box2) {
      const int j1 = next_index(j, m);
      if (!CGAL::do_overlap(b1, b2)) continue;
      const S s2(l2[j], l2[j1]);
      // Nearly collinear overlapping edges (a lattice whose coordinates were rounded):
      // their overlap's end points are candidates too, as they would be exactly.
      near_collinear_overlap<K>(p0, p1, l2[j], l2[j1], side_a, side_b, out);
      decltype(inter(s1, s2)) r;
      {
        const Rounding_for<K> rounding;
        // The construction decides the intersection first itself (CGAL's
        // do_intersect_with_info): a separate test only repeated it. Under Epeck the test
        // stays: what it makes exact could change how a later point rounds.
        if constexpr (std::is_same<K, CGAL::Epeck>::value) {
          if (!bool(do_int(s1, s2))) continue;
        }
        r = inter(s1, s2);
      }
      if (!r) continue;
      if (const P* pt = boost::get<P>(&*r)) out.push_back(*pt);
      else if (const S* sg = boost::get<S>(&*r)) add_piece<K>(sg->source(), sg->target(), side_a, side_b, out);
    }
  }
}

}  // namespace afpack::detail

namespace afpack {

namespace detail {

// Alg. 3 in kernel K (see place()); the candidate is returned as a K point.
template <class K, class Scratch>
std::optional<typename K::Point_2> place_in(const Element& d, const Element& e, Poly_view shape, Scratch& scratch,
                                            const std::function<bool(Vec2)>& admit) {
  using P = typename K::Point_2;
  Vec2 rd, re;
  const bool side_rule = front_line(d, e, rd, re);
  const P prd(rd.x, rd.y), pre(re.x, re.y);
  // Each locus from the cache of the last few if the same element and offsets made it
  // (the same points: merge_locus is deterministic), else built into the slot used least
  // recently (not the other locus's).
  thread_local detail::Negated_shape<K> nb;  // -B once for both loci
  bool prepared = false;
  auto find = [&](Poly_view a) {
    // Not under Epeck: a lazy point whose exact value an earlier call computed has a
    // tighter approximation, which could round a later candidate differently.
    if (std::is_same<K, CGAL::Epeck>::value) return -1;
    return cached_slot(scratch, a, shape);
  };
  auto victim = [&](int keep) {
    int v = keep == 0 ? 1 : 0;
    for (int k = 0; k < Placement_scratch<K>::cached; ++k)
      if (k != keep && scratch.cache[k].used < scratch.cache[v].used) v = k;
    return v;
  };
  auto build = [&](int k, Poly_view a) {
    if (!prepared) nb.prepare(shape);
    prepared = true;
    auto& c = scratch.cache[k];
    // Keyed only once complete: the interval kernel's merge may throw half way (exact
    // mode then repeats the placement with Epeck), and a half-built locus must not match.
    c.element.clear();
    detail::merge_locus<K>(a, nb, c.locus);
    c.element.assign(a.p, a.p + a.n);
    c.shape.assign(shape.p, shape.p + shape.n);
    ++scratch.loci_built;
  };
  int kd = find(d.poly), ke = find(e.poly);
  scratch.loci_reused += (kd >= 0) + (ke >= 0);
  if (kd < 0) build(kd = victim(ke), d.poly);
  if (ke < 0 && (ke = find(e.poly)) < 0) build(ke = victim(kd), e.poly);
  scratch.cache[kd].used = ++scratch.clock;
  scratch.cache[ke].used = ++scratch.clock;
  detail::boundary_intersections<K>(scratch.cache[kd].locus, scratch.cache[ke].locus, scratch.candidates,
                                    side_rule ? &prd : nullptr, side_rule ? &pre : nullptr);
  auto orient = K().orientation_2_object();
  auto inner = [&](const Element& el, const P& c) -> bool {
    if (el.kind != Element::Kind::segment) return true;
    const Rounding_for<K> rounding;
    return bool(orient(P(el.poly[0].x, el.poly[0].y), P(el.poly[1].x, el.poly[1].y), c) == CGAL::LEFT_TURN);
  };

  const Vec2 dir = re - rd;
  const double tie = tol::placement_tie * norm2(dir);
  // Picks the best admissible candidate not yet vetoed (rejected[i]); with `admit` the
  // selection repeats until a candidate is admitted (at most a few candidates).
  thread_local std::vector<char> rejected;
  if (admit) rejected.assign(scratch.candidates.size(), 0);
  for (;;) {
    std::optional<P> best;
    std::size_t best_i = 0;
    double best_score = 0, best_near_d = 0;
    Vec2 best_cd;
    for (std::size_t i = 0; i < scratch.candidates.size(); ++i) {
      const P& c = scratch.candidates[i];
      if ((admit && rejected[i]) || !inner(d, c) || !inner(e, c)) continue;
      // Side and ranking (every admissible point is a valid placement; certification
      // follows): the distance right of the front line, in double. Within 1e-9 of the front
      // length squared counts as on the line, so rounded lattices choose as exact ones do.
      const Vec2 cd = approx_vec(c);
      const double score = side_rule ? cross(cd - rd, dir) : 0.0;
      const double near_d = norm2(cd - rd);
      if (side_rule && score < -tie) continue;  // left of the front: the filled side
      const bool better = score < best_score - tie;  // nearest the front line: tucked in
      const bool tied = !better && score <= best_score + tie;
      if (!best || better ||
          (tied && (near_d < best_near_d - tie ||
                    (near_d <= best_near_d + tie && compare_xy_smaller<K>(c, *best))))) {
        best = c;
        best_i = i;
        best_score = score;
        best_near_d = near_d;
        best_cd = cd;
      }
    }
    if (!best || !admit || admit(best_cd)) return best;
    rejected[best_i] = 1;
  }
}

}  // namespace detail

template <class K>
std::optional<typename K::Point_2> place(const Element& d, const Element& e, Poly_view shape,
                                         Placement_scratch<K>& scratch, const std::function<bool(Vec2)>& admit) {
  return detail::place_in<K>(d, e, shape, scratch, admit);
}

// Exact mode computes the placement first in interval arithmetic (Issue 12): when every
// predicate is decided on the intervals and every double read off a point is within
// Epeck's to_double precision, Epeck decides the same way and reads the same doubles
// (its approximations are these intervals until something forces an exact value), so the
// rounded result is Epeck's bit for bit. Otherwise the whole placement is repeated with
// Epeck (counted in scratch.interval_fallbacks).
template <class K>
std::optional<Vec2> place_rounded(const Element& d, const Element& e, Poly_view shape, Placement_scratch<K>& scratch,
                                  const std::function<bool(Vec2)>& admit) {
  if constexpr (std::is_same<K, CGAL::Epeck>::value) {
    if (scratch.interval_first) {
      thread_local Placement_scratch<detail::Interval_kernel> is;
      ++scratch.interval_tries;
      try {
        const auto r = detail::place_in<detail::Interval_kernel>(d, e, shape, is, admit);
        if (!r) return std::nullopt;
        return detail::approx_vec(*r);
      } catch (const CGAL::Uncertain_conversion_exception&) {
        ++scratch.interval_fallbacks;
      }
    }
  }
  const auto r = detail::place_in<K>(d, e, shape, scratch, admit);
  if (!r) return std::nullopt;
  return Vec2{CGAL::to_double(r->x()), CGAL::to_double(r->y())};
}

template <class K>
void locus_intersections(const std::vector<typename K::Point_2>& l1, const std::vector<typename K::Point_2>& l2,
                         std::vector<typename K::Point_2>& out, const Height_band* band) {
  detail::boundary_intersections<K>(l1, l2, out, nullptr, nullptr, band);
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
