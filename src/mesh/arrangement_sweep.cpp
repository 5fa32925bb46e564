#include "arrangement_sweep.h"

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <chrono>

namespace afpack {

Arrangement_summary mesh_arrangement_sweep(const Mesh& m, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  using Traits = CGAL::Arr_segment_traits_2<K>;
  std::vector<Traits::Curve_2> curves;
  curves.reserve(edges.size());
  for (const auto& e : edges)
    curves.emplace_back(K::Point_2(m.points[e.first].x, m.points[e.first].y),
                        K::Point_2(m.points[e.second].x, m.points[e.second].y));
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::Arrangement_2<Traits> arr;
  CGAL::insert(arr, curves.begin(), curves.end());
  Arrangement_summary s;
  s.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.vertices = arr.number_of_vertices();
  s.edges = arr.number_of_edges();
  s.faces = arr.number_of_faces();
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
    if (!f->is_unbounded() && f->number_of_holes() > 0) ++s.faces_with_holes;
  return s;
}

}  // namespace afpack
