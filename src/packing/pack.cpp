#include <algorithm>
#include <chrono>
#include <cmath>

#include "afpack/core/error.h"
#include "afpack/domain/simplify.h"
#include "pack_dispatch.h"

namespace afpack {

namespace {

// The smallest circumradius a placement can have: of the list (every layer's), or
// Alg. 4's lambda_l where it is smaller.
double smallest_size(const Pack_params& p) {
  double r = HUGE_VAL;
  if (p.layers.empty()) r = smallest_circumradius(p.particles);
  for (const Layer_params& L : p.layers) r = std::min(r, smallest_circumradius(L.particles));
  if (p.lambda_l > 0) r = std::min(r, p.lambda_l);
  return r;
}

Packing pack_in(const Domain& d, const Pack_params& p) {
  switch (p.kernel) {
    case Kernel_mode::fast: return detail::pack_fast(d, p);
    case Kernel_mode::filtered: return detail::pack_filtered(d, p);
    case Kernel_mode::exact: return detail::pack_exact(d, p);
  }
  return {};
}

}  // namespace

Packing pack(const Domain& d, const Pack_params& p) {
  if (!known_method(p.method)) throw Input_error("method: must be 'closed', 'open', 'gravity' or 'density'");
  // A boundary finer than the particles is packed as its chords (domain/simplify.h): a
  // subset of d, so what is certified there is inside d.
  const auto t0 = std::chrono::steady_clock::now();
  const double r = smallest_size(p);
  const Simplified_domain s = std::isfinite(r) ? simplify_boundary(d, p.boundary_simplify * r, r) : Simplified_domain{};
  const double simplify_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Packing out = pack_in(s.dropped > 0 ? s.domain : d, p);
  out.stats.time_s += simplify_s;  // part of the packing
  out.stats.boundary_vertices_dropped = s.dropped;
  out.stats.boundary_max_deviation = s.max_deviation;
  return out;
}

}  // namespace afpack
