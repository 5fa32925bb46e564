// Certifying a candidate particle: overlapped neighbours (Fig. 13 broad phase, GJK or
// proven filter + exact SAT), and the deterministic repair of rounding overlaps.
// Member definitions of Placement_engine; included by engine_impl.h.
#pragma once

namespace afpack::detail {

// Overlapped particles of the candidate at its vertices v (Fig. 13 broad phase, then
// GJK in fast mode, proven filter + exact SAT otherwise). d and e are skipped in fast
// mode: they touch by construction and double GJK cannot tell touch from overlap.
template <class K>
void Placement_engine<K>::overlapped(Poly_view v, Vec2 c, double r, int d, int e, std::vector<int>& out) {
  out.clear();
  const auto& ps = m_out.particles;
  double rv = -1;  // v's inradius about c, when first needed
  m_grid.query(c, r + m_rmax, [&](int j) {
    if (fast && (j == d || j == e)) return;
    const double rr = (r + ps.radius[j]) * (1 + tol::broad_margin);
    const double dist2 = norm2(ps.center[j] - c);
    if (dist2 > rr * rr) return;
    if (discs_overlap(v, c, r, rv, j, dist2, 0)) {  // then so do they, whatever the test below says
      out.push_back(j);
      return;
    }
    const Poly_view w = ps.poly(j);
    if (fast) {
      if (gjk_distance(v, w).overlap) out.push_back(j);
      return;
    }
    if (separated_along(v, w, ps.center[j] - c) || separated_along(w, v, c - ps.center[j])) return;
    const int proven = proven_contact(v, w);
    if (proven == 0) return;
    if (proven < 0) ++m_out.stats.exact_handoffs;
    if (proven == 2 || polygon_contact<K>(v, w) == Contact_state::overlap) out.push_back(j);
  });
}

template <class K>
bool Placement_engine<K>::blocked(Poly_view v, Vec2 c, double r, int d, int e) {
  const auto& ps = m_out.particles;
  bool hit = false;
  const double t = tol::rounding_depth * r;
  double rv = -1;  // v's inradius about c, when first needed
  m_grid.query(c, r + m_rmax, [&](int j) {
    if (hit || j == d || j == e) return;
    const double rr = (r + ps.radius[j]) * (1 + tol::broad_margin);
    const double dist2 = norm2(ps.center[j] - c);
    if (dist2 > rr * rr) return;
    // Most blocked candidates end here (penetration at least 2t, so the test below would
    // say so).
    if (discs_overlap(v, c, r, rv, j, dist2, 2 * t)) {
      hit = true;
      return;
    }
    const Poly_view w = ps.poly(j);
    if (separated_along(v, w, ps.center[j] - c) || separated_along(w, v, c - ps.center[j])) return;
    hit = penetrates_at_least(v, w, t);
  });
  return hit;
}

// Rounding may push a particle placed exactly against d and e (and a wall) a few ulps
// into them. Nudge it away from all of them (the sum of the unit directions from their
// references, a wall's inner normal), 4 ulp * 2^k of the coordinate magnitude, until
// none overlaps. d or e == -2: no element.
// Unit direction away from the touched elements (0 if they cancel).
template <class K>
Vec2 Placement_engine<K>::away(Vec2 c, int d, int e, int wall) const {
  Vec2 u = Vec2{0, 0};
  for (int s : m_tiny_walls) u = u + inner_normal(s);
  for (int j : m_tiny) {
    const Vec2 w = c - m_out.particles.center[j];
    const double l = norm(w);
    if (l > 0) u = u + (1.0 / l) * w;
  }
  for (int el : {d, e}) {
    if (el == -2) continue;
    if (el <= -10 && piece_of(el) < 0) {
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
template <class K>
bool Placement_engine<K>::still_overlaps(const Candidate& cand, Vec2 c, int d, int e, int wall) {
  instance(cand, c, m_tmp);
  const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
  if (wall >= 0 && crosses(v, wall)) return true;
  for (int el : {d, e}) {
    if (el == -2) continue;
    if (el <= -10 && piece_of(el) < 0) {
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
  for (int s : m_tiny_walls)
    if (crosses(v, s)) return true;
  return false;
}

// First nudge the particle away from them by 4 ulp * 2^k; if they surround it (the
// directions cancel, as for a lattice cell closing a hole), shrink it by 4 eps * 2^k
// instead. Both are far below any tolerance a user sees (< 1e-7 relative).
template <class K>
bool Placement_engine<K>::repair(Candidate& cand, Vec2& c, int d, int e, int wall) {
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

// Certifies the candidate at c: inside the domain and overlapping no particle. An
// overlap with d or e only (or with P0's ring when P0 is d or e) comes from rounding
// the exact touching position: it is repaired once by a nudge, then re-certified.
// Returns false if the particle is outside; m_over lists overlapped particles.
template <class K>
bool Placement_engine<K>::certify(Candidate& cand, Vec2& c, int d, int e, int wall) {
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
    Vec2 vlo, vhi;
    bounding_box(v, vlo, vhi);
    enum { clear, rounded, tiny_wall, outside };
    auto crossing = [&](int s) {
      if (!crosses(v, s, vlo, vhi)) return clear;
      if (touches_by_construction(s, d, e) || s == wall) return rounded;
      // Crossed by a rounding of the touching position only (the particle touches the
      // common vertex of two walls, one of them d or e): repaired like a particle's.
      if (!fast && m_repair_wall_rounding &&
          !penetrates_at_least(v, Poly_view{m_seg_pts[s].data(), 2}, tol::rounding_depth * cand.radius))
        return tiny_wall;
      return outside;
    };
    // The segment that last put a candidate outside first: the fall-back placements
    // against a fine curved ring mostly cross the same one (any crossing decides).
    if (m_last_outside >= 0 && crossing(m_last_outside) == outside) return false;
    bool rounding = false;
    near_segments(c, cand.radius, m_segs_near);
    m_tiny_walls.clear();
    for (int s : m_segs_near) {
      const auto k = crossing(s);
      if (k == outside) {
        m_last_outside = s;
        return false;  // nothing else can change that
      }
      if (k == tiny_wall) m_tiny_walls.push_back(s);
      rounding = rounding || k != clear;
    }
    if (!m_segs_near.empty() && m_loc->side(c) <= 0) return false;
    overlapped(v, c, cand.radius, d, e, m_over);
    // Overlaps of rounding size with particles other than d and e (a lattice neighbour
    // touching at a corner) are repaired too: nudged away from as well.
    m_tiny.clear();
    bool others = false;
    for (int j : m_over) {
      if (j == d || j == e) continue;
      if (!fast && !penetrates_at_least(v, m_out.particles.poly(j), tol::rounding_depth * cand.radius))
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

}  // namespace afpack::detail
