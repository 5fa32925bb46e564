// VEM diffusion on particle + void meshes: the patch test, convergence on Torres's
// problem with k = 1 (exact solution known), laminates against the Wiener means, and
// k_eff of packings inside the Hashin-Shtrikman bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "../mesh/mesh_fixtures.h"
#include "afpack/core/error.h"
#include "afpack/effects/effect.h"
#include "afpack/effects/vem.h"
#include "afpack/mesh/refine.h"
#include "sanitized.h"

#include <map>

using namespace afpack;
using namespace afpack::test;

namespace {

Scene unit_square(double size, std::uint64_t seed, int vertices = 6) {
  const std::string text = R"({"domain": {"type": "rectangle", "width": 1, "height": 1},
    "particles": {"shapes": [{"type": "regular", "vertices": )" + std::to_string(vertices) + R"(}],
                  "size": {"distribution": "uniform", "min": )" + std::to_string(size) + ", \"max\": " +
                           std::to_string(1.2 * size) + R"(}},
    "method": "open", "seed": )" + std::to_string(seed) + "}";
  return parse_scene(text, "test.json", ".");
}

Vem_problem dirichlet_all(const Mesh& m, double k, const std::function<double(double, double)>& g) {
  Vem_problem p;
  p.k.assign(m.cells(), k);
  p.fixed.assign(m.points.size(), 0);
  p.g.assign(m.points.size(), 0);
  for (std::uint32_t v : m.boundary_verts) p.fixed[v] = 1, p.g[v] = g(m.points[v].x, m.points[v].y);
  return p;
}

// Patch test: a linear solution is reproduced exactly (to rounding) on a packing mesh
// with non-convex voids, hanging nodes and slivers, with any constant conductivity.
TEST(Vem, PatchTestOnPackingMeshes) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const Scene sc = unit_square(0.04, seed, seed == 2 ? 5 : 6);
    const Mesh m = build_mesh(sc.domain, packed(sc));
    ASSERT_GT(m.voids, 100u);
    auto g = [](double x, double y) { return 1 + 2 * x - 3 * y; };
    const Vem_problem p = dirichlet_all(m, 2.5, g);
    const Vem_solution s = solve_vem(m, p);
    double worst = 0;
    for (std::size_t i = 0; i < m.points.size(); ++i) worst = std::max(worst, std::abs(s.u[i] - g(m.points[i].x, m.points[i].y)));
    EXPECT_LE(worst / 4.0, 1e-10) << "seed " << seed;  // relative to max |g| = 4
    for (std::size_t c = 0; c < m.cells(); ++c) {
      EXPECT_NEAR(s.grad[c].x, 2, 1e-8);
      EXPECT_NEAR(s.grad[c].y, -3, 1e-8);
    }
  }
}

// Torres's problem with k = 1: u = 16 x(1-x) y(1-y). Packings with the mean size halved
// four times; the L2 error of the projected solution falls at rate 2, the H1 seminorm
// error at rate 1.
TEST(Vem, ConvergesAtTheExpectedRates) {
  auto u = [](double x, double y) { return 16 * x * (1 - x) * y * (1 - y); };
  auto gu = [](double x, double y) { return Vec2{16 * (1 - 2 * x) * y * (1 - y), 16 * x * (1 - x) * (1 - 2 * y)}; };
  std::vector<double> h, l2, h1;
  std::printf("| size | cells | unknowns | L2 error | rate | H1 error | rate |\n|---|---|---|---|---|---|---|\n");
  for (double size = 0.08; size > 0.004; size /= 2) {
    const Scene sc = unit_square(size, 1);
    const Mesh m = build_mesh(sc.domain, packed(sc));
    Vem_problem p = dirichlet_all(m, 1, [](double, double) { return 0.0; });
    p.f = [](double x, double y) { return 32 * y * (1 - y) + 32 * x * (1 - x); };
    const Vem_solution s = solve_vem(m, p);
    double e0 = 0, e1 = 0;
    vem_errors(m, s, u, gu, e0, e1);
    h.push_back(size), l2.push_back(e0), h1.push_back(e1);
    const std::size_t k = h.size() - 1;
    std::printf("| %.4g | %zu | %ld | %.3e | %s | %.3e | %s |\n", size, m.cells(), s.unknowns, e0,
                k ? std::to_string(std::log(l2[k - 1] / e0) / std::log(2.0)).substr(0, 4).c_str() : "",
                e1, k ? std::to_string(std::log(h1[k - 1] / e1) / std::log(2.0)).substr(0, 4).c_str() : "");
  }
  // Least-squares slopes of log error against log size.
  auto slope = [&](const std::vector<double>& e) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double x = std::log(h[i]), y = std::log(e[i]);
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  };
  EXPECT_NEAR(slope(l2), 2.0, 0.3);
  EXPECT_NEAR(slope(h1), 1.0, 0.3);
}

