// Completeness (issue 8): the largest empty disc against a brute-force oracle, the local
// point location against the global exact test, the hashed grid against the dense one,
// and packings that must leave no room: every paper and hard scene over 10 seeds, the
// two front-death scenes over 20 seeds against the other form, and random scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "afpack/core/rng.h"
#include "afpack/domain/locator.h"
#include "afpack/io/outputs.h"
#include "scene_files.h"
#include "afpack/io/wkt.h"
#include "afpack/packing/grid.h"
#include "afpack/scene/scene.h"
#include "afpack/stats/empty_disc.h"
#include "afpack/verify/verify.h"

using namespace afpack;

namespace {

const std::string src = AFPACK_SOURCE_DIR;

Verify_report verify(const Scene& s, const Packing& p) {
  return verify_packing(s.domain, parse_wkt_particles(particles_wkt(p.particles), "mem"));
}

// Brute force: clearance at q over all particles and all boundary segments.
double brute_clearance(const Domain& d, const std::vector<Ring>& ps, Vec2 q) {
  const int side = domain_side(d, q);
  if (side <= 0) return -1;
  auto seg = [](Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 t = b - a;
    const double u = std::clamp(dot(p - a, t) / norm2(t), 0.0, 1.0);
    return norm(p - (a + u * t));
  };
  double g = HUGE_VAL;
  for (const auto& s : d.segments()) g = std::min(g, seg(q, s.a, s.b));
  for (const Ring& r : ps) {
    bool inside = true;
    double m = HUGE_VAL;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 a = r[i], b = r[(i + 1) % r.size()];
      inside = inside && cross(b - a, q - a) >= 0;
      m = std::min(m, seg(q, a, b));
    }
    g = std::min(g, inside ? 0.0 : m);
  }
  return g;
}

void check_led_against_brute(const std::string& scene, long max_particles) {
  Scene s = load_scene(src + "/data/" + scene);
  s.params.max_particles = max_particles;
  const Packing p = pack(s.domain, s.params);
  const auto rings = parse_wkt_particles(particles_wkt(p.particles), "mem");
  const Verify_report r = verify_packing(s.domain, rings);
  Vec2 lo, hi;
  s.domain.bbox(lo, hi);
  double best = 0;
  const int n = 160;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      best = std::max(best, brute_clearance(s.domain, rings, {lo.x + (hi.x - lo.x) * i / n, lo.y + (hi.y - lo.y) * j / n}));
  // The grid's max is a lower bound on the true one, which the reported bounds hold.
  EXPECT_GE(r.led_upper, best) << scene;
  EXPECT_GE(r.led_radius, best - r.led_tolerance - 1e-12) << scene;
  EXPECT_LE(r.led_radius, r.led_upper);
  EXPECT_LE(r.led_upper - r.led_radius, r.led_tolerance * 1.01 + 1e-9);
  // The disc reported is empty.
  EXPECT_GE(brute_clearance(s.domain, rings, r.led_centre), r.led_radius - 1e-12) << scene;
}

}  // namespace

TEST(EmptyDisc, EmptySquareAndCircleHaveTheirInradius) {
  for (const char* text : {R"({"domain": {"type": "rectangle", "width": 10, "height": 6}, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"fixed": 1}}})",
                           R"({"domain": {"type": "regular", "vertices": 12, "radius": 5}, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"fixed": 1}}})"}) {
    const Scene s = parse_scene(text, "mem", ".");
    const Verify_report r = verify_packing(s.domain, {});
    const double want = s.domain.regions[0].outer.size() == 4 ? 3.0 : 5 * std::cos(M_PI / 12);  // half height / apothem
    EXPECT_LE(r.led_radius, want + 1e-12);
    EXPECT_GE(r.led_upper, want - 1e-12);
    EXPECT_LE(r.led_upper - r.led_radius, r.led_tolerance + 1e-9);
  }
}

