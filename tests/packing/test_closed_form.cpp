// The closed form on the bundled scenes: certified by the exact verifier, boundary
// fits really touch, deterministic, and every kernel mode runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "afpack/io/outputs.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"

using namespace afpack;

namespace {

const std::string data = std::string(AFPACK_SOURCE_DIR) + "/data/";

Verify_report certify(const Domain& d, const Particle_set& ps) {
  // Through the written text, as `afpack pack` does.
  return verify_packing(d, parse_wkt_particles(particles_wkt(ps), "mem"));
}

class PaperScene : public ::testing::TestWithParam<std::string> {};

// The particle-segment distance: a vertex of one against the other (a ring's vertex on
// the particle's edge, near a fine curved hole), in long double.
double particle_segment_distance(Poly_view v, Vec2 a, Vec2 b) {
  auto dist = [](Vec2 p, Vec2 a, Vec2 b) {
    const long double tx = (long double)b.x - a.x, ty = (long double)b.y - a.y;
    const long double px = (long double)p.x - a.x, py = (long double)p.y - a.y;
    long double u = (px * tx + py * ty) / (tx * tx + ty * ty);
    u = u < 0 ? 0 : (u > 1 ? 1 : u);
    return std::hypot(px - u * tx, py - u * ty);
  };
  long double best = HUGE_VALL;
  for (int k = 0; k < v.n; ++k)
    best = std::min({best, dist(v[k], a, b), dist(a, v[k], v[(k + 1) % v.n]), dist(b, v[k], v[(k + 1) % v.n])});
  return static_cast<double>(best);
}

}  // namespace

TEST_P(PaperScene, OpenFormIsCertifiedToo) {  // Fig. 17 and the data/ domains
  Scene s = load_scene(data + "paper/" + GetParam() + ".json");
  s.params.method = "open";
  const Packing pk = pack(s.domain, s.params);
  const Verify_report r = certify(s.domain, pk.particles);
  EXPECT_TRUE(r.certified()) << r.to_json();
  EXPECT_FALSE(pk.stats.iteration_cap);
  double area = 0;
  for (std::size_t i = 0; i < pk.particles.count(); ++i) area += polygon_area(pk.particles.poly(i));
  EXPECT_GT(area / s.domain.area(), GetParam() == "fig16_triangle" ? 0.5 : 0.6) << GetParam();
}

TEST_P(PaperScene, FilteredPackingIsCertifiedAndDense) {
  Scene s = load_scene(data + "paper/" + GetParam() + ".json");
  const Packing pk = pack(s.domain, s.params);
  const Verify_report r = certify(s.domain, pk.particles);
  EXPECT_EQ(r.overlapping_pairs, 0) << r.to_json();
  EXPECT_EQ(r.outside, 0) << r.to_json();
  EXPECT_EQ(r.nonconvex, 0);
  EXPECT_FALSE(pk.stats.iteration_cap);
  // The packing fills the domain: a front that stopped early would leave it sparse.
  double area = 0;
  for (std::size_t i = 0; i < pk.particles.count(); ++i) area += polygon_area(pk.particles.poly(i));
  EXPECT_GT(area / s.domain.area(), GetParam() == "fig16_triangle" ? 0.5 : 0.6) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Data, PaperScene,
                         ::testing::Values("fig16_triangle", "fig16_rectangle", "fig16_pentagon", "fig16_hexagon",
                                           "fig16_heptagon", "fig16_mixed", "ib_triangle", "ib_rectangle",
                                           "ib_horseshoe", "ib_circle", "eb_rectangle", "eb_circle",
                                           "eb_superellipse", "fig15_lifting_on", "fig15_lifting_off"));

// Alg. 4: fitted particles touch a boundary segment (its line or, beside a short segment
// of a fine curved ring, its end) to 1e-9 of their size; the secant steps reach that in
// a few placements per fit where halving took 30-45 (bench_holes300: 2.8 placements per
// fit on average, counting the fits that end at once, against about 8.2 with halving).
TEST(ClosedForm, BoundaryFitsTouchTheBoundary) {
  for (const char* name : {"paper/eb_circle", "paper/eb_superellipse", "paper/fig16_pentagon", "hard/fine_holes"}) {
    Scene s = load_scene(data + name + ".json");
    const Packing pk = pack(s.domain, s.params);
    const auto segs = s.domain.segments();
    long fitted = 0;
    for (std::size_t i = 0; i < pk.particles.count(); ++i) {
      if (!pk.particles.fitted[i]) continue;
      ++fitted;
      double best = HUGE_VAL;
      for (const Boundary_segment& b : segs) best = std::min(best, particle_segment_distance(pk.particles.poly(i), b.a, b.b));
      EXPECT_LE(best, 1e-9 * pk.particles.size[i]) << name << " particle " << i + 1;
    }
    EXPECT_GT(fitted, 5) << name;
    EXPECT_GT(pk.stats.boundary_fits, 0) << name;
    EXPECT_LT(pk.stats.fit_placements, 4 * pk.stats.boundary_fits) << name;
  }
}

