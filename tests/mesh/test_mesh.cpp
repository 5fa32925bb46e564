// The mesh of particles and voids: areas tile the domain, each particle is one cell,
// Euler's formula, known answers (lattice, honeycomb, hand-placed squares), kernel
// independence, and the hard domains.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <functional>
#include <set>

#include "afpack/io/wkt.h"
#include "afpack/mesh/mesh.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"
#include "mesh_fixtures.h"
#include "sanitized.h"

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
  // The welded boundary differs from the domain's by the slivers closed at boundary
  // contacts: each welded boundary vertex lies within dev_b of the domain's boundary
  // (dev_b: the largest such distance; boundary vertices never move, particle vertices
  // welded into its edges bend them), so the areas differ by at most dev_b times the
  // domain's perimeter; far from the origin, tolerance_floor times the particles'.
  double perim = 0;
  for (std::size_t k = 0; k < ps.count(); ++k)
    for (int i = 0; i < ps.poly(k).n; ++i) perim += norm(ps.poly(k)[(i + 1) % ps.poly(k).n] - ps.poly(k)[i]);
  double dperim = 0, dev_b = 0;
  std::vector<std::pair<Vec2, Vec2>> dsegs;
  for (const Region& g : d.regions) {
    auto add = [&](const Ring& r) {
      for (std::size_t i = 0; i < r.size(); ++i) dsegs.push_back({r[i], r[(i + 1) % r.size()]});
    };
    add(g.outer);
    for (const Ring& h : g.holes) add(h);
  }
  for (const auto& sg : dsegs) dperim += norm(sg.second - sg.first);
  for (std::uint32_t v : m.boundary_verts) {
    double best = 1e300;
    for (const auto& sg : dsegs) best = std::min(best, dist_to_segment(m.points[v], sg.first, sg.second));
    dev_b = std::max(dev_b, best);
  }
  const double sliver = std::max(m.tolerance_floor * perim, dev_b * dperim);
  const double domain_slack = std::max(1e-12, sliver / d.area());
  EXPECT_NEAR(CGAL::to_double(cells) / CGAL::to_double(domain), 1.0, domain_slack);
  // Each particle is one cell with the particle's area (to what its welds may change,
  // below); its vertices are its own plus contact vertices within the tolerance of one
  // of its edges.
  for (std::size_t k = 0; k < ps.count(); ++k) {
    const Poly_view p = ps.poly(k);
    double pa = 0;
    for (int i = 1; i + 1 < p.n; ++i) pa += cross(p[i] - p[0], p[i + 1] - p[0]);
    double pp = 0;
    for (int i = 0; i < p.n; ++i) pp += norm(p[(i + 1) % p.n] - p[i]);
    Vec2 c;
    for (int i = 0; i < p.n; ++i) c = c + p[i];
    c = (1.0 / p.n) * c;
    double r = 0;
    for (int i = 0; i < p.n; ++i) r = std::max(r, norm(p[i] - c));
    const double tau = std::max(tau_rel * r, m.tolerance_floor);
    int own = 0;
    double dev = 0;
    for (std::size_t i = 0; i < m.cell_size(k); ++i) {
      const Vec2 v = m.points[m.cell(k)[i]];
      double best = 1e300;
      bool is_own = false;
      for (int e = 0; e < p.n; ++e) {
        best = std::min(best, dist_to_segment(v, p[e], p[(e + 1) % p.n]));
        is_own = is_own || norm(v - p[e]) <= tau;
      }
      own += is_own;
      dev = std::max(dev, best);
      EXPECT_LE(best, 2 * tau) << "particle " << k << " vertex " << i;
    }
    EXPECT_GE(own, p.n) << "particle " << k << " lost a vertex";
    // The cell's area: moving vertex i by d_i changes a shoelace sum by at most
    // d_i (|e_i-1| + |e_i|) / 2 to first order, and a vertex inserted dev from an edge
    // adds at most dev |e| / 2: in all at most (d + dev) * perimeter, plus the second
    // order n (d + dev)^2 (d: the largest distance from a vertex to the cell's nearest).
    double moved = 0;
    for (int e = 0; e < p.n; ++e) {
      double near = 1e300;
      for (std::size_t i = 0; i < m.cell_size(k); ++i) near = std::min(near, norm(m.points[m.cell(k)[i]] - p[e]));
      moved = std::max(moved, near);
    }
    const double shift = moved + dev;
    EXPECT_NEAR(m.area[k] / (0.5 * pa), 1.0,
                std::max({1e-12, m.tolerance_floor * pp / (0.5 * pa), (shift * pp + p.n * shift * shift) / (0.5 * pa)}))
        << "particle " << k;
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
  EXPECT_NEAR(va / d.area(), 1 - pa / d.area(), domain_slack);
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
  // The widest weld allowed: its welds cross more often, and the contacts re-opened
  // leave particles that touch exactly unwelded (the case of the test above).
  Mesh_params wide;
  wide.weld_tolerance = 1e-2;
  const Mesh w = build_mesh(sc.domain, ps, wide);
  check_mesh(w, sc.domain, ps, 1e-2, p.file + " at 1e-2");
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
                                           Scene_case{"hard/slivers.json", "closed", 100000},
                                           Scene_case{"hard/swarm_holes.json", "open", 500}),
                         [](const ::testing::TestParamInfo<Scene_case>& i) {
                           std::string s = i.param.file.substr(i.param.file.find('/') + 1);
                           s = s.substr(0, s.find('.'));
                           return s + "_" + i.param.method;
                         });

}  // namespace