// A long strip of free space is a ridge of equal clearance (half the strip's height): a
// search to the tolerance would refine cells along all of it (3.9 M evaluations for 30
// particles in a 6000 x 150 box; fuzz_scene's timeout). The verifier's budget stops it with
// bounds that still hold the true value, 75.
TEST(EmptyDisc, LongFreeStripStopsAtTheBudgetWithCertifiedBounds) {
  Scene s = load_scene(std::string(AFPACK_SOURCE_DIR) + "/tests/fuzz/regressions/scene/led_ridge_strip.json");
  s.params.max_particles = 30;
  const Packing pk = pack(s.domain, s.params);
  std::vector<Ring> rings;
  for (std::size_t i = 0; i < pk.particles.count(); ++i) rings.emplace_back(pk.particles.poly(i).p, pk.particles.poly(i).p + pk.particles.poly(i).n);
  ASSERT_EQ(rings.size(), 30u);
  const Verify_report r = verify_packing(s.domain, rings);
  EXPECT_TRUE(r.certified());
  EXPECT_FALSE(r.led_converged);
  EXPECT_LE(r.led_evaluations, 100000 + 16 * 30 + 4096);
  EXPECT_LE(r.led_radius, 75 + 1e-9);
  EXPECT_GE(r.led_upper, 75 - 1e-9);
  EXPECT_GT(r.led_radius, 74);  // the best found early is near the ridge
  EXPECT_GE(brute_clearance(s.domain, rings, r.led_centre), r.led_radius - 1e-12);
}

TEST(EmptyDisc, MatchesABruteForceOracle) {
  check_led_against_brute("paper/ib_horseshoe.json", 60);  // a partial packing: big voids
  check_led_against_brute("hard/l_shape.json", 1000000);
  check_led_against_brute("hard/holes_touching.json", 30);
  check_led_against_brute("hard/fine_holes.json", 3);  // far from particles: the boundary in growing discs
}

TEST(DomainLocator, AgreesWithTheGlobalExactTest) {
  for (const char* f : {"hard/horseshoe_domain.json", "hard/holes_touching.json", "hard/hole_touching_outer.json",
                        "paper/ib_horseshoe.json", "hard/c_hole.json", "hard/collinear_vertices.json"}) {
    const Scene s = load_scene(src + "/data/" + f);
    const Domain_locator loc(s.domain, 2.4);
    Rng rng(7);
    Vec2 lo, hi;
    s.domain.bbox(lo, hi);
    long n = 0;
    // Random points, and every vertex and edge midpoint (on the boundary).
    for (int i = 0; i < 20000; ++i) {
      const Vec2 q{lo.x - 1 + (hi.x - lo.x + 2) * rng.uniform01(), lo.y - 1 + (hi.y - lo.y + 2) * rng.uniform01()};
      ASSERT_EQ(loc.side(q), domain_side(s.domain, q)) << f << " at " << q.x << " " << q.y;
      ++n;
    }
    for (const auto& b : s.domain.segments()) {
      EXPECT_EQ(loc.side(b.a), 0) << f;
      const Vec2 m = 0.5 * (b.a + b.b);
      EXPECT_EQ(loc.side(m), domain_side(s.domain, m)) << f;
      // Points on the same horizontal line as a vertex (degenerate connectors).
      for (double dx : {-0.5, 0.5}) {
        const Vec2 q{b.a.x + dx, b.a.y};
        EXPECT_EQ(loc.side(q), domain_side(s.domain, q)) << f;
      }
    }
    EXPECT_GT(n, 0);
  }
}

