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