namespace {

std::size_t count_type(const Mesh& m, Contact_type t, bool boundary) {
  std::size_t n = 0;
  for (const Contact& c : m.contacts) n += c.type == t && (c.j < 0) == boundary;
  return n;
}

// Known answer: unit squares tiling [0, 10]^2 exactly. No void; 180 shared edges
// between squares, 162 diagonal neighbours touching at a corner (vertex-vertex), 40
// wall contacts (a corner square touches two walls).
TEST(MeshKnown, SquareLatticeHasNoVoids) {
  const Domain d = box_domain(0, 0, 10, 10);
  const Polygon_list ps = square_lattice(10);
  const Mesh m = build_mesh(d, ps);
  check_mesh(m, d, ps, 1e-9, "lattice");
  EXPECT_EQ(m.voids, 0u);
  EXPECT_EQ(count_type(m, Contact_type::edge_edge, false), 180u);
  EXPECT_EQ(count_type(m, Contact_type::edge_edge, true), 40u);
  EXPECT_EQ(count_type(m, Contact_type::vertex_vertex, false), 162u);
  EXPECT_EQ(m.contacts.size(), 382u);
  EXPECT_EQ(m.open_contacts, 0);
  // Edge-edge contacts carry the shared segment and its normal.
  for (const Contact& c : m.contacts) {
    if (c.type != Contact_type::edge_edge) continue;
    EXPECT_DOUBLE_EQ(norm(c.b - c.a), 1.0);
    EXPECT_NEAR(std::abs(dot(c.normal, c.b - c.a)), 0.0, 1e-15);
  }
}

// Known answer: the honeycomb in the hexagonal domain. Between lattice cells there is
// no void: every void touches the boundary or a boundary-fitted (off-lattice)
// particle; the shared edges between lattice cells are exactly the lattice neighbours
// (centres sqrt(3) apart).
TEST(MeshKnown, HoneycombVoidsOnlyAtTheBoundary) {
  Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/hard/honeycomb_hexagon.json");
  const Packing pk = pack(sc.domain, sc.params);
  const Polygon_list ps = to_list(pk.particles);
  const Mesh m = build_mesh(sc.domain, ps);
  check_mesh(m, sc.domain, ps, 1e-9, "honeycomb");
  // Lattice cells: unit size, centre on the pointy-top lattice through the origin.
  std::vector<char> lattice(ps.count(), 0);
  for (std::size_t i = 0; i < ps.count(); ++i) {
    const Vec2 c = pk.particles.center[i];
    const double r = c.y / 1.5, q = c.x / std::sqrt(3.0) - 0.5 * std::round(r);
    lattice[i] = std::abs(pk.particles.size[i] - 1) < 1e-12 && std::abs(r - std::round(r)) < 1e-6 &&
                 std::abs(q - std::round(q)) < 1e-6;
  }
  std::size_t neighbours = 0, lattice_edges = 0, n_lattice = 0;
  for (std::size_t i = 0; i < ps.count(); ++i) {
    n_lattice += lattice[i];
    for (std::size_t j = i + 1; j < ps.count(); ++j)
      neighbours += lattice[i] && lattice[j] &&
                    std::abs(norm(pk.particles.center[i] - pk.particles.center[j]) - std::sqrt(3.0)) < 1e-6;
  }
  EXPECT_GE(n_lattice, 100u);
  for (const Contact& c : m.contacts)
    lattice_edges += c.j >= 0 && lattice[c.i] && lattice[c.j] && c.type == Contact_type::edge_edge;
  EXPECT_EQ(lattice_edges, neighbours);
  EXPECT_GT(m.voids, 0u);
  for (std::size_t j = 0; j < m.voids; ++j) {
    bool off_lattice = false;
    const int node = m.graph.void_node(j);
    for (std::uint32_t k = m.graph.first[node]; k < m.graph.first[node + 1]; ++k) {
      const auto& l = m.graph.links[m.graph.adjacent[k]];
      const int other = l.a == node ? l.b : l.a;
      off_lattice = off_lattice || m.graph.kind(other) != Spaces_graph::particle || !lattice[other];
    }
    EXPECT_TRUE(off_lattice) << "void " << j << " lies between lattice cells";
  }
}

// Known answer by hand, in [0, 3]^2: A = [0,1]^2 in the corner, B = A shifted by 1 + g
// along x, C on top of A (touching exactly), D floating at [1.5, 2.5]^2. The void is
// one face (area 9 - 4 = 5) with D as a hole, so it is cut by two bridges into two
// simple cells. With g = 1e-3 A and B do not touch; with g = 1e-13 they are welded
// (edge-edge) and B's top-left corner touches C's bottom-right one (vertex-vertex).
TEST(MeshKnown, FourSquaresByHand) {
  const Domain d = box_domain(0, 0, 3, 3);
  for (double g : {1e-3, 1e-13}) {
    SCOPED_TRACE(g);
    Polygon_list ps;
    ps.add(box(0, 0, 1, 1));
    ps.add(box(1 + g, 0, 2 + g, 1));
    ps.add(box(0, 1, 1, 2));
    ps.add(box(1.5, 1.5, 2.5, 2.5));
    const Mesh m = build_mesh(d, ps);
    check_mesh(m, d, ps, 1e-9, "four squares");
    EXPECT_EQ(m.voids, 2u);
    EXPECT_EQ(m.bridges, 2);
    double va = 0;
    for (std::size_t c = m.particles; c < m.cells(); ++c) va += m.area[c];
    EXPECT_NEAR(va, 5.0, 1e-12);
    std::map<std::pair<int, int>, int> got;
    for (const Contact& c : m.contacts) ++got[{c.i, c.j}];
    std::map<std::pair<int, int>, int> want = {{{0, 2}, 1}, {{0, -1}, 2}, {{1, -1}, 1}, {{2, -1}, 1}};
    if (g < 1e-9) want[{0, 1}] = want[{1, 2}] = 1;  // B's corner is then 1e-13 from C's
    EXPECT_EQ(got, want);
    for (const Contact& c : m.contacts)
      if ((c.j >= 0 || c.i != 1) && !(c.i == 1 && c.j == 2)) {
        EXPECT_EQ(c.type, Contact_type::edge_edge) << c.i << "-" << c.j;
      }
    // Rattlers: fewer than two contacts (D always; B has the floor only when apart).
    std::vector<int> z(4, 0);
    for (const Contact& c : m.contacts) z[c.i]++, z[c.j < 0 ? c.i : c.j] += c.j >= 0;
    EXPECT_EQ(z[3], 0);
    EXPECT_EQ(z[1], g < 1e-9 ? 3 : 1);
  }
}

// Eight particles of a certified packing (cut out of a 1 065-particle one) meshed at the
// largest allowed tolerance, 1e-2: welds of that width cross, so contacts are re-opened
// (rollbacks), among them those of two triangles sharing a vertex exactly. Left as two
// points at one place, that vertex gave the void's bridges two targets in one direction
// ("mesh: internal: a bridge runs along an edge"); it is one point.
TEST(MeshKnown, AVertexSharedExactlyStaysOnePointWhenItsWeldsReopen) {
  const std::vector<Ring> rings = parse_wkt_particles(
      "POLYGON ((8.2348295350466 10.585520082478787, 8.737502906315019 9.020228958358242, 9.257254505906621 9.426480428106611, 8.655964905532839 10.63201717007391, 8.2348295350466 10.585520082478787))\n"
      "POLYGON ((9.928874432157123 10.40904169630203, 9.360926289378424 11.11667781527576, 8.851622280946362 10.865046323715386, 8.83966489816328 10.847575461692669, 8.74976235217157 10.62083439433491, 8.744191129092517 10.455130767847612, 9.02058608298333 10.011241036949139, 9.583748916994404 9.97094058975333, 9.917616941848596 10.359880757974057, 9.928874432157123 10.40904169630203))\n"
      "POLYGON ((8.904651446792924 11.54847475427587, 8.179107776740508 10.94637366437238, 8.303218279041168 10.59307080759686, 8.904651446792924 11.54847475427587))\n"
      "POLYGON ((8.93448666925468 11.360996343002197, 9.309235674177499 11.097549772567382, 9.636399100116426 11.21861615878964, 9.702051308594235 11.764446908887095, 9.110503303538843 11.904637289797652, 8.899626608922617 11.539780837083352, 8.899557652718787 11.529816148129171, 8.92982866660435 11.372347348403403, 8.93448666925468 11.360996343002197))\n"
      "POLYGON ((9.421162695005219 11.041626145786855, 9.93063251610721 10.67246215705724, 10.174206602261396 10.988219166328712, 9.922635719273572 11.38287122242095, 9.427924144667028 11.098984131365226, 9.421162695005219 11.041626145786855))\n"
      "POLYGON ((8.662438366022625 12.231781272144769, 8.344037249061408 11.65640505870737, 8.904651446792924 11.54847475427587, 8.662438366022625 12.231781272144769))\n"
      "POLYGON ((7.912202387400452 11.612965968984348, 7.824115643647868 11.283583961343387, 8.430564028110732 11.155047641229103, 8.48229749816455 11.495455227993242, 8.380503659052978 11.636899819226736, 8.258281196085191 11.702274458810143, 8.058649657007102 11.701734879931944, 7.912202387400452 11.612965968984348))\n"
      "POLYGON ((7.612426896557617 12.972539183674513, 7.614664169055328 11.57072339696557, 8.429713318849474 11.811228550180427, 7.612426896557617 12.972539183674513))\n",
      "test");
  Polygon_list ps;
  for (const Ring& r : rings) ps.add(r);
  const Domain d = box_domain(6.612426896557617, 8.020228958358242, 11.174206602261396, 13.972539183674513);
  ASSERT_TRUE(verify_packing(d, rings).certified());
  Mesh_params mp;
  mp.weld_tolerance = 1e-2;
  const Mesh m = build_mesh(d, ps, mp);
  check_mesh(m, d, ps, 1e-2, "shared vertex, wide welds");
  EXPECT_GT(m.rollbacks, 0);  // the path this case is for
  const Vec2 shared{8.904651446792924, 11.54847475427587};
  EXPECT_EQ(std::count(m.points.begin(), m.points.end(), shared), 1);
}

// A domain and a packing given as WKT, the packing certified first.
struct Wkt_packing {
  Domain d;
  std::vector<Ring> rings;
  Polygon_list ps;
};
Wkt_packing wkt_packing(const std::string& domain, const std::string& particles) {
  Wkt_packing w;
  w.d = parse_wkt_domain(domain, "test");
  w.d.validate("test");
  w.rings = parse_wkt_particles(particles, "test");
  for (const Ring& r : w.rings) w.ps.add(r);
  EXPECT_TRUE(verify_packing(w.d, w.rings).certified());
  return w;
}

// No void cell has vertices on both sides of `side` (< 0 and > 0): none runs from one
// polygon of the domain into another.
void expect_voids_on_one_side(const Mesh& m, const std::function<double(Vec2)>& side) {
  for (std::size_t c = m.particles; c < m.cells(); ++c) {
    bool below = false, above = false;
    for (std::size_t i = 0; i < m.cell_size(c); ++i) {
      const double f = side(m.points[m.cell(c)[i]]);
      below = below || f < 0;
      above = above || f > 0;
    }
    EXPECT_FALSE(below && above) << "void " << c - m.particles << " runs from one polygon into another";
  }
}

// Two polygons of a MULTIPOLYGON sharing a corner, a particle touching each: the crossing
// check found where a boundary segment starts in its welded ring by the point, which both
// rings hold, so it walked the other ring's sub-edges and stopped with "particle 0 cannot
// be meshed" (from a density packing of 87 particles; these two are enough).
TEST(MeshKnown, PolygonsSharingACornerMesh) {
  const Wkt_packing w = wkt_packing(
      "MULTIPOLYGON (((0 0, 14.64388745822681 0, 14.64388745822681 19.27919573199408, 0 19.27919573199408, 0 0)), "
      "((14.64388745822681 0, 35.29404916029064 0, 24.968968309258727 10.862082191857759, 14.64388745822681 0)))",
      "POLYGON ((14.617771111038298 0.5659533319062361, 14.64388745822681 2.4777946378405513, 12.83368872120799 3.0934242140977086, 11.688808028149715 1.5620629107700115, 12.791431583794985 0, 14.617771111038298 0.5659533319062361))\n"
      "POLYGON ((8.687529931284148 2.658760425955324, 6.5918174553665 4.812750114448502, 3.8956407557103447 3.485228527398763, 4.3250243915649715 0.510785377309646, 7.286574772392294 3.9968028886505635e-15, 8.687529931284148 2.658760425955324))\n");
  const Mesh m = build_mesh(w.d, w.ps);
  check_mesh(m, w.d, w.ps, 1e-9, "two polygons sharing a corner");
  EXPECT_EQ(m.open_contacts, 0);
  expect_voids_on_one_side(m, [](Vec2 v) { return v.x - 14.64388745822681; });
}

// Two boxes of a MULTIPOLYGON touching at a corner, a triangle in each with a vertex
// there: the outside of either box is one face with the other's at that point, so the
// check that each outside cycle is a face of the rotation system must let it pass
// through the other box (it failed there, and a certified packing of 499 particles in
// such a domain "cannot be meshed" at the default tolerance).
TEST(MeshKnown, PolygonsTouchingAtACornerWithParticlesThere) {
  const Wkt_packing w = wkt_packing("MULTIPOLYGON (((0 0, 10 0, 10 10, 0 10, 0 0)), ((10 10, 20 10, 20 20, 10 20, 10 10)))",
                                    "POLYGON ((10 10, 11 10.1, 10.5 11, 10 10))\n"
                                    "POLYGON ((10 10, 9 9.5, 9.8 9, 10 10))\n");
  const Mesh m = build_mesh(w.d, w.ps);
  check_mesh(m, w.d, w.ps, 1e-9, "two boxes touching at a corner");
  EXPECT_EQ(m.rollbacks, 0);
  EXPECT_EQ(std::count(m.points.begin(), m.points.end(), Vec2{10, 10}), 1);
  // A point of the lower box has x < 10 or y < 10; of the upper one, x > 10 or y > 10.
  expect_voids_on_one_side(m, [](Vec2 v) { return v.x < 10 || v.y < 10 ? -1.0 : (v.x > 10 || v.y > 10 ? 1.0 : 0.0); });
}

// A fine circle (6 000 vertices) is packed as its chords (domain/simplify.h), so the
// particles against the wall stop short of it by up to the chords' departure; with that
// as the boundary gap (as afpack pack sets it) each of them is welded to the wall: a
// boundary contact for every particle within half the gap, none beyond twice it (a
// brute-force gap over every segment), each contact's gap within the allowance.
TEST(MeshKnown, ParticlesAgainstChordsWeldToTheBoundaryTheyReplaced) {
  std::string wkt = "POLYGON((";
  for (int i = 0; i <= 6000; ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "%s%.17g %.17g", i ? ", " : "", 20 * std::cos(2 * M_PI * (i % 6000) / 6000),
                  20 * std::sin(2 * M_PI * (i % 6000) / 6000));
    wkt += b;
  }
  const Scene sc = parse_scene(R"({"domain": {"wkt": ")" + wkt + R"x())"}, "particles": {"shapes": [{"type": "regular", "vertices": 6}],)x"
                               R"( "size": {"distribution": "uniform", "min": 0.8, "max": 1.6}}, "method": "open", "max_particles": 400})",
                               "t", "");
  const Packing pk = pack(sc.domain, sc.params);
  ASSERT_GT(pk.stats.boundary_vertices_dropped, 5000);
  const double gap = pk.stats.boundary_max_deviation * (1 + 1e-6);
  const Polygon_list ps = to_list(pk.particles);
  Mesh_params mp;
  mp.boundary_gap = gap;
  const Mesh m = build_mesh(sc.domain, ps, mp), m0 = build_mesh(sc.domain, ps);
  check_mesh(m, sc.domain, ps, gap / 0.8, "fine circle, boundary gap");
  std::vector<char> contact(ps.count(), 0);
  long at0 = 0;
  for (const Contact& c : m.contacts)
    if (c.j < 0) {
      contact[c.i] = 1;
      EXPECT_LE(c.gap, gap);
    }
  for (const Contact& c : m0.contacts) at0 += c.j < 0;
  const auto segs = sc.domain.segments();
  long near = 0;
  for (std::size_t k = 0; k < ps.count(); ++k) {
    const Poly_view p = ps.poly(k);
    double g = HUGE_VAL;
    for (const Boundary_segment& s : segs) {
      for (int i = 0; i < p.n; ++i) g = std::min(g, dist_to_segment(p[i], s.a, s.b));
      for (int i = 0; i < p.n; ++i) g = std::min({g, dist_to_segment(s.a, p[i], p[(i + 1) % p.n])});
    }
    if (g <= 0.5 * gap) {
      EXPECT_TRUE(contact[k]) << "particle " << k << " at gap " << g;
    } else if (g > 2 * gap) {
      EXPECT_FALSE(contact[k]) << "particle " << k << " at gap " << g;
    }
    near += g <= 0.5 * gap;
  }
  EXPECT_GE(near, 8);
  // Without the gap few touch the wall (1 of the 44 welded with it, 2026-12-21).
  EXPECT_LT(4 * at0, std::count(contact.begin(), contact.end(), 1));
}