// Rows of cell centres through hole vertices (a row of circular holes' top vertices, as
// in the 300-hole benchmark): the construction detours around them instead of taking the
// global test, and agrees with it everywhere; a hole vertex exactly on a centre still
// takes the global test (that centre is on the boundary).
TEST(DomainLocator, DetoursAroundRowsThroughVertices) {
  const double h = 2.4;
  Domain box;
  box.regions.push_back({{{0, 0}, {24, 0}, {24, 24}, {0, 24}}, {}});
  const Domain_locator box_loc(box, h);
  const Cell_index& ci = box_loc.grid().index();  // the cells depend on the bbox only
  auto diamond = [&](Vec2 c, Vec2 half) { return Ring{{c.x, c.y - half.y}, {c.x - half.x, c.y}, {c.x, c.y + half.y}, {c.x + half.x, c.y}}; };
  {
    Domain d = box;
    for (int k = 0; k < 3; ++k) {
      // Left and right vertices on row 2 + 3k's centre line, between two centres; the top
      // vertex on the centre line of the row above.
      const Vec2 c{ci.centre(2 + 3 * k, 2 + 3 * k).x + 0.37 * h, ci.centre(0, 2 + 3 * k).y};
      d.regions[0].holes.push_back(diamond(c, {1.1 * h, ci.centre(0, 3 + 3 * k).y - c.y}));
    }
    d.validate("test");
    const Domain_locator loc(d, h);
    EXPECT_EQ(loc.global_centres(), 0);
    Rng rng(11);
    for (int i = 0; i < 20000; ++i) {
      const Vec2 q{-1 + 26 * rng.uniform01(), -1 + 26 * rng.uniform01()};
      ASSERT_EQ(loc.side(q), domain_side(d, q)) << q.x << " " << q.y;
    }
    for (int iy = 0; iy < ci.ny(); ++iy)
      for (int ix = 0; ix < ci.nx(); ++ix) {
        const Vec2 q = ci.centre(ix, iy);
        ASSERT_EQ(loc.side(q), domain_side(d, q)) << ix << " " << iy;
      }
    for (const Ring& r : d.regions[0].holes)
      for (Vec2 p : r)
        for (double dx : {-0.3, 0.0, 0.3}) ASSERT_EQ(loc.side(p + Vec2{dx, 0}), domain_side(d, p + Vec2{dx, 0}));
  }
  // A hole with a vertex exactly on a centre: that centre is on the boundary.
  Domain d = box;
  const Vec2 v = ci.centre(8, 2);
  d.regions[0].holes.push_back({v, v + Vec2{1, -1}, v + Vec2{2, 0}, v + Vec2{1, 1}});
  d.validate("test");
  const Domain_locator loc(d, h);
  EXPECT_GE(loc.global_centres(), 1);
  EXPECT_EQ(loc.side(v), 0);
  Rng rng(12);
  for (int i = 0; i < 5000; ++i) {
    const Vec2 q{-1 + 26 * rng.uniform01(), -1 + 26 * rng.uniform01()};
    ASSERT_EQ(loc.side(q), domain_side(d, q)) << q.x << " " << q.y;
  }
}

TEST(ParticleGrid, HashedAndDenseReportTheSameNeighbours) {
  Particle_grid dense, hashed;
  dense.init({0, 0}, {100, 100}, 1.0, 1 << 20);
  hashed.init({0, 0}, {100, 100}, 1.0, 16);  // forces the hashed mode
  ASSERT_TRUE(dense.dense());
  ASSERT_FALSE(hashed.dense());
  Rng rng(3);
  std::vector<Vec2> c;
  for (int i = 0; i < 5000; ++i) {
    c.push_back({100 * rng.uniform01() * rng.uniform01(), 100 * rng.uniform01()});
    dense.insert(i, c.back());
    hashed.insert(i, c.back());
  }
  for (int k = 0; k < 500; ++k) {
    const Vec2 q{100 * rng.uniform01(), 100 * rng.uniform01()};
    const double r = k % 50 == 0 ? 80.0 : 3 * rng.uniform01();  // some boxes wider than the occupied cells
    std::set<int> a, b;
    dense.query(q, r, [&](int id) { a.insert(id); });
    hashed.query(q, r, [&](int id) { b.insert(id); });
    ASSERT_EQ(a, b);
    for (int i = 0; i < 5000; ++i)  // complete: every centre within the box is reported
      if (std::fabs(c[i].x - q.x) <= r && std::fabs(c[i].y - q.y) <= r) {
        ASSERT_TRUE(a.count(i));
      }
  }
}

