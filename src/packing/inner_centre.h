// The domain's inner centre for the initial front (Xia §3.2.1, Fig. 7A): the point
// farthest from the boundary (pole of inaccessibility), found by a deterministic
// coarse-to-fine grid search.
#pragma once
#include "afpack/domain/locator.h"

namespace afpack::detail {

Vec2 inner_centre(const Domain_locator& loc);

}  // namespace afpack::detail
