// Torres's gravity and density heuristics against an exact brute-force oracle over all
// source pairs (tests/support/gravity_oracle.cpp): every choice is the lowest valid
// position (gravity) or a valid position of the smallest score (density, the score from
// the spaces rebuilt from scratch, tests/support/spaces_oracle.cpp), and every discarded
// polygon fits nowhere, in a box, a holed concave domain and in layers.
#include <gtest/gtest.h>

#include "afpack/packing/incremental_spaces.h"
#include "gravity_fixtures.h"
#include "gravity_oracle.h"
#include "spaces_oracle.h"

using namespace afpack;
using namespace afpack::gravity_fixtures;

namespace {

// Replays the list(s) and checks each polygon against the oracle: a placed one has no
// valid position lower than its own (beyond the tie band and rounding), a discarded one
// none. Layers: each layer's list in turn, under its container top.
void check_against_oracle(const Scene& s, const Packing& pk) {
  const auto& ps = pk.particles;
  const bool density = s.params.method == "density";
  const long nseg = static_cast<long>(s.domain.segments().size());
  const double no_cut = s.domain.area(), tol = 1e-9 * no_cut;
  std::vector<std::array<int, 2>> links;  // the placed particles' sources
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
      // (a rounding repair may have shrunk the placed polygon by a few ulps)
      const bool is_next = k < ps.count() && ps.shape[k] == c.shape && ps.angle_deg[k] == c.angle_deg &&
                           ps.size[k] <= c.size && ps.size[k] >= c.size * (1 - 1e-12);
      const long i = entries;
      // Density: the score of c touching the oracle's sources sa and sb (walls first).
      auto score = [&](Vec2 at, int sa, int sb) {
        std::vector<Vec2> q;
        for (const Vec2& o : c.offsets) q.push_back(at + o);
        auto src = [&](int x) { return x < nseg ? -1 - x : static_cast<int>(x - nseg); };
        return oracle::density_score(s.domain, placed, links, q, src(sa), src(sb), no_cut);
      };
      if (is_next) {
        const Poly_view v = ps.poly(k);
        if (density) {
          const std::vector<Vec2> q(v.p, v.p + v.n);
          const double chosen =
              oracle::density_score(s.domain, placed, links, q, pk.sources[k][0], pk.sources[k][1], no_cut);
          const auto ans = oracle::best_valid_position(s.domain, placed, c.offsets, score, g, chosen - tol, lid);
          EXPECT_FALSE(ans.found) << "polygon " << i << " (particle " << k << ") scores " << chosen
                                  << ": a valid position scores less, " << ans.height << " at (" << ans.c.x << ", "
                                  << ans.c.y << ") touching sources " << ans.source_a << " and " << ans.source_b;
        } else {
          const double h = -dot(ps.center[k], g);
          const auto ans =
              oracle::lowest_valid_position(s.domain, placed, c.offsets, g, h - 1e-7 * (1 + std::fabs(h)), lid);
          EXPECT_FALSE(ans.found) << "polygon " << i << " (particle " << k << ") at height " << h
                                  << ": a valid position lies lower, at " << ans.height << " (" << ans.c.x << ", "
                                  << ans.c.y << ") touching sources " << ans.source_a << " and " << ans.source_b
                                  << "; chosen (" << ps.center[k].x << ", " << ps.center[k].y << ")";
        }
        placed.emplace_back(v.p, v.p + v.n);
        links.push_back(pk.sources[k]);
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

// Gravity: no valid position lower than the chosen one; density: none scoring less.
const char* kMethods[] = {"gravity", "density"};

TEST(Heuristics, NoValidPositionBeatsTheChosenOneInABox) {
  long too_tight = 0;
  for (const char* method : kMethods)
    for (int seed : {1, 2}) {
      const Scene s = scene(kBox, seed, std::string(R"(, "method": ")") + method + "\"");
      const Packing pk = pack(s.domain, s.params);
      ASSERT_GT(pk.particles.count(), 12u) << method;
      EXPECT_GT(pk.stats.discarded, 0) << "the list (area = the box's) should not all fit";
      // Density skips the pairs without room near both sources, gravity after a discard
      // also those too tight for the polygon (queued for both cores there): the oracle
      // covers that.
      if (std::string(method) == "density") {
        EXPECT_GT(pk.stats.pairs_without_room, 0);
      } else {
        too_tight += pk.stats.pairs_too_tight;
      }
      check_against_oracle(s, pk);
      EXPECT_TRUE(certified(s, pk)) << method;
    }
  EXPECT_GT(too_tight, 0) << "gravity's seeds should skip pairs too tight for a polygon after a discard";
}

TEST(Heuristics, NoValidPositionBeatsTheChosenOneInAHoledConcaveDomainWithSlantedGravity) {
  for (const char* method : kMethods) {
    const Scene s = scene(kHoledL, 3, std::string(R"(, "gravity": [1, -2], "method": ")") + method + "\"");
    const Packing pk = pack(s.domain, s.params);
    ASSERT_GT(pk.particles.count(), 10u) << method;
    check_against_oracle(s, pk);
    EXPECT_TRUE(certified(s, pk)) << method;
  }
}

// A WKT ring "(x y, ...)" of n vertices about c at angles dir 2 pi i / n + phase, radius
// r_even or r_odd by the vertex's parity, closed.
static std::string ring_text(Vec2 c, int n, double dir, double phase, double r_even, double r_odd) {
  std::string ring = "(";
  for (int i = 0; i <= n; ++i) {
    const double t = dir * 2 * M_PI * (i % n) / n + phase, r = i % 2 ? r_odd : r_even;
    ring += (i ? ", " : "") + std::to_string(c.x + r * std::cos(t)) + " " + std::to_string(c.y + r * std::sin(t));
  }
  return ring + ")";
}

// A round hole of 24 segments and a star of 10 (five convex pieces): pairs of segments of
// one convex piece that share no end point are skipped (one_hole_piece); the oracle
// intersects every pair. Density's retirement of particles by their spaces' areas failed
// here (a particle retired that a polygon could still touch, seed 5), and is now off
// where a hole is not convex.
TEST(Heuristics, NoValidPositionBeatsTheChosenOneAroundRoundAndStarHoles) {
  const std::string holes = ", " + ring_text({14, 12}, 24, -1, 0, 6.5, 6.5) + ", " + ring_text({28, 26}, 10, -1, 0, 6.5, 3);
  const std::string dom = R"j("domain": {"wkt": "POLYGON((0 0, 40 0, 40 40, 0 40, 0 0))j" + holes + R"j()"})j";
  for (const char* method : kMethods) {
    const Scene s = scene(dom, 5, std::string(R"(, "method": ")") + method + "\"");
    const Packing pk = pack(s.domain, s.params);
    ASSERT_GT(pk.particles.count(), 10u) << method;
    check_against_oracle(s, pk);
    EXPECT_TRUE(certified(s, pk)) << method;
  }
}

// A star-shaped container (the outer ring non-convex at five notches), three seeds.
TEST(Heuristics, NoValidPositionBeatsTheChosenOneInAStar) {
  const std::string ring = ring_text({30, 30}, 10, 1, 0.3, 30, 14);
  const std::string dom = R"j("domain": {"wkt": "POLYGON()j" + ring + R"j()"})j";
  for (const char* method : kMethods)
    for (int seed : {2, 3, 4}) {
      const Scene s = scene(dom, seed, std::string(R"(, "method": ")") + method + "\"");
      const Packing pk = pack(s.domain, s.params);
      ASSERT_GE(pk.particles.count(), 8u) << method;
      check_against_oracle(s, pk);
      EXPECT_TRUE(certified(s, pk)) << method;
    }
}

TEST(Heuristics, NoValidPositionBeatsTheChosenOneInLayersWithSmallerPolygonsLater) {
  // The room floors must hold for a later layer's smaller polygons too.
  for (const char* method : kMethods) {
    const Scene s = parse_scene("{" + kBox + ", " + kTwoLayers + ", \"method\": \"" + method + "\", \"seed\": 2}", "t", "");
    const Packing pk = pack(s.domain, s.params);
    check_against_oracle(s, pk);
  }
}

TEST(Heuristics, NoValidPositionBeatsTheChosenOneWithAWideSizeRange) {
  // Sizes 2-6: a polygon whose inradius is 1.5^k times the smallest to come walks tier
  // k's keys, room floors that ask for that much clearance (heuristic_impl.h).
  const Scene s = parse_scene("{" + kBox + R"j(, "particles": {"shapes": [{"type": "regular", "vertices": 5, "jitter": 5,
      "fraction": 0.5}, {"type": "regular", "vertices": 7, "jitter": 5, "fraction": 0.5}],
      "size": {"distribution": "uniform", "min": 2, "max": 6}, "rotation": {"fixed": 0}},
      "method": "gravity", "gravity": [0.3, -1], "seed": 5})j", "t", "");
  const Packing pk = pack(s.domain, s.params);
  ASSERT_GT(pk.particles.count(), 20u);
  EXPECT_GE(pk.stats.key_tiers, 3) << "the large polygons should walk tiers of their own";
  check_against_oracle(s, pk);
  EXPECT_TRUE(certified(s, pk));
}

