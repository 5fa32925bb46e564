#include "afpack/domain/domain.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Surface_sweep_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "afpack/core/error.h"
#include "afpack/core/shape.h"
#include "afpack/core/tolerances.h"

namespace afpack {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;
P pt(Vec2 v) { return P(v.x, v.y); }

std::string ring_name(std::size_t region, std::size_t ring) {
  std::string s = "polygon " + std::to_string(region + 1);
  return ring == 0 ? s + " outer ring" : s + " hole " + std::to_string(ring);
}

// Removes repeated and collinear (including spike) vertices until none remain.
void clean_ring(Ring& r) {
  bool changed = true;
  while (changed && r.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < r.size() && r.size() >= 3; ++i) {
      const std::size_t n = r.size();
      const Vec2 a = r[(i + n - 1) % n], b = r[i], c = r[(i + 1) % n];
      if (b == c || CGAL::orientation(pt(a), pt(b), pt(c)) == CGAL::COLLINEAR) {
        r.erase(r.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
}

bool proper_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const auto o1 = CGAL::orientation(pt(a), pt(b), pt(c)), o2 = CGAL::orientation(pt(a), pt(b), pt(d));
  const auto o3 = CGAL::orientation(pt(c), pt(d), pt(a)), o4 = CGAL::orientation(pt(c), pt(d), pt(b));
  if (o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR)
    return o1 != o2 && o3 != o4;
  // Collinear overlap of positive length is a crossing too (rings share an edge piece).
  if (o1 == CGAL::COLLINEAR && o2 == CGAL::COLLINEAR) {
    auto on = [](Vec2 p, Vec2 q, Vec2 r) {  // r strictly inside segment pq (collinear)
      return CGAL::collinear_are_strictly_ordered_along_line(pt(p), pt(r), pt(q));
    };
    return on(a, b, c) || on(a, b, d) || on(c, d, a) || on(c, d, b) || (a == c && b == d) || (a == d && b == c);
  }
  return false;
}

CGAL::Bounded_side side_of(const Ring& r, Vec2 p) {
  std::vector<P> pts;
  pts.reserve(r.size());
  for (Vec2 v : r) pts.push_back(pt(v));
  return CGAL::bounded_side_2(pts.begin(), pts.end(), pt(p), K());
}

// Rings a and b must not cross; b's vertices off a's boundary must be on the given side.
void check_pair(const Ring& a, const Ring& b, const std::string& an, const std::string& bn, const std::string& src,
                CGAL::Bounded_side want_b_in_a, const char* rel, bool may_meet) {
  for (std::size_t i = 0; may_meet && i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (proper_cross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) {
        const bool along = CGAL::collinear(pt(a[i]), pt(a[(i + 1) % a.size()]), pt(b[j])) &&
                           CGAL::collinear(pt(a[i]), pt(a[(i + 1) % a.size()]), pt(b[(j + 1) % b.size()]));
        if (along)  // rings may touch at points only (OGC); a shared piece of edge is one ring
          throw Input_error(src + ": " + bn + " shares a piece of an edge with " + an + " (edge from vertex " +
                            std::to_string(j + 1) + " runs along edge from vertex " + std::to_string(i + 1) +
                            "); rings may touch at points only: merge polygons that share an edge into one");
        throw Input_error(src + ": " + bn + " crosses " + an + " (edge from vertex " + std::to_string(j + 1) +
                          " crosses edge from vertex " + std::to_string(i + 1) + ")");
      }
  for (std::size_t j = 0; j < b.size(); ++j) {
    const auto s = side_of(a, b[j]);
    if (s == CGAL::ON_BOUNDARY) continue;
    if (s != want_b_in_a)
      throw Input_error(src + ": " + bn + " vertex " + std::to_string(j + 1) + " lies " + rel + " " + an);
    return;  // one off-boundary vertex decides: the rings do not cross
  }
}

}  // namespace

void Domain::validate(const std::string& src) {
  if (regions.empty()) throw Input_error(src + ": domain has no polygon");
  for (std::size_t g = 0; g < regions.size(); ++g) {
    Region& reg = regions[g];
    for (std::size_t k = 0; k <= reg.holes.size(); ++k) {
      Ring& r = k == 0 ? reg.outer : reg.holes[k - 1];
      const std::string name = ring_name(g, k);
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (!std::isfinite(r[i].x) || !std::isfinite(r[i].y))
          throw Input_error(src + ": " + name + " vertex " + std::to_string(i + 1) + " is not a finite number");
        // Beyond it CGAL's sweep met an assertion (the fuzzer: coordinates near 1e165).
        const double c = std::max(std::fabs(r[i].x), std::fabs(r[i].y));
        if (c > tol::max_coordinate) {
          throw Input_error(src + ": polygon " + std::to_string(g) + (k ? " hole " + std::to_string(k - 1) : " outer ring") +
                            " vertex " + std::to_string(i) + " has a coordinate of " + message_number(c) +
                            ", beyond +-1e15 where the double filters' error bounds hold (shift or scale the domain)");
        }
      }
      clean_ring(r);
      if (r.size() < 3) throw Input_error(src + ": " + name + " has zero area (fewer than 3 distinct non-collinear vertices)");
      std::vector<P> pts;
      for (Vec2 v : r) pts.push_back(pt(v));
      if (!CGAL::is_simple_2(pts.begin(), pts.end(), K())) {
        // Name a vertex: the first edge that crosses a non-adjacent edge.
        std::size_t bad = 0;
        for (std::size_t i = 0; i < r.size() && !bad; ++i)
          for (std::size_t j = i + 2; j < r.size(); ++j) {
            if (i == 0 && j + 1 == r.size()) continue;
            if (proper_cross(r[i], r[(i + 1) % r.size()], r[j], r[(j + 1) % r.size()])) { bad = i + 1; break; }
          }
        throw Input_error(src + ": " + name + " is self-intersecting" +
                          (bad ? " (edge from vertex " + std::to_string(bad) + ")" : std::string(" (touches itself)")));
      }
      const auto o = CGAL::orientation_2(pts.begin(), pts.end(), K());
      if ((k == 0) != (o == CGAL::COUNTERCLOCKWISE)) std::reverse(r.begin(), r.end());
    }
  }
  // Rings against rings: CGAL's surface sweep over all segments (O(E log E), exact
  // kernel: it constructs intersection points) tells whether any two segments meet
  // other than at shared end points. Only if some do (a vertex of one ring on another's
  // edge, or a crossing) are ring pairs compared segment by segment, to accept the
  // touch or name the crossing; otherwise one vertex per ring pair decides nesting.
  bool may_meet = false;
  {
    using EK = CGAL::Exact_predicates_exact_constructions_kernel;
    using Traits = CGAL::Arr_segment_traits_2<EK>;
    std::vector<Traits::Curve_2> all;
    for (const Region& reg : regions)
      for (std::size_t k = 0; k <= reg.holes.size(); ++k) {
        const Ring& r = k == 0 ? reg.outer : reg.holes[k - 1];
        for (std::size_t i = 0; i < r.size(); ++i) {
          const Vec2 a = r[i], b = r[(i + 1) % r.size()];
          all.emplace_back(EK::Point_2(a.x, a.y), EK::Point_2(b.x, b.y));
        }
      }
    may_meet = CGAL::do_curves_intersect(all.begin(), all.end());
  }
  for (std::size_t g = 0; g < regions.size(); ++g) {
    const Region& reg = regions[g];
    for (std::size_t k = 0; k < reg.holes.size(); ++k) {
      check_pair(reg.outer, reg.holes[k], ring_name(g, 0), ring_name(g, k + 1), src, CGAL::ON_BOUNDED_SIDE, "outside",
                 may_meet);
      for (std::size_t l = 0; l < k; ++l)
        check_pair(reg.holes[l], reg.holes[k], ring_name(g, l + 1), ring_name(g, k + 1), src, CGAL::ON_UNBOUNDED_SIDE,
                   "inside", may_meet);
    }
  }
  for (std::size_t g = 0; g < regions.size(); ++g)
    for (std::size_t h = 0; h < g; ++h)
      check_pair(regions[h].outer, regions[g].outer, ring_name(h, 0), ring_name(g, 0), src, CGAL::ON_UNBOUNDED_SIDE,
                 "inside", may_meet);
  if (!(area() > 0)) throw Input_error(src + ": domain has zero area");
}

// A ring's signed area (CCW positive): polygon_area, about its first vertex.
static double ring_area(const Ring& r) { return polygon_area({r.data(), static_cast<int>(r.size())}); }

std::vector<Boundary_segment> Domain::segments() const {
  std::vector<Boundary_segment> s;
  std::size_t total = 0;
  for (const Region& g : regions) {
    total += g.outer.size();
    for (const Ring& h : g.holes) total += h.size();
  }
  s.reserve(total);
  for (std::size_t g = 0; g < regions.size(); ++g)
    for (std::size_t k = 0; k <= regions[g].holes.size(); ++k) {
      const Ring& r = k == 0 ? regions[g].outer : regions[g].holes[k - 1];
      for (std::size_t i = 0; i < r.size(); ++i)
        s.push_back({r[i], r[(i + 1) % r.size()], static_cast<int>(g), static_cast<int>(k)});
    }
  return s;
}

double Domain::area() const {
  double a = 0;
  for (const Region& g : regions) {
    a += ring_area(g.outer);
    for (const Ring& h : g.holes) a += ring_area(h);  // CW: negative
  }
  return a;
}

void Domain::bbox(Vec2& lo, Vec2& hi) const {
  lo = {HUGE_VAL, HUGE_VAL};
  hi = {-HUGE_VAL, -HUGE_VAL};
  for (const Region& g : regions)
    for (Vec2 v : g.outer) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
    }
}

int domain_side(const Domain& d, Vec2 p) {
  for (const Region& g : d.regions) {
    const auto s = side_of(g.outer, p);
    if (s == CGAL::ON_UNBOUNDED_SIDE) continue;
    if (s == CGAL::ON_BOUNDARY) return 0;
    for (const Ring& h : g.holes) {
      const auto sh = side_of(h, p);
      if (sh == CGAL::ON_BOUNDARY) return 0;
      if (sh == CGAL::ON_BOUNDED_SIDE) return -1;
    }
    return 1;
  }
  return -1;
}

double band_area(const Domain& d, Vec2 g, double lo, double hi) {
  // Keep the part of ring r where s * (h(p) - level) >= 0.
  auto clip = [&](const Ring& r, double level, double s) {
    Ring out;
    const std::size_t n = r.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = r[i], b = r[(i + 1) % n];
      const double fa = s * (-dot(a, g) - level), fb = s * (-dot(b, g) - level);
      if (fa >= 0) out.push_back(a);
      if ((fa >= 0) != (fb >= 0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
    }
    return out;
  };
  double a = 0;
  for (const Region& rg : d.regions) {
    a += ring_area(clip(clip(rg.outer, lo, 1), hi, -1));
    for (const Ring& h : rg.holes) a += ring_area(clip(clip(h, lo, 1), hi, -1));
  }
  return a;
}

}  // namespace afpack