nlohmann::json keff(const Mesh& m, const Domain& d, const std::string& direction, double kp, double kv, int refine = 0) {
  const nlohmann::json spec = {{"type", "effective_conductivity"}, {"direction", direction},
                               {"conductivity", {{"particle", kp}, {"void", kv}}}, {"refine", refine}};
  const auto e = parse_effect(spec, "effects[0]", "test.json", {});
  const Effect_context ctx{d, m, nullptr, nullptr};
  return nlohmann::json::parse(e->run(ctx, [](const std::string&) { return false; }).report_json);
}

// A laminate: particle strips [0, 0.25] and [0.5, 0.75] across the unit square, the
// voids between them. Across the layers k_eff is the harmonic mean, along them the
// arithmetic mean.
TEST(Vem, LaminateMatchesTheWienerMeans) {
  const Domain d = box_domain(0, 0, 1, 1);
  Polygon_list ps;
  ps.add(box(0, 0, 0.25, 1));
  ps.add(box(0.5, 0, 0.75, 1));
  const Mesh m = build_mesh(d, ps);
  ASSERT_EQ(m.voids, 2u);
  const double kp = 1, kv = 0.1;
  for (int refine : {0, 2}) {
    EXPECT_NEAR(keff(m, d, "x", kp, kv, refine)["k_eff"].get<double>(), 1 / (0.5 / kp + 0.5 / kv), 1e-10);
    EXPECT_NEAR(keff(m, d, "y", kp, kv, refine)["k_eff"].get<double>(), 0.5 * kp + 0.5 * kv, 1e-10);
  }
}

// Packings: k_eff between the Hashin-Shtrikman bounds, both directions. With the grains
// the better conductor (Torres's set-up: rock or soil grains, pore fluid) on the medium
// itself. With the voids the better conductor the medium alone exceeds the upper bound by
// 2-13 %: the void cells on either side of a contact share its vertex, and one nodal
// element per cell lets them exchange flux there as if connected. A conforming method
// only errs upwards, and the error shrinks with the elements: two levels of refinement
// ("refine": 2) bring it within the bounds, and each nested level lowers k_eff.
// Under AddressSanitizer (70 s there, 3 s in the plain build) the x direction only.
TEST(Vem, PackingsLieWithinHashinShtrikman) {
  const std::vector<const char*> dirs = test::kSanitized ? std::vector<const char*>{"x"} : std::vector<const char*>{"x", "y"};
  for (std::uint64_t seed : {1, 2, 3}) {
    const Scene sc = unit_square(0.03, seed, 4 + static_cast<int>(seed));
    const Mesh m = build_mesh(sc.domain, packed(sc));
    for (const char* dir : dirs)
      for (auto kk : {std::pair<double, double>{1, 0.1}, {1, 0.01}, {10, 1}, {1, 5}, {0.1, 1}}) {
        const bool voids_conduct = kk.second > kk.first;
        const int refine = voids_conduct ? 2 : 0;
        const nlohmann::json r = keff(m, sc.domain, dir, kk.first, kk.second, refine);
        const double k = r["k_eff"], lo = r["hashin_shtrikman"]["lower"], hi = r["hashin_shtrikman"]["upper"];
        std::printf("seed %d %s kp %g kv %g refine %d: %.4f in [%.4f, %.4f] phi_p %.3f\n", (int)seed, dir, kk.first,
                    kk.second, refine, k, lo, hi, r["fractions"]["particle"].get<double>());
        EXPECT_GE(k, lo) << "seed " << seed << " " << dir;
        EXPECT_LE(k, hi) << "seed " << seed << " " << dir;
        EXPECT_TRUE(r["within_hashin_shtrikman"].get<bool>());
        if (voids_conduct) {  // nested P1 spaces: refining never raises the energy
          const double k1 = keff(m, sc.domain, dir, kk.first, kk.second, 1)["k_eff"];
          EXPECT_LE(k, k1 * (1 + 1e-12)) << "seed " << seed << " " << dir;
        }
      }
  }
}