// The incremental spaces, replayed over a packing's particles and sources, have the
// cycles of the spaces rebuilt from scratch (areas to 1e-9 of the domain's).
TEST(Spaces, IncrementalCyclesAreTheSpacesRebuiltFromScratch) {
  // Pentagons and heptagons, then ellipses of 40 vertices and more (the pruned touch).
  const std::string ellipses = R"j("particles": {"shapes": [{"type": "ellipse", "aspect": 2.5}], "size": {"fixed": 4}})j";
  for (const char* method : {"density", "gravity"})
    for (const std::string& dom : {kBox, kHoledL, kHoledL + ", " + ellipses}) {
      const bool ell = dom.find("ellipse") != std::string::npos;
      const Scene s = ell ? parse_scene("{" + dom + ", \"method\": \"" + method + "\", \"seed\": 4}", "t", "")
                          : scene(dom, 4, std::string(R"(, "method": ")") + method + "\"");
      const Packing pk = pack(s.domain, s.params);
      ASSERT_EQ(pk.sources.size(), pk.particles.count());
      Vec2 lo, hi;
      s.domain.bbox(lo, hi);
      Incremental_spaces sp(0.5 * (lo + hi), norm(hi - lo));
      std::vector<std::pair<int, int>> seg;  // wall segment -> (ring element, edge)
      for (const Region& rg : s.domain.regions)
        for (std::size_t h = 0; h <= rg.holes.size(); ++h) {
          const Ring& r = h == 0 ? rg.outer : rg.holes[h - 1];
          const int e = sp.add_ring(r);
          for (std::size_t i = 0; i < r.size(); ++i) seg.push_back({e, static_cast<int>(i)});
        }
      std::vector<int> elem;
      std::vector<std::vector<Vec2>> placed;
      Incremental_spaces::Walk walk;
      for (std::size_t k = 0; k < pk.particles.count(); ++k) {
        const Poly_view v = pk.particles.poly(k);
        auto at = [&](int src) { return src >= 0 ? std::pair<int, int>{elem[src], -1} : seg[-1 - src]; };
        const auto [ea, wa] = at(pk.sources[k][0]);
        const auto [eb, wb] = at(pk.sources[k][1]);
        sp.set_polygon(v, walk);
        elem.push_back(sp.insert(ea, sp.touch(ea, wa, walk), eb, sp.touch(eb, wb, walk), walk));
        placed.emplace_back(v.p, v.p + v.n);
      }
      std::vector<double> inc = sp.cycle_areas();
      std::sort(inc.begin(), inc.end());
      const std::vector<double> ref = oracle::space_cycle_areas(s.domain, placed, pk.sources);
      ASSERT_EQ(inc.size(), ref.size()) << method;
      double total = 0;
      for (std::size_t i = 0; i < inc.size(); ++i) {
        EXPECT_NEAR(inc[i], ref[i], 1e-9 * s.domain.area()) << method << " cycle " << i;
        total += inc[i];
      }
      // Every boundary is walked once: the cycles sum to the void's area.
      double solid = 0;
      for (const auto& p : placed) solid += polygon_area({p.data(), static_cast<int>(p.size())});
      EXPECT_NEAR(total, s.domain.area() - solid, 1e-9 * s.domain.area());
      EXPECT_GT(inc.size(), pk.particles.count() / 2) << "each insertion should mostly cut a space in two";
    }
}
