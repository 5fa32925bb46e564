// The packers instantiated for the 'fast' mode (Fast_kernel).
#include "afpack/geometry/kernels.h"
#include "front/front_impl.h"
#include "heuristic/heuristic_impl.h"
#include "pack_dispatch.h"

namespace afpack::detail {
Packing pack_fast(const Domain& d, const Pack_params& p) {
  if (heuristic_method(p.method)) return Heuristic_packer<Fast_kernel>(d, p).run();
  return Front_packer<Fast_kernel>(d, p).run();
}
}  // namespace afpack::detail
