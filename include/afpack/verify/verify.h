// Exact certification of a packing as written (Epick predicates on the stored doubles,
// which are exact): every particle strictly convex, inside the closed domain, and no
// two particle interiors overlapping.
#pragma once
#include <string>
#include <vector>

#include "afpack/domain/domain.h"

namespace afpack {

struct Verify_report {
  long particles = 0, overlapping_pairs = 0, outside = 0, nonconvex = 0;
  long touching_pairs = 0;     ///< exact zero gap (boundaries meet, interiors disjoint)
  double max_penetration = 0;  ///< deepest overlap (minimum translation distance), domain units
  double min_gap = -1;         ///< smallest positive distance between neighbours (-1: none)
  std::vector<std::string> violations;  ///< the first few, human-readable
  double time_s = 0;
  bool certified() const { return overlapping_pairs == 0 && outside == 0 && nonconvex == 0; }
  std::string to_json() const;
};

/// `domain` must be validated. Particles may be CW or CCW; non-convex ones are counted
/// and skipped for the other checks.
Verify_report verify_packing(const Domain& domain, const std::vector<Ring>& particles);

}  // namespace afpack
