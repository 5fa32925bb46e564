// Exact certification of a packing as written (Epick predicates on the stored doubles,
// which are exact): every particle strictly convex, inside the closed domain, and no
// two particle interiors overlapping.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "afpack/domain/domain.h"

namespace afpack {

struct Verify_report {
  long particles = 0, overlapping_pairs = 0, outside = 0, nonconvex = 0;
  long touching_pairs = 0;     ///< exact zero gap (boundaries meet, interiors disjoint)
  double max_penetration = 0;  ///< deepest overlap (minimum translation distance), domain units
  double min_gap = -1;         ///< smallest positive distance between neighbours (-1: none)
  /// Largest disc inside the domain overlapping no particle: certified bounds
  /// [led_radius, led_upper] (branch and bound on the 1-Lipschitz clearance, to
  /// led_tolerance), its centre, and the mean circumradius of the particles (about their
  /// vertex mean) that `relative` divides by.
  double led_radius = 0, led_upper = 0, led_tolerance = 0, mean_radius = 0;
  Vec2 led_centre;
  long led_evaluations = 0;
  bool led_converged = true;   ///< false: the search hit its budget; the bounds hold but are wider than led_tolerance
  double led_time_s = 0;
  std::vector<std::string> violations;  ///< the first few, human-readable
  double time_s = 0;
  bool certified() const { return overlapping_pairs == 0 && outside == 0 && nonconvex == 0; }
  std::string to_json() const;
  std::string led_json() const;  ///< the largest_empty_disc object
};

/// `domain` must be validated. Particles may be CW or CCW; non-convex ones are counted
/// and skipped for the other checks.
Verify_report verify_packing(const Domain& domain, const std::vector<Ring>& particles);
/// The same on flat storage: particle i is verts[first[i] .. first[i + 1]). One copy of
/// the vertices, no allocation per particle (the CLI verifies a million this way).
Verify_report verify_packing(const Domain& domain, std::vector<Vec2> verts, const std::vector<std::uint32_t>& first);

}  // namespace afpack
