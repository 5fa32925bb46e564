// The hard-case suite (data/hard/*.json, each with a note saying what must hold).
// Filtered and exact kernels, both forms: no exception, bounded, certified by the
// exact verifier (0 overlapping pairs, 0 outside), same output on a second run.
// Lattices must match their known counts. Fast mode is run too and its failures are
// counted and printed (that contrast is the point), not asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "afpack/io/outputs.h"
#include "scene_files.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"

using namespace afpack;

namespace {

const std::string hard = std::string(AFPACK_SOURCE_DIR) + "/data/hard/";

const std::vector<std::string> cases = scene_names(hard);

struct Param {
  std::string scene, method;
  Kernel_mode kernel;
};
std::string name_of(const ::testing::TestParamInfo<Param>& i) {
  return i.param.scene + "_" + i.param.method + "_" + to_string(i.param.kernel);
}
std::vector<Param> all_params() {
  std::vector<Param> v;
  for (const auto& s : cases)
    for (const char* m : {"closed", "open"})
      for (Kernel_mode k : {Kernel_mode::filtered, Kernel_mode::exact}) v.push_back({s, m, k});
  return v;
}

Scene load(const Param& p) {
  Scene s = load_scene(hard + p.scene + ".json");
  s.params.method = p.method;
  s.params.kernel = p.kernel;
  return s;
}

class HardCase : public ::testing::TestWithParam<Param> {};

// Independent count: cells of the pointy-top unit honeycomb through the origin whose six
// vertices lie in the (convex) domain.
long honeycomb_cells_inside(const Domain& d) {
  const Ring& r = d.regions[0].outer;
  auto inside = [&](Vec2 p) {
    for (std::size_t i = 0; i < r.size(); ++i)
      if (cross(r[(i + 1) % r.size()] - r[i], p - r[i]) < -1e-9) return false;
    return true;
  };
  long n = 0;
  for (int i = -40; i <= 40; ++i)
    for (int j = -40; j <= 40; ++j) {
      const Vec2 c{std::sqrt(3.0) * (i + 0.5 * j), 1.5 * j};
      bool all = true;
      for (int k = 0; k < 6 && all; ++k)
        all = inside(c + Vec2{std::cos((30 + 60 * k) * M_PI / 180), std::sin((30 + 60 * k) * M_PI / 180)});
      n += all;
    }
  return n;
}

}  // namespace

TEST_P(HardCase, CertifiedBoundedAndDeterministic) {
  const Param& p = GetParam();
  const Scene s = load(p);
  Packing a, b;
  ASSERT_NO_THROW(a = pack(s.domain, s.params));
  // Exact mode's second run uses Epeck throughout instead of interval-first placements:
  // the same bytes show both determinism and that the interval shortcut changes nothing.
  Pack_params pb = s.params;
  pb.interval_first = false;
  ASSERT_NO_THROW(b = pack(s.domain, pb));
  EXPECT_FALSE(a.stats.iteration_cap);
  const std::string wa = particles_wkt(a.particles);
  EXPECT_EQ(wa, particles_wkt(b.particles)) << "second run differs";
  if (p.kernel == Kernel_mode::exact) {
    EXPECT_GT(a.stats.interval_placements, 0);
    EXPECT_LE(a.stats.interval_fallbacks, a.stats.interval_placements);
    EXPECT_EQ(b.stats.interval_placements, 0);
  }
  const Verify_report r = verify_packing(s.domain, parse_wkt_particles(wa, "mem"));
  EXPECT_EQ(r.overlapping_pairs, 0) << r.to_json();
  EXPECT_EQ(r.outside, 0) << r.to_json();
  EXPECT_EQ(r.nonconvex, 0);
  EXPECT_GT(a.particles.count(), 0u);
  // Known answers (lattices): the open form builds the square lattice from the lowest
  // corner; the closed form grows the honeycomb from three cells at the domain's centre,
  // filling every lattice cell that fits in the domain.
  double area = 0;
  for (std::size_t i = 0; i < a.particles.count(); ++i) area += polygon_area(a.particles.poly(i));
  if (p.scene == "lattice_squares" && p.method == "open") {
    EXPECT_EQ(a.particles.count(), 100u);  // 10 x 10
    EXPECT_NEAR(area / s.domain.area(), 1.0, 1e-8);
  }
  if (p.scene == "honeycomb_hexagon" && p.method == "closed") {
    EXPECT_EQ(static_cast<long>(a.particles.count()), honeycomb_cells_inside(s.domain));
  }
  EXPECT_LE(area, s.domain.area() * (1 + 1e-12));
}

INSTANTIATE_TEST_SUITE_P(Suite, HardCase, ::testing::ValuesIn(all_params()), name_of);

