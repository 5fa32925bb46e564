// libFuzzer target: the scene parser on JSON bytes, then a tiny packing of what it accepts.
// A scene is either refused with an Input_error or packed into a certified packing;
// anything else (another exception, a crash, a sanitizer report, a hang past the
// per-input timeout, an uncertified packing) is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "afpack/core/error.h"
#include "afpack/io/outputs.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace afpack;
  Scene sc;
  try {
    sc = parse_scene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json", "/nonexistent");
  } catch (const Input_error&) {
    return 0;
  }
  // Small and bounded: the packer's robustness on odd but accepted scenes, not its speed.
  sc.params.max_particles = std::min<long>(sc.params.max_particles, 30);
  sc.params.time_limit_s = 2;
  try {
    const Packing pk = pack(sc.domain, sc.params);
    const Verify_report vr = verify_packing(sc.domain, parse_wkt_particles(particles_wkt(pk.particles), "fuzz"));
    if (sc.params.kernel != Kernel_mode::fast && !vr.certified()) std::abort();  // a silently wrong packing
  } catch (const Input_error&) {
  }
  return 0;
}
