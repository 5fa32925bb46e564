// Torres's gravity heuristic (seed 001, §4.1): every choice checked against an exact
// brute-force oracle over all source pairs, the first polygon in the corner, certified
// packings in a box, a holed concave domain and in layers, determinism, and the
// filtered and exact kernels agreeing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "afpack/io/outputs.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"
#include "gravity_oracle.h"

using namespace afpack;

namespace {

const char* kShapes = R"j("particles": {"shapes": [{"type": "regular", "vertices": 5, "jitter": 5, "fraction": 0.5},
    {"type": "regular", "vertices": 7, "jitter": 5, "fraction": 0.5}], "size": {"fixed": 5}})j";

Scene scene(const std::string& domain, int seed, const std::string& extra = "", const char* kernel = "filtered") {
  return parse_scene("{" + domain + ", " + kShapes + ", \"method\": \"gravity\", \"kernel\": \"" + kernel +
                         "\", \"seed\": " + std::to_string(seed) + extra + "}",
                     "t", "");
}
const std::string kBox = R"j("domain": {"type": "rectangle", "width": 40, "height": 40})j";
// An L-shaped container with a square hole: concave, holed.
const std::string kHoledL =
    R"j("domain": {"wkt": "POLYGON((0 0, 50 0, 50 20, 25 20, 25 45, 0 45, 0 0), (8 8, 16 8, 16 16, 8 16, 8 8))"})j";

double line_gap(Poly_view v, Vec2 a, Vec2 b) {
  const Vec2 t = b - a;
  double g = HUGE_VAL;
  for (int k = 0; k < v.n; ++k) g = std::min(g, std::fabs(cross(t, v[k] - a)) / norm(t));
  return g;
}

bool certified(const Scene& s, const Packing& pk) {
  return verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "m")).certified();
}

// Replays the list(s) and checks each polygon against the oracle: a placed one has no
// valid position lower than its own (beyond the tie band and rounding), a discarded one
// none. Layers: each layer's list in turn, under its container top.
void check_against_oracle(const Scene& s, const Packing& pk) {
  const auto& ps = pk.particles;
  std::vector<std::vector<Vec2>> placed;
  std::size_t k = 0;
  long discarded = 0, entries = 0;
  const Vec2 g = s.params.gravity;
  std::vector<Layer_params> layers = s.params.layers;
  const bool layered = !layers.empty();
  if (!layered) layers.push_back({s.params.particles, 0, 0});
  double lid = HUGE_VAL;  // the container's top (layers), from the domain's lowest point
  if (layered)
    for (const Region& rg : s.domain.regions)
      for (const Vec2& v : rg.outer) lid = std::min(lid, -dot(v, g));
  for (std::size_t li = 0; li < layers.size(); ++li) {
    // Torres's list: drawn until its area reaches the container's (a layer: its band's).
    const double target = layered ? band_area(s.domain, g, lid, lid + layers[li].height) : s.domain.area();
    if (layered) lid += layers[li].height;
    Particle_source src(layers[li].particles, s.params.seed + 1000003ull * li);
    for (double area = 0; area < target; ++entries) {
      Candidate c;
      src.next(c);
      area += polygon_area(c.view());
      c.shape += layers[li].shape_offset;
      const bool is_next =
          k < ps.count() && ps.shape[k] == c.shape && ps.angle_deg[k] == c.angle_deg && ps.size[k] == c.size;
      const long i = entries;
      if (is_next) {
        const double h = -dot(ps.center[k], g);
        const auto ans =
            oracle::lowest_valid_position(s.domain, placed, c.offsets, g, h - 1e-7 * (1 + std::fabs(h)), lid);
        EXPECT_FALSE(ans.found) << "polygon " << i << " (particle " << k << ") at height " << h
                                << ": a valid position lies lower, at " << ans.height << " (" << ans.c.x << ", "
                                << ans.c.y << ") touching sources " << ans.source_a << " and " << ans.source_b
                                << "; chosen (" << ps.center[k].x << ", " << ps.center[k].y << ")";
        const Poly_view v = ps.poly(k);
        placed.emplace_back(v.p, v.p + v.n);
        ++k;
      } else {
        const auto ans = oracle::lowest_valid_position(s.domain, placed, c.offsets, g, HUGE_VAL, lid);
        EXPECT_FALSE(ans.found) << "polygon " << i << " was discarded, but fits at height " << ans.height;
        ++discarded;
      }
    }
  }
  EXPECT_EQ(k, ps.count()) << "the list does not replay the packing";
  EXPECT_EQ(entries, pk.stats.list_polygons);
  EXPECT_EQ(discarded, pk.stats.discarded);
}

}  // namespace

TEST(Gravity, NoValidPositionIsLowerThanTheChosenOneInABox) {
  for (int seed : {1, 2}) {
    const Scene s = scene(kBox, seed);
    const Packing pk = pack(s.domain, s.params);
    ASSERT_GT(pk.particles.count(), 15u);
    EXPECT_GT(pk.stats.discarded, 0) << "the list (area = the box's) should not all fit";
    check_against_oracle(s, pk);
    EXPECT_TRUE(certified(s, pk));
  }
}

TEST(Gravity, NoValidPositionIsLowerInAHoledConcaveDomainWithSlantedGravity) {
  const Scene s = scene(kHoledL, 3, R"(, "gravity": [1, -2])");
  const Packing pk = pack(s.domain, s.params);
  ASSERT_GT(pk.particles.count(), 10u);
  check_against_oracle(s, pk);
  EXPECT_TRUE(certified(s, pk));
}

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

TEST(Gravity, LayersShareTheContainerAndConfineKeepsEachInItsBand) {
  const std::string layers = R"j("layers": [
      {"height": 20, "shapes": [{"type": "regular", "vertices": 5, "jitter": 5}], "size": {"fixed": 5}},
      {"height": 20, "shapes": [{"type": "regular", "vertices": 7, "jitter": 5}], "size": {"fixed": 3.5}}])j";
  auto layered = [&](bool confine) {
    return parse_scene("{" + kBox + ", " + layers + ", \"method\": \"gravity\", \"seed\": 2" +
                           (confine ? ", \"confine\": true" : "") + "}",
                       "t", "");
  };
  for (bool confine : {false, true}) {
    const Scene s = layered(confine);
    const Packing pk = pack(s.domain, s.params);
    EXPECT_TRUE(certified(s, pk));
    if (!confine) check_against_oracle(s, pk);  // smaller polygons later: the room floors must hold for them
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
    if (!confine) {
      EXPECT_TRUE(second_low);
    }
  }
}
