// The mesh of particles and voids: areas tile the domain, each particle is one cell,
// Euler's formula, known answers (lattice, honeycomb, hand-placed squares), kernel
// independence, and the hard domains.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_2.h>

#include <cmath>
#include <map>
#include <functional>
#include <set>

#include "afpack/mesh/mesh.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"
#include "mesh_fixtures.h"

using namespace afpack;
using namespace afpack::test;

namespace {

using Q = CGAL::Exact_rational;

Q exact_twice_area(const std::vector<Vec2>& pts, const std::uint32_t* ids, std::size_t n) {
  Q s = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = pts[ids[i]], b = pts[ids[(i + 1) % n]];
    s += Q(a.x) * Q(b.y) - Q(a.y) * Q(b.x);
  }
  return s;
}
Q exact_twice_area(const Ring& r) {
  Q s = 0;
  for (std::size_t i = 0; i < r.size(); ++i) s += Q(r[i].x) * Q(r[(i + 1) % r.size()].y) - Q(r[i].y) * Q(r[(i + 1) % r.size()].x);
  return s;
}

double dist_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  double t = dot(p - a, d) / dot(d, d);
  t = std::max(0.0, std::min(1.0, t));
  return norm(p - (a + t * d));
}

// Every check that holds for any mesh of a certified packing.
void check_mesh(const Mesh& m, const Domain& d, const Polygon_list& ps, double tau_rel, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(m.particles, ps.count());
  ASSERT_EQ(m.cells(), m.particles + m.voids);
  // Areas: cells tile the welded domain exactly; the welded domain differs from the
  // domain only by the slivers closed at boundary contacts.
  Q cells = 0;
  for (std::size_t c = 0; c < m.cells(); ++c) {
    const Q a = exact_twice_area(m.points, m.cell(c), m.cell_size(c));
    ASSERT_GT(a, 0) << "cell " << c << " is not counter-clockwise with positive area";
    cells += a;
  }
  Q welded_domain = 0, domain = 0;
  for (std::size_t r = 0; r + 1 < m.boundary_first.size(); ++r)
    welded_domain += exact_twice_area(m.points, m.boundary_verts.data() + m.boundary_first[r],
                                      m.boundary_first[r + 1] - m.boundary_first[r]);
  for (const Region& g : d.regions) {
    domain += exact_twice_area(g.outer);
    for (const Ring& h : g.holes) domain += exact_twice_area(h);
  }
  EXPECT_EQ(cells, welded_domain) << "cells do not tile the welded domain exactly";
  // Far from the origin the coordinates resolve only tolerance_floor: the slivers closed
  // at boundary contacts are that wide.
  double perim = 0;
  for (std::size_t k = 0; k < ps.count(); ++k)
    for (int i = 0; i < ps.poly(k).n; ++i) perim += norm(ps.poly(k)[(i + 1) % ps.poly(k).n] - ps.poly(k)[i]);
  EXPECT_NEAR(CGAL::to_double(cells) / CGAL::to_double(domain), 1.0,
              std::max(1e-12, m.tolerance_floor * perim / d.area()));
  // Each particle is one cell with the particle's area; its vertices are its own plus
  // contact vertices within the tolerance of one of its edges.
  for (std::size_t k = 0; k < ps.count(); ++k) {
    const Poly_view p = ps.poly(k);
    double pa = 0;
    for (int i = 1; i + 1 < p.n; ++i) pa += cross(p[i] - p[0], p[i + 1] - p[0]);
    double pp = 0;
    for (int i = 0; i < p.n; ++i) pp += norm(p[(i + 1) % p.n] - p[i]);
    EXPECT_NEAR(m.area[k] / (0.5 * pa), 1.0, std::max(1e-12, m.tolerance_floor * pp / (0.5 * pa))) << "particle " << k;
    Vec2 c;
    for (int i = 0; i < p.n; ++i) c = c + p[i];
    c = (1.0 / p.n) * c;
    double r = 0;
    for (int i = 0; i < p.n; ++i) r = std::max(r, norm(p[i] - c));
    const double tau = std::max(tau_rel * r, m.tolerance_floor);
    int own = 0;
    for (std::size_t i = 0; i < m.cell_size(k); ++i) {
      const Vec2 v = m.points[m.cell(k)[i]];
      double best = 1e300;
      bool is_own = false;
      for (int e = 0; e < p.n; ++e) {
        best = std::min(best, dist_to_segment(v, p[e], p[(e + 1) % p.n]));
        is_own = is_own || norm(v - p[e]) <= tau;
      }
      own += is_own;
      EXPECT_LE(best, 2 * tau) << "particle " << k << " vertex " << i;
    }
    EXPECT_GE(own, p.n) << "particle " << k << " lost a vertex";
  }
  // Void cells are simple polygons.
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  for (std::size_t c = m.particles; c < m.cells(); ++c) {
    CGAL::Polygon_2<K> poly;
    for (std::size_t i = 0; i < m.cell_size(c); ++i) poly.push_back({m.points[m.cell(c)[i]].x, m.points[m.cell(c)[i]].y});
    ASSERT_TRUE(poly.is_simple()) << "void cell " << c - m.particles << " is not simple";
  }
  // Euler: V - E + F = 1 + C over the graph of all cell and boundary edges.
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  auto add_ring = [&](const std::uint32_t* ids, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t a = ids[i], b = ids[(i + 1) % n];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  };
  for (std::size_t c = 0; c < m.cells(); ++c) add_ring(m.cell(c), m.cell_size(c));
  std::size_t holes = 0;
  for (std::size_t r = 0; r + 1 < m.boundary_first.size(); ++r) {
    add_ring(m.boundary_verts.data() + m.boundary_first[r], m.boundary_first[r + 1] - m.boundary_first[r]);
    holes += m.boundary_ring[r].second > 0;
  }
  std::vector<std::uint32_t> parent(m.points.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  std::function<std::uint32_t(std::uint32_t)> find = [&](std::uint32_t x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  std::size_t comps = m.points.size();
  for (const auto& e : edges) {
    const std::uint32_t a = find(e.first), b = find(e.second);
    if (a != b) parent[a] = b, --comps;
  }
  // Faces: the cells, the holes, the outside (a domain of several regions has one
  // unbounded face too).
  const long F = static_cast<long>(m.cells() + holes + 1);
  EXPECT_EQ(static_cast<long>(m.points.size()) - static_cast<long>(edges.size()) + F, 1 + static_cast<long>(comps));
  // Porosity = 1 - density.
  double pa = 0, va = 0;
  for (std::size_t c = 0; c < m.cells(); ++c) (m.kind[c] == Mesh::particle ? pa : va) += m.area[c];
  EXPECT_NEAR(va / d.area(), 1 - pa / d.area(), std::max(1e-12, m.tolerance_floor * perim / d.area()));
}

struct Scene_case {
  std::string file, method;
  long max_particles;
};

class MeshScenes : public ::testing::TestWithParam<Scene_case> {};

TEST_P(MeshScenes, TilesTheDomainWithSimpleCells) {
  const Scene_case& p = GetParam();
  Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/" + p.file);
  sc.params.method = p.method;
  sc.params.max_particles = p.max_particles;
  const Polygon_list ps = packed(sc);
  const Mesh m = build_mesh(sc.domain, ps);
  check_mesh(m, sc.domain, ps, 1e-9, p.file);
  EXPECT_EQ(m.open_contacts, 0);
  EXPECT_GT(m.contacts.size(), ps.count());  // a front packing touches everywhere
}

INSTANTIATE_TEST_SUITE_P(Scenes, MeshScenes,
                         ::testing::Values(Scene_case{"paper/eb_circle.json", "closed", 3000},
                                           Scene_case{"paper/ib_horseshoe.json", "open", 3000},
                                           Scene_case{"paper/ib_circle.json", "closed", 3000},
                                           Scene_case{"hard/l_shape.json", "closed", 100000},
                                           Scene_case{"hard/horseshoe_domain.json", "open", 100000},
                                           Scene_case{"hard/holes_touching.json", "closed", 100000},
                                           Scene_case{"hard/hole_touching_outer.json", "open", 100000},
                                           Scene_case{"hard/far_offset.json", "closed", 100000},
                                           Scene_case{"hard/c_hole.json", "closed", 100000},
                                           Scene_case{"hard/triangles.json", "open", 100000},
                                           Scene_case{"hard/slivers.json", "closed", 100000}),
                         [](const ::testing::TestParamInfo<Scene_case>& i) {
                           std::string s = i.param.file.substr(i.param.file.find('/') + 1);
                           s = s.substr(0, s.find('.'));
                           return s + "_" + i.param.method;
                         });

}  // namespace