// Far from the origin a heuristic packing's touches are rounded and repaired (nudged
// apart by 4 ulps * 2^k of the coordinates), to gaps a relative tolerance does not see:
// at (1e5, -2e5) gaps up to 2e-9 between sliver triangles of size 1. The weld's floor
// covers the first six nudges (128 ulps of the largest coordinate): every pair that
// close is a contact, and none stays open. With 16 ulps, 151 of 467 contacts stayed
// open there and a chevron void between two corners 1.2e-10 apart was left.
TEST(MeshKnown, RepairedTouchesFarFromTheOriginWeld) {
  const Scene sc = parse_scene(R"({"domain": {"type": "rectangle", "width": 30, "height": 12, "origin": [100000, -200000]},
      "particles": {"shapes": [{"type": "polygon", "points": [[0, 0], [1, 0], [0.31, 0.042]]}, {"type": "regular", "vertices": 4}],
      "size": {"fixed": 1}}, "method": "gravity", "gravity": [0.18, -0.98], "max_particles": 150, "seed": 5})",
                               "t", "");
  const Packing pk = pack(sc.domain, sc.params);
  ASSERT_GT(pk.stats.rounding_repairs, 0);
  const Polygon_list ps = to_list(pk.particles);
  const Mesh m = build_mesh(sc.domain, ps);
  check_mesh(m, sc.domain, ps, 1e-9, "far from the origin");
  EXPECT_EQ(m.open_contacts, 0);
  EXPECT_EQ(m.rollbacks, 0);
  std::set<std::pair<int, int>> contact;
  for (const Contact& c : m.contacts) contact.insert({c.i, c.j});
  long close = 0;
  for (std::size_t a = 0; a < ps.count(); ++a)
    for (std::size_t b = a + 1; b < ps.count(); ++b) {
      const Poly_view p = ps.poly(a), q = ps.poly(b);
      double g = HUGE_VAL;
      for (int i = 0; i < p.n; ++i)
        for (int k = 0; k < q.n; ++k)
          g = std::min({g, dist_to_segment(p[i], q[k], q[(k + 1) % q.n]), dist_to_segment(q[k], p[i], p[(i + 1) % p.n])});
      if (g > 0.5 * m.tolerance_floor) continue;
      ++close;
      EXPECT_TRUE(contact.count({static_cast<int>(a), static_cast<int>(b)})) << a << " " << b << " at gap " << g;
    }
  EXPECT_GT(close, 100);
}

