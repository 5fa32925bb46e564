// The open form (Xia §4, Alg. 7): the first layer along the bottom wall, the right-wall
// fix of the one-sided lifting (Eq. 19), and gravity in another direction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "afpack/io/outputs.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"

using namespace afpack;

namespace {

// Distance from the particle to the line through a and b (its nearest vertex).
double line_gap(Poly_view v, Vec2 a, Vec2 b) {
  const Vec2 t = b - a;
  double g = HUGE_VAL;
  for (int k = 0; k < v.n; ++k) g = std::min(g, std::fabs(cross(t, v[k] - a)) / norm(t));
  return g;
}

Scene box_scene(bool fix, const char* gravity = "[0, -1]", const char* extra = "") {
  return parse_scene(std::string(R"j({"domain": {"type": "rectangle", "width": 30.3, "height": 20},
    "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"distribution": "uniform", "min": 1.0, "max": 1.2}},
    "method": "open", "kernel": "filtered", "seed": 3, "gravity": )j") + gravity +
                         ", \"lifting_fix\": " + (fix ? "true" : "false") + extra + "}",
                     "t", "");
}

}  // namespace

TEST(OpenForm, FirstLayerRunsAlongTheBottomFromTheLowerLeftCorner) {
  const Scene s = box_scene(true);
  const Packing pk = pack(s.domain, s.params);
  ASSERT_GT(pk.particles.count(), 50u);
  const double W = 30.3;
  // Particle 1 touches the left wall and the floor (Fig. 4C); then each next one touches
  // the floor and lies right of the one before (Fig. 4B), until the right wall.
  EXPECT_LE(line_gap(pk.particles.poly(0), {0, 0}, {W, 0}), 1e-9);
  EXPECT_LE(line_gap(pk.particles.poly(0), {0, 0}, {0, 20}), 1e-9);
  std::size_t i = 1;
  for (; i < pk.particles.count(); ++i) {
    if (line_gap(pk.particles.poly(i), {0, 0}, {W, 0}) > 1e-9) break;
    EXPECT_GT(pk.particles.center[i].x, pk.particles.center[i - 1].x) << i;
  }
  EXPECT_GE(i, 12u);  // 30.3 wide, hexagons at most 2.4 across: at least 12 on the floor
  // The layer ends at the right wall: its last particle is within a particle of it.
  EXPECT_GT(pk.particles.center[i - 1].x, W - 2 * 1.2);
  EXPECT_TRUE(verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "m")).certified());
}

TEST(OpenForm, RightWallFixKeepsTheLayerEndOnTheFloor) {
  // Eq. 19: with the fix, the floor's last particle is fitted (Alg. 4) to touch the floor
  // and the right wall whenever a size in [lambda_l, lambda_u] allows it (lambda_l = 0.5
  // here, so that the gap left at the wall usually admits one); without the fix
  // the particle at the right wall is placed against its neighbour and the wall, lifted
  // off the floor (Fig. 14A). Over ten seeds: never a floor particle on the right wall
  // without the fix, and several with it.
  const double W = 30.3;
  auto floor_particle_on_right_wall = [&](bool fix, std::uint64_t seed, bool& lifted) {
    Scene s = box_scene(fix, "[0, -1]", ", \"boundary\": {\"lambda_l\": 0.5}");
    s.params.seed = seed;
    const Packing pk = pack(s.domain, s.params);
    bool on = false;
    lifted = false;
    for (std::size_t i = 0; i < pk.particles.count(); ++i) {
      const bool floor = line_gap(pk.particles.poly(i), {0, 0}, {W, 0}) <= 1e-9;
      const bool wall = line_gap(pk.particles.poly(i), {W, 0}, {W, 20}) <= 1e-9;
      on = on || (floor && wall);
      lifted = lifted || (wall && !floor && pk.particles.center[i].y < 2.5 * 1.2);
    }
    return on;
  };
  int with_fix = 0, without_fix = 0, lifted_without = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    bool lifted;
    with_fix += floor_particle_on_right_wall(true, seed, lifted);
    without_fix += floor_particle_on_right_wall(false, seed, lifted);
    lifted_without += lifted;
  }
  EXPECT_GE(with_fix, 5);
  EXPECT_EQ(without_fix, 0);
  EXPECT_GE(lifted_without, 8);
}

TEST(OpenForm, GravityChoosesTheStartingCorner) {
  // Gravity pointing to +x: "bottom" is the right wall; the first particle sits in the
  // corner lowest along gravity (the right wall's end with smallest "across" coordinate).
  const Scene s = box_scene(true, "[1, 0]");
  const Packing pk = pack(s.domain, s.params);
  ASSERT_GT(pk.particles.count(), 0u);
  EXPECT_LE(line_gap(pk.particles.poly(0), {30.3, 0}, {30.3, 20}), 1e-9);
  EXPECT_TRUE(verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "m")).certified());
}

TEST(OpenForm, LayersInACurvedDomainDoNotRunDry) {
  // A circle polygonised into short chords: the first layer's wall is one short chord,
  // so the layer walk runs dry early; the front then continues lowest first and fills
  // the disc. Ceiling corners (upper chords) never start a layer.
  const Scene s = parse_scene(R"j({"domain": {"type": "circle", "radius": 10},
    "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"distribution": "uniform", "min": 1.0, "max": 1.2}},
    "method": "open", "kernel": "filtered", "seed": 1})j", "t", "");
  const Packing pk = pack(s.domain, s.params);
  double area = 0;
  for (std::size_t i = 0; i < pk.particles.count(); ++i) area += polygon_area(pk.particles.poly(i));
  EXPECT_GT(area / s.domain.area(), 0.65);
  EXPECT_TRUE(verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "m")).certified());
  // No particle hangs from the top of the disc before the disc below it is full: the
  // highest particle is placed after at least 3/4 of the particles.
  std::size_t top = 0;
  for (std::size_t i = 0; i < pk.particles.count(); ++i)
    if (pk.particles.center[i].y > pk.particles.center[top].y) top = i;
  EXPECT_GT(top, pk.particles.count() * 3 / 4);
}

TEST(OpenForm, TriangleDomainStartsAtItsBaseCorners) {
  // The base corners of a triangle are formed by the floor and a wall that overhangs
  // (faces down): they still start layers, being local minima along gravity; the apex
  // does not. Both orders must fill the triangle.
  for (const char* order : {"lowest", "layers"}) {
    const Scene s = parse_scene(std::string(R"j({"domain": {"type": "regular", "vertices": 3, "radius": 10},
      "particles": {"shapes": [{"type": "regular", "vertices": 5}], "size": {"distribution": "uniform", "min": 0.5, "max": 0.6}},
      "method": "open", "kernel": "filtered", "seed": 2, "open_order": ")j") + order + "\"}",
                                "t", "");
    const Packing pk = pack(s.domain, s.params);
    double area = 0;
    for (std::size_t i = 0; i < pk.particles.count(); ++i) area += polygon_area(pk.particles.poly(i));
    EXPECT_GT(area / s.domain.area(), 0.6) << order;
    EXPECT_TRUE(verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "m")).certified()) << order;
  }
}
