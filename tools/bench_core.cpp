// Micro-benchmarks of the geometry core per kernel: "what accuracy costs" (issue 2).
//   build/tools/bench_core
#include <benchmark/benchmark.h>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>

#include "afpack/core/shape.h"
#include "afpack/geometry/contact.h"
#include "afpack/geometry/gjk.h"
#include "afpack/geometry/hull.h"
#include "afpack/geometry/kernels.h"
#include "afpack/geometry/locus.h"
#include "afpack/geometry/placement.h"

using namespace afpack;

namespace {

struct Fixture {
  std::vector<std::vector<Vec2>> polys;  // random hexagon-ish polygons around the origin
  std::vector<Vec2> centers;
  Fixture() {
    Rng rng(1);
    const Shape hex = make_regular(6);
    for (int i = 0; i < 256; ++i) {
      std::vector<Vec2> v;
      const Vec2 c{2.0 * rng.uniform01(), 2.0 * rng.uniform01()};
      transform_shape(hex, 6.28 * rng.uniform01(), 1.0 + 0.2 * rng.uniform01(), 1.0 + 0.2 * rng.uniform01(), v);
      for (Vec2& p : v) p = p + c;
      polys.push_back(convex_hull_exact(v));
      centers.push_back(c);
    }
  }
  Poly_view view(int i) const { return {polys[i].data(), (int)polys[i].size()}; }
};
const Fixture& fx() {
  static Fixture f;
  return f;
}
const Shape& offsets() {
  static Shape s = [] {
    Shape h = make_regular(6);
    std::vector<Vec2> v;
    transform_shape(h, 0.4, 1.1, 1.1, v);
    return Shape{convex_hull_exact(v)};
  }();
  return s;
}

template <class K>
void BM_locus(benchmark::State& st) {
  std::vector<typename K::Point_2> out;
  int i = 0;
  for (auto _ : st) {
    minkowski_locus<K>(fx().view(i & 255), offsets().view(), out);
    benchmark::DoNotOptimize(out.data());
    ++i;
  }
}

// Case A: two adjacent polygons (a pair 0-1 apart in the fixture, touching-ish).
template <class K>
void BM_place_polygons(benchmark::State& st) {
  Placement_scratch<K> s;
  std::vector<Vec2> a = fx().polys[0], b = fx().polys[1];
  for (Vec2& p : b) p = p + Vec2{2.2, 0.3};
  const Vec2 ca = polygon_centroid({a.data(), (int)a.size()}), cb = polygon_centroid({b.data(), (int)b.size()});
  int found = 0;
  for (auto _ : st) {
    auto c = place_rounded<K>(Element::polygon({a.data(), (int)a.size()}, ca), Element::polygon({b.data(), (int)b.size()}, cb),
                      offsets().view(), s);
    found += c.has_value();
    benchmark::DoNotOptimize(c);
  }
  if (!found) st.SkipWithError("no placement");
}

template <class K>
void BM_place_polygon_wall(benchmark::State& st) {
  Placement_scratch<K> s;
  static const Vec2 wall[2] = {{-10, -1.2}, {10, -1.2}};
  std::vector<Vec2> a = fx().polys[0];
  const Vec2 ca = polygon_centroid({a.data(), (int)a.size()});
  int found = 0;
  for (auto _ : st) {
    auto c = place_rounded<K>(Element::polygon({a.data(), (int)a.size()}, ca), Element::segment(wall), offsets().view(), s);
    found += c.has_value();
    benchmark::DoNotOptimize(c);
  }
  if (!found) st.SkipWithError("no placement");
}

template <class K>
void BM_place_walls(benchmark::State& st) {
  Placement_scratch<K> s;
  static const Vec2 bottom[2] = {{0, 0}, {10, 0}}, left[2] = {{0, 10}, {0, 0}};
  int found = 0;
  for (auto _ : st) {
    auto c = place_rounded<K>(Element::segment(bottom), Element::segment(left), offsets().view(), s);
    found += c.has_value();
    benchmark::DoNotOptimize(c);
  }
  if (!found) st.SkipWithError("no placement");
}

template <class K>
void BM_contact_sat(benchmark::State& st) {
  int i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(polygon_contact<K>(fx().view(i & 255), fx().view((i * 7 + 3) & 255)));
    ++i;
  }
}

void BM_gjk(benchmark::State& st) {
  int i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(gjk_distance(fx().view(i & 255), fx().view((i * 7 + 3) & 255)));
    ++i;
  }
}

template <class K>
void BM_cgal_do_intersect(benchmark::State& st) {
  std::vector<CGAL::Polygon_2<K>> ps;
  for (const auto& p : fx().polys) {
    CGAL::Polygon_2<K> q;
    for (const Vec2& v : p) q.push_back(typename K::Point_2(v.x, v.y));
    ps.push_back(q);
  }
  int i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(CGAL::do_intersect(ps[i & 255], ps[(i * 7 + 3) & 255]));
    ++i;
  }
}

}  // namespace

BENCHMARK_TEMPLATE(BM_locus, Fast_kernel);
BENCHMARK_TEMPLATE(BM_locus, Filtered_kernel);
BENCHMARK_TEMPLATE(BM_locus, Exact_kernel);
BENCHMARK_TEMPLATE(BM_place_polygons, Fast_kernel);
BENCHMARK_TEMPLATE(BM_place_polygons, Filtered_kernel);
BENCHMARK_TEMPLATE(BM_place_polygons, Exact_kernel);
BENCHMARK_TEMPLATE(BM_place_polygon_wall, Fast_kernel);
BENCHMARK_TEMPLATE(BM_place_polygon_wall, Filtered_kernel);
BENCHMARK_TEMPLATE(BM_place_polygon_wall, Exact_kernel);
BENCHMARK_TEMPLATE(BM_place_walls, Fast_kernel);
BENCHMARK_TEMPLATE(BM_place_walls, Filtered_kernel);
BENCHMARK_TEMPLATE(BM_place_walls, Exact_kernel);
BENCHMARK(BM_gjk);
BENCHMARK_TEMPLATE(BM_contact_sat, Fast_kernel);
BENCHMARK_TEMPLATE(BM_contact_sat, Filtered_kernel);
BENCHMARK_TEMPLATE(BM_contact_sat, Exact_kernel);
// Epick is not benchmarked: CGAL::do_intersect(Polygon_2) throws Precondition_exception
// on these inputs with inexact constructions (CGAL-NOTES; reproduced here).
BENCHMARK_TEMPLATE(BM_cgal_do_intersect, Exact_kernel);
BENCHMARK_MAIN();
