// libFuzzer target: `verify` on arbitrary particle files against a fixed domain (a square
// with a square hole). The report must be consistent with independent checks: a file
// with a vertex outside the closed square, or strictly inside the hole, is never
// certified.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "afpack/core/error.h"
#include "afpack/io/wkt.h"
#include "afpack/verify/verify.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace afpack;
  static const Domain dom = [] {
    Domain d = parse_wkt_domain("POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 4 6, 6 6, 6 4, 4 4))", "fixed");
    d.validate("fixed");
    return d;
  }();
  std::vector<Ring> ps;
  try {
    ps = parse_wkt_particles(std::string(reinterpret_cast<const char*>(data), size), "fuzz.wkt");
  } catch (const Input_error&) {
    return 0;
  }
  try {
    const Verify_report r = verify_packing(dom, ps);
    if (r.particles != static_cast<long>(ps.size())) std::abort();
    if (!r.certified()) return 0;
    for (const Ring& p : ps)
      for (const Vec2& v : p)
        if (!(v.x >= 0 && v.x <= 10 && v.y >= 0 && v.y <= 10) || (v.x > 4 && v.x < 6 && v.y > 4 && v.y < 6))
          std::abort();  // certified but outside
  } catch (const Input_error&) {
  }
  return 0;
}