// Filtered (double filters, exact fallback) and exact-only predicates give the same
// mesh on the same packing, and the contact features agree with a brute-force
// rational oracle.
// Under AddressSanitizer (44 s there, 5 s in the plain build) 400 particles per scene.
TEST(MeshKernels, FilteredAndExactGiveTheSameMesh) {
  for (const char* f : {"paper/eb_circle.json", "hard/far_offset.json", "hard/collinear_vertices.json", "hard/tiny_edge.json"}) {
    SCOPED_TRACE(f);
    Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/" + f);
    sc.params.max_particles = kSanitized ? 400 : 1500;
    const Polygon_list ps = packed(sc);
    Mesh_params mp;
    const Mesh a = build_mesh(sc.domain, ps, mp);
    mp.kernel = Kernel_mode::exact;
    const Mesh b = build_mesh(sc.domain, ps, mp);
    ASSERT_EQ(a.cells(), b.cells());
    EXPECT_EQ(a.cell_verts, b.cell_verts);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_TRUE(a.points[i] == b.points[i]);
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (std::size_t i = 0; i < a.contacts.size(); ++i) {
      EXPECT_EQ(a.contacts[i].i, b.contacts[i].i);
      EXPECT_EQ(a.contacts[i].j, b.contacts[i].j);
      EXPECT_EQ(a.contacts[i].type, b.contacts[i].type);
    }
    // Oracle: particle pairs with an exact vertex-to-polygon distance <= tau.
    std::set<std::pair<int, int>> oracle, got;
    for (const Contact& c : a.contacts)
      if (c.j >= 0) got.insert({c.i, c.j});
    auto tau_of = [&](std::size_t k) {
      const Poly_view p = ps.poly(k);
      Vec2 c;
      for (int i = 0; i < p.n; ++i) c = c + p[i];
      c = (1.0 / p.n) * c;
      double r = 0;
      for (int i = 0; i < p.n; ++i) r = std::max(r, norm(p[i] - c));
      return std::max(1e-9 * r, a.tolerance_floor);
    };
    auto near = [&](Vec2 v, Vec2 s0, Vec2 s1, double T) {  // exact squared distance to the segment <= T
      const Q ux = Q(s1.x) - Q(s0.x), uy = Q(s1.y) - Q(s0.y), vx = Q(v.x) - Q(s0.x), vy = Q(v.y) - Q(s0.y);
      const Q L2 = ux * ux + uy * uy, t = ux * vx + uy * vy;
      if (t <= 0) return vx * vx + vy * vy <= Q(T);
      if (t >= L2) {
        const Q wx = Q(v.x) - Q(s1.x), wy = Q(v.y) - Q(s1.y);
        return wx * wx + wy * wy <= Q(T);
      }
      const Q c = ux * vy - uy * vx;
      return c * c <= Q(T) * L2;
    };
    for (std::size_t i = 0; i < ps.count(); ++i)
      for (std::size_t j = i + 1; j < ps.count(); ++j) {
        const Poly_view p = ps.poly(i), q = ps.poly(j);
        if (norm(p[0] - q[0]) > 10) continue;
        const double tau = std::min(tau_of(i), tau_of(j)), T = tau * tau;
        bool hit = false;
        for (int u = 0; u < p.n && !hit; ++u)
          for (int v = 0; v < q.n && !hit; ++v)
            hit = near(p[u], q[v], q[(v + 1) % q.n], T) || near(q[v], p[u], p[(u + 1) % p.n], T);
        if (hit) oracle.insert({static_cast<int>(i), static_cast<int>(j)});
      }
    EXPECT_EQ(got, oracle);
  }
}

}  // namespace
