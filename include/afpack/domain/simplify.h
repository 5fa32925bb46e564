// The domain the packer works in where the boundary is finer than the particles: runs of
// ring vertices along stretches of segments shorter than the smallest particle are
// replaced, where the boundary bulges out of the domain by their chord, where it bulges
// into it by the corner where the run's first and last edges' lines meet; each only
// where it lies inside the domain, so the packing domain is a subset of the domain
// (every placement certified in it is inside the domain the verifier checks) and departs
// from it by at most the tolerance.
//
// Why: every boundary segment is an element the placements meet (Alg. 2 loci, Alg. 4
// fits, the heuristics' wall sources and their pairs). A 6 000-vertex circle of radius
// 20 against particles of size 0.8-1.6 puts ~115 segments within a particle's diameter
// of each wall point: gravity took 24 s for 237 particles (0.07 s with 100 vertices),
// density 174 s for 60. With the default tolerance (1e-3 of the smallest circumradius)
// the ring keeps 353 vertices: 0.16 s and 0.46 s.
#pragma once
#include "afpack/domain/domain.h"

namespace afpack {

struct Simplified_domain {
  Domain domain;             ///< the packing domain (the input's rings, some vertices dropped); empty if none
  long dropped = 0;          ///< vertices fewer than the domain's (dropped, less the corners added)
  double max_deviation = 0;  ///< the largest distance between a replaced run and its replacement
};

/// Replaces runs of consecutive vertices of the validated domain d by a chord or a corner
/// (one new vertex): its edges no longer than max_len, every dropped vertex on their
/// outer side (exact orientation: the replacement is inside the domain) and within tol
/// of them, the replacement strictly inside the domain's angle at both ends of the run,
/// and no other segment of the domain within the run's bounding box; the result
/// validated again (Domain::validate), else nothing is replaced. tol <= 0: nothing is.
Simplified_domain simplify_boundary(const Domain& d, double tol, double max_len);

}  // namespace afpack
