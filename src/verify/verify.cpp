#include "afpack/verify/verify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "afpack/geometry/contact.h"
#include "afpack/geometry/gjk.h"
#include "afpack/geometry/penetration.h"
#include "afpack/io/wkt.h"
#include "afpack/geometry/hull.h"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "afpack/packing/grid.h"
#include "afpack/domain/locator.h"
#include "afpack/stats/empty_disc.h"

namespace afpack {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;  // exact predicates only

// What one pass over particles [begin, end) found. The two halves of a large packing are
// checked on two threads and merged in index order, so the report (its first notes
// included) is the one a single pass gives.
struct Tally {
  long overlapping = 0, outside = 0, touching = 0;
  double max_penetration = 0, min_gap = -1;
  std::vector<std::string> notes;  // the first 10
  void note(const std::string& s) {
    if (notes.size() < 10) notes.push_back(s);
  }
  void gap(double g) {
    if (min_gap < 0 || g < min_gap) min_gap = g;
  }
};

template <class F>
void two_halves(std::size_t n, Verify_report& r, F&& pass) {
  Tally a, b;
  const std::size_t mid = n < 20000 ? n : n / 2;  // small packings: one thread
  if (mid < n) {
    std::thread t([&] { pass(mid, n, b); });
    pass(0, mid, a);
    t.join();
  } else {
    pass(0, n, a);
  }
  for (const Tally* x : {&a, &b}) {
    r.overlapping_pairs += x->overlapping;
    r.outside += x->outside;
    r.touching_pairs += x->touching;
    r.max_penetration = std::max(r.max_penetration, x->max_penetration);
    if (x->min_gap >= 0 && (r.min_gap < 0 || x->min_gap < r.min_gap)) r.min_gap = x->min_gap;
    for (const std::string& s : x->notes)
      if (r.violations.size() < 10) r.violations.push_back(s);
  }
}

// A point strictly inside the convex polygon p, certified with exact orientation.
bool interior_point(Poly_view p, Vec2& out) {
  auto strictly_inside = [&](Vec2 q) {
    for (int i = 0; i < p.n; ++i)
      if (CGAL::orientation(K::Point_2(p[i].x, p[i].y), K::Point_2(p[(i + 1) % p.n].x, p[(i + 1) % p.n].y),
                            K::Point_2(q.x, q.y)) != CGAL::LEFT_TURN)
        return false;
    return true;
  };
  Vec2 m{0, 0};
  for (int i = 0; i < p.n; ++i) m = m + p[i];
  m = (1.0 / p.n) * m;
  if (strictly_inside(m)) return (out = m, true);
  for (int i = 2; i < p.n; ++i) {  // centroids of fan triangles
    const Vec2 q{(p[0].x + p[i - 1].x + p[i].x) / 3, (p[0].y + p[i - 1].y + p[i].y) / 3};
    if (strictly_inside(q)) return (out = q, true);
  }
  return false;
}

// Distance between two disjoint convex polygons: attained from a vertex to an edge.
// The pairs are ranked in double; the two nearest are re-measured in long double, which
// resolves gaps far below double's resolution at the coordinates' magnitude.
double vertex_edge_gap(Poly_view a, Poly_view b) {
  struct Cand { double d2; Vec2 v, p, q; };
  Cand c1{HUGE_VAL, {}, {}, {}}, c2 = c1;
  auto scan = [&](Poly_view x, Poly_view y) {
    for (int k = 0; k < y.n; ++k) {
      const Vec2 p = y[k], q = y[(k + 1) % y.n], t = q - p;
      const double l2 = norm2(t);
      for (int i = 0; i < x.n; ++i) {
        const Vec2 w = x[i] - p;
        const double u = dot(w, t);
        const double d2 = u <= 0 ? norm2(w) : (u >= l2 ? norm2(x[i] - q) : cross(t, w) * cross(t, w) / l2);
        if (d2 < c1.d2) { c2 = c1; c1 = {d2, x[i], p, q}; }
        else if (d2 < c2.d2) c2 = {d2, x[i], p, q};
      }
    }
  };
  scan(a, b);
  scan(b, a);
  auto exact_ish = [](const Cand& c) {
    const long double tx = (long double)c.q.x - c.p.x, ty = (long double)c.q.y - c.p.y;
    const long double px = (long double)c.v.x - c.p.x, py = (long double)c.v.y - c.p.y;
    long double u = (px * tx + py * ty) / (tx * tx + ty * ty);
    u = u < 0 ? 0 : (u > 1 ? 1 : u);
    const long double dx = px - u * tx, dy = py - u * ty;
    return static_cast<double>(std::sqrt(dx * dx + dy * dy));
  };
  return std::min(exact_ish(c1), c2.d2 < HUGE_VAL ? exact_ish(c2) : HUGE_VAL);
}

std::string jstr(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}
}  // namespace

