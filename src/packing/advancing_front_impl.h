// The advancing front, closed form (Xia §3, Alg. 6) and open form (§4, Alg. 7),
// templated on the kernel. Included only by packing/instantiate_<mode>.cpp.
//
// Front: cyclic doubly linked lists of nodes; a node is a particle, the interior
// boundary P0 (a compound of convex pieces) or a boundary segment (a wall). New
// particles go on the right of each oriented front segment (d -> e); the filled region
// is on the left. The closed form starts from three particles or a ring around P0 and
// walks the front (§3.3); the open form starts from the outer ring's walls and always
// takes the lowest segment along gravity next, which fills layer by layer from the
// lowest corner (Alg. 7) in any domain.
#pragma once
#include <algorithm>
#include <array>
#include <queue>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <vector>

#include "afpack/core/detmath.h"
#include "afpack/core/error.h"
#include "afpack/core/tolerances.h"
#include "afpack/domain/partition.h"
#include "afpack/geometry/contact.h"
#include "afpack/geometry/gjk.h"
#include "afpack/geometry/penetration.h"
#include "afpack/geometry/placement.h"
#include "afpack/packing/grid.h"
#include "afpack/packing/packing.h"
#include "certify.h"
#include "inner_centre.h"

namespace afpack::detail {

template <class K>
class Front_packer {
 public:
  Front_packer(const Domain& dom, const Pack_params& p) : m_dom(dom), m_p(p), m_src(p.particles, p.seed) {}

  Packing run();

 private:
  using P = typename K::Point_2;
  static constexpr bool fast = std::is_same<K, CGAL::Simple_cartesian<double>>::value;

  struct Node {
    int elem;  // >= 0: particle id; -1: the interior boundary P0; <= -10: wall -10 - s
    int next, prev;
    bool dead;
    bool alive = true;       // still on the front
    unsigned version = 0;    // bumped when the segment (this, next) changes (open form heap)
  };
  static int wall_elem(int s) { return -10 - s; }
  static int wall_of(int elem) { return elem <= -10 ? -10 - elem : -1; }
  enum class Fit { ok, reject };

  // ---- elements -------------------------------------------------------------------
  void pieces(int elem, std::vector<Element>& out) const {
    out.clear();
    if (elem >= 0) out.push_back(Element::polygon(m_out.particles.poly(elem), m_out.particles.center[elem]));
    else if (elem <= -10) out.push_back(Element::segment(m_seg_pts[wall_of(elem)].data()));
    else
      for (const Ring& r : m_ib_pieces) out.push_back(Element::polygon({r.data(), (int)r.size()}, m_ib_ref));
  }
  // Reference point of el for the side rule against `other` (a wall: its point nearest
  // to other's reference; two walls: the wall's midpoint), as place() defines it.
  Vec2 ref(int el, int other = -2) const {
    if (el >= 0) return m_out.particles.center[el];
    if (el == -1) return m_ib_ref;
    const auto& w = m_seg_pts[wall_of(el)];
    if (other == -2 || other <= -10) return 0.5 * (w[0] + w[1]);
    const Vec2 o = ref(other), t = w[1] - w[0];
    const double u = std::clamp(dot(o - w[0], t) / norm2(t), 0.0, 1.0);
    return w[0] + u * t;
  }

  // ---- Alg. 3 over compound elements: best admissible point over piece pairs --------
  bool place_on(int d, int e, const Candidate& cand, Vec2& c) {
    pieces(d, m_pd);
    pieces(e, m_pe);
    ++m_out.stats.attempts;
    bool found = false;
    double best = 0;
    const Vec2 rd = ref(d, e), dir = ref(e, d) - rd;
    for (const Element& a : m_pd)
      for (const Element& b : m_pe) {
        const auto pc = place<K>(a, b, cand.view(), m_scratch);
        if (!pc) continue;
        const Vec2 q{CGAL::to_double(pc->x()), CGAL::to_double(pc->y())};
        if ((m_pd.size() > 1 || m_pe.size() > 1) && overlaps_compound_piece(q, cand)) continue;
        const double score = cross(q - rd, dir);
        if (!found || score > best) {
          found = true;
          best = score;
          c = q;
        }
      }
    if (!found) ++m_out.stats.no_placement;
    return found;
  }
  // A point touching one convex piece of P0 may lie inside another piece's locus.
  bool overlaps_compound_piece(Vec2 c, const Candidate& cand) {
    instance(cand, c, m_tmp);
    for (const Ring& r : m_ib_pieces)
      if (polygon_contact<K>(Poly_view{m_tmp.data(), (int)m_tmp.size()}, Poly_view{r.data(), (int)r.size()}) ==
          Contact_state::overlap)
        return true;
    return false;
  }

