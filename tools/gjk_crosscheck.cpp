// GJK cross-check harness (issue 2): N pairs per run (default 1e6) across the random and
// adversarial families, against CGAL Epeck. Prints the counts per family. Each pair's
// exact overlap verdict (tests/support/exact_convex.h, separating axes on Epeck, which
// ctest's sample uses) is checked here against CGAL::do_intersect of the two Polygon_2,
// the regularized Boolean operation too slow to compile for every CI build.
//   build/tools/gjk_crosscheck [pairs] [seed]
#include <CGAL/Boolean_set_operations_2.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "exact_convex.h"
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
  long oracle_vs_cgal = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& fam : fams)
    for (bool far : {false, true}) {
      oracle::Crosscheck_counts c;
      for (long i = 0; i < per; ++i) {
        const oracle::Pair p = oracle::make_pair(fam, far, rng);
        oracle::crosscheck(p, c);
        const oracle::EPoly pa = oracle::exact_polygon(p.a), pb = oracle::exact_polygon(p.b);
        oracle_vs_cgal += CGAL::do_intersect(pa, pb) != oracle::interiors_overlap(pa, pb);
      }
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
  std::printf("exact overlap verdict against CGAL::do_intersect: %ld disagreements in %ld pairs\n", oracle_vs_cgal,
              all.pairs);
  return all.disagree_outside == 0 && all.distance_errors == 0 && oracle_vs_cgal == 0 ? 0 : 1;
}
