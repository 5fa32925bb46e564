// Torres's gravity and density heuristics (seed 001, §4.1-4.2): the first polygon in the
// corner, layers and confine, determinism, and the filtered and exact kernels agreeing. The exact
// brute-force oracle checks are in test_gravity_oracle.cpp (slow under the sanitizers).
#include <gtest/gtest.h>

#include <vector>

#include "gravity_fixtures.h"

using namespace afpack;
using namespace afpack::gravity_fixtures;

TEST(Gravity, FirstPolygonTouchesBothCornerWalls) {
  for (int seed : {1, 2, 3, 4}) {
    const Scene s = scene(kBox, seed);
    const Packing pk = pack(s.domain, s.params);
    ASSERT_GE(pk.particles.count(), 1u);
    // The two bottom corners are equally low; the tie goes to the smaller x.
    EXPECT_LE(line_gap(pk.particles.poly(0), {0, 0}, {40, 0}), 1e-9) << seed;
    EXPECT_LE(line_gap(pk.particles.poly(0), {0, 0}, {0, 40}), 1e-9) << seed;
  }
}

TEST(Gravity, DeterministicAndTheKernelsAgree) {
  const Scene s = scene(kBox, 5);
  const Packing a = pack(s.domain, s.params), b = pack(s.domain, s.params);
  EXPECT_EQ(particles_wkt(a.particles), particles_wkt(b.particles));
  const Scene e = scene(kBox, 5, "", "exact");
  const Packing x = pack(e.domain, e.params);
  ASSERT_EQ(x.particles.count(), a.particles.count());
  for (std::size_t i = 0; i < a.particles.count(); ++i)
    EXPECT_LE(norm(x.particles.center[i] - a.particles.center[i]), 1e-9) << i;
  EXPECT_TRUE(certified(e, x));
}

// The room floors a placement dirtied are computed on the idle core ahead of the walk
// (Pack_params::helper_thread) or all on the packer's thread: each floor once, with the
// same inputs, so the packings are the same bit for bit, in a box, a holed concave L with
// slanted gravity, a circle of 200 walls (many chunks), under a layer's lid, and with a
// wide size range (tiers).
TEST(Gravity, HelperThreadChangesNoPacking) {
  const std::string circle = R"j("domain": {"type": "circle", "radius": 22, "vertices": 200})j";
  const std::string layers = R"j("domain": {"type": "rectangle", "width": 40, "height": 40}, "layers": [
      {"height": 25, "shapes": [{"type": "regular", "vertices": 5, "jitter": 5}], "size": {"fixed": 3}}])j";
  struct Case {
    std::string domain, extra;
  };
  for (const Case& c : {Case{kBox, ""}, Case{kHoledL, R"(, "gravity": [0.3, -0.954])"}, Case{circle, ""}}) {
    for (int seed : {1, 2}) {
      Scene s = scene(c.domain, seed, c.extra);
      s.params.helper_thread = false;
      const Packing a = pack(s.domain, s.params);
      s.params.helper_thread = true;
      const Packing b = pack(s.domain, s.params);
      ASSERT_GT(a.particles.count(), 10u);
      EXPECT_EQ(particles_wkt(a.particles), particles_wkt(b.particles)) << c.domain << " seed " << seed;
      EXPECT_EQ(a.stats.room_sweeps, b.stats.room_sweeps);
      EXPECT_EQ(a.stats.room_evaluations, b.stats.room_evaluations);
      EXPECT_GT(a.stats.room_sweeps, 0);
    }
  }
  // Under a layer's lid, and with sizes 0.8-4 (tiers of keys, each with its batches).
  const std::string wide = R"j("domain": {"type": "rectangle", "width": 40, "height": 40}, "particles": {"shapes":
      [{"type": "regular", "vertices": 5}, {"type": "random_convex", "min_vertices": 4, "max_vertices": 8}],
      "size": {"distribution": "uniform", "min": 0.8, "max": 4}}, "max_particles": 300)j";
  for (const std::string& text : {layers, wide}) {
    Scene s = parse_scene("{" + text + R"(, "method": "gravity", "seed": 3})", "t", "");
    s.params.helper_thread = false;
    const Packing a = pack(s.domain, s.params);
    s.params.helper_thread = true;
    const Packing b = pack(s.domain, s.params);
    EXPECT_EQ(particles_wkt(a.particles), particles_wkt(b.particles));
    EXPECT_EQ(a.stats.room_evaluations, b.stats.room_evaluations);
    if (text == wide) {
      EXPECT_GE(a.stats.key_tiers, 3);
    }
  }
}

TEST(Gravity, LayersShareTheContainerAndConfineKeepsEachInItsBand) {
  auto layered = [&](bool confine, const std::string& method) {
    return parse_scene("{" + kBox + ", " + kTwoLayers + ", \"method\": \"" + method + "\", \"seed\": 2" +
                           (confine ? ", \"confine\": true" : "") + "}",
                       "t", "");
  };
  for (const std::string method : {"gravity", "density"})
  for (bool confine : {false, true}) {
    const Scene s = layered(confine, method);
    const Packing pk = pack(s.domain, s.params);
    EXPECT_TRUE(certified(s, pk));
    ASSERT_EQ(s.params.particles.shapes.size(), 2u);
    bool second_low = false;
    for (std::size_t i = 0; i < pk.particles.count(); ++i) {
      const Poly_view v = pk.particles.poly(i);
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (int j = 0; j < v.n; ++j) lo = std::min(lo, v[j].y), hi = std::max(hi, v[j].y);
      const int layer = pk.particles.shape[i];
      // Every layer stays below its top; confined, above its bottom too.
      EXPECT_LE(hi, layer == 0 ? 20 : 40) << i;
      if (confine && layer == 1) {
        EXPECT_GE(lo, 20) << i;
      }
      second_low = second_low || (layer == 1 && lo < 20 - 1e-9);
    }
    // Unconfined, small heptagons of the second layer fall into the first layer's gaps.
    if (!confine && method == "gravity") {
      EXPECT_TRUE(second_low);
    }
  }
}

