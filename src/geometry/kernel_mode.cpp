#include "afpack/geometry/kernel_mode.h"

#include "afpack/core/error.h"

namespace afpack {

const char* to_string(Kernel_mode m) {
  switch (m) {
    case Kernel_mode::fast: return "fast";
    case Kernel_mode::filtered: return "filtered";
    case Kernel_mode::exact: return "exact";
  }
  return "?";
}

Kernel_mode parse_kernel_mode(const std::string& s, const std::string& field) {
  if (s == "fast") return Kernel_mode::fast;
  if (s == "filtered") return Kernel_mode::filtered;
  if (s == "exact") return Kernel_mode::exact;
  throw Input_error(field + ": unknown kernel '" + s + "' (expected fast, filtered or exact)");
}

}  // namespace afpack
