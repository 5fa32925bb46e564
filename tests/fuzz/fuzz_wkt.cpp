// libFuzzer target: the WKT readers on arbitrary bytes, as a domain (then validated) and
// as a particle file. Input_error is the only accepted failure; an accepted domain must
// write back to WKT that reads back to the same rings.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "afpack/core/error.h"
#include "afpack/io/wkt.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace afpack;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    Domain d = parse_wkt_domain(text, "fuzz.wkt");
    d.validate("fuzz.wkt");
    const Domain back = parse_wkt_domain(to_wkt(d), "back.wkt");
    if (back.regions.size() != d.regions.size()) std::abort();
    for (std::size_t g = 0; g < d.regions.size(); ++g) {
      if (back.regions[g].outer != d.regions[g].outer || back.regions[g].holes != d.regions[g].holes) std::abort();
    }
  } catch (const Input_error&) {
  }
  try {
    (void)parse_wkt_particles(text, "fuzz.wkt");
  } catch (const Input_error&) {
  }
  return 0;
}
