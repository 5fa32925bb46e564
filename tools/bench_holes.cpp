// Issue 8's last target, run by hand, never by ctest:
//   build/tools/bench_holes [--room-at-end] [--no-verify] [pairs=15] [holes=data/bench_holes300.json] [box=data/bench_box200.json]
// The cost per particle of packing a domain with many fine curved holes against a plain
// box of the same size (target: within 2x). Both scenes are packed in this process, in
// alternating pairs (the machine's drift hits both alike), with the scenes' own method
// and kernel (both `fast`). Printed: each run's packing time per particle
// (Packing::stats.time_s, as report.json's time_s), then the best and median of each
// scene (with the median time of the room search left to the packer's thread at the end:
// what the completeness pass's background rounds did not reach), the ratio of the
// medians, and the median of the pairwise ratios; and the exact
// verification of each scene's packing (the fast kernel leaves rounding overlaps of
// about 1e-12, see the accuracy table in the README). --room-at-end: the completeness
// pass's room search all at the end instead of behind the front on the idle core
// (Pack_params::room_behind; the same packings), to see what it costs the packer.
// --no-verify: no exact verification (for callgrind, under which Epeck's interval
// filters fail and the verification takes minutes).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "afpack/packing/packing.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"

using namespace afpack;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  bool room_at_end = false, verify = true;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--room-at-end")) room_at_end = true;
    else if (!std::strcmp(argv[i], "--no-verify")) verify = false;
    else args.push_back(argv[i]);
  }
  // A flag it does not know, or pairs that are not a count, is a usage error (not one pair).
  const bool count = args.empty() || (args[0].find_first_not_of("0123456789") == std::string::npos &&
                                      std::atoi(args[0].c_str()) >= 1);
  if (!count || args.size() > 3 ||
      std::any_of(args.begin(), args.end(), [](const std::string& a) { return a.rfind("-", 0) == 0; })) {
    std::fprintf(stderr, "usage: bench_holes [--room-at-end] [--no-verify] [pairs=15] [holes=data/bench_holes300.json] "
                         "[box=data/bench_box200.json]\n");
    return 2;
  }
  const int pairs = args.size() > 0 ? std::atoi(args[0].c_str()) : 15;
  const std::string holes_path = args.size() > 1 ? args[1] : "data/bench_holes300.json";
  const std::string box_path = args.size() > 2 ? args[2] : "data/bench_box200.json";
  try {
    Scene scenes[2] = {load_scene(holes_path), load_scene(box_path)};
    for (Scene& sc : scenes) sc.params.room_behind = !room_at_end;
    std::vector<double> us[2], ratio, tail[2];  // tail: the room search left to the packer's thread (ms)
    long particles[2] = {0, 0};
    Verify_report verified[2];
    std::printf("| pair | %s (us/particle) | %s (us/particle) | ratio |\n|---|---|---|---|\n", holes_path.c_str(),
                box_path.c_str());
    for (int r = 0; r < pairs; ++r) {
      double t[2];
      for (int k = 0; k < 2; ++k) {
        const Packing p = pack(scenes[k].domain, scenes[k].params);
        particles[k] = static_cast<long>(p.particles.count());
        t[k] = 1e6 * p.stats.time_s / std::max<long>(1, particles[k]);
        us[k].push_back(t[k]);
        tail[k].push_back(1e3 * p.stats.room_time_s);
        if (r == 0 && verify) verified[k] = verify_packing(scenes[k].domain, p.particles.verts, p.particles.first);
      }
      ratio.push_back(t[0] / t[1]);
      std::printf("| %d | %.2f | %.2f | %.2f |\n", r + 1, t[0], t[1], t[0] / t[1]);
      std::fflush(stdout);
    }
    const double m0 = median(us[0]), m1 = median(us[1]);
    std::printf("\n");
    for (int k = 0; k < 2; ++k)
      std::printf("%s: %ld particles, best %.2f, median %.2f us/particle (room search on the packer's thread: "
                  "median %.2f ms)\n",
                  (k ? box_path : holes_path).c_str(), particles[k], *std::min_element(us[k].begin(), us[k].end()),
                  median(us[k]), median(tail[k]));
    for (int k = 0; k < 2 && verify; ++k)
      std::printf("%s, exact verification: %s (%ld overlapping pairs, max penetration %.2g)\n", scenes[k].path.c_str(),
                  verified[k].certified() ? "certified" : "NOT certified", verified[k].overlapping_pairs,
                  verified[k].max_penetration);
    std::printf("ratio of the medians %.2f, of the bests %.2f, median of the %d pairwise ratios %.2f (target <= 2)\n",
                m0 / m1,
                *std::min_element(us[0].begin(), us[0].end()) / *std::min_element(us[1].begin(), us[1].end()), pairs,
                median(ratio));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_holes: %s\n", e.what());
    return 2;
  }
  return 0;
}