// Removing particles (the heuristics' grid of active sources): every query reports the
// full grid's particles less the removed ones, in the full grid's order, dense and hashed.
TEST(ParticleGrid, RemoveKeepsTheOthersInOrder) {
  for (const std::int64_t cells : {std::int64_t(1) << 20, std::int64_t(16)}) {
    Particle_grid full, part;
    full.init({0, 0}, {50, 50}, 1.0, cells);
    part.init({0, 0}, {50, 50}, 1.0, cells);
    Rng rng(5);
    std::vector<Vec2> c;
    std::vector<char> gone;
    for (int i = 0; i < 3000; ++i) {
      c.push_back({50 * rng.uniform01(), 50 * rng.uniform01() * rng.uniform01()});
      full.insert(i, c.back());
      part.insert(i, c.back());
      gone.push_back(0);
      // Remove older ones as we go, some twice (a no-op), heads and middles of cell lists.
      if (i % 3 == 2) {
        const int j = static_cast<int>(rng.uniform01() * i);
        part.remove(j, c[j]);
        gone[j] = 1;
      }
    }
    for (int k = 0; k < 300; ++k) {
      const Vec2 q{50 * rng.uniform01(), 50 * rng.uniform01()};
      const double r = k % 30 == 0 ? 40.0 : 3 * rng.uniform01();
      std::vector<int> want, got;
      full.query(q, r, [&](int id) {
        if (!gone[id]) want.push_back(id);
      });
      part.query(q, r, [&](int id) { got.push_back(id); });
      ASSERT_EQ(got, want) << (cells > 16 ? "dense" : "hashed") << " query " << k;
    }
  }
}

// Every paper and hard scene, 10 seeds, both forms, filtered: certified and no room left
// (largest empty disc below the smallest circumradius, to find_room's resolution).
TEST(SeedSweep, PaperAndHardScenesLeaveNoRoom) {
  std::vector<std::string> scenes;
  for (const char* folder : {"paper", "hard"})
    for (const auto& f : scene_names(src + "/data/" + folder)) scenes.push_back(folder + ("/" + f));
  double worst = 0;
  std::string worst_at;
  for (const auto& f : scenes)
    for (const char* m : {"closed", "open"})
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        Scene s = load_scene(src + "/data/" + f + ".json");
        s.params.method = m;
        s.params.kernel = Kernel_mode::filtered;
        s.params.seed = seed;
        const Packing p = pack(s.domain, s.params);
        const Verify_report r = verify(s, p);
        const double rmin = smallest_circumradius(s.params.particles);
        ASSERT_TRUE(r.certified()) << f << " " << m << " seed " << seed << r.to_json();
        EXPECT_FALSE(p.stats.room_left) << f << " " << m << " seed " << seed;
        EXPECT_LT(r.led_radius, rmin * (1 + room_resolution)) << f << " " << m << " seed " << seed << " " << r.led_json();
        if (r.led_radius / rmin > worst) worst = r.led_radius / rmin, worst_at = f + " " + m + " " + std::to_string(seed);
      }
  std::printf("largest empty disc / smallest circumradius, worst: %.4f (%s)\n", worst, worst_at.c_str());
}

// The two front deaths of issue 8: within 0.03 of the other form's density, over 20
// seeds, in filtered and exact.
TEST(SeedSweep, FrontDeathScenesMatchTheOtherForm) {
  for (const char* f : {"c_hole", "elongated_wide_sizes"})
    for (Kernel_mode k : {Kernel_mode::filtered, Kernel_mode::exact})
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        double dens[2];
        int i = 0;
        for (const char* m : {"closed", "open"}) {
          Scene s = load_scene(src + "/data/hard/" + std::string(f) + ".json");
          s.params.method = m;
          s.params.kernel = k;
          s.params.seed = seed;
          const Packing p = pack(s.domain, s.params);
          double a = 0;
          for (std::size_t j = 0; j < p.particles.count(); ++j) a += polygon_area(p.particles.poly(j));
          dens[i++] = a / s.domain.area();
          EXPECT_FALSE(p.stats.room_left);
        }
        EXPECT_NEAR(dens[0], dens[1], 0.03) << f << " " << to_string(k) << " seed " << seed;
      }
}

