// The spaces of a heuristic packing so far (Torres §3.3 and §4.2), kept incrementally
// for the density heuristic: each new polygon is linked to its two sources and cuts the
// space it lies in into two, at O(log n) per insertion and per what-if score.
//
// The model. Every element (a domain ring, a packed polygon) has its boundary walked
// with the void on the left: a ring in its stored order (outer CCW, holes CW), a
// polygon clockwise. The contact points of its links cut an element's boundary into
// arcs. At a link between X and Y the arc of X ending at the contact continues with the
// arc of Y starting there, and the other way round; the cycles of that successor map
// are the spaces' boundaries (a ring or polygon with no link is a cycle of its own).
// A cycle's area is the shoelace sum of its arcs' polylines (the gap of a touch, a few
// ulps, is not walked): positive for a space, negative for the outline of a cluster of
// obstacles that touches nothing else (an untouched hole). A space's area here is the
// area its boundary cycle encloses: a hole no polygon touches yet counts as void.
//
// Linking is swapping the successors of the two arcs that end at the contact points:
// on one cycle it splits it in two, on two cycles it merges them. Each cycle is a treap
// of arcs in order with area sums, so a split, a merge and the area of any stretch of a
// cycle cost O(log n) (Tarjan's Euler-tour-tree technique applied to face cycles).
#pragma once
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "afpack/core/vec2.h"

namespace afpack {

class Incremental_spaces {
 public:
  /// Where a polygon touches an element: the nearest points of the two boundaries, as
  /// (edge + t) parameters along each one's walk and the points (about the origin).
  struct Touch {
    double s_elem = 0, s_q = 0;
    Vec2 p_elem, p_q;
  };

  /// origin: near the domain (the shoelace sums are taken about it, for precision);
  /// scale: the domain's size (two touches of one element closer than 1e-9 of it are
  /// one point).
  Incremental_spaces(Vec2 origin, double scale) : m_origin(origin), m_same(1e-9 * scale) {}

  /// A domain ring (domain on its left), unlinked; returns its element id.
  int add_ring(const std::vector<Vec2>& ring);
  /// A polygon walked once for touch(), score() and insert(): the caller's scratch, so
  /// that several threads may score what-ifs at once, each with a walk of its own.
  class Walk;
  /// Walks the polygon q (CCW, in place) into w.
  void set_polygon(Poly_view q, Walk& w) const;
  /// Where the walked polygon touches element e; for a ring, only its edge `edge` (a
  /// wall segment) is considered.
  Touch touch(int e, int edge, const Walk& w) const;
  /// Torres's density score of the polygon linked to (ea, ta) and (eb, tb): the smaller
  /// area of the spaces it would cut its space into. An insertion that cuts nothing
  /// scores the area left in its space (or, between two untouched obstacles, `no_cut`).
  double score(int ea, const Touch& ta, int eb, const Touch& tb, double no_cut, const Walk& w) const;
  /// Inserts the walked polygon linked to its two sources; returns its element id. Two
  /// touches of one element at one point (a corner vertex of two walls: at a convex one,
  /// the only way to touch both) are one link.
  int insert(int ea, const Touch& ta, int eb, const Touch& tb, const Walk& w);

  /// The largest area of the spaces element e faces (0 if it faces none).
  double largest_adjacent(int e) const;
  /// Every cycle's area (spaces positive, untouched obstacle outlines negative), in
  /// element then arc order: for the tests.
  std::vector<double> cycle_areas() const;
  std::size_t elements() const { return m_elems.size(); }

 private:
  struct Element {
    std::vector<Vec2> v;      // walk order, about the origin
    std::vector<double> pre;  // pre[k]: sum of cross(v_i, v_i+1), i < k (k = 0..n)
    std::map<std::pair<double, std::uint32_t>, int> arcs;  // by start parameter
    int loop = -1;  // the arc of an element with no link yet
  };
  struct Arc {
    int elem = 0;
    double s0 = 0, s1 = 0;  // start and end parameters (equal: the whole boundary)
    Vec2 p0, p1;
    bool whole = false;     // the whole boundary from p0 back to p0 (or, unlinked, no p0)
    double val = 0;         // twice its shoelace area
    // treap
    int l = -1, r = -1, par = -1;
    std::uint32_t prio = 0;
    int cnt = 1;
    double sum = 0;
  };

  Element walk_of(const Vec2* v, int n, bool reverse) const;  // about the origin, with prefix sums
  void walk_into(const Vec2* v, int n, bool reverse, Element& e) const;
  int add_element(Element e);
  bool one_point(int ea, const Touch& ta, int eb, const Touch& tb) const {
    return ea == eb && norm(ta.p_elem - tb.p_elem) <= m_same;
  }
  double arc_value(const Element& e, double s0, Vec2 p0, double s1, Vec2 p1, bool whole) const;
  int arc_at(int e, double s) const;
  /// Cuts arc u at (s, p): returns (the arc ending there, the arc starting there).
  std::pair<int, int> cut(int u, double s, Vec2 p);
  void link(int ex, double sx, Vec2 px, int ey, double sy, Vec2 py);
  // The arc's parts before and after parameter s (twice their areas).
  std::pair<double, double> parts(int u, double s, Vec2 p) const;
  // treap on m_arcs
  void pull(int x);
  int root(int x) const;
  int index(int x) const;
  double prefix(int x) const;  // sum of the arcs before x in its cycle
  int merge(int a, int b);
  std::pair<int, int> split(int t, int k);  // first k, the rest
  void pull_up(int x);
  int new_arc(const Arc& a);

  Vec2 m_origin;
  double m_same;
  std::vector<Element> m_elems;
  std::vector<Arc> m_arcs;
  std::uint32_t m_seq = 0;
  std::uint64_t m_rng = 0x9E3779B97F4A7C15ull;
};

class Incremental_spaces::Walk {
  friend class Incremental_spaces;
  Element e;
};

}  // namespace afpack
