// A brute-force exact oracle for the gravity heuristic (Torres §4.1): every pair of
// sources (all boundary segments, all particles, no distance filter), their loci built
// independently of afpack (CGAL convex hull of the pairwise vertex differences, Epeck),
// the loci boundaries intersected edge by edge, and each point validated exactly
// (exact_convex.h, separating axes): the polygon's interior meets no particle's and it
// lies in the closed domain.
#pragma once
#include <cmath>
#include <functional>
#include <vector>

#include "afpack/domain/domain.h"

namespace afpack::oracle {

struct Gravity_answer {
  bool found = false;  ///< a valid candidate at height <= stop_above exists
  double height = 0;   ///< its height along -gravity (rounded to double)
  Vec2 c;              ///< its centroid (rounded)
  long candidates = 0; ///< touching points enumerated
  /// The two sources it touches: boundary segments first (rings in order), then particles.
  int source_a = -1, source_b = -1;
};

/// The lowest valid touching position of the polygon `offsets` (its vertices about its
/// centroid) among `particles` in `domain`, searching candidates in height order up to
/// stop_above. With a lid (multi-layer), a position is valid only if the polygon stays
/// at or below that height.
Gravity_answer lowest_valid_position(const Domain& domain, const std::vector<std::vector<Vec2>>& particles,
                                     const std::vector<Vec2>& offsets, Vec2 gravity, double stop_above,
                                     double lid = HUGE_VAL);

/// The same search in the order of any key (the density heuristic's score): every
/// touching point gets key(c, source_a, source_b), and the first valid one in key order
/// up to stop_above is returned; `height` holds its key.
using Position_key = std::function<double(Vec2 c, int source_a, int source_b)>;
Gravity_answer best_valid_position(const Domain& domain, const std::vector<std::vector<Vec2>>& particles,
                                   const std::vector<Vec2>& offsets, const Position_key& key, Vec2 gravity,
                                   double stop_above, double lid = HUGE_VAL);

}  // namespace afpack::oracle
