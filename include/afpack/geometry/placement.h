// Placing a new particle in contact with two front elements (Xia §2.2, Alg. 3, Fig. 4):
// two polygons (4A), a polygon and a boundary line (4B), two lines (4C).
#pragma once
#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

#include "afpack/core/vec2.h"

namespace afpack {

/// A front element as the placement sees it: a particle (stored vertices and its
/// reference point) or a boundary segment (from -> to, the domain on its left).
struct Element {
  enum class Kind { polygon, segment } kind = Kind::polygon;
  Poly_view poly;  ///< polygon: its vertices; segment: 2 points (from, to)
  Vec2 ref;        ///< polygon: its reference point (centroid); unused for segments
  static Element polygon(Poly_view p, Vec2 c) { return {Kind::polygon, p, c}; }
  static Element segment(const Vec2* two) { return {Kind::segment, {two, 2}, two[0]}; }
};

/// Reusable scratch so that placement does not allocate in the hot path.
template <class K>
struct Placement_scratch {
  std::vector<typename K::Point_2> locus_d, locus_e, candidates;
  /// The last loci place() built, with the element and particle offsets they came
  /// from (compared by value: an element's storage may be reused for another): a front
  /// update or the next front segment shares one element with the attempt before
  /// (Issue 12: each locus once per front update).
  struct Cached_locus {
    std::vector<Vec2> element, shape;
    std::vector<typename K::Point_2> locus;
    long used = 0;  // when last used (scratch's clock)
  };
  /// Near a hole the same candidate goes against the hole's piece before and after its
  /// fits (other sizes, other loci): four slots keep the piece's 70-vertex locus.
  static constexpr int cached = 4;
  Cached_locus cache[cached];
  long clock = 0;
  long loci_built = 0, loci_reused = 0;
  // Exact kernel only: place_rounded() tries interval arithmetic first (same result, bit for bit);
  // tries and fallbacks to Epeck are counted. Off: Epeck throughout (the test oracle).
  bool interval_first = true;
  long interval_tries = 0, interval_fallbacks = 0;
};

/// The front line place() ranks its candidates against, from ref(d) to ref(e) (a
/// segment's ref: its point nearest the other element's ref; see place()); false when
/// the side rule does not apply (two segments, or the two refs equal).
inline bool front_line(const Element& d, const Element& e, Vec2& rd, Vec2& re) {
  const bool dseg = d.kind == Element::Kind::segment, eseg = e.kind == Element::Kind::segment;
  rd = d.ref, re = e.ref;
  if (dseg && !eseg) rd = nearest_on_segment(re, d.poly[0], d.poly[1]);
  if (eseg && !dseg) re = nearest_on_segment(rd, e.poly[0], e.poly[1]);
  return !(dseg && eseg) && !(rd == re);
}

/// The same points, coordinate for coordinate (a cached locus's key).
inline bool same_points(const std::vector<Vec2>& v, Poly_view p) {
  return static_cast<int>(v.size()) == p.n &&
         std::equal(v.begin(), v.end(), p.p, [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; });
}

/// The cache slot of the locus of `element` with the particle offsets `shape`, if the
/// scratch still holds it; else -1.
template <class K>
int cached_slot(const Placement_scratch<K>& scratch, Poly_view element, Poly_view shape) {
  // The shape first: a fit's steps resize it against the same elements, whose points (a
  // hole piece's 64) then need no comparison.
  for (int k = 0; k < Placement_scratch<K>::cached; ++k)
    if (same_points(scratch.cache[k].shape, shape) && same_points(scratch.cache[k].element, element)) return k;
  return -1;
}
/// The locus of `element` with the particle offsets `shape` that place() last built, if
/// the scratch still holds it; else null.
template <class K>
const std::vector<typename K::Point_2>* cached_locus(const Placement_scratch<K>& scratch, Poly_view element,
                                                    Poly_view shape) {
  const int k = cached_slot(scratch, element, shape);
  return k >= 0 ? &scratch.cache[k].locus : nullptr;
}

/// Alg. 3: the reference point c of the new particle (vertex offsets `shape`) such
/// that it touches d and e. Among all points of the two loci's boundary intersection:
///  - a segment element only admits points with c strictly on its inner (left) side;
///  - the point must not lie left of the oriented front segment ref(d) -> ref(e), where
///    a segment's ref is its point nearest to the other element's ref (for two segments
///    the side rule is skipped: the inner-side rule already decides);
///  - of the admissible points the one nearest that line wins (the particle tucked in
///    between d and e, the densest choice); ties go to the point nearest ref(d), then
///    to the lexicographically smallest (x, y). Where the loci share a collinear piece
///    (all of it touches both), its end points and its points nearest ref(d) and ref(e)
///    are the candidates, so on a lattice the site beside d is chosen.
/// Returns nullopt when the loci do not meet on the admissible side ("no placement").
/// `admit`, if set, vetoes candidates (in double): the best admitted one is returned.
/// A compound element (the convex pieces of a non-convex P0) uses it to drop points
/// inside another piece's locus, so the point touching the compound is found even when
/// the best point of one piece pair lies inside a neighbouring piece.
template <class K>
std::optional<typename K::Point_2> place(const Element& d, const Element& e, Poly_view shape,
                                         Placement_scratch<K>& scratch,
                                         const std::function<bool(Vec2)>& admit = {});

/// place()'s point rounded to doubles as the packer stores it, (to_double(x), to_double(y)).
/// Exact kernel: computed first in interval arithmetic, repeated with Epeck only where
/// the intervals cannot decide; the doubles are the same bit for bit either way
/// (scratch.interval_first = false: Epeck throughout).
template <class K>
std::optional<Vec2> place_rounded(const Element& d, const Element& e, Poly_view shape, Placement_scratch<K>& scratch,
                                  const std::function<bool(Vec2)>& admit = {});

/// Every point where the particle touches two elements whose loci (minkowski_locus of
/// each element with the particle's offsets) are l1 and l2: the points of the loci
/// boundaries' intersection, a shared collinear piece contributing its end points. No
/// side rule (Torres's candidates: any touching position, validated afterwards).
/// With a band, edges wholly below band.lo or wholly above band.hi along band.up are
/// skipped: only the points whose height dot(p, up) lies in [lo, hi] are sure to be
/// reported (a caller that discards the others gets the same answer, sooner).
struct Height_band {
  Vec2 up;
  double lo = -HUGE_VAL, hi = HUGE_VAL;
};
template <class K>
void locus_intersections(const std::vector<typename K::Point_2>& l1, const std::vector<typename K::Point_2>& l2,
                         std::vector<typename K::Point_2>& out, const Height_band* band = nullptr);

/// The point c on the segment origin -> origin + dir farthest along it such that the
/// particle at c touches d (the first-front construction of Fig. 7A: P2 beside P1).
template <class K>
std::optional<typename K::Point_2> place_along_ray(const Element& d, Poly_view shape, Vec2 origin, Vec2 dir,
                                                   Placement_scratch<K>& scratch);

}  // namespace afpack
