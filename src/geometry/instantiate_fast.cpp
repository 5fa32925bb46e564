// The geometry core instantiated for the 'fast' mode (Fast_kernel).
#include "afpack/geometry/kernels.h"
#include "instantiate.h"

namespace afpack {
AFPACK_INSTANTIATE_GEOMETRY(Fast_kernel)
}  // namespace afpack
