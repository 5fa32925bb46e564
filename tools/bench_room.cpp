// The completeness pass's room search and the verifier's largest empty disc on one
// finished packing (issue 8), run by hand, never by ctest:
//   build/tools/bench_room [N=100000] [repeat=5] [form=open]
// Packs hexagons U[1, 1.2] (fast) in a square box sized for about N, then times
// find_room at the smallest circumradius (the "no room left" proof the packer runs last)
// and largest_empty_disc as the verifier calls it; prints evaluations, time per run and
// per particle, and the share of the packing's time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "afpack/core/shape.h"
#include "afpack/domain/locator.h"
#include "afpack/packing/packing.h"
#include "afpack/packing/particle_source.h"
#include "afpack/stats/empty_disc.h"

using namespace afpack;

int main(int argc, char** argv) {
  const long target = argc > 1 ? std::atol(argv[1]) : 100000;
  const int repeat = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const std::string form = argc > 3 ? argv[3] : "open";
  Pack_params p;
  Shape_spec s;
  s.name = "hexagon";
  s.ref = make_regular(6);
  p.particles.shapes = {s};
  p.particles.size = Distribution::uniform(1.0, 1.2);
  p.particles.rotation = Distribution::uniform(0, 360);
  p.kernel = Kernel_mode::fast;
  p.method = form;
  p.seed = 1;
  p.max_particles = 100000000;
  const double side = std::sqrt(target * polygon_area(s.ref.view()) * 1.2133 / 0.78);
  Domain d;
  d.regions.push_back({{{0, 0}, {side, 0}, {side, side}, {0, side}}, {}});
  d.validate("bench");
  const Packing pk = pack(d, p);
  const auto& ps = pk.particles;
  double rmax = 0;
  for (float r : ps.radius) rmax = std::max(rmax, static_cast<double>(r));
  const Domain_locator loc(d, 2 * rmax);
  Clearance_field f(loc, 2 * rmax);
  f.update({ps.verts.data(), ps.first.data(), ps.center.data(), ps.radius.data(), ps.count()});
  const double T = smallest_circumradius(p.particles);
  auto now = [] { return std::chrono::steady_clock::now(); };
  double best_room = HUGE_VAL, best_led = HUGE_VAL;
  long evals = 0, led_evals = 0;
  std::size_t rooms = 0;
  double led = 0;
  for (int r = 0; r < repeat; ++r) {
    auto t0 = now();
    evals = 0;
    rooms = find_room(f, T, &evals).size();
    best_room = std::min(best_room, std::chrono::duration<double>(now() - t0).count());
    t0 = now();
    const Empty_disc e = largest_empty_disc(f, 1e-3 * 1.1, 100000 + 16 * static_cast<long>(ps.count()));
    best_led = std::min(best_led, std::chrono::duration<double>(now() - t0).count());
    led_evals = e.evaluations;
    led = e.radius;
  }
  const double n = static_cast<double>(ps.count());
  std::printf("| N | packing (s) | room: evaluations/particle | room (s, best of %d) | room us/particle | room / packing | rooms found | LED evaluations/particle | LED (s) | LED radius / T |\n", repeat);
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  std::printf("| %zu | %.3f | %.2f | %.4f | %.3f | %.1f %% | %zu | %.2f | %.4f | %.4f |\n", ps.count(), pk.stats.time_s,
              evals / n, best_room, 1e6 * best_room / n, 100 * best_room / pk.stats.time_s, rooms, led_evals / n, best_led,
              led / T);
  std::printf("packing's own room search: %ld sweeps, %ld evaluations, %.4f s\n", pk.stats.room_sweeps,
              pk.stats.room_evaluations, pk.stats.room_time_s);
  return 0;
}
