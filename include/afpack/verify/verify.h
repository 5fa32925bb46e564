// Exact certification of a packing as written (Epick predicates on the stored doubles,
// which are exact): every particle strictly convex, inside the closed domain, and no
// two particle interiors overlapping.
#pragma once
#include <string>
#include <vector>

#include "afpack/domain/domain.h"

namespace afpack {

struct Verify_report {
  long particles = 0, overlapping_pairs = 0, outside = 0, nonconvex = 0, touching_pairs = 0;
  std::vector<std::string> violations;  ///< the first few, human-readable
  double time_s = 0;
  bool certified() const { return overlapping_pairs == 0 && outside == 0 && nonconvex == 0; }
  std::string to_json() const;
};

/// `domain` must be validated. Particles may be CW or CCW; non-convex ones are counted
/// and skipped for the other checks.
Verify_report verify_packing(const Domain& domain, const std::vector<Ring>& particles);

}  // namespace afpack