// A hole's convex piece joins the front once a particle is placed against it (Fig. 4B):
// the particles after it go against the piece directly, around the hole. Before, each
// one crossed the hole, failed its fit and fell back again: as many fall-back placements
// as particles touching the holes (fine_holes: 61 for 53 closed, 43 for 47 open); now
// fewer than half as many.
TEST(ClosedForm, CurvedHolesJoinTheFront) {
  for (const char* method : {"closed", "open"}) {
    Scene s = load_scene(data + "hard/fine_holes.json");
    s.params.method = method;
    const Packing pk = pack(s.domain, s.params);
    EXPECT_TRUE(certify(s.domain, pk.particles).certified()) << method;
    std::vector<Boundary_segment> hole_segs;
    for (const Boundary_segment& b : s.domain.segments())
      if (b.ring > 0) hole_segs.push_back(b);
    long touching = 0;
    for (std::size_t i = 0; i < pk.particles.count(); ++i) {
      double best = HUGE_VAL;
      for (const Boundary_segment& b : hole_segs) best = std::min(best, particle_segment_distance(pk.particles.poly(i), b.a, b.b));
      touching += best <= 1e-9 * pk.particles.size[i];
    }
    EXPECT_GT(touching, 40) << method;  // 9 rings of 64 segments 0.25 long; particles 1-1.2
    EXPECT_LT(2 * pk.stats.wall_placements, touching) << method;
  }
}

TEST(ClosedForm, SameSceneAndSeedGiveByteIdenticalParticles) {
  Scene s = load_scene(data + "default.json");
  const std::string a = particles_wkt(pack(s.domain, s.params).particles);
  const std::string b = particles_wkt(pack(s.domain, s.params).particles);
  EXPECT_EQ(a, b);
  s.params.seed = 2;
  EXPECT_NE(a, particles_wkt(pack(s.domain, s.params).particles));
}

TEST(ClosedForm, AllKernelModesPackWithoutViolations) {
  Scene s = load_scene(data + "paper/ib_circle.json");
  s.params.max_particles = 400;
  for (Kernel_mode m : {Kernel_mode::fast, Kernel_mode::filtered, Kernel_mode::exact}) {
    s.params.kernel = m;
    const Packing pk = pack(s.domain, s.params);
    EXPECT_EQ(pk.particles.count(), 400u) << to_string(m);
    const Verify_report r = certify(s.domain, pk.particles);
    if (m != Kernel_mode::fast) {  // fast mode may fail by rounding; that is issue 5's count
      EXPECT_TRUE(r.certified()) << to_string(m) << " " << r.to_json();
      EXPECT_GT(pk.stats.exact_handoffs, 0);
    }
  }
}

TEST(ClosedForm, DomainSmallerThanAParticleTerminatesEmpty) {
  Scene s = parse_scene(R"({"domain": {"type": "rectangle", "width": 0.5, "height": 0.5},
     "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"fixed": 1}}})", "t", "");
  const Packing pk = pack(s.domain, s.params);
  EXPECT_EQ(pk.particles.count(), 0u);
}

TEST(ClosedForm, MaxParticlesIsHonoured) {
  Scene s = load_scene(data + "default.json");
  s.params.max_particles = 57;
  EXPECT_EQ(pack(s.domain, s.params).particles.count(), 57u);
}

TEST(Outputs, FailedRunLeavesThePreviousOutput) {
  const std::string dir = ::testing::TempDir() + "afpack_out_test";
  std::filesystem::remove_all(dir);
  {
    Staged_output o(dir);
    o.add("a.txt", "old");
    o.commit();
  }
  {
    Staged_output o(dir);
    o.add("a.txt", "new-but-incomplete");
    // destroyed without commit: a failed run
  }
  EXPECT_EQ(read_file(dir + "/a.txt"), "old");
  for (const auto& e : std::filesystem::directory_iterator(::testing::TempDir()))
    EXPECT_EQ(e.path().filename().string().find("afpack_out_test.partial"), std::string::npos);
  {
    Staged_output o(dir);
    o.add("a.txt", "new");
    o.commit();
  }
  EXPECT_EQ(read_file(dir + "/a.txt"), "new");
}

// A MULTIPOLYGON whose first polygon has no hole and whose second has one: "auto" grows
// the front around the first hole there (it asked for hole 0 of polygon 0 and stopped
// with "initial_front: hole 0 of polygon 0 does not exist"). Both polygons are filled
// (the second by the completeness pass) and the packing is certified.
TEST(ClosedForm, AutoStartFindsTheFirstPolygonWithAHole) {
  for (const char* front : {"", R"j(, "initial_front": {"type": "hole"})j"}) {
    SCOPED_TRACE(front);
    Scene s = parse_scene(std::string(R"j({"domain": {"wkt": "MULTIPOLYGON(((0 0,12 0,12 10,0 10,0 0)),((20 0,34 0,34 12,20 12,20 0),(25 4,29 4,29 8,25 8,25 4)))"},
       "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"distribution": "uniform", "min": 0.5, "max": 0.6}})j") +
                              front + "}",
                          "t", "");
    EXPECT_EQ(s.params.ib_region, 1);
    EXPECT_EQ(s.params.ib_hole, 0);
    const Packing pk = pack(s.domain, s.params);
    EXPECT_TRUE(certify(s.domain, pk.particles).certified());
    double left = 0, right = 0;  // particle area in each polygon
    for (std::size_t i = 0; i < pk.particles.count(); ++i) {
      const Poly_view v = pk.particles.poly(i);
      double a = 0;
      for (int k = 1; k + 1 < v.n; ++k) a += 0.5 * cross(v[k] - v[0], v[k + 1] - v[0]);
      (pk.particles.center[i].x < 16 ? left : right) += a;
    }
    EXPECT_GT(left / 120, 0.65);
    EXPECT_GT(right / (168 - 16), 0.65);
  }
}
