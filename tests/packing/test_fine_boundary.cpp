// A boundary finer than the particles (domain/simplify.h): every method packs the
// chords, the very packing of the simplified domain given as the input, and is certified
// in the domain itself (exact verifier); the report says how far the chords depart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "afpack/domain/simplify.h"
#include "afpack/io/outputs.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"
#include "afpack/verify/verify.h"

using namespace afpack;

namespace {

// A wiggly circle of 3 000 vertices (convex and concave stretches) with a fine star hole.
std::string fine_domain_wkt() {
  auto ring = [](double cx, double r, int k, double a, int f, bool ccw) {
    std::string s = "(";
    for (int i = 0; i <= k; ++i) {
      const double t = 2 * M_PI * (ccw ? i % k : (k - i) % k) / k, rr = r * (1 + a * std::sin(f * t));
      char b[80];
      std::snprintf(b, sizeof b, "%s%.17g %.17g", i ? ", " : "", cx + rr * std::cos(t), rr * std::sin(t));
      s += b;
    }
    return s + ")";
  };
  return "POLYGON(" + ring(0, 16, 3000, 0.004, 23, true) + ", " + ring(5, 3, 1500, 0.1, 5, false) + ")";
}

Scene fine_scene(const std::string& method, double simplify, const std::string& wkt) {
  return parse_scene(R"({"domain": {"wkt": ")" + wkt + R"("}, "particles": {"shapes": [{"type": "regular", "vertices": 6}, )"
                         R"({"type": "rectangle", "aspect": 2}], "size": {"distribution": "uniform", "min": 0.8, "max": 1.3}},)"
                         R"( "boundary": {"simplify": )" + std::to_string(simplify) + R"(}, "method": ")" + method +
                         R"(", "seed": 4, "max_particles": )" + (method == "density" ? "25" : method == "gravity" ? "120" : "250") + "}",
                     "t", "");
}

}  // namespace

TEST(FineBoundary, EveryMethodPacksTheChordsAndIsCertifiedInTheDomain) {
  const std::string wkt = fine_domain_wkt();
  for (const std::string method : {"closed", "open", "gravity", "density"}) {
    const Scene s = fine_scene(method, 1e-3, wkt);
    const Packing pk = pack(s.domain, s.params);
    ASSERT_GE(pk.particles.count(), 25u) << method;
    EXPECT_GT(pk.stats.boundary_vertices_dropped, 2000) << method;
    EXPECT_GT(pk.stats.boundary_max_deviation, 0) << method;
    EXPECT_LE(pk.stats.boundary_max_deviation, 1e-3 * 0.8) << method;
    const Verify_report v = verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "mem"));
    EXPECT_TRUE(v.certified()) << method << ": " << (v.violations.empty() ? "" : v.violations[0]);
    // The same particles as packing the simplified domain itself, with simplification off.
    const Simplified_domain sd = simplify_boundary(s.domain, 1e-3 * 0.8, 0.8);
    ASSERT_EQ(sd.dropped, pk.stats.boundary_vertices_dropped);
    const Scene off = fine_scene(method, 0, to_wkt(sd.domain));
    const Packing po = pack(off.domain, off.params);
    EXPECT_EQ(po.stats.boundary_vertices_dropped, 0);
    EXPECT_EQ(particles_wkt(po.particles), particles_wkt(pk.particles)) << method;
  }
}

// Off, the front forms still pack the domain itself (slowly: every segment an element).
TEST(FineBoundary, OffPacksTheDomainItself) {
  const Scene s = fine_scene("closed", 0, fine_domain_wkt());
  const Packing pk = pack(s.domain, s.params);
  EXPECT_EQ(pk.stats.boundary_vertices_dropped, 0);
  EXPECT_TRUE(verify_packing(s.domain, parse_wkt_particles(particles_wkt(pk.particles), "mem")).certified());
}
