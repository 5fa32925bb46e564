// One packer entry point per kernel, defined in packing/instantiate_<mode>.cpp.
#pragma once
#include "afpack/packing/packing.h"

namespace afpack::detail {
Packing pack_fast(const Domain& d, const Pack_params& p);
Packing pack_filtered(const Domain& d, const Pack_params& p);
Packing pack_exact(const Domain& d, const Pack_params& p);
}  // namespace afpack::detail
