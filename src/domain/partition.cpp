#include "afpack/domain/partition.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <iterator>
#include <list>

namespace afpack {

std::vector<Ring> convex_partition(const Ring& solid) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Traits = CGAL::Partition_traits_2<K>;
  // A ring whose turns all have one orientation is convex (validated rings are simple and
  // have no collinear vertices): the common case, circular holes, decided without
  // Polygon_2 (is_convex on a copy took about 50 000 instructions for a 64-gon: the 300
  // holes' pieces cost 2 % of that packing). The ring as the general path returns it:
  // counter-clockwise by Polygon_2::reverse_orientation (the first vertex kept).
  const std::size_t n = solid.size();
  if (n >= 3) {
    CGAL::Orientation turn = CGAL::COLLINEAR;
    bool convex = true;
    for (std::size_t i = 0; i < n && convex; ++i) {
      const Vec2 a = solid[i], b = solid[(i + 1) % n], c = solid[(i + 2) % n];
      const CGAL::Orientation o = CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y));
      convex = o != CGAL::COLLINEAR && (turn == CGAL::COLLINEAR || o == turn);
      turn = o;
    }
    if (convex) {
      Ring r = solid;
      if (turn == CGAL::CLOCKWISE) std::reverse(r.begin() + 1, r.end());
      return {r};
    }
  }
  Traits::Polygon_2 poly;
  for (Vec2 v : solid) poly.push_back(Traits::Point_2(v.x, v.y));
  // The orientation as Polygon_2::orientation() finds it (at the leftmost vertex), without
  // its precondition's O(n log n) simplicity sweep: Domain::validate has proven every
  // ring simple (300 holes of 64 vertices: 2 % of the packing's time went there).
  if (poly.size() >= 3) {
    const auto i = CGAL::left_vertex_2(poly.vertices_begin(), poly.vertices_end(), K());
    const auto prev = i == poly.vertices_begin() ? std::prev(poly.vertices_end()) : std::prev(i);
    const auto next = std::next(i) == poly.vertices_end() ? poly.vertices_begin() : std::next(i);
    if (CGAL::orientation(*prev, *i, *next) == CGAL::CLOCKWISE) poly.reverse_orientation();
  }
  std::vector<Ring> out;
  if (poly.is_convex()) {
    Ring r;
    for (auto it = poly.vertices_begin(); it != poly.vertices_end(); ++it) r.push_back({it->x(), it->y()});
    out.push_back(r);
    return out;
  }
  std::list<Traits::Polygon_2> parts;
  CGAL::approx_convex_partition_2(poly.vertices_begin(), poly.vertices_end(), std::back_inserter(parts), Traits());
  for (const auto& p : parts) {
    Ring r;
    for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it) r.push_back({it->x(), it->y()});
    out.push_back(r);
  }
  return out;
}

}  // namespace afpack
