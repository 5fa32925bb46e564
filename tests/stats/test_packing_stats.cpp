// Statistics against hand-computable cases, the KS distance against a direct count, and
// the plotting module's SVG (well-formed XML, the marks, the axis ranges).
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/squared_distance_2.h>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <cmath>
#include <sstream>

#include "../mesh/mesh_fixtures.h"
#include "afpack/core/rng.h"
#include "afpack/core/shape.h"
#include "afpack/io/mesh_exports.h"
#include "afpack/io/svg_plot.h"
#include "afpack/packing/packing.h"
#include "afpack/scene/scene.h"
#include "afpack/stats/boundary_gap.h"
#include "afpack/stats/packing_stats.h"

using namespace afpack;
using namespace afpack::test;

namespace {

// 10 x 10 unit squares tiling [0, 10]^2: inside, 4 edge-edge contacts and 4 corner
// (vertex-vertex) ones; the fabric is isotropic (the diagonals' off-terms cancel).
TEST(PackingStats, SquareLatticeCoordinationAndFabric) {
  const Domain d = box_domain(0, 0, 10, 10);
  const Polygon_list ps = square_lattice(10);
  const Mesh m = build_mesh(d, ps);
  const Packing_stats s = packing_stats(d, ps, m, nullptr, nullptr, {0, -1});
  std::vector<int> edge(100, 0);
  for (const Contact& c : m.contacts)
    if (c.type == Contact_type::edge_edge && c.j >= 0) edge[c.i]++, edge[c.j]++;
  for (int y = 1; y < 9; ++y)
    for (int x = 1; x < 9; ++x) {
      EXPECT_EQ(edge[y * 10 + x], 4);
      EXPECT_EQ(s.coordination[y * 10 + x], 8);
    }
  EXPECT_EQ(s.coordination[0], 3 + 2);  // corner square: 2 edges, 1 corner, 2 walls
  EXPECT_NEAR(s.fabric_eig[0], 0.5, 1e-12);
  EXPECT_NEAR(s.fabric_eig[1], 0.5, 1e-12);
  EXPECT_NEAR(s.fabric_anisotropy, 0, 1e-12);
  EXPECT_EQ(s.rattlers, 0);
}

// The honeycomb: lattice cells away from the boundary have coordination 6.
TEST(PackingStats, HoneycombCoordinationIsSix) {
  Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/hard/honeycomb_hexagon.json");
  const Packing pk = pack(sc.domain, sc.params);
  const Polygon_list ps = to_list(pk.particles);
  const Mesh m = build_mesh(sc.domain, ps);
  const Packing_stats s = packing_stats(sc.domain, ps, m, nullptr, nullptr, {0, -1});
  int inner = 0;
  for (std::size_t k = 0; k < ps.count(); ++k)
    if (norm(pk.particles.center[k]) < 6) {
      EXPECT_EQ(s.coordination[k], 6) << "particle " << k;
      ++inner;
    }
  EXPECT_GT(inner, 20);
}

// A horizontal chain of squares: every normal is (1, 0), fabric eigenvalues 1 and 0.
TEST(PackingStats, ChainFabricIsFullyAnisotropic) {
  const Domain d = box_domain(0, 0, 20, 5);
  Polygon_list ps;
  for (int x = 0; x < 10; ++x) ps.add(box(2 + x, 2, 3 + x, 3));
  const Mesh m = build_mesh(d, ps);
  const Packing_stats s = packing_stats(d, ps, m, nullptr, nullptr, {0, -1});
  EXPECT_NEAR(s.fabric_eig[0], 1, 1e-12);
  EXPECT_NEAR(s.fabric_eig[1], 0, 1e-12);
  EXPECT_NEAR(s.fabric_anisotropy, 2, 1e-12);
  EXPECT_NEAR(s.fabric_angle_deg, 0, 1e-9);
  // The two end squares touch one neighbour only (no wall): rattlers.
  EXPECT_EQ(s.coordination[0], 1);
  EXPECT_EQ(s.coordination[5], 2);
  EXPECT_EQ(s.rattlers, 2);
}

// One full layer of unit squares on the floor of a 10 x 10 box: the solid fraction is
// 10 / 25 in the lowest bin (2.5 high) and 0 above.
TEST(PackingStats, PorosityProfileOfAKnownLayer) {
  const Domain d = box_domain(0, 0, 10, 10);
  Polygon_list ps;
  for (int x = 0; x < 10; ++x) ps.add(box(x, 0, x + 1, 1));
  const Mesh m = build_mesh(d, ps);
  const Packing_stats s = packing_stats(d, ps, m, nullptr, nullptr, {0, -1});
  const auto& g = s.profiles[0];
  ASSERT_EQ(g.axis, "gravity");
  ASSERT_EQ(g.fraction.size(), 4u);  // bins of about 2 mean sizes: 4 x 0.71 -> 2.5
  EXPECT_NEAR(g.bin, 2.5, 1e-12);
  EXPECT_NEAR(g.fraction[0], 0.4, 1e-12);
  for (std::size_t b = 1; b < 4; ++b) EXPECT_NEAR(g.fraction[b], 0, 1e-12);
  EXPECT_TRUE(g.wall[0]);
  const auto& x = s.profiles[1];
  ASSERT_EQ(x.axis, "x");
  for (double f : x.fraction) EXPECT_NEAR(f, 0.1, 1e-12);
}

// Monodisperse: the achieved CDF is a step at the size, D10 = D50 = D90, and the KS
// distance to the (fixed) requested size is 0; a uniform request is compared too.
TEST(PackingStats, MonodisperseSizeDistributionIsAStep) {
  Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/hard/lattice_squares.json");
  sc.params.method = "open";
  const Packing pk = pack(sc.domain, sc.params);
  const Polygon_list ps = to_list(pk.particles);
  const Mesh m = build_mesh(sc.domain, ps);
  const std::vector<int> shape(pk.particles.shape.begin(), pk.particles.shape.end());
  const Packing_stats s = packing_stats(sc.domain, ps, m, &sc.params.particles, &shape, sc.params.gravity, &pk.particles.size);
  EXPECT_EQ(s.size.d10, 1.0);
  EXPECT_EQ(s.size.d50, 1.0);
  EXPECT_EQ(s.size.d90, 1.0);
  EXPECT_EQ(s.size.ks_number, 0.0);
  for (std::size_t i = 0; i < s.size.cdf_x.size(); ++i)
    EXPECT_EQ(s.size.achieved_number[i], s.size.cdf_x[i] >= 1.0 ? 1.0 : 0.0);
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0].count, static_cast<long>(ps.count()));
  EXPECT_NEAR(s.shapes[0].achieved_area, 1.0, 1e-12);
}