namespace {

// Random scenes from our own generator: circles, stars and polygons, with C-shaped,
// polygonal or circular holes; regular, rectangular (aspect <= 4) and random convex
// shapes; size ratios up to 5. Scene t of the sequence drawn from rng, packed by `method`
// ("": the closed and open forms in turn), with the extra scene keys `extra`.
std::string random_scene(Rng& rng, int t, const std::string& method = "", const std::string& extra = "") {
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6f", v);
    return std::string(b);
  };
  auto ring = [&](const std::vector<Vec2>& p) {
    std::string s = "(";
    for (std::size_t i = 0; i <= p.size(); ++i) s += (i ? ", " : "") + num(p[i % p.size()].x) + " " + num(p[i % p.size()].y);
    return s + ")";
  };
  const double R = 12 + 10 * rng.uniform01();
  std::string outer, hole;  // WKT rings
  const int kind = t % 3;
  {
    std::vector<Vec2> p;
    const int n = kind == 0 ? 48 : (kind == 1 ? 10 : 7);  // circle, star or polygon
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      const double rr = kind == 0 ? R : (kind == 1 ? (i % 2 ? 0.6 * R : R) : R * (0.8 + 0.2 * rng.uniform01()));
      p.push_back({rr * std::cos(a), rr * std::sin(a)});
    }
    outer = ring(p);
  }
  const int hk = (t / 3) % 4;  // none, C-shaped, polygonal, circular
  std::vector<Vec2> h;
  if (hk == 1) {
    const double r0 = 0.15 * R, r1 = 0.15 * R + 2.5, rot = 360 * rng.uniform01();
    for (int i = 0; i < 16; ++i) {
      const double a = (rot + 30 + 300.0 * i / 15) * M_PI / 180;
      h.push_back({r1 * std::cos(a), r1 * std::sin(a)});
    }
    for (int i = 0; i < 16; ++i) {
      const double a = (rot + 330 - 300.0 * i / 15) * M_PI / 180;
      h.push_back({r0 * std::cos(a), r0 * std::sin(a)});
    }
  } else if (hk == 2) {
    h = {{-0.2 * R, -0.1 * R}, {0.2 * R, -0.15 * R}, {0.1 * R, 0.2 * R}};
  } else if (hk == 3) {
    for (int i = 0; i < 24; ++i) h.push_back({0.2 * R * std::cos(2 * M_PI * i / 24), 0.2 * R * std::sin(2 * M_PI * i / 24)});
  }
  if (!h.empty()) hole = ", " + ring(h);
  const std::string dom = "{\"wkt\": \"POLYGON(" + outer + hole + ")\"}";
  const double smin = 0.5 + 0.5 * rng.uniform01(), ratio = 1 + 4 * rng.uniform01();
  const int sk = t % 4;
  const std::string shape = sk == 0   ? R"({"type": "regular", "vertices": )" + std::to_string(3 + t % 6) + "}"
                            : sk == 1 ? R"({"type": "rectangle", "aspect": )" + num(1 + 3 * rng.uniform01()) + "}"
                            : sk == 2 ? R"({"type": "random_convex", "min_vertices": 4, "max_vertices": 9})"
                                      : R"({"type": "regular", "vertices": 6, "fraction": 0.5}, {"type": "rectangle", "aspect": 2, "fraction": 0.5})";
  std::string text = "{\"domain\": " + dom +
                     ", \"particles\": {\"shapes\": [" + shape + "], \"size\": {\"distribution\": \"uniform\", \"min\": " +
                     num(smin) + ", \"max\": " + num(smin * ratio) + "}}, \"method\": \"" +
                     (method.empty() ? (t % 2 ? "open" : "closed") : method) + "\", \"seed\": " + std::to_string(t + 1) +
                     extra + "}";
  return text;
}

}  // namespace

// The random scenes, both forms: certified, and no room left.
TEST(RandomScenes, CertifiedAndComplete) {
  Rng rng(2026);
  for (int t = 0; t < 24; ++t) {
    const std::string text = random_scene(rng, t);
    const Scene s = parse_scene(text, "random scene " + std::to_string(t), ".");
    const Packing p = pack(s.domain, s.params);
    const Verify_report r = verify(s, p);
    const double rmin = smallest_circumradius(s.params.particles);
    ASSERT_TRUE(r.certified()) << text << r.to_json();
    EXPECT_FALSE(p.stats.iteration_cap) << text;
    EXPECT_FALSE(p.stats.room_left) << text;
    EXPECT_LT(r.led_radius, rmin * (1 + room_resolution)) << text << r.led_json();
    double a = 0;
    for (std::size_t j = 0; j < p.particles.count(); ++j) a += polygon_area(p.particles.poly(j));
    std::printf("scene %2d: %5zu particles, density %.3f, reseeds %3ld, led/rmin %.3f\n", t, p.particles.count(),
                a / s.domain.area(), p.stats.reseeds, r.led_radius / rmin);
  }
}

