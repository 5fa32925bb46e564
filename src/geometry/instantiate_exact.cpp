// The geometry core instantiated for the 'exact' mode (Exact_kernel).
#include "afpack/geometry/kernels.h"
#include "instantiate.h"

namespace afpack {
AFPACK_INSTANTIATE_GEOMETRY(Exact_kernel)
}  // namespace afpack
