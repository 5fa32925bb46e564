// The geometry core instantiated for the 'filtered' mode (Filtered_kernel).
#include "afpack/geometry/kernels.h"
#include "instantiate.h"

namespace afpack {
AFPACK_INSTANTIATE_GEOMETRY(Filtered_kernel)
}  // namespace afpack