// Torres's heuristics on the same kind of scenes (lists of at most 150 polygons, random
// orientations kept, translation only): certified, two sources recorded per particle,
// every list polygon placed or discarded, and something placed.
TEST(RandomScenes, HeuristicsCertified) {
  Rng rng(4711);
  for (int t = 0; t < 16; ++t) {
    const std::string method = t % 2 ? "density" : "gravity";
    const std::string text = random_scene(rng, t, method, ", \"max_particles\": 150");
    const Scene s = parse_scene(text, "random scene " + std::to_string(t), ".");
    const Packing p = pack(s.domain, s.params);
    const Verify_report r = verify(s, p);
    ASSERT_TRUE(r.certified()) << text << r.to_json();
    ASSERT_EQ(p.sources.size(), p.particles.count()) << text;
    EXPECT_GT(p.particles.count(), 0u) << text;
    EXPECT_EQ(p.stats.list_polygons, static_cast<long>(p.particles.count()) + p.stats.discarded) << text;
    std::printf("%s scene %2d: %4zu particles, %4ld discarded\n", method.c_str(), t, p.particles.count(),
                p.stats.discarded);
  }
}

// --time-limit in a scene whose fronts die every few particles (hexagons of size 1 to 182
// in a radius-13 circle with a C-shaped hole: most candidates never fit, the packer
// reseeds 35 times). The limit was checked every 256 iterations of a front only, so a
// 50 ms limit ran the whole 0.2-0.3 s packing (fuzz_scene: 2 s limit, 10 s under ASan).
// Now it stops near the limit with a certified partial packing. The bound is 5x the
// limit (a functional bound, not a benchmark: the overrun is one 16-iteration granule).
TEST(TimeLimit, HoldsAcrossReseeds) {
  Scene s = load_scene(std::string(AFPACK_SOURCE_DIR) + "/tests/fuzz/regressions/scene/time_limit_reseeds.json");
  Pack_params full = s.params;
  const Packing all = pack(s.domain, full);
  ASSERT_FALSE(all.stats.time_limited);
  s.params.time_limit_s = 0.02;
  const Packing pk = pack(s.domain, s.params);
  if (all.stats.time_s < 0.1) GTEST_SKIP() << "the full packing took only " << all.stats.time_s << " s here";
  EXPECT_TRUE(pk.stats.time_limited);
  // A room sweep is not interrupted: the bound is a few sweeps past the limit, relative
  // to the machine (under ASan everything here is about 15 times slower).
  EXPECT_LT(pk.stats.time_s, std::max(0.1, 0.05 * all.stats.time_s));
  EXPECT_LT(pk.particles.count(), all.particles.count());
  const Verify_report r = verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "mem"));
  EXPECT_TRUE(r.certified());
}

// --time-limit in a heuristic: a density packing in exact arithmetic against a finely
// tessellated circle spends about 60 ms per polygon (every wall pair near the polygons
// is evaluated), and the limit was checked every 64 polygons only, so a list of 30 ran
// to the end (fuzz_scene: 10 s under ASan with a 2 s limit). Now it is checked before
// every polygon; the bound is a functional one (a few polygons past the limit).
TEST(TimeLimit, HoldsInTheHeuristics) {
  Scene s = load_scene(std::string(AFPACK_SOURCE_DIR) +
                       "/tests/fuzz/regressions/scene/density_exact_curved_time_limit.json");
  const Packing all = pack(s.domain, s.params);
  ASSERT_FALSE(all.stats.time_limited);
  if (all.stats.time_s < 0.5) GTEST_SKIP() << "the full packing took only " << all.stats.time_s << " s here";
  s.params.time_limit_s = 0.05;
  const Packing pk = pack(s.domain, s.params);
  EXPECT_TRUE(pk.stats.time_limited);
  EXPECT_LT(pk.stats.time_s, 0.4 * all.stats.time_s);
  EXPECT_LT(pk.particles.count(), all.particles.count());
  const Verify_report r = verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "mem"));
  EXPECT_TRUE(r.certified());
}