// KS distance: the formula at the sample points against a brute-force count of the
// empirical CDF on a fine grid.
TEST(PackingStats, KsDistanceMatchesADirectCount) {
  Rng rng(7);
  std::vector<double> x;
  for (int i = 0; i < 200; ++i) x.push_back(std::pow(rng.uniform01(), 1.3));  // not uniform
  std::sort(x.begin(), x.end());
  auto F = [](double t) { return std::clamp(t, 0.0, 1.0); };
  const double d = ks_distance(x, F);
  double g = 0;
  for (int k = 0; k <= 200000; ++k) {
    const double t = k / 200000.0;
    const double fn = static_cast<double>(std::upper_bound(x.begin(), x.end(), t) - x.begin()) / 200.0;
    g = std::max(g, std::abs(fn - F(t)));
  }
  EXPECT_GE(d, g - 1e-12);
  EXPECT_LE(d - g, 1e-4);
  EXPECT_GT(d, 0.02);
}

// The plotting module: well-formed XML, one mark per bar and one per line, ticks inside
// the axis range.
TEST(SvgPlot, ParsesWithTheExpectedMarksAndRanges) {
  Plot p;
  p.title = "t <&> test";
  p.xlabel = "x";
  p.ylabel = "y";
  p.series.push_back({"bars", {1, 2, 3, 4, 5}, {3, 1, 4, 1, 5}, true, 1, ""});
  p.series.push_back({"line", {0.5, 5.5}, {0, 6}, false, 0, ""});
  const std::string svg = plot_svg(p);
  boost::property_tree::ptree t;
  std::istringstream is(svg);
  ASSERT_NO_THROW(boost::property_tree::read_xml(is, t));
  std::size_t marks = 0, pos = 0;
  while ((pos = svg.find("class=\"mark\"", pos)) != std::string::npos) ++marks, ++pos;
  EXPECT_EQ(marks, 5u + 1u);
  EXPECT_NE(svg.find("t &lt;&amp;&gt; test"), std::string::npos);
  const std::vector<double> ticks = nice_ticks(0.5, 5.5);
  ASSERT_FALSE(ticks.empty());
  EXPECT_GE(ticks.front(), 0.5);
  EXPECT_LE(ticks.back(), 5.5);
  for (std::size_t i = 1; i < ticks.size(); ++i) EXPECT_NEAR(ticks[i] - ticks[i - 1], ticks[1] - ticks[0], 1e-12);
  // The rose: 18 sectors, mirrored.
  const std::string rose = rose_svg("r", std::vector<double>(18, 1));
  std::istringstream ir(rose);
  ASSERT_NO_THROW(boost::property_tree::read_xml(ir, t));
  marks = 0, pos = 0;
  while ((pos = rose.find("class=\"mark\"", pos)) != std::string::npos) ++marks, ++pos;
  EXPECT_EQ(marks, 36u);
}

}  // namespace