// The refined medium tiles every cell with its triangles, keeps the medium's points first,
// is conforming (each interior edge in two triangles, each boundary edge in one), and a
// linear solution and the laminate's Wiener means stay exact on it.
TEST(Vem, RefinedMediumIsAConformingTilingAndStaysExact) {
  const Scene sc = unit_square(0.05, 2, 5);
  const Mesh m = build_mesh(sc.domain, packed(sc));
  for (int L : {0, 1, 2}) {
    const Refined_mesh rm = refine_mesh(m, L);
    const Mesh& t = rm.mesh;
    ASSERT_EQ(static_cast<double>(t.cells()), refined_triangles(m, L));
    for (std::size_t i = 0; i < m.points.size(); ++i) ASSERT_EQ(t.points[i].x, m.points[i].x);
    std::vector<double> a(m.cells(), 0);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::size_t c = 0; c < t.cells(); ++c) {
      ASSERT_EQ(t.cell_size(c), 3u);
      ASSERT_GT(t.area[c], 0);
      EXPECT_EQ(t.kind[c], m.kind[rm.parent[c]]);
      a[rm.parent[c]] += t.area[c];
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t u = t.cell(c)[i], v = t.cell(c)[(i + 1) % 3];
        ++uses[{std::min(u, v), std::max(u, v)}];
      }
    }
    for (std::size_t c = 0; c < m.cells(); ++c) EXPECT_NEAR(a[c], m.area[c], 1e-12 * m.area[c] + 1e-18);
    std::size_t boundary_edges = 0;
    for (const auto& e : uses) {
      ASSERT_LE(e.second, 2);
      boundary_edges += e.second == 1;
    }
    EXPECT_EQ(boundary_edges, t.boundary_verts.size());  // every ring edge, and only those
    EXPECT_EQ(t.boundary_verts.size(), m.boundary_verts.size() << L);
    // Euler: V - E + F = 1 + holes for the triangles (F without the outer face).
    EXPECT_EQ(static_cast<long>(t.points.size()) - static_cast<long>(uses.size()) + static_cast<long>(t.cells()), 1);
    const auto lin = [](double x, double y) { return 0.3 + 2 * x - 0.7 * y; };
    const Vem_solution s = solve_vem(t, dirichlet_all(t, 2.5, lin));
    double err = 0;
    for (std::size_t i = 0; i < t.points.size(); ++i) err = std::max(err, std::fabs(s.u[i] - lin(t.points[i].x, t.points[i].y)));
    EXPECT_LT(err, 1e-10) << "refine " << L;
  }
}