std::string Verify_report::to_json() const {
  std::string s = "{\"certified\": " + std::string(certified() ? "true" : "false") +
                  ", \"particles\": " + std::to_string(particles) +
                  ", \"overlapping_pairs\": " + std::to_string(overlapping_pairs) +
                  ", \"outside\": " + std::to_string(outside) + ", \"nonconvex\": " + std::to_string(nonconvex) +
                  ", \"touching_pairs\": " + std::to_string(touching_pairs) + ", \"max_penetration\": " +
                  format_double(max_penetration) + ", \"min_gap\": " + format_double(min_gap) + ", \"violations\": [";
  for (std::size_t i = 0; i < violations.size(); ++i) s += (i ? ", " : "") + jstr(violations[i]);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", time_s);
  return s + "], \"largest_empty_disc\": " + led_json() + ", \"time_s\": " + buf + "}";
}

std::string Verify_report::led_json() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"radius\": %s, \"upper_bound\": %s, \"center\": [%s, %s], \"mean_circumradius\": %s, "
                "\"relative\": %s, \"relative_upper_bound\": %s, \"tolerance\": %s, \"evaluations\": %ld, "
                "\"converged\": %s, \"time_s\": %.3f}",
                format_double(led_radius).c_str(), format_double(led_upper).c_str(), format_double(led_centre.x).c_str(),
                format_double(led_centre.y).c_str(), format_double(mean_radius).c_str(),
                format_double(mean_radius > 0 ? led_radius / mean_radius : 0).c_str(),
                format_double(mean_radius > 0 ? led_upper / mean_radius : 0).c_str(), format_double(led_tolerance).c_str(),
                led_evaluations, led_converged ? "true" : "false", led_time_s);
  return buf;
}

Verify_report verify_packing(const Domain& domain, const std::vector<Ring>& particles) {
  std::vector<Vec2> verts;
  std::vector<std::uint32_t> first{0};
  for (const Ring& p : particles) {
    verts.insert(verts.end(), p.begin(), p.end());
    first.push_back(static_cast<std::uint32_t>(verts.size()));
  }
  return verify_packing(domain, std::move(verts), first);
}