namespace {

// particles.vtu reads back to the same counts and areas, with the coordination array.
TEST(PackingStats, ParticlesVtuReadsBack) {
  Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/paper/eb_circle.json");
  sc.params.max_particles = 500;
  const Polygon_list ps = packed(sc);
  const Mesh m = build_mesh(sc.domain, ps);
  const Packing_stats s = packing_stats(sc.domain, ps, m, nullptr, nullptr, {0, -1});
  const std::string v = particles_vtu(ps, std::vector<int>(ps.count(), 0), s.size_of, s.angle_deg, s.coordination);
  boost::property_tree::ptree t;
  std::istringstream xs(v);
  ASSERT_NO_THROW(boost::property_tree::read_xml(xs, t));
  auto array = [&](const std::string& key) { return vtu_array(v, key); };
  const auto pts = array("NumberOfComponents=\"3\""), conn = array("Name=\"connectivity\""), off = array("Name=\"offsets\"");
  const auto coord = array("Name=\"coordination\"");
  ASSERT_EQ(off.size(), ps.count());
  ASSERT_EQ(coord.size(), ps.count());
  for (std::size_t k = 0, at = 0; k < ps.count(); ++k) {
    double a = 0;
    const std::size_t b = at;
    for (; at < static_cast<std::size_t>(off[k]); ++at) {
      const std::size_t i = static_cast<std::size_t>(conn[at]), j = static_cast<std::size_t>(conn[at + 1 < static_cast<std::size_t>(off[k]) ? at + 1 : b]);
      a += pts[3 * i] * pts[3 * j + 1] - pts[3 * j] * pts[3 * i + 1];
    }
    EXPECT_NEAR(0.5 * a, polygon_area(ps.poly(k)), 1e-9);
    EXPECT_EQ(coord[k], s.coordination[k]);
  }
}

}  // namespace

// The boundary gap of report.json searches the nearest particle in two growing boxes and
// the touched segments in a segment grid. The claim: the same mean, max and touching
// fraction as a scan of every particle and every segment. Oracle: that scan. Holed and
// plain scenes, both forms.
namespace {
// Distance from p to the polygon (0 inside) by CGAL's own predicates and distances: an
// implementation independent of the one in boundary_gap.cpp.
double scan_point_polygon(Vec2 p, Poly_view v) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_2> pts;
  for (int i = 0; i < v.n; ++i) pts.emplace_back(v[i].x, v[i].y);
  const K::Point_2 q(p.x, p.y);
  if (CGAL::bounded_side_2(pts.begin(), pts.end(), q, K()) != CGAL::ON_UNBOUNDED_SIDE) return 0;
  double best = HUGE_VAL;
  for (int i = 0; i < v.n; ++i)
    best = std::min(best, std::sqrt(CGAL::squared_distance(q, K::Segment_2(pts[i], pts[(i + 1) % v.n]))));
  return best;
}
}  // namespace

TEST(BoundaryGap, SameAsAScanOfEverything) {
  for (const char* name : {"/data/hard/fine_holes.json", "/data/paper/ib_horseshoe.json", "/data/default.json"})
    for (const char* method : {"closed", "open"}) {
      Scene s = load_scene(std::string(AFPACK_SOURCE_DIR) + name);
      s.params.method = method;
      const Packing pk = pack(s.domain, s.params);
      const Particle_set& ps = pk.particles;
      const Boundary_gap g = boundary_gap(s.domain, ps);
      double smin = HUGE_VAL, smean = 0, rmax = 0;
      for (std::size_t i = 0; i < ps.count(); ++i)
        smin = std::min(smin, ps.size[i]), smean += ps.size[i], rmax = std::max<double>(rmax, ps.radius[i]);
      smean /= ps.count();
      double sum = 0, mx = 0;
      long samples = 0;
      for (const Boundary_segment& sg : s.domain.segments()) {
        const int k = std::max(1, static_cast<int>(std::ceil(norm(sg.b - sg.a) / (0.25 * smin))));
        for (int i = 0; i < k; ++i) {
          const Vec2 p = sg.a + ((i + 0.5) / k) * (sg.b - sg.a);
          double best = 4 * rmax;
          for (std::size_t j = 0; j < ps.count(); ++j) best = std::min(best, scan_point_polygon(p, ps.poly(j)));
          sum += best, mx = std::max(mx, best), ++samples;
        }
      }
      long fitted = 0, touching = 0;
      for (std::size_t i = 0; i < ps.count(); ++i) {
        if (!ps.fitted[i]) continue;
        ++fitted;
        double best = HUGE_VAL;
        for (const Boundary_segment& sg : s.domain.segments())
          for (int k = 0; k < ps.poly(i).n; ++k) {
            const Vec2 p = ps.poly(i)[k], q = ps.poly(i)[(k + 1) % ps.poly(i).n];
            best = std::min({best, segment_distance(p, sg.a, sg.b), segment_distance(sg.a, p, q), segment_distance(sg.b, p, q)});
          }
        if (best <= 1e-9 * ps.size[i]) ++touching;
      }
      const std::string what = std::string(name) + " " + method;
      EXPECT_EQ(g.samples, samples) << what;
      EXPECT_NEAR(g.max, mx / smean, 1e-12) << what;  // distances rounded differently
      EXPECT_NEAR(g.mean, sum / samples / smean, 1e-12) << what;
      ASSERT_GT(fitted, 10) << what;
      EXPECT_EQ(g.touching_fraction, static_cast<double>(touching) / fitted) << what;
    }
}
