// The exact oracle and adversarial pair generators for the GJK cross-check, shared by
// the ctest case (a sample) and tools/gjk_crosscheck (the full million).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "afpack/core/rng.h"
#include "afpack/core/vec2.h"

namespace afpack::oracle {

struct Pair {
  std::vector<Vec2> a, b;
  std::string family;
};

/// Families: "random", "gap" (1e-15..1e-3 of size, both signs), "parallel" (touching
/// parallel edges), "vertex_on_edge"; each also "far" (shifted by 1e7).
Pair make_pair(const std::string& family, bool far, Rng& rng);
const std::vector<std::string>& pair_families();

struct Exact_truth {
  double signed_gap;  ///< > 0 separated (exact distance), 0 touch, < 0 minus penetration
  bool interiors_overlap;  ///< exact, on Epeck (touching is not overlapping)
};
Exact_truth exact_truth(const Pair& p);

struct Crosscheck_counts {
  long pairs = 0, outside_band = 0, disagree_outside = 0, disagree_inside = 0, distance_errors = 0;
  double worst_distance_error = 0;  ///< relative to the band, outside the band
};
/// tau = 1e-9 * size + 32 * eps * max|coordinate|: the band within which GJK in double
/// may disagree with exact arithmetic.
double tolerance_band(const Pair& p);
void crosscheck(const Pair& p, Crosscheck_counts& c);

}  // namespace afpack::oracle