Verify_report verify_packing(const Domain& domain, std::vector<Vec2> verts_in, const std::vector<std::uint32_t>& first_in) {
  const auto t0 = std::chrono::steady_clock::now();
  Verify_report r;
  const std::size_t n = first_in.empty() ? 0 : first_in.size() - 1;
  r.particles = static_cast<long>(n);
  auto note = [&](const std::string& s) {
    if (r.violations.size() < 10) r.violations.push_back(s);
  };
  // Flat storage (one allocation, not one per particle); clockwise rings are reversed in place.
  std::vector<Vec2>& flat = verts_in;
  const std::vector<std::uint32_t>& off = first_in;
  struct Flat {
    const std::vector<Vec2>& v;
    const std::vector<std::uint32_t>& f;
    Poly_view operator[](std::size_t i) const { return {v.data() + f[i], static_cast<int>(f[i + 1] - f[i])}; }
  } const ps{flat, off};
  std::vector<char> ok(n, 1);
  std::vector<Vec2> centre(n);
  std::vector<double> rad(n, 0);
  double rmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Poly_view v = ps[i];
    if (!is_strictly_convex_ccw(v)) {
      std::reverse(flat.begin() + off[i], flat.begin() + off[i + 1]);
      v = ps[i];
    }
    if (!is_strictly_convex_ccw(v)) {
      ++r.nonconvex;
      ok[i] = 0;
      note("particle " + std::to_string(i + 1) + " is not strictly convex");
      continue;
    }
    Vec2 m{0, 0};
    for (int k = 0; k < v.n; ++k) m = m + v[k];
    centre[i] = (1.0 / v.n) * m;
    for (int k = 0; k < v.n; ++k) rad[i] = std::max(rad[i], norm(v[k] - centre[i]));
    rad[i] *= 1 + 1e-12;
    rmax = std::max(rmax, rad[i]);
  }
  // Containment: no boundary segment crosses the interior, and an interior point is in
  // the domain (then the connected interior is, and the closed particle in the closed domain).
  Vec2 lo, hi;
  domain.bbox(lo, hi);
  const Domain_locator loc(domain, rmax > 0 ? 2 * rmax : 1e-3 * norm(hi - lo));
  const auto& segs = loc.segments();
  const Segment_grid& sg = loc.grid();
  two_halves(n, r, [&](std::size_t begin, std::size_t end, Tally& t) {
    for (std::size_t i = begin; i < end; ++i) {
      if (!ok[i]) continue;
      const Poly_view v = ps[i];
      bool out = false;
      sg.query(centre[i], rad[i], [&](int s) {
        if (out) return;
        const Vec2 two[2] = {segs[s].a, segs[s].b};
        if (polygon_contact<K>(v, Poly_view{two, 2}) == Contact_state::overlap) out = true;
      });
      Vec2 q;
      if (!out && (!interior_point(v, q) || loc.side(q) <= 0)) out = true;
      if (out) {
        ++t.outside;
        t.note("particle " + std::to_string(i + 1) + " is not inside the domain");
      }
    }
  });
  // Pairs through a grid of centres; each pair is tested once (j < i), in the order a
  // grid filled particle by particle visits them.
  Particle_grid g;
  g.init(lo, hi, std::max(2 * rmax, 1e-300), std::max<std::int64_t>(1 << 16, 4 * (std::int64_t)n));
  for (std::size_t i = 0; i < n; ++i)
    if (ok[i]) g.insert(static_cast<int>(i), centre[i]);
  two_halves(n, r, [&](std::size_t begin, std::size_t end, Tally& t) {
    for (std::size_t i = begin; i < end; ++i) {
      if (!ok[i]) continue;
      const Poly_view v = ps[i];
      g.query(centre[i], rad[i] + rmax, [&](int j) {
        if (static_cast<std::size_t>(j) >= i) return;
        const double rr = rad[i] + rad[j];
        if (norm2(centre[j] - centre[i]) > rr * rr) return;
        const Poly_view w = ps[j];
        const Contact_state st = polygon_contact<K>(v, w);
        if (st == Contact_state::overlap) {
          ++t.overlapping;
          t.max_penetration = std::max(t.max_penetration, penetration_depth(v, w));
          t.note("particles " + std::to_string(j + 1) + " and " + std::to_string(i + 1) + " overlap");
        } else if (st == Contact_state::touch) {
          ++t.touching;
        } else {
          // GJK is accurate for clear gaps; near zero it reports contact, so the gap of an
          // exactly separated pair is then measured vertex-to-edge in long double.
          const Gjk_result gr = gjk_distance(v, w);
          t.gap((!gr.overlap && gr.distance > 1e-9 * (rad[i] + rad[j])) ? gr.distance : vertex_edge_gap(v, w));
        }
      });
    }
  });
  // Largest empty disc, over the convex particles (the others were counted as faults).
  {
    const auto t1 = std::chrono::steady_clock::now();
    // The particles as they are when all are convex (the usual case); else a copy of the
    // convex ones.
    const bool all_ok = std::find(ok.begin(), ok.end(), 0) == ok.end();
    std::vector<Vec2> verts;
    std::vector<std::uint32_t> first{0};
    std::vector<Vec2> cs;
    std::vector<float> rs;
    double rsum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!ok[i]) continue;
      if (!all_ok) {
        verts.insert(verts.end(), flat.begin() + off[i], flat.begin() + off[i + 1]);
        first.push_back(static_cast<std::uint32_t>(verts.size()));
      }
      cs.push_back(centre[i]);
      float rf = static_cast<float>(rad[i]);
      if (static_cast<double>(rf) < rad[i]) rf = std::nextafter(rf, HUGE_VALF);
      rs.push_back(rf);
      rsum += rad[i];
    }
    r.mean_radius = cs.empty() ? 0 : rsum / static_cast<double>(cs.size());
    Clearance_field field(loc, rmax > 0 ? 2 * rmax : loc.grid().index().side());
    field.update({all_ok ? flat.data() : verts.data(), all_ok ? off.data() : first.data(), cs.data(), rs.data(), cs.size()});
    // 1e-3 of the mean size: far below what separates "room" from "no room".
    r.led_tolerance = 1e-3 * (r.mean_radius > 0 ? r.mean_radius : norm(hi - lo));
    // Bounded work (1e5 + 16 per particle; a normal packing needs 4-10 per particle).
    const Empty_disc e = largest_empty_disc(field, r.led_tolerance, 100000 + 16 * static_cast<long>(cs.size()));
    r.led_converged = e.converged;
    r.led_radius = e.radius;
    r.led_upper = e.upper;
    r.led_centre = e.centre;
    r.led_evaluations = e.evaluations;
    r.led_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace afpack
