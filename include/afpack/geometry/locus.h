// Minkowski loci (Xia §2.1, Alg. 1 and 2). With B's vertices given relative to its
// reference point, the boundary of A (-) B = A (+) (-B) is the locus of B's reference
// point while B slides in contact around A (Eq. 2, Fig. 1). A may be a 2-gon (a
// segment W): then the same O(n+m) edge merge yields the boundary of W (-) B.
#pragma once
#include <vector>

#include "afpack/core/vec2.h"

namespace afpack {

/// Writes the CCW vertices of the boundary of A (+) (-B) into `out` (cleared first).
/// A: convex, CCW, n >= 2 (n == 2: a segment). B: strictly convex, CCW, offsets from
/// its reference point. Output has no collinear vertices when the inputs have none.
/// O(n + m) by merging edge directions sorted by angle from the lowest vertex.
template <class K>
void minkowski_locus(Poly_view a, Poly_view b, std::vector<typename K::Point_2>& out);

}  // namespace afpack
