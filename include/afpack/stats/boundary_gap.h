// How closely the packing hugs the boundary (the "boundary gap" of report.json).
// The boundary is sampled every quarter of the smallest particle size; for each sample
// the distance to the nearest particle is measured. Mean and max are reported in units
// of the mean particle size (circumscribed radius). 0 would mean particles cover the
// whole boundary; the paper's Alg. 4 aims to make the max small.
#pragma once
#include "afpack/domain/domain.h"
#include "afpack/packing/packing.h"

namespace afpack {

struct Boundary_gap {
  double mean = 0, max = 0;  ///< in mean particle sizes
  long samples = 0;
  double touching_fraction = 0;  ///< fraction of fitted particles within 1e-9 size of a boundary line
};

Boundary_gap boundary_gap(const Domain& d, const Particle_set& ps);

}  // namespace afpack
