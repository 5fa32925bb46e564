// GJK cross-check harness (issue 2): N pairs per run (default 1e6) across the random and
// adversarial families, against CGAL Epeck. Prints the counts per family.
//   build/tools/gjk_crosscheck [pairs] [seed]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "gjk_oracle.h"

using namespace afpack;

int main(int argc, char** argv) {
  const long total = argc > 1 ? std::atol(argv[1]) : 1000000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  Rng rng(seed);
  const auto& fams = oracle::pair_families();
  const long per = total / static_cast<long>(2 * fams.size());
  std::printf("%-20s %9s %9s %12s %12s %10s %10s\n", "family", "pairs", "outside", "disagr_out", "disagr_in",
              "dist_err", "worst/tau");
  oracle::Crosscheck_counts all;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& fam : fams)
    for (bool far : {false, true}) {
      oracle::Crosscheck_counts c;
      for (long i = 0; i < per; ++i) oracle::crosscheck(oracle::make_pair(fam, far, rng), c);
      std::printf("%-20s %9ld %9ld %12ld %12ld %10ld %10.3g\n", (fam + (far ? "_far" : "")).c_str(), c.pairs,
                  c.outside_band, c.disagree_outside, c.disagree_inside, c.distance_errors, c.worst_distance_error);
      all.pairs += c.pairs;
      all.outside_band += c.outside_band;
      all.disagree_outside += c.disagree_outside;
      all.disagree_inside += c.disagree_inside;
      all.distance_errors += c.distance_errors;
    }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-20s %9ld %9ld %12ld %12ld %10ld\n", "TOTAL", all.pairs, all.outside_band, all.disagree_outside,
              all.disagree_inside, all.distance_errors);
  std::printf("band tau = 1e-9*size + 32*eps*max|coord|; %.1f s\n", s);
  return all.disagree_outside == 0 && all.distance_errors == 0 ? 0 : 1;
}