// Holed, concave and touching-hole domains: the flood fill keeps holes and the outside
// out, every cell is tiled, and the refined boundary rings are exactly the edges used once.
TEST(Vem, RefinementOfHoledDomainsTilesEveryCell) {
  for (const char* name : {"paper/ib_circle", "paper/ib_horseshoe", "hard/holes_touching", "hard/hole_touching_outer",
                           "hard/slit", "hard/collinear_vertices"}) {
    Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/" + name + ".json");
    sc.params.max_particles = std::min(sc.params.max_particles, 400L);
    const Mesh m = build_mesh(sc.domain, packed(sc));
    const Refined_mesh rm = refine_mesh(m, 1);
    std::vector<double> a(m.cells(), 0);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::size_t c = 0; c < rm.mesh.cells(); ++c) {
      ASSERT_GT(rm.mesh.area[c], 0) << name;
      a[rm.parent[c]] += rm.mesh.area[c];
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t u = rm.mesh.cell(c)[i], v = rm.mesh.cell(c)[(i + 1) % 3];
        ++uses[{std::min(u, v), std::max(u, v)}];
      }
    }
    double total = 0, cells = 0;
    for (std::size_t c = 0; c < m.cells(); ++c) total += a[c], cells += m.area[c];
    EXPECT_NEAR(total, cells, 1e-9 * cells) << name;
    for (std::size_t c = 0; c < m.cells(); ++c) ASSERT_NEAR(a[c], m.area[c], 1e-9 * m.area[c] + 1e-15) << name << " cell " << c;
    std::size_t once = 0;
    for (const auto& e : uses) once += e.second == 1;
    EXPECT_EQ(once, rm.mesh.boundary_verts.size()) << name;
  }
}

TEST(Vem, BadEffectFieldsNameTheField) {
  auto msg = [](const nlohmann::json& j) {
    try {
      parse_effect(j, "effects[0]", "s.json", {"regular6"});
    } catch (const Input_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg({{"type", "difusion"}}).find("effects[0].type: unknown effect 'difusion'"), std::string::npos);
  EXPECT_NE(msg({{"type", "diffusion"}, {"boundary", {{"dirichlet", 0}}}, {"source", "x*"}}).find("effects[0].source: cannot parse"),
            std::string::npos);
  EXPECT_NE(msg({{"type", "diffusion"}, {"boundary", {{"dirichlet", 0}}}, {"sauce", 1}}).find("effects[0].sauce: unknown field"),
            std::string::npos);
  EXPECT_NE(msg({{"type", "diffusion"}, {"boundary", {{"dirichlet", 0}}}, {"conductivity", {{"void", -1}}}})
                .find("effects[0].conductivity.void: must be > 0"),
            std::string::npos);
  EXPECT_NE(msg({{"type", "diffusion"}, {"boundary", {{"dirichlet", 0}}}, {"conductivity", {{"shapes", {{"square", 2}}}}}})
                .find("conductivity.shapes.square: no such shape"),
            std::string::npos);
  EXPECT_NE(msg({{"type", "effective_conductivity"}, {"direction", "z"}}).find("effects[0].direction: must be"), std::string::npos);
  EXPECT_NE(msg({{"type", "diffusion"}}).find("effects[0].boundary: missing required field"), std::string::npos);
  EXPECT_NE(msg({{"type", "effective_conductivity"}, {"refine", 7}}).find("effects[0].refine:"), std::string::npos);
  EXPECT_NE(msg({{"type", "effective_conductivity"}, {"refine", 1.5}}).find("effects[0].refine: must be an integer"),
            std::string::npos);
}

}  // namespace