// The paper scenes in exact mode, both forms: interval-first placements give the bytes
// of Epeck throughout (Issue 12's promise that exact mode's output did not change).
class PaperExact : public ::testing::TestWithParam<Param> {};
TEST_P(PaperExact, IntervalFirstIsEpeckBitForBit) {
  Scene s = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/paper/" + GetParam().scene + ".json");
  s.params.method = GetParam().method;
  s.params.kernel = Kernel_mode::exact;
  const Packing a = pack(s.domain, s.params);
  s.params.interval_first = false;
  const Packing b = pack(s.domain, s.params);
  EXPECT_GT(a.particles.count(), 0u);
  EXPECT_EQ(particles_wkt(a.particles), particles_wkt(b.particles));
  std::printf("%s %s: %ld interval placements, %ld fell back to Epeck\n", GetParam().scene.c_str(),
              GetParam().method.c_str(), a.stats.interval_placements, a.stats.interval_fallbacks);
}
std::vector<Param> paper_params() {
  std::vector<std::string> names;  // every scene in data/paper, in name order
  for (const auto& f : std::filesystem::directory_iterator(std::string(AFPACK_SOURCE_DIR) + "/data/paper"))
    if (f.path().extension() == ".json") names.push_back(f.path().stem().string());
  std::sort(names.begin(), names.end());
  std::vector<Param> v;
  for (const auto& sc : names)
    for (const char* m : {"closed", "open"}) v.push_back({sc, m, Kernel_mode::exact});
  return v;
}
INSTANTIATE_TEST_SUITE_P(Paper, PaperExact, ::testing::ValuesIn(paper_params()),
                         [](const ::testing::TestParamInfo<Param>& i) { return i.param.scene + "_" + i.param.method; });

TEST(HardCaseFast, FailuresAreCountedAndShown) {
  long total_over = 0, total_out = 0;
  std::printf("%-22s %-7s %9s %12s %8s %14s\n", "case", "form", "particles", "overlapping", "outside", "max penetration");
  for (const auto& c : cases)
    for (const char* m : {"closed", "open"}) {
      const Scene s = load({c, m, Kernel_mode::fast});
      Packing pk;
      ASSERT_NO_THROW(pk = pack(s.domain, s.params)) << c;
      EXPECT_FALSE(pk.stats.iteration_cap) << c;
      const Verify_report r = verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "mem"));
      std::printf("%-22s %-7s %9zu %12ld %8ld %14.3g\n", c.c_str(), m, pk.particles.count(), r.overlapping_pairs,
                  r.outside, r.max_penetration);
      total_over += r.overlapping_pairs;
      total_out += r.outside;
    }
  std::printf("fast mode total: %ld overlapping pairs, %ld outside\n", total_over, total_out);
  RecordProperty("fast_overlapping_pairs", static_cast<int>(total_over));
  RecordProperty("fast_outside", static_cast<int>(total_out));
}

// Alg. 4's grow bound (Pack_params::grow_bound, fit_impl.h): a grow attempt it excludes
// would have made exactly one placement, at lambda_u, that did not reach the line. So a
// packing is the same with the bound or without, and the placements it saves are the
// attempts it excluded. Scenes with fine curved holes, a curved non-convex hole, the
// paper's horseshoe, and the 300 holes; both forms, the fast and filtered kernels.
TEST(GrowBound, ChangesNoPackingAndSavesOnePlacementPerExcludedGrow) {
  const std::string data = std::string(AFPACK_SOURCE_DIR) + "/data/";
  long excluded = 0;
  for (const char* f : {"hard/fine_holes.json", "hard/c_hole.json", "paper/ib_horseshoe.json", "bench_holes300.json"})
    for (const char* method : {"closed", "open"})
      for (Kernel_mode k : {Kernel_mode::fast, Kernel_mode::filtered}) {
        Scene s = load_scene(data + f);
        s.params.method = method;
        s.params.kernel = k;
        s.params.grow_bound = false;
        const Packing every = pack(s.domain, s.params);
        s.params.grow_bound = true;
        const Packing bounded = pack(s.domain, s.params);
        const std::string what = std::string(f) + " " + method + " " + to_string(k);
        EXPECT_EQ(particles_wkt(every.particles), particles_wkt(bounded.particles)) << what;
        EXPECT_EQ(every.stats.grows_excluded, 0) << what;
        EXPECT_EQ(every.stats.fit_placements - bounded.stats.fit_placements, bounded.stats.grows_excluded) << what;
        EXPECT_EQ(every.stats.boundary_fits, bounded.stats.boundary_fits) << what;
        excluded += bounded.stats.grows_excluded;
      }
  EXPECT_GT(excluded, 5000);
}
