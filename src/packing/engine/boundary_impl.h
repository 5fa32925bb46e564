// The engine near the domain boundary: segments near a particle, crossing (filter,
// then the kernel's predicate), containment, the distance to a boundary line in its
// active area (Xia Eq. 6-10). Member definitions of Placement_engine; included by
// engine_impl.h.
#pragma once

namespace afpack::detail {

// Boundary segments whose bbox cells meet the particle's disc, deduplicated. The cells'
// set is wider than the segments whose own box meets the disc's, and Alg. 4 grows to
// lines in it: narrowed to the box, the particles grown to a wall beyond it are lost
// (300 holes: density 0.7203 -> 0.7191, ib_horseshoe 0.7372 -> 0.7345, filtered), while
// the crossing tests gain nothing measurable (their first filter is that box test).
// The last cells' answer is kept: placement, fitting and certification of one particle
// ask about the same cells (300 holes: 55 % of the calls repeat the previous cells).
template <class K>
void Placement_engine<K>::near_segments(Vec2 c, double r, std::vector<int>& out) {
  const Segment_grid::Cell_box cells = m_loc->grid().cells(c, r);
  if (!(m_near_valid && cells == m_near_cells)) {
    m_near_cache.clear();
    m_loc->grid().query(cells, [&](int s) { m_near_cache.push_back(s); });
    std::sort(m_near_cache.begin(), m_near_cache.end());
    m_near_cache.erase(std::unique(m_near_cache.begin(), m_near_cache.end()), m_near_cache.end());
    m_near_cells = cells;
    m_near_valid = true;
  }
  out.assign(m_near_cache.begin(), m_near_cache.end());
}

// Does the particle cross segment s (interiors meet)? Filter first, then exact.
template <class K>
bool Placement_engine<K>::crosses(Poly_view v, int s) {
  Vec2 lo, hi;
  bounding_box(v, lo, hi);
  return crosses(v, s, lo, hi);
}

template <class K>
bool Placement_engine<K>::crosses(Poly_view v, int s, Vec2 lo, Vec2 hi) {
  const Boundary_segment& b = m_segs[s];
  // Near a fine curved ring most of the segments the grid reports are beside the
  // particle (300 holes of 64 vertices: 62 % of the calls end here).
  if (box_apart(lo, hi, b.a, b.b) || strictly_left_of_line(v, b.a, b.b)) return false;
  const Vec2 two[2] = {b.a, b.b};
  if (separated_along(v, Poly_view{two, 2}, b.b - b.a) || separated_along(Poly_view{two, 2}, v, b.b - b.a) ||
      separated_along(v, Poly_view{two, 2}, b.a - b.b) || separated_along(Poly_view{two, 2}, v, b.a - b.b))
    return false;
  if (!fast) ++m_out.stats.exact_handoffs;
  return polygon_contact<K>(v, Poly_view{two, 2}) == Contact_state::overlap;
}

// The particle lies in the closed domain: no boundary segment crosses its interior and
// its reference point is inside (then its whole interior is, being connected).
template <class K>
bool Placement_engine<K>::contained(Poly_view v, Vec2 c, double r) {
  near_segments(c, r, m_segs_near);
  // No boundary within the circumscribed disc: the particle touches d (inside), so the
  // whole disc is inside. (The first particle is checked with domain_side directly.)
  if (m_segs_near.empty()) return true;
  Vec2 lo, hi;
  bounding_box(v, lo, hi);
  for (int s : m_segs_near)
    if (crosses(v, s, lo, hi)) return false;
  return m_loc->side(c) > 0;
}

// Eq. 6 signed distance from the particle to the line of segment s, if the particle is
// in its active area (Eq. 8-10); +inf otherwise.
template <class K>
double Placement_engine<K>::line_distance(Poly_view v, int s) const {
  return in_active_area(v, s) ? line_height(v, s) : HUGE_VAL;
}

template <class K>
double Placement_engine<K>::line_height(Poly_view v, int s) const {
  const Vec2 a = m_segs[s].a, n = m_seg_frame[s].n;
  double dmin = HUGE_VAL;
  for (int i = 0; i < v.n; ++i) dmin = std::min(dmin, dot(v[i] - a, n));
  return dmin;
}

template <class K>
bool Placement_engine<K>::in_active_area(Poly_view v, int s) const {
  const Vec2 a = m_segs[s].a, t = m_seg_frame[s].t;
  const double len = m_seg_frame[s].len;
  double dmin = HUGE_VAL, dmax = -HUGE_VAL;
  for (int i = 0; i < v.n; ++i) {
    const double d = dot(v[i] - a, t);
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  // Two divisions, not one per vertex: a correctly rounded division by len > 0 is
  // monotone, so the extremes of the quotients are the quotients of the extremes.
  return !(dmax / len < 0 || dmin / len > len);
}

// Outside the active area of segment s: the Euclidean gap between the particle and the
// segment (they are apart along the segment, so the nearest points pair a vertex of one
// with the other).
template <class K>
double Placement_engine<K>::segment_gap(Poly_view v, int s) const {
  return polygon_segment_gap(v, m_segs[s].a, m_segs[s].b);
}

// Walls that are d or e, and P0's ring when P0 is d or e: the particle touches them by
// construction, so they are neither fitted against nor, up to rounding, a containment
// failure.
template <class K>
bool Placement_engine<K>::touches_by_construction(int s, int d, int e) const {
  if (s == wall_of(d) || s == wall_of(e)) return true;
  // Placed against a hole's convex piece (exactly, on its locus): clear of all its edges.
  const int pd = piece_of(d), pe = piece_of(e);
  if ((pd >= 0 || pe >= 0) && m_seg_piece[s] >= 0 && (m_seg_piece[s] == pd || m_seg_piece[s] == pe)) return true;
  return (d == -1 || e == -1) && m_segs[s].region == m_p.ib_region && m_segs[s].ring == m_p.ib_hole + 1;
}

// Unit inner normal of segment s (the domain is on its left).
template <class K>
Vec2 Placement_engine<K>::inner_normal(int s) const {
  const Vec2 t = m_segs[s].b - m_segs[s].a;
  return (1.0 / norm(t)) * Vec2{-t.y, t.x};
}

template <class K>
int Placement_engine<K>::hole_piece(int s) {
  if (m_seg_piece.empty()) {
    m_seg_piece.assign(m_segs.size(), -1);
    // Segments come ring by ring (Domain::segments): hole k of region g from its first.
    for (std::size_t base = 0; base < m_segs.size();) {
      const Boundary_segment& b0 = m_segs[base];
      const Ring& h = b0.ring > 0 ? m_dom.regions[b0.region].holes[b0.ring - 1] : m_dom.regions[b0.region].outer;
      if (b0.ring > 0) {
        std::vector<Ring> parts = convex_partition(h);
        // Piece edge p -> q (CCW) is the hole's segment q -> p (CW): by vertex index.
        std::map<std::pair<double, double>, int> index;
        if (parts.size() > 1)
          for (std::size_t i = 0; i < h.size(); ++i) index[{h[i].x, h[i].y}] = static_cast<int>(i);
        for (Ring& r : parts) {
          Hole_piece hp{std::move(r), {}};
          hp.ref = polygon_centroid({hp.ring.data(), (int)hp.ring.size()});
          const int n = static_cast<int>(h.size());
          for (int i = 0; i < static_cast<int>(hp.ring.size()); ++i) {
            int seg = i;  // one piece: the whole hole reversed, its edges are all the segments
            if (parts.size() > 1) {
              const int ip = index.at({hp.ring[i].x, hp.ring[i].y});
              const Vec2 q = hp.ring[(i + 1) % hp.ring.size()];
              const int iq = index.at({q.x, q.y});
              if (ip != (iq + 1) % n) continue;  // a diagonal of the partition
              seg = iq;
            }
            m_seg_piece[base + seg] = static_cast<int>(m_hole_pieces.size());
          }
          m_hole_pieces.push_back(std::move(hp));
        }
      }
      base += h.size();
    }
  }
  return m_seg_piece[s];
}

}  // namespace afpack::detail
