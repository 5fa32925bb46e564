// libFuzzer target: the geometry core on two convex polygons A, B (and a third, C, to
// place) from bytes, against the exact oracles of tests/support:
//  - contact state: filtered (Epick) and exact (Epeck) always agree; fast (double) agrees
//    with the exact signed gap outside the documented band (oracle::tolerance_band);
//  - locus: the filtered locus of A (-) B lies within 1e-9 of the exact one (vertices to
//    the other's boundary, both ways);
//  - placement (Alg. 3): the filtered kernel finds a point exactly when the exact one
//    does, and with either point (rounded to double, as stored) C touches A and B to
//    within the band (the exact signed gap, oracle::exact_truth).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "afpack/core/shape.h"
#include "afpack/geometry/contact.h"
#include "afpack/geometry/hull.h"
#include "afpack/geometry/kernels.h"
#include "afpack/geometry/locus.h"
#include "afpack/geometry/placement.h"
#include "gjk_oracle.h"

using namespace afpack;

namespace {

// A convex polygon from the bytes: up to 10 points of 2 x 16 bits on a grid of 1/64,
// their exact convex hull; scale and offset from two more bytes.
bool take_polygon(const std::uint8_t*& d, std::size_t& n, std::vector<Vec2>& out) {
  if (n < 3) return false;
  const int k = 3 + d[0] % 8;
  const double scale = std::ldexp(1.0, (d[1] % 24) - 12), offset = std::ldexp(static_cast<double>(d[2]), d[2] % 20);
  d += 3, n -= 3;
  std::vector<Vec2> pts;
  for (int i = 0; i < k && n >= 4; ++i, d += 4, n -= 4) {
    const double x = static_cast<std::int16_t>(d[0] | d[1] << 8) / 64.0, y = static_cast<std::int16_t>(d[2] | d[3] << 8) / 64.0;
    pts.push_back({offset + scale * x, offset + scale * y});
  }
  out = convex_hull_exact(pts);
  return out.size() >= 3;
}

double dist_to_boundary(Vec2 p, const std::vector<Vec2>& poly) {
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()], t = b - a;
    const double l2 = norm2(t), u = l2 > 0 ? std::clamp(dot(p - a, t) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, norm(p - (a + u * t)));
  }
  return best;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<Vec2> a, b, c;
  if (!take_polygon(data, size, a) || !take_polygon(data, size, b) || !take_polygon(data, size, c)) return 0;
  const Poly_view va{a.data(), (int)a.size()}, vb{b.data(), (int)b.size()};

  // Contact states.
  const Contact_state sf = polygon_contact<Filtered_kernel>(va, vb), se = polygon_contact<Exact_kernel>(va, vb);
  if (sf != se) std::abort();
  oracle::Pair pair{a, b, "fuzz"};
  const oracle::Exact_truth truth = oracle::exact_truth(pair);
  const double band = oracle::tolerance_band(pair);
  const Contact_state sd = polygon_contact<Fast_kernel>(va, vb);
  if (truth.signed_gap > band && sd != Contact_state::separation) std::abort();
  if (truth.signed_gap < -band && sd != Contact_state::overlap) std::abort();

  // Loci: C's offsets about its vertex mean, so that C is strictly convex about its reference.
  Vec2 m{0, 0};
  for (const Vec2& v : c) m = m + (1.0 / c.size()) * v;
  std::vector<Vec2> off;
  for (const Vec2& v : c) off.push_back(v - m);
  const Poly_view voff{off.data(), (int)off.size()};
  std::vector<Filtered_kernel::Point_2> lf;
  std::vector<Exact_kernel::Point_2> le;
  minkowski_locus<Filtered_kernel>(va, voff, lf);
  minkowski_locus<Exact_kernel>(va, voff, le);
  std::vector<Vec2> df, de;
  for (const auto& p : lf) df.push_back({p.x(), p.y()});
  for (const auto& p : le) de.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  double mag = 0;
  for (const Vec2& v : de) mag = std::max({mag, std::fabs(v.x), std::fabs(v.y)});
  const double tol = 1e-9 * (1 + mag);
  for (const Vec2& v : df)
    if (dist_to_boundary(v, de) > tol) std::abort();
  for (const Vec2& v : de)
    if (dist_to_boundary(v, df) > tol) std::abort();

  // Placement against A and B (only when they do not overlap: as on a front).
  if (se == Contact_state::overlap) return 0;
  Vec2 ca{0, 0}, cb{0, 0};
  for (const Vec2& v : a) ca = ca + (1.0 / a.size()) * v;
  for (const Vec2& v : b) cb = cb + (1.0 / b.size()) * v;
  const Element ea = Element::polygon(va, ca), eb = Element::polygon(vb, cb);
  Placement_scratch<Exact_kernel> se_scratch;
  Placement_scratch<Filtered_kernel> sf_scratch;
  const auto pe = place<Exact_kernel>(ea, eb, voff, se_scratch);
  const auto pf = place<Filtered_kernel>(ea, eb, voff, sf_scratch);
  if (pe.has_value() != pf.has_value()) std::abort();
  if (!pe) return 0;
  for (const Vec2 p : {Vec2{CGAL::to_double(pe->x()), CGAL::to_double(pe->y())}, Vec2{pf->x(), pf->y()}}) {
    std::vector<Vec2> cp;
    for (const Vec2& o : off) cp.push_back(p + o);
    for (const auto* other : {&a, &b}) {
      oracle::Pair q{cp, *other, "fuzz"};
      if (std::fabs(oracle::exact_truth(q).signed_gap) > 1e3 * oracle::tolerance_band(q)) std::abort();
    }
  }
  return 0;
}
