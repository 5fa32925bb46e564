#include "afpack/core/error.h"
#include "pack_dispatch.h"

namespace afpack {

Packing pack(const Domain& d, const Pack_params& p) {
  if (!known_method(p.method)) throw Input_error("method: must be 'closed', 'open', 'gravity' or 'density'");
  switch (p.kernel) {
    case Kernel_mode::fast: return detail::pack_fast(d, p);
    case Kernel_mode::filtered: return detail::pack_filtered(d, p);
    case Kernel_mode::exact: return detail::pack_exact(d, p);
  }
  return {};
}

}  // namespace afpack
