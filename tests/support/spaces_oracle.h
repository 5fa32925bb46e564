// Torres's spaces (§3.3) rebuilt from scratch, an oracle for the incremental structure
// (afpack::Incremental_spaces) and the density heuristic's score: every element's
// contacts sorted along its boundary, the arcs between them linked at each contact to
// the partner's arc, the cycles traced and their areas summed in long double.
#pragma once
#include <array>
#include <vector>

#include "afpack/domain/domain.h"

namespace afpack::oracle {

/// The areas of the spaces' boundary cycles (spaces positive, untouched obstacle
/// outlines negative), particle k linked to its two sources[k] (a particle id, or
/// -1 - s for wall segment s of Domain::segments()), sorted.
std::vector<double> space_cycle_areas(const Domain& domain, const std::vector<std::vector<Vec2>>& particles,
                                      const std::vector<std::array<int, 2>>& sources);

/// The density score of polygon q (CCW, in place) linked to sources a and b: the
/// smaller area of the spaces its two arcs face, or (one space) its area, or no_cut.
double density_score(const Domain& domain, const std::vector<std::vector<Vec2>>& particles,
                     const std::vector<std::array<int, 2>>& sources, const std::vector<Vec2>& q, int a, int b,
                     double no_cut);

}  // namespace afpack::oracle