namespace {

// A mesh that cannot be solved on is an error naming the cell and why.
TEST(Vem, ZeroAreaCellIsAnErrorNamingIt) {
  const Domain d = box_domain(0, 0, 1, 1);
  Polygon_list ps;
  ps.add(box(0, 0, 0.5, 1));
  ps.add(box(0.5, 0, 1, 1));
  Mesh m = build_mesh(d, ps);
  ASSERT_EQ(m.voids, 0u);
  m.area[1] = 0;  // as a degenerate cell would have
  Vem_problem p;
  p.k.assign(m.cells(), 1);
  p.fixed.assign(m.points.size(), 1);
  p.g.assign(m.points.size(), 0);
  p.fixed[0] = 0;
  try {
    solve_vem(m, p);
    FAIL() << "no error";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("cell 1 (particle 1) has zero area"), std::string::npos) << e.what();
  }
  p.fixed.assign(m.points.size(), 0);
  m.area[1] = 0.5;
  EXPECT_THROW(solve_vem(m, p), Input_error);  // nothing fixed: no unique solution
}

}  // namespace

namespace {

// The square [0, 2]^2 (moved to `at`) as three cells: the triangle above a thin chevron,
// the rest, and the chevron void (v0 v1 v2 v3, its reflex tip v2 a distance delta above
// its outer tip v0, its arms up to the top edge): the void a certified packing left where
// two particles' corners stayed 1e-10 apart (there |Pi| was 5e9). v0 and v2 are the free
// nodes.
Mesh chevron_square(double delta, Vec2 at = {0, 0}) {
  Mesh m;
  m.points = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0.5}, {1.8, 2}, {1, 0.5 + delta}, {0.2, 2}};  // A B C D v0 v1 v2 v3
  for (Vec2& p : m.points) p = p + at;
  m.cell_verts = {6, 5, 7, /**/ 0, 1, 2, 5, 4, 7, 3, /**/ 4, 5, 6, 7};  // particles first, then the void
  m.cell_first = {0, 3, 10, 14};
  m.kind = {Mesh::particle, Mesh::particle, Mesh::void_cell};
  for (std::size_t c = 0; c < 3; ++c) {
    double a = 0;
    for (std::size_t i = 0; i < m.cell_size(c); ++i)
      a += cross(m.points[m.cell(c)[i]], m.points[m.cell(c)[(i + 1) % m.cell_size(c)]]);
    m.area.push_back(0.5 * a);
  }
  m.particles = 2, m.voids = 1;
  m.boundary_verts = {0, 1, 2, 5, 7, 3};
  m.boundary_first = {0, 6};
  m.boundary_ring = {{0, 0}};
  return m;
}

}  // namespace

// A chevron void has an ill-conditioned projector (|Pi| ~ arm / delta): the dofi-dofi
// stabilization grows like its square, 1e20 against the consistency part's 1e10, and a
// certified packing's diffusion stopped with "not positive definite". Such a cell is
// assembled as linear elements on its triangulation: the patch test holds to rounding,
// and the wide chevron keeps the virtual element.
TEST(Vem, ChevronVoidsPassThePatchTest) {
  for (double delta : {1e-2, 1e-6, 1e-10, 1e-12}) {
    const Mesh m = chevron_square(delta);
    ASSERT_GT(m.area[2], 0);
    auto g = [](double x, double y) { return 1 + 2 * x - 3 * y; };
    const Vem_problem p = dirichlet_all(m, 2.5, g);
    const Vem_solution s = solve_vem(m, p);
    EXPECT_EQ(s.triangulated_cells, delta < 1e-3 ? 1 : 0) << delta;
    // Rounding: the needle triangles' gradients are ~1/delta (the standard element:
    // off by 5e-4 at delta = 1e-6, not positive definite at 1e-10).
    const double tol = 1e-9 + 1e-15 / delta;
    for (int v : {4, 6}) EXPECT_NEAR(s.u[v], g(m.points[v].x, m.points[v].y), tol) << delta << " point " << v;
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_NEAR(s.grad[c].x, 2, tol) << delta;
      EXPECT_NEAR(s.grad[c].y, -3, tol) << delta;
    }
  }
}