TEST(Density, FirstPolygonGoesIntoACornerOfTheBox) {
  // Every candidate touches two walls: only a corner's two walls cut off a pocket, and
  // a smallest pocket wins.
  for (int seed : {1, 2, 3}) {
    const Scene s = scene(kBox, seed, R"(, "method": "density")");
    const Packing pk = pack(s.domain, s.params);
    ASSERT_GE(pk.particles.count(), 1u);
    const Poly_view v = pk.particles.poly(0);
    const Vec2 c[4] = {{0, 0}, {40, 0}, {40, 40}, {0, 40}};
    int touched = 0;
    for (int k = 0; k < 4; ++k) touched += line_gap(v, c[k], c[(k + 1) % 4]) <= 1e-9;
    EXPECT_EQ(touched, 2) << seed;
    EXPECT_EQ(pk.sources[0][0] < 0 && pk.sources[0][1] < 0, true) << seed;
  }
}

namespace {

// The density scenes of the tests that switch a mechanism off (the oracle) and on: a box,
// a holed concave L with slanted gravity, 160 smaller polygons in a circle of 120 walls
// (hundreds of pairs per polygon), random convex polygons of sizes 0.8-2.4, two layers.
std::vector<std::string> density_scenes() {
  const std::string circle = R"j("domain": {"type": "circle", "radius": 22, "vertices": 120},
      "particles": {"shapes": [{"type": "regular", "vertices": 6, "jitter": 5}], "size": {"fixed": 1.6}},
      "max_particles": 160)j";
  const std::string sizes = R"j("domain": {"type": "rectangle", "width": 30, "height": 24}, "particles": {"shapes":
      [{"type": "regular", "vertices": 5, "jitter": 5}, {"type": "random_convex", "min_vertices": 4, "max_vertices": 8}],
      "size": {"distribution": "uniform", "min": 0.8, "max": 2.4}}, "max_particles": 200)j";
  return {"{" + kBox + ", " + kShapes + R"(, "method": "density", "seed": 2})",
          "{" + kHoledL + ", " + kShapes + R"(, "method": "density", "gravity": [0.3, -0.954], "seed": 3})",
          "{" + circle + R"(, "method": "density", "seed": 4})",
          "{" + sizes + R"(, "method": "density", "seed": 7})",
          "{" + kBox + ", " + kTwoLayers + R"(, "method": "density", "seed": 5})"};
}

// Scene `text` packed with Pack_params::*flag off, then on.
std::pair<Packing, Packing> off_and_on(const std::string& text, bool Pack_params::*flag) {
  Scene s = parse_scene(text, "t", "");
  s.params.*flag = false;
  Packing a = pack(s.domain, s.params);
  s.params.*flag = true;
  return {std::move(a), pack(s.domain, s.params)};
}

}  // namespace

// Density's source pairs are evaluated by both threads (Pack_params::helper_thread) or
// by the packer's alone; their points go to the heap in the walk's order either way, so
// the packings are the same bit for bit.
TEST(Density, HelperThreadChangesNoPacking) {
  for (const std::string& text : density_scenes()) {
    const auto [a, b] = off_and_on(text, &Pack_params::helper_thread);
    ASSERT_GT(a.particles.count(), 10u) << text;
    EXPECT_EQ(particles_wkt(a.particles), particles_wkt(b.particles)) << text;
    EXPECT_EQ(a.stats.pairs_evaluated, b.stats.pairs_evaluated) << text;
    // Polygons of 16 pairs or more share them with the helper.
    EXPECT_GT(a.stats.pairs_evaluated + a.stats.pairs_without_room, 16 * static_cast<long>(a.particles.count())) << text;
  }
}

// The partner lists (Pack_params::partner_lists) meet the pairs a grid query per visit
// would, in its order: the same packing, each polygon linked to the same two sources in
// the same order (a pair found from its other source first swaps them), and the same
// pairs intersected; only dead pairs are no longer met.
TEST(Density, PartnerListsChangeNoPacking) {
  for (const std::string& text : density_scenes()) {
    const auto [a, b] = off_and_on(text, &Pack_params::partner_lists);
    ASSERT_GT(a.particles.count(), 10u) << text;
    EXPECT_EQ(particles_wkt(a.particles), particles_wkt(b.particles)) << text;
    EXPECT_EQ(a.sources, b.sources) << text;
    EXPECT_EQ(a.stats.pairs_evaluated, b.stats.pairs_evaluated) << text;
    EXPECT_LT(b.stats.pairs_without_room, a.stats.pairs_without_room) << text;
  }
}

TEST(Density, DeterministicCertifiedAndTheKernelsAgree) {
  for (const std::string& dom : {kBox, kHoledL}) {
    const Scene s = scene(dom, 6, R"(, "method": "density")");
    const Packing a = pack(s.domain, s.params), b = pack(s.domain, s.params);
    EXPECT_EQ(particles_wkt(a.particles), particles_wkt(b.particles));
    EXPECT_TRUE(certified(s, a));
    EXPECT_GT(a.particles.count(), 10u);
    const Scene e = scene(dom, 6, R"(, "method": "density")", "exact");
    const Packing x = pack(e.domain, e.params);
    ASSERT_EQ(x.particles.count(), a.particles.count());
    for (std::size_t i = 0; i < a.particles.count(); ++i)
      EXPECT_LE(norm(x.particles.center[i] - a.particles.center[i]), 1e-9) << i;
    EXPECT_TRUE(certified(e, x));
  }
}
