// Convex pieces of a simple polygon (Hertel-Mehlhorn approximate convex partition on
// exact predicates): a non-convex interior boundary such as the paper's horseshoe is
// touched through the union of its pieces' loci (Xia §6, remark 1).
#pragma once
#include <vector>

#include "afpack/domain/domain.h"

namespace afpack {

/// `solid` in either orientation; the pieces are CCW and use only its vertices.
std::vector<Ring> convex_partition(const Ring& solid);

}  // namespace afpack