// Refining a sliver far from the origin splits it at rounded midpoints, and a triangle can
// fold to nothing: an error naming the medium's cell, not the refined mesh's triangle.
TEST(Vem, RefinedSliverFoldingToNothingNamesItsCell) {
  const Mesh m = chevron_square(3e-11, {1e5, -2e5});
  ASSERT_GT(m.area[2], 0);
  try {
    refine_mesh(m, 2);
    FAIL() << "no error";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("a triangle of cell 2 (void 0) rounds to zero area"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(refine_mesh(chevron_square(3e-11), 2));  // at the origin it resolves
}

// A cell with many vertices (a void along a boundary finer than the particles) is
// assembled as linear elements on its triangulation, which couples each vertex to its
// few neighbours: the virtual element would couple every pair (n^2 entries, n^3 work; a
// void along a 20 000-vertex ring asked for 7 GB and did not finish). A disc of 3 000
// vertices inside a square, the four cells between them with 752 vertices each: the
// patch test holds, and the matrix has a few entries per unknown.
TEST(Vem, CellsWithManyVerticesStaySparseAndPassThePatchTest) {
  const int quarter = 750, n = 4 * quarter;
  Mesh m;
  const double pi = 3.141592653589793;
  for (int k = 0; k < 4; ++k) m.points.push_back({2 * std::cos(pi / 4 + k * pi / 2) * std::sqrt(2.0), 2 * std::sin(pi / 4 + k * pi / 2) * std::sqrt(2.0)});
  for (int i = 0; i < n; ++i) m.points.push_back({std::cos(pi / 4 + 2 * pi * i / n), std::sin(pi / 4 + 2 * pi * i / n)});
  auto on_disc = [&](int i) { return static_cast<std::uint32_t>(4 + (i % n + n) % n); };
  for (int i = 0; i < n; ++i) m.cell_verts.push_back(on_disc(i));  // the disc, CCW
  m.cell_first.push_back(static_cast<std::uint32_t>(m.cell_verts.size()));
  m.kind.push_back(Mesh::particle);
  for (int k = 0; k < 4; ++k) {  // corner k, corner k + 1, then the arc from k + 1 back to k
    m.cell_verts.push_back(static_cast<std::uint32_t>(k));
    m.cell_verts.push_back(static_cast<std::uint32_t>((k + 1) % 4));
    for (int j = quarter; j >= 0; --j) m.cell_verts.push_back(on_disc(k * quarter + j));
    m.cell_first.push_back(static_cast<std::uint32_t>(m.cell_verts.size()));
    m.kind.push_back(Mesh::void_cell);
  }
  for (std::size_t c = 0; c < m.cells(); ++c) {
    double a = 0;
    for (std::size_t i = 0; i < m.cell_size(c); ++i)
      a += cross(m.points[m.cell(c)[i]], m.points[m.cell(c)[(i + 1) % m.cell_size(c)]]);
    ASSERT_GT(a, 0) << "cell " << c;
    m.area.push_back(0.5 * a);
  }
  m.particles = 1, m.voids = 4;
  m.boundary_verts = {0, 1, 2, 3};
  m.boundary_first = {0, 4};
  m.boundary_ring = {{0, 0}};
  auto g = [](double x, double y) { return 1 + 2 * x - 3 * y; };
  const Vem_problem p = dirichlet_all(m, 2.5, g);
  const Vem_solution s = solve_vem(m, p);
  EXPECT_EQ(s.triangulated_cells, 5);
  EXPECT_EQ(s.unknowns, n);
  EXPECT_LE(s.nonzeros, 7 * s.unknowns);  // the virtual element: n^2 = 9e6 for the disc alone
  double worst = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i) worst = std::max(worst, std::abs(s.u[i] - g(m.points[i].x, m.points[i].y)));
  EXPECT_LE(worst, 1e-9);
  for (std::size_t c = 0; c < m.cells(); ++c) {
    EXPECT_NEAR(s.grad[c].x, 2, 1e-7) << "cell " << c;
    EXPECT_NEAR(s.grad[c].y, -3, 1e-7) << "cell " << c;
  }
}
