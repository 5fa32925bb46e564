// The domain's inner centre for the initial front (Xia §3.2.1, Fig. 7A): the point
// farthest from the boundary (pole of inaccessibility), found by a deterministic
// coarse-to-fine grid search.
#pragma once
#include "afpack/domain/domain.h"

namespace afpack::detail {

Vec2 inner_centre(const Domain& d);
double distance_to_boundary(const std::vector<Boundary_segment>& segs, Vec2 p);

}  // namespace afpack::detail