  static void instance(const Candidate& cand, Vec2 c, std::vector<Vec2>& v) {
    v.resize(cand.offsets.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = c + cand.offsets[i];  // Eq. 13
  }

  // ---- boundary ---------------------------------------------------------------------
  // Boundary segments whose bbox cells meet the particle's disc, deduplicated.
  void near_segments(Vec2 c, double r, std::vector<int>& out) {
    out.clear();
    m_seg_grid.query(c, r, [&](int s) { out.push_back(s); });
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  // Does the particle cross segment s (interiors meet)? Filter first, then exact.
  bool crosses(Poly_view v, int s) {
    const Boundary_segment& b = m_segs[s];
    if (strictly_left_of_line(v, b.a, b.b)) return false;
    const Vec2 two[2] = {b.a, b.b};
    if (separated_along(v, Poly_view{two, 2}, b.b - b.a) || separated_along(Poly_view{two, 2}, v, b.b - b.a) ||
        separated_along(v, Poly_view{two, 2}, b.a - b.b) || separated_along(Poly_view{two, 2}, v, b.a - b.b))
      return false;
    if (!fast) ++m_out.stats.exact_handoffs;
    return polygon_contact<K>(v, Poly_view{two, 2}) == Contact_state::overlap;
  }
  // The particle lies in the closed domain: no boundary segment crosses its interior and
  // its reference point is inside (then its whole interior is, being connected).
  bool contained(Poly_view v, Vec2 c, double r) {
    near_segments(c, r, m_segs_near);
    // No boundary within the circumscribed disc: the particle touches d (inside), so the
    // whole disc is inside. (The first particle is checked with domain_side directly.)
    if (m_segs_near.empty()) return true;
    for (int s : m_segs_near)
      if (crosses(v, s)) return false;
    return domain_side(m_dom, c) > 0;
  }
  // Eq. 6 signed distance from the particle to the line of segment s, if the particle is
  // in its active area (Eq. 8-10); +inf otherwise.
  double line_distance(Poly_view v, int s) const {
    const Boundary_segment& b = m_segs[s];
    const Vec2 t = b.b - b.a;
    const double len = norm(t);
    const Vec2 n{-t.y / len, t.x / len};  // inner normal: domain on the left
    double dmin = HUGE_VAL, pmin = HUGE_VAL, pmax = -HUGE_VAL;
    for (int i = 0; i < v.n; ++i) {
      dmin = std::min(dmin, dot(v[i] - b.a, n));
      const double p = dot(v[i] - b.a, t) / len;
      pmin = std::min(pmin, p);
      pmax = std::max(pmax, p);
    }
    if (pmax < 0 || pmin > len) return HUGE_VAL;
    return dmin;
  }

  // Alg. 4: bisection on the size so that the particle touches d, e and segment s.
  // Returns ok with cand resized and c placed, gap to s in [0, fit_gap * size].
  Fit fit_to_line(int d, int e, Candidate& cand, Vec2& c, int s, double lo_bound, double hi_bound) {
    ++m_out.stats.boundary_fits;
    auto eval = [&](double lam, Vec2& at, double& dist) {
      cand.resize(lam);
      if (!place_on(d, e, cand, at)) return false;
      instance(cand, at, m_tmp);
      dist = line_distance({m_tmp.data(), (int)m_tmp.size()}, s);
      return true;
    };
    const double lam_n = cand.size;
    double d1;
    Vec2 at = c;
    instance(cand, c, m_tmp);
    d1 = line_distance({m_tmp.data(), (int)m_tmp.size()}, s);
    const double tau1 = tol::fit_gap * cand.size;
    double a, b;
    Vec2 ca = c;
    if (d1 >= 0 && d1 <= tau1) return Fit::ok;
    if (d1 < 0) {
      b = lam_n;
      double d2;
      if (!eval(lo_bound, at, d2) || d2 < 0) return Fit::reject;  // even lambda_l overlaps
      a = lo_bound;
      ca = at;
      if (d2 <= tol::fit_gap * lo_bound) { c = at; return Fit::ok; }
    } else {
      if (!m_p.grow_to_boundary) return Fit::ok;
      a = lam_n;
      double d2;
      if (!eval(hi_bound, at, d2)) { cand.resize(lam_n); return Fit::ok; }
      if (d2 >= 0) { cand.resize(lam_n); return Fit::ok; }  // lambda_u does not reach: keep lambda_n
      b = hi_bound;
    }
    for (int k = 0; k < tol::fit_max_steps && b - a > tol::fit_lambda * b; ++k) {
      const double lam = 0.5 * (a + b);
      double d3;
      if (!eval(lam, at, d3) || d3 < 0) { b = lam; continue; }
      a = lam;
      ca = at;
      if (d3 <= tol::fit_gap * lam) break;
    }
    cand.resize(a);
    c = ca;
    return Fit::ok;
  }

  // Walls that are d or e, and P0's ring when P0 is d or e: the particle touches them by
  // construction, so they are neither fitted against nor, up to rounding, a containment
  // failure.
  bool touches_by_construction(int s, int d, int e) const {
    if (s == wall_of(d) || s == wall_of(e)) return true;
    return (d == -1 || e == -1) && m_segs[s].region == m_p.ib_region && m_segs[s].ring == m_p.ib_hole + 1;
  }

  // Boundary treatment of a placed candidate (Alg. 6 step 4b, Fig. 10, Eq. 17-18):
  // fit to the most penetrated boundary line, then re-check the others (corners),
  // each re-fit only shrinking. With grow_to_boundary, a clear particle whose line is
  // within reach is grown to touch it (Alg. 4, branch d1 > 0).
  Fit treat_boundary(int d, int e, Candidate& cand, Vec2& c, bool& fitted) {
    fitted = false;
    const Shape_spec& spec = m_p.particles.shapes[cand.shape];
    const Distribution& sd = spec.has_size ? spec.size : m_p.particles.size;
    const double lo = m_p.lambda_l > 0 ? m_p.lambda_l : sd.min;  // §3.5.2: lambda_l = lambda_min
    const double hi = m_p.lambda_u > 0 ? m_p.lambda_u : sd.max;  // lambda_u = lambda_max
    const double reach = cand.radius * (std::max(hi, cand.size) / cand.size);
    if (norm(c - m_c0) + reach < m_r_eb) return Fit::ok;  // Eq. 18
    double upper = hi;
    for (int round = 0; round <= tol::fit_max_lines; ++round) {
      instance(cand, c, m_tmp);
      const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
      near_segments(c, reach, m_segs_near);
      int target = -1;
      double td = HUGE_VAL;
      bool crossing = false;
      for (int s : m_segs_near) {
        if (touches_by_construction(s, d, e)) continue;
        const double dist = line_distance(v, s);
        if (dist == HUGE_VAL) continue;
        if (dist < 0 && crosses(v, s)) {
          if (!crossing || dist < td) { target = s; td = dist; }
          crossing = true;
        } else if (!crossing && round == 0 && m_p.grow_to_boundary && dist >= 0 && dist < td) {
          target = s;
          td = dist;
        }
      }
      if (target < 0 || (!crossing && round > 0)) return Fit::ok;
      // Without the lifting fix (Fig. 14A) the open form behaves as the earlier AFA: a
      // particle crossing a wall of the front is not fitted (Eq. 19, Alg. 4) but re-placed
      // against its neighbour and that wall, which lifts the ends of the layers.
      if (crossing && m_open && !m_p.lifting_fix && m_segs[target].ring == 0) return Fit::reject;
      if (fit_to_line(d, e, cand, c, target, lo, crossing ? std::min(upper, cand.size) : upper) == Fit::reject)
        return Fit::reject;
      instance(cand, c, m_tmp);
      const double gap = line_distance({m_tmp.data(), (int)m_tmp.size()}, target);
      fitted = fitted || (gap >= 0 && gap <= 1e-9 * cand.size);
      upper = cand.size;
    }
    return Fit::reject;  // still crossing after fit_max_lines re-fits
  }

  // ---- neighbours ---------------------------------------------------------------------
  // Overlapped particles of the candidate at its vertices v (Fig. 13 broad phase, then
  // GJK in fast mode, proven filter + exact SAT otherwise). d and e are skipped in fast
  // mode: they touch by construction and double GJK cannot tell touch from overlap.
  void overlapped(Poly_view v, Vec2 c, double r, int d, int e, std::vector<int>& out) {
    out.clear();
    const auto& ps = m_out.particles;
    m_grid.query(c, r + m_rmax, [&](int j) {
      const double rr = (r + ps.radius[j]) * (1 + tol::broad_margin);
      if (norm2(ps.center[j] - c) > rr * rr) return;
      const Poly_view w = ps.poly(j);
      if (fast) {
        if (j == d || j == e) return;
        if (gjk_distance(v, w).overlap) out.push_back(j);
        return;
      }
      if (separated_along(v, w, ps.center[j] - c) || separated_along(w, v, c - ps.center[j])) return;
      ++m_out.stats.exact_handoffs;
      if (polygon_contact<K>(v, w) == Contact_state::overlap) out.push_back(j);
    });
  }

  // Rounding may push a particle placed exactly against d and e (and a wall) a few ulps
  // into them. Nudge it away from all of them (the sum of the unit directions from their
  // references, a wall's inner normal), 4 ulp * 2^k of the coordinate magnitude, until
  // none overlaps. d or e == -2: no element.
  Vec2 inner_normal(int s) const {
    const Vec2 t = m_segs[s].b - m_segs[s].a;
    return (1.0 / norm(t)) * Vec2{-t.y, t.x};
  }
  // Unit direction away from the touched elements (0 if they cancel).
  Vec2 away(Vec2 c, int d, int e, int wall) const {
    Vec2 u = Vec2{0, 0};
    for (int j : m_tiny) {
      const Vec2 w = c - m_out.particles.center[j];
      const double l = norm(w);
      if (l > 0) u = u + (1.0 / l) * w;
    }
    for (int el : {d, e}) {
      if (el == -2) continue;
      if (el <= -10) {
        if (wall_of(el) != wall) u = u + inner_normal(wall_of(el));
        continue;
      }
      const Vec2 w = c - ref(el);
      const double l = norm(w);
      if (l > 0) u = u + (1.0 / l) * w;
    }
    if (wall >= 0) u = u + inner_normal(wall);
    const double lu = norm(u);
    return lu > 0 ? (1.0 / lu) * u : Vec2{0, 0};
  }

  // Does the particle at c still overlap what it was placed against (d, e, the wall)
  // or the rounding-size overlaps in m_tiny?
  bool still_overlaps(const Candidate& cand, Vec2 c, int d, int e, int wall) {
    instance(cand, c, m_tmp);
    const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
    if (wall >= 0 && crosses(v, wall)) return true;
    for (int el : {d, e}) {
      if (el == -2) continue;
      if (el <= -10) {
        if (crosses(v, wall_of(el))) return true;
        continue;
      }
      pieces(el, m_pd);
      for (const Element& x : m_pd) {
        if (!fast) ++m_out.stats.exact_handoffs;
        if (polygon_contact<K>(v, x.poly) == Contact_state::overlap) return true;
      }
    }
    for (int j : m_tiny)
      if (polygon_contact<K>(v, m_out.particles.poly(j)) == Contact_state::overlap) return true;
    return false;
  }

  // First nudge the particle away from them by 4 ulp * 2^k; if they surround it (the
  // directions cancel, as for a lattice cell closing a hole), shrink it by 4 eps * 2^k
  // instead. Both are far below any tolerance a user sees (< 1e-7 relative).
  bool repair(Candidate& cand, Vec2& c, int d, int e, int wall = -1) {
    const Vec2 u = away(c, d, e, wall);
    const double mag = std::max({std::fabs(c.x), std::fabs(c.y), cand.radius});
    if (!(u == Vec2{0, 0}))
      for (int k = 0; k < tol::repair_max_steps; ++k) {
        const Vec2 c2 = c + std::ldexp(4 * DBL_EPSILON * mag, k) * u;
        if (!still_overlaps(cand, c2, d, e, wall)) {
          c = c2;
          ++m_out.stats.rounding_repairs;
          return true;
        }
      }
    const double size0 = cand.size;
    for (int k = 0; k < tol::repair_max_steps; ++k) {
      cand.resize(size0 * (1 - std::ldexp(4 * DBL_EPSILON, k)));
      if (!still_overlaps(cand, c, d, e, wall)) {
        ++m_out.stats.rounding_repairs;
        return true;
      }
    }
    cand.resize(size0);
    return false;
  }

  // When the front segment's particle cannot be fitted near the boundary, place it
  // against one of the two front particles and the nearest boundary line instead
  // (Fig. 4B), on the front's empty side: this fills the gaps the bisection leaves.
  bool wall_fallback(int d, int e, Candidate& cand, Vec2 c0, Vec2& c) {
    near_segments(c0, 2 * cand.radius, m_walls);
    if (m_walls.empty()) return false;
    instance(cand, c0, m_tmp);
    std::vector<std::pair<double, int>> order;
    for (int s : m_walls) order.push_back({line_distance({m_tmp.data(), (int)m_tmp.size()}, s), s});
    std::sort(order.begin(), order.end());
    const Vec2 rd = ref(d, e), re = ref(e, d);
    for (std::size_t k = 0; k < order.size() && k < 3; ++k) {
      const int w = order[k].second;
      const Vec2 two[2] = {m_segs[w].a, m_segs[w].b};
      for (int el : {d, e}) {
        if (el <= -10 || wall_of(el) == w) continue;  // against particles (or P0) only
        pieces(el, m_pd);
        for (const Element& x : m_pd)
          for (int flip = 0; flip < 2; ++flip) {
            const auto pc = flip ? place<K>(Element::segment(two), x, cand.view(), m_scratch)
                                 : place<K>(x, Element::segment(two), cand.view(), m_scratch);
            if (!pc) continue;
            Vec2 q{CGAL::to_double(pc->x()), CGAL::to_double(pc->y())};
            if (cross(re - rd, q - rd) >= 0) continue;  // not on the front's empty side
            if (certify(cand, q, el, -2, w) && m_over.empty()) {
              c = q;
              m_fb_el = el;
              m_fb_wall = w;
              return true;
            }
          }
      }
    }
    return false;
  }

  // Certifies the candidate at c: inside the domain and overlapping no particle. An
  // overlap with d or e only (or with P0's ring when P0 is d or e) comes from rounding
  // the exact touching position: it is repaired once by a nudge, then re-certified.
  // Returns false if the particle is outside; m_over lists overlapped particles.
  bool certify(Candidate& cand, Vec2& c, int d, int e, int wall = -1) {
    // Fast mode cannot afford exact checks against d and e; it keeps a slop instead, a
    // fixed nudge away from them (Box2D's linear slop in spirit), so rounding rarely
    // leaves a placed particle inside its neighbours.
    // Its scale is the magnitude of the numbers the placement was computed from: the
    // particle's coordinates, and for walls (long segments) the domain's extent.
    if (fast) {
      const double mag = std::max({std::fabs(c.x), std::fabs(c.y), cand.radius, (d <= -10 || e <= -10 || wall >= 0) ? m_dom_mag : 0.0});
      c = c + tol::fast_slop * mag * away(c, d, e, wall);
    }
    for (int pass = 0;; ++pass) {
      instance(cand, c, m_tmp);
      const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
      bool outside = false, rounding = false;
      near_segments(c, cand.radius, m_segs_near);
      for (int s : m_segs_near)
        if (crosses(v, s)) {
          (touches_by_construction(s, d, e) || s == wall ? rounding : outside) = true;
        }
      if (!m_segs_near.empty() && domain_side(m_dom, c) <= 0) outside = true;
      if (outside) return false;
      overlapped(v, c, cand.radius, d, e, m_over);
      // Overlaps of rounding size with particles other than d and e (a lattice neighbour
      // touching at a corner) are repaired too: nudged away from as well.
      m_tiny.clear();
      bool others = false;
      for (int j : m_over) {
        if (j == d || j == e) continue;
        if (!fast && penetration_depth(v, m_out.particles.poly(j)) < tol::rounding_depth * cand.radius)
          m_tiny.push_back(j);
        else
          others = true;
      }
      rounding = rounding || (!m_over.empty() && !others);
      if (!rounding) return true;
      if (others) {  // a real overlap: leave the rounding one in m_over for Fig. 9
        return true;
      }
      if (fast || pass > 0 || !repair(cand, c, d, e, wall)) {
        m_over.clear();
        return false;  // unrepairable: treat as blocked
      }
    }
  }

  // ---- front --------------------------------------------------------------------------
  int new_node(int elem) {
    m_nodes.push_back({elem, -1, -1, false});
    return static_cast<int>(m_nodes.size()) - 1;
  }
  void link(int a, int b) {
    m_nodes[a].next = b;
    m_nodes[b].prev = a;
  }
  void remove_between(int a, int b) {  // drop nodes strictly between a and b
    for (int k = m_nodes[a].next; k != b; k = m_nodes[k].next) {
      --m_front_size;
      m_nodes[k].alive = false;
    }
    link(a, b);
    m_nodes[a].dead = false;
  }
  // Front length over time (for the lifting-fix figure): every `stride` accepted
  // particles; when 1024 samples are held, every other one is dropped, stride doubles.
  void record_front() {
    if (m_out.particles.count() % m_front_stride) return;
    m_out.front_length.push_back({static_cast<long>(m_out.particles.count()), m_front_size});
    if (m_out.front_length.size() >= 1024) {
      std::vector<std::pair<long, long>> half;
      for (std::size_t i = 1; i < m_out.front_length.size(); i += 2) half.push_back(m_out.front_length[i]);
      m_out.front_length.swap(half);
      m_front_stride *= 2;
    }
  }
  void accept(const Candidate& cand, Vec2 c, bool fitted) {
    const int id = static_cast<int>(m_out.particles.count());
    m_out.particles.add({m_tmp.data(), (int)m_tmp.size()}, c, cand.size, cand.angle_deg, cand.shape, fitted,
                        cand.radius);
    m_grid.insert(id, c);
    m_rmax = std::max(m_rmax, cand.radius);
  }

  // Only walls strictly between front nodes a and b: a bridge may cover walls (the
  // bottom wall at the end of the first layer), never particles still on the front.
  bool only_walls_between(int a, int b) const {
    for (int k = m_nodes[a].next; k != b; k = m_nodes[k].next)
      if (m_nodes[k].elem > -10) return false;
    return true;
  }
  // After wall_fallback: if its wall is on the front near the segment (dn, en), set
  // (a, b) to the front nodes the new particle goes between (it touches m_fb_el and the
  // wall, so the nodes between those two are covered). False if the wall is not near.
  bool bridge_wall(int dn, int en, int& a, int& b) {
    const int we = wall_elem(m_fb_wall);
    const int el_node = m_fb_el == m_nodes[dn].elem ? dn : en;
    // Walk back from d (wall -> n -> el) or forward from e (el -> n -> wall).
    for (const bool back : {true, false}) {
      int k = back ? dn : en;
      for (int i = 0; i <= tol::front_window && m_nodes[k].alive; ++i) {
        if (m_nodes[k].elem == we) {
          const int from = back ? k : el_node, to = back ? el_node : k;
          if (k == el_node || !only_walls_between(from, to)) return false;
          a = from;
          b = to;
          return true;
        }
        if ((back ? m_nodes[k].prev : m_nodes[k].next) == (back ? en : dn)) break;
        k = back ? m_nodes[k].prev : m_nodes[k].next;
      }
    }
    return false;
  }

  bool start_front();
  void start_open_front();
  int next_segment();    // the next front segment's first node, or -1 when done
  void schedule(int node);  // (re)queue the segment (node, next) after it changed
  /// Places one of the initial particles at c; `touching` (or -2) is the particle it
  /// touches by construction.
  bool place_first(Candidate& cand, Vec2 c, int touching = -2);

  const Domain& m_dom;
  const Pack_params& m_p;
  Particle_source m_src;
  Packing m_out;
  Placement_scratch<K> m_scratch;
  std::vector<Element> m_pd, m_pe;
  std::vector<Vec2> m_tmp;
  std::vector<int> m_segs_near, m_walls, m_over, m_tiny;  // m_tiny: rounding overlaps to repair
  std::vector<unsigned> m_mark;  // per particle: == m_stamp when in m_over
  unsigned m_stamp = 0;
  std::vector<Boundary_segment> m_segs;
  std::vector<std::array<Vec2, 2>> m_seg_pts;  // the same, as 2-gons for Element::segment
  Segment_grid m_seg_grid;
  Particle_grid m_grid;
  double m_rmax = 0;
  double m_dom_mag = 0;  // largest coordinate magnitude of the domain
  std::vector<Ring> m_ib_pieces;
  Vec2 m_ib_ref;
  Vec2 m_c0;          // Eq. 17 centre
  double m_r_eb = 0;  // Eq. 17 inscribed radius about m_c0
  std::vector<Node> m_nodes;
  int m_front_size = 0, m_cursor = -1, m_consecutive_dead = 0;
  long m_front_stride = 16;
  bool m_open = false;
  struct Heap_entry {
    double height, across;
    int node;
    unsigned version;
    bool operator<(const Heap_entry& o) const {  // std::priority_queue is a max-heap
      if (height != o.height) return height > o.height;
      if (across != o.across) return across > o.across;
      return node > o.node;
    }
  };
  std::priority_queue<Heap_entry> m_heap;
  int m_fb_el = -2, m_fb_wall = -1;  // what the last wall_fallback placed against
  int m_layer_wall = -2;             // open form, layers: the first layer's wall element (-2: none)
  const bool m_trace = std::getenv("AFPACK_TRACE") != nullptr;  // front-update log on stderr
};

template <class K>
bool Front_packer<K>::place_first(Candidate& cand, Vec2 c, int touching) {
  instance(cand, c, m_tmp);
  const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
  if (domain_side(m_dom, c) <= 0 || !contained(v, c, cand.radius)) return false;
  overlapped(v, c, cand.radius, touching, -2, m_over);
  if (!m_over.empty()) return false;
  if (!m_ib_pieces.empty())
    for (const Ring& r : m_ib_pieces)
      if (polygon_contact<K>(v, Poly_view{r.data(), (int)r.size()}) == Contact_state::overlap) return false;
  accept(cand, c, false);
  return true;
}

template <class K>
bool Front_packer<K>::start_front() {
  Candidate cand;
  const std::string& mode = m_p.initial_front;
  const bool has_holes = [&] {
    for (const Region& g : m_dom.regions)
      if (!g.holes.empty()) return true;
    return false;
  }();
  const bool use_ib = mode == "hole" || (mode == "auto" && has_holes);
  if (use_ib) {  // §3.2.2: P0 -> P1 -> P2 -> P0
    if (m_p.ib_region < 0 || m_p.ib_region >= (int)m_dom.regions.size() || m_p.ib_hole < 0 ||
        m_p.ib_hole >= (int)m_dom.regions[m_p.ib_region].holes.size())
      throw Input_error("initial_front: hole " + std::to_string(m_p.ib_hole) + " of polygon " +
                        std::to_string(m_p.ib_region) + " does not exist");
    const Ring& hole = m_dom.regions[m_p.ib_region].holes[m_p.ib_hole];
    m_ib_pieces = convex_partition(hole);
    Ring ccw(hole.rbegin(), hole.rend());
    m_ib_ref = polygon_centroid({ccw.data(), (int)ccw.size()});
    for (int attempt = 0; attempt < 64; ++attempt) {
      m_src.next(cand);
      // P1 on the ray from P0's centroid, downwards first, then turning by 30 degrees.
      bool ok = false;
      for (int k = 0; k < 12 && !ok; ++k) {
        const double th = -detmath::pi / 2 + k * detmath::pi / 6;
        double s, co;
        detmath::sincos(th, s, co);
        Vec2 lo, hi;
        m_dom.bbox(lo, hi);
        const double L = 2 * norm(hi - lo) + 4 * cand.radius;
        bool got = false;
        Vec2 best;
        double bt = 0;
        for (const Ring& r : m_ib_pieces) {
          const auto pc = place_along_ray<K>(Element::polygon({r.data(), (int)r.size()}, m_ib_ref), cand.view(),
                                             m_ib_ref, Vec2{L * co, L * s}, m_scratch);
          if (!pc) continue;
          const Vec2 q{CGAL::to_double(pc->x()), CGAL::to_double(pc->y())};
          const double t = dot(q - m_ib_ref, Vec2{co, s});
          if (!got || t > bt) { got = true; bt = t; best = q; }
        }
        if (got && !overlaps_compound_piece(best, cand)) {
          instance(cand, best, m_tmp);
          ok = place_first(cand, best);
          if (!ok && !fast && repair(cand, best, -1, -1)) ok = place_first(cand, best);
        }
      }
      if (ok) break;
    }
    if (m_out.particles.count() < 1) return false;
    const int p0 = new_node(-1), p1 = new_node(0);
    link(p0, p1);
    link(p1, p0);
    m_front_size = 2;
    m_cursor = p1;  // segment P1 -> P0 places P2 (P0, P1, P2 counter-clockwise)
    m_c0 = m_ib_ref;
  } else {  // §3.2.1: three mutually touching particles, P1 -> P2 -> P3 -> P1
    Vec2 c0 = mode == "seed" ? m_p.seed_point : inner_centre(m_dom);
    if (mode == "seed" && domain_side(m_dom, c0) <= 0)
      throw Input_error("initial_front.seed: the seed point is not inside the domain");
    for (int attempt = 0; attempt < 64 && m_out.particles.count() == 0; ++attempt) {
      m_src.next(cand);
      place_first(cand, c0);
    }
    if (m_out.particles.count() == 0) return false;
    for (int attempt = 0; attempt < 64 && m_out.particles.count() == 1; ++attempt) {
      m_src.next(cand);
      const Vec2 dir{4 * (m_out.particles.radius[0] + cand.radius), 0};
      const auto pc = place_along_ray<K>(Element::polygon(m_out.particles.poly(0), m_out.particles.center[0]),
                                         cand.view(), m_out.particles.center[0], dir, m_scratch);
      if (!pc) continue;
      Vec2 q{CGAL::to_double(pc->x()), CGAL::to_double(pc->y())};
      if (!place_first(cand, q, 0) && !fast && repair(cand, q, 0, 0)) place_first(cand, q, 0);
    }
    if (m_out.particles.count() < 2) return false;
    const int n1 = new_node(0), n2 = new_node(1);
    link(n1, n2);
    link(n2, n1);
    m_front_size = 2;
    m_cursor = n2;  // segment P2 -> P1 places P3 (P1, P2, P3 counter-clockwise)
    m_c0 = c0;
  }
  // Eq. 17: inscribed radius about c0 = distance to the nearest boundary segment.
  m_r_eb = HUGE_VAL;
  for (const Boundary_segment& b : m_segs) {
    const Vec2 t = b.b - b.a;
    const double l2 = norm2(t);
    const double u = l2 > 0 ? std::clamp(dot(m_c0 - b.a, t) / l2, 0.0, 1.0) : 0.0;
    m_r_eb = std::min(m_r_eb, norm(m_c0 - (b.a + u * t)));
  }
  if (!(domain_side(m_dom, m_c0) > 0)) m_r_eb = 0;  // c0 outside (an IB centroid): no shortcut
  return true;
}

template <class K>
int Front_packer<K>::next_segment() {
  if (m_front_size < 2) return -1;
  if (!m_open || m_p.open_order != "lowest") {  // walk the loop; done after a dead lap
    while (m_nodes[m_cursor].dead) {
      if (++m_consecutive_dead > m_front_size) return -1;
      m_cursor = m_nodes[m_cursor].next;
    }
    return m_cursor;
  }
  while (!m_heap.empty()) {  // open form: the lowest live segment
    const Heap_entry h = m_heap.top();
    m_heap.pop();
    const Node& nd = m_nodes[h.node];
    if (nd.alive && !nd.dead && nd.version == h.version) return h.node;
  }
  return -1;
}

template <class K>
void Front_packer<K>::schedule(int node) {
  if (!m_open || m_p.open_order != "lowest") return;
  Node& nd = m_nodes[node];
  ++nd.version;
  // Height of a segment: the lower of its two reference points along gravity; ties go
  // to the smaller coordinate across gravity, then to the older node.
  const int d = nd.elem, e = m_nodes[nd.next].elem;
  const Vec2 a = ref(d, e), b = ref(e, d);
  const Vec2 g = m_p.gravity, across{-g.y, g.x};
  const double ha = -dot(a, g), hb = -dot(b, g);
  const Vec2 low = ha <= hb ? a : b;
  m_heap.push({std::min(ha, hb), dot(low, across), node, nd.version});
}

template <class K>
void Front_packer<K>::start_open_front() {
  // Each outer ring, reversed, is a loop of walls with the domain on its right.
  for (std::size_t g = 0; g < m_dom.regions.size(); ++g) {
    std::vector<int> walls;
    for (std::size_t s = 0; s < m_segs.size(); ++s)
      if (m_segs[s].region == (int)g && m_segs[s].ring == 0) walls.push_back(static_cast<int>(s));
    std::vector<int> nodes;
    for (auto it = walls.rbegin(); it != walls.rend(); ++it) nodes.push_back(new_node(wall_elem(*it)));
    for (std::size_t k = 0; k < nodes.size(); ++k) link(nodes[k], nodes[(k + 1) % nodes.size()]);
    m_front_size += static_cast<int>(nodes.size());
    if (m_p.open_order == "lowest") {
      for (int n : nodes) schedule(n);
      continue;
    }
    // Layers (Alg. 7): only the corner at the lowest vertex along gravity is open; the
    // first layer runs along the wall leaving it (Fig. 4C, then Fig. 4B).
    if (g != 0) {  // one region is packed in layers; others take the lowest-first order
      for (int n : nodes) schedule(n);
      continue;
    }
    int best = nodes[0];
    double bh = HUGE_VAL, ba = HUGE_VAL;
    const Vec2 gv = m_p.gravity, across{-gv.y, gv.x};
    for (int n : nodes) {
      // Segment (n, next): walls s_k -> s_{k-1} meet at the start of s_k.
      const Vec2 v = m_seg_pts[wall_of(m_nodes[n].elem)][0];
      const double h = -dot(v, gv), t = dot(v, across);
      if (h < bh || (h == bh && t < ba)) { bh = h; ba = t; best = n; }
    }
    for (int n : nodes) m_nodes[n].dead = n != best;
    m_cursor = best;
    m_layer_wall = m_nodes[best].elem;
  }
  m_r_eb = 0;  // no Eq. 18 shortcut: the walls are the front
}

template <class K>
Packing Front_packer<K>::run() {
  const auto t0 = std::chrono::steady_clock::now();
  m_segs = m_dom.segments();
  for (const auto& b : m_segs) m_seg_pts.push_back({b.a, b.b});
  Vec2 lo, hi;
  m_dom.bbox(lo, hi);
  const double rmax = m_src.max_radius();
  std::vector<std::pair<Vec2, Vec2>> sp;
  for (const auto& b : m_segs) sp.push_back({b.a, b.b});
  m_seg_grid.init(lo, hi, 2 * rmax, sp);
  m_grid.init(lo, hi, 2 * rmax, std::max<std::int64_t>(1 << 16, 4 * m_p.max_particles));
  m_dom_mag = std::max({std::fabs(lo.x), std::fabs(lo.y), std::fabs(hi.x), std::fabs(hi.y)});
  m_out.particles.first.push_back(0);
  m_open = m_p.method == "open";
  {
    // Reserve for the most particles the domain can hold (smallest size, density 1):
    // untouched reserved pages cost no memory, and growth would copy everything.
    double amin = HUGE_VAL;  // smallest particle area: random shapes hold >= 5% of their circle
    for (const auto& sh : m_p.particles.shapes) {
      const double smin = sh.has_size ? sh.size.min : m_p.particles.size.min;
      amin = std::min(amin, (sh.random_min > 0 ? 0.05 * detmath::pi : polygon_area(sh.ref.view())) * smin * smin);
    }
    const double most = std::min<double>(static_cast<double>(m_p.max_particles), m_dom.area() / std::max(amin, 1e-300) + 16);
    const std::size_t np = static_cast<std::size_t>(std::min(most, 2e8));
    std::size_t nv = 0;
    for (const auto& sh : m_p.particles.shapes) nv = std::max<std::size_t>(nv, sh.random_min > 0 ? sh.random_max : sh.ref.v.size());
    m_out.particles.reserve(np, np * nv);
    m_nodes.reserve(np + 64);
  }

  bool started = false;
  if (m_p.max_particles > 0) {
    if (m_open) {
      start_open_front();
      started = true;
    } else {
      started = start_front();
    }
  }
  if (started) {
    Candidate cand;
    m_src.next(cand);
    int failures = 0;
    const long cap = 64 * m_p.max_particles + 100000;
    for (long it = 0; (long)m_out.particles.count() < m_p.max_particles; ++it) {
      if (it > cap) { m_out.stats.iteration_cap = true; break; }
      const int dn = next_segment();
      if (dn < 0) break;
      const int d = m_nodes[dn].elem, e_node = m_nodes[dn].next, e = m_nodes[e_node].elem;
      auto close_segment = [&] {
        if (m_trace) std::fprintf(stderr, "dead d=%d e=%d front=%d\n", d, e, m_front_size);
        m_nodes[dn].dead = true;
        ++m_out.stats.dead_segments;
        m_cursor = e_node;
        ++m_consecutive_dead;
        if (++failures >= tol::candidate_max_failures) {
          m_src.next(cand);
          ++m_out.stats.resampled;
          failures = 0;
        }
      };
      const double size0 = cand.size;
      Vec2 c;
      if (!place_on(d, e, cand, c)) {
        if (m_trace) std::fprintf(stderr, "no placement\n");
        close_segment();
        continue;
      }
      bool fitted = false;
      const Vec2 c_placed = c;
      bool ok = treat_boundary(d, e, cand, c, fitted) == Fit::ok;
      if (!ok) ++m_out.stats.boundary_rejects;
      if (m_trace && !ok) std::fprintf(stderr, "boundary reject at (%g, %g)\n", c.x, c.y);
      ok = ok && certify(cand, c, d, e);
      if (m_trace && !ok) std::fprintf(stderr, "not certified at (%g, %g), %zu overlapped\n", c.x, c.y, m_over.size());
      bool fallback = false;
      if (!ok) {
        cand.resize(size0);
        fallback = true;
        if (!wall_fallback(d, e, cand, c_placed, c)) {
          close_segment();
          continue;
        }
        ++m_out.stats.wall_placements;
        fitted = true;
        m_over.clear();
      }
      if (m_over.empty()) {  // accept (Fig. 9A)
        fitted = fitted || d < 0 || e < 0;  // touches P0 or a wall by construction
        instance(cand, c, m_tmp);
        accept(cand, c, fitted);
        const int n = new_node(static_cast<int>(m_out.particles.count()) - 1);
        // Normally n goes between d and e. A particle placed against a front particle and
        // a wall that is itself on the front bridges them: the nodes between go (as in
        // Fig. 9), e.g. at the end of the open form's first layer B_r -> B_b -> P_i
        // becomes B_r -> n -> P_i.
        int a = dn, b = e_node;
        const bool bridged = fallback && bridge_wall(dn, e_node, a, b);
        if (m_trace)
          std::fprintf(stderr, "accept %d on d=%d e=%d between %d %d%s at (%g, %g)\n", m_nodes[n].elem, d, e,
                       m_nodes[a].elem, m_nodes[b].elem, fallback ? " (wall fallback)" : "", c.x, c.y);
        remove_between(a, b);
        link(a, n);
        link(n, b);
        ++m_front_size;
        m_nodes[a].dead = false;
        schedule(a);
        schedule(n);
        if (m_open) {
          // Layers (Alg. 7): stay on the first layer's wall while it takes particles,
          // then walk the front.
          if (bridged || d != m_layer_wall) m_layer_wall = -2;
          m_cursor = m_layer_wall <= -10 && d == m_layer_wall ? dn : (fallback ? n : b);
        } else {
          // Closed form, §3.2.2: while P0 is on the front, keep placing against it so the
          // ring around the interior boundary closes first (d -> n -> P0: next n -> P0;
          // P0 -> n: P0 -> n). Otherwise move on along the front (§3.3: after P1 -> P2,
          // the segment P2 -> P3).
          m_cursor = e == -1 ? n : (d == -1 ? dn : (fallback ? n : b));
        }
        m_consecutive_dead = 0;
        failures = 0;
        record_front();
        m_src.next(cand);
        continue;
      }
      // Fig. 9B-D: the nearest overlapped front node after e and before d, within the window.
      cand.resize(size0);
      ++m_stamp;  // m_mark[j] == m_stamp: particle j is overlapped (O(1) front search)
      if (m_mark.size() < m_out.particles.count()) m_mark.resize(m_out.particles.count() + 1024, 0);
      for (int j : m_over) m_mark[j] = m_stamp;
      auto hit = [&](int node) {
        const int el = m_nodes[node].elem;
        return el >= 0 && m_mark[el] == m_stamp;
      };
      // The two searches cover disjoint halves of the loop, so 9D means two nodes.
      int after = -1, before = -1;
      const int window = std::min(tol::front_window, (m_front_size - 2) / 2);
      {
        int k = m_nodes[e_node].next;
        for (int i = 0; i < window && k != dn; ++i, k = m_nodes[k].next)
          if (hit(k)) { after = k; break; }
        k = m_nodes[dn].prev;
        for (int i = 0; i < window && k != e_node; ++i, k = m_nodes[k].prev)
          if (hit(k)) { before = k; break; }
      }
      if (m_trace) {
        std::fprintf(stderr, "overlap d=%d e=%d front=%d over:", d, e, m_front_size);
        for (int j : m_over) std::fprintf(stderr, " %d", j);
        std::fprintf(stderr, " after=%d before=%d\n", after >= 0 ? m_nodes[after].elem : -9,
                     before >= 0 ? m_nodes[before].elem : -9);
      }
      if (after < 0 && before < 0) { close_segment(); continue; }
      ++m_out.stats.front_updates;
      m_consecutive_dead = 0;
      const int from = before >= 0 ? before : dn;  // 9C/9D start before d; 9B at d
      const int to = after >= 0 ? after : e_node;  // 9B/9D end after e; 9C at e
      remove_between(from, to);
      schedule(from);
      m_cursor = from;
    }
  }
  m_out.stats.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::move(m_out);
}

}  // namespace afpack::detail
