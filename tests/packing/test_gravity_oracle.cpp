// Torres's gravity heuristic against an exact brute-force oracle over all source pairs
// (tests/support/gravity_oracle.cpp): every choice is the lowest valid position and every
// discarded polygon fits nowhere, in a box, a holed concave domain and in layers.
#include <gtest/gtest.h>

#include "gravity_fixtures.h"
#include "gravity_oracle.h"

using namespace afpack;
using namespace afpack::gravity_fixtures;

namespace {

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

TEST(Gravity, NoValidPositionIsLowerInLayersWithSmallerPolygonsLater) {
  // The room floors must hold for a later layer's smaller polygons too.
  const std::string layers = R"j("layers": [
      {"height": 20, "shapes": [{"type": "regular", "vertices": 5, "jitter": 5}], "size": {"fixed": 5}},
      {"height": 20, "shapes": [{"type": "regular", "vertices": 7, "jitter": 5}], "size": {"fixed": 3.5}}])j";
  const Scene s = parse_scene("{" + kBox + ", " + layers + ", \"method\": \"gravity\", \"seed\": 2}", "t", "");
  const Packing pk = pack(s.domain, s.params);
  check_against_oracle(s, pk);
}
