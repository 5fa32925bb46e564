// The advancing front near the domain boundary: Alg. 4 (secant steps on the size) with the corner
// re-check (Fig. 10), the inscribed-circle shortcut (Eq. 17-18), and the fall-back
// placement against a wall (Fig. 4B). Member definitions of Front_packer; included by
// front_impl.h.
#pragma once

namespace afpack::detail {

// Are segments pq and uv within distance r of each other? Never false when they are (in
// double: a crossing its orientation signs miss has end points within rounding of the
// other segment, far below any r used here).
inline bool segments_within(Vec2 p, Vec2 q, Vec2 u, Vec2 v, double r) {
  const double o1 = cross(q - p, u - p), o2 = cross(q - p, v - p), o3 = cross(v - u, p - u), o4 = cross(v - u, q - u);
  if (o1 * o2 <= 0 && o3 * o4 <= 0) return true;
  return std::min({segment_distance(p, u, v), segment_distance(q, u, v), segment_distance(u, p, q),
                   segment_distance(v, p, q)}) <= r;
}

// Alg. 4: the size at which the particle touches d, e and segment s, by secant steps on
// the gap (fit_gap_to) where the paper halves the bracket. Returns ok with cand resized
// and c placed, the gap to s in [0, fit_gap * size] (or at a jump of the gap, below);
// `gap` is then fit_gap_to of the particle as returned.
template <class K>
typename Front_packer<K>::Fit Front_packer<K>::fit_to_line(int d, int e, Candidate& cand, Vec2& c, int s, double lo_bound,
                                                           double hi_bound, double& gap) {
  ++m_out.stats.boundary_fits;
  auto eval = [&](double lam, Vec2& at, double& dist) {
    ++m_out.stats.fit_placements;
    cand.resize(lam);
    if (!place_on(d, e, cand, at)) return false;
    instance(cand, at, m_tmp);
    dist = fit_gap_to({m_tmp.data(), (int)m_tmp.size()}, s);
    return true;
  };
  const double lam_n = cand.size;
  Vec2 at = c;
  instance(cand, c, m_tmp);
  const double d1 = fit_gap_to({m_tmp.data(), (int)m_tmp.size()}, s);
  const double tau1 = tol::fit_gap * cand.size;
  // The bracket [a, b]: d(a) >= 0, and at b the particle crosses s (d < 0) or cannot be
  // placed. fa, fb: d - the middle of the band [0, fit_gap * lambda] at a and
  // b (fb NaN when b could not be placed).
  double a, b, fa, fb, da;
  Vec2 ca = c;
  gap = d1;
  if (d1 >= 0 && d1 <= tau1) return Fit::ok;
  auto band_mid = [](double lam) { return 0.5 * tol::fit_gap * lam; };
  if (d1 < 0) {
    b = lam_n;
    fb = d1 - band_mid(lam_n);
    double d2;
    if (!eval(lo_bound, at, d2) || d2 < 0) return Fit::reject;  // even lambda_l overlaps
    a = lo_bound;
    ca = at;
    if (d2 <= tol::fit_gap * lo_bound) { c = at; gap = d2; return Fit::ok; }
    fa = d2 - band_mid(a);
    da = d2;
  } else {
    if (!m_p.grow_to_boundary) return Fit::ok;
    if (!can_reach_line(d, e, cand, s, hi_bound)) return Fit::ok;  // the eval at hi would not reach
    if (m_p.grow_bound && !loci_may_reach_line(d, e, cand, s, hi_bound)) {  // nor by the loci's bound
      ++m_out.stats.grows_excluded;
      return Fit::ok;
    }
    a = lam_n;
    fa = d1 - band_mid(a);
    da = d1;
    double d2;
    if (!eval(hi_bound, at, d2)) { cand.resize(lam_n); return Fit::ok; }
    if (d2 >= 0) { cand.resize(lam_n); return Fit::ok; }  // lambda_u does not reach: keep lambda_n
    b = hi_bound;
    fb = d2 - band_mid(b);
  }
  // Secant steps instead of halving: the gap shrinks smoothly as the particle grows
  // towards the segment, so the line through the last two clear sizes, aimed at the
  // band's middle, lands in the band in a step or two where halving the bracket took
  // 30-45. The first step (one clear size) uses the bracket's ends; the crossing end is
  // no good for more, as the Eq. 6 distance jumps once the particle crosses (a vertex
  // beside a short segment). A step that neither halved the bracket nor the gap is
  // followed by a halving; so are steps whose point falls outside the bracket, or
  // when b could not be placed. Where the gap itself jumps (the placement moves to
  // other contacts) no size in the bracket touches: the fit stops once the bracket is
  // narrower than fit_jump_slope allows for the gap left at a.
  double ap = NAN, fap = NAN;  // the clear size before a
  double width = b - a;
  bool halve = false;
  for (int k = 0; k < tol::fit_max_steps && b - a > tol::fit_lambda * b; ++k) {
    double lam = 0.5 * (a + b), sec = NAN;
    if (!halve && fap > fa) sec = a + (a - ap) * (fa / (fap - fa));
    else if (!halve && fa > fb) sec = a + (b - a) * (fa / (fa - fb));
    if (sec > a && sec < b) lam = sec;
    double d3 = NAN;
    const double fa0 = fa;
    if (!eval(lam, at, d3) || d3 < 0) {
      b = lam;
      fb = d3 < 0 ? d3 - band_mid(lam) : NAN;
    } else {
      ap = a, fap = fa;
      a = lam;
      ca = at;
      da = d3;
      if (d3 <= tol::fit_gap * lam) break;
      fa = d3 - band_mid(lam);
    }
    halve = b - a > 0.5 * width && !(fa < 0.5 * fa0);
    width = b - a;
    if (da > tol::fit_jump_slope * width) break;
  }
  cand.resize(a);
  c = ca;
  gap = da;
  return Fit::ok;
}

// Boundary treatment of a placed candidate (Alg. 6 step 4b, Fig. 10, Eq. 17-18):
// fit to the most penetrated boundary line, then re-check the others (corners),
// each re-fit only shrinking. With grow_to_boundary, a clear particle whose line is
// within reach is grown to touch it (Alg. 4, branch d1 > 0).
template <class K>
typename Front_packer<K>::Fit Front_packer<K>::treat_boundary(int d, int e, Candidate& cand, Vec2& c, bool& fitted) {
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
    Vec2 vlo, vhi;
    bounding_box(v, vlo, vhi);
    for (int s : m_segs_near) {
      if (touches_by_construction(s, d, e)) continue;
      // line_distance(v, s), its active-area part only where the height may decide.
      const double dist = this->line_height(v, s);
      if (dist < 0) {
        // Below the line but boxes apart: not crossed (crosses' own first test, taken
        // before the active area; most of a hole's far side lands here).
        if (box_apart(vlo, vhi, m_segs[s].a, m_segs[s].b)) continue;
        if (!this->in_active_area(v, s) || !crosses(v, s, vlo, vhi)) continue;
        if (!crossing || dist < td) { target = s; td = dist; }
        crossing = true;
      } else if (!crossing && round == 0 && m_p.grow_to_boundary && dist < td && this->in_active_area(v, s)) {
        target = s;
        td = dist;
      }
    }
    if (target < 0 || (!crossing && round > 0)) return Fit::ok;
    // Without the lifting fix (Fig. 14A) the open form behaves as the earlier AFA: a
    // particle crossing a wall of the front is not fitted (Eq. 19, Alg. 4) but re-placed
    // against its neighbour and that wall, which lifts the ends of the layers.
    if (crossing && m_open && !m_p.lifting_fix && m_segs[target].ring == 0) return Fit::reject;
    const Vec2 c_before = c;
    const double size_before = cand.size;
    double gap;
    if (fit_to_line(d, e, cand, c, target, lo, crossing ? std::min(upper, cand.size) : upper, gap) == Fit::reject)
      return Fit::reject;
    // The last fit decides: a re-fit against another line (a corner) re-places the
    // particle, which then no longer touches the line fitted before.
    fitted = gap >= 0 && gap <= tol::touch_report * cand.size;
    if (m_trace) instance(cand, c, m_tmp);
    if (m_trace) std::fprintf(stderr, "fit round %d target %d gap %g size %g at (%g, %g) line %g\n", round, target, gap, cand.size, c.x, c.y, line_distance({m_tmp.data(), (int)m_tmp.size()}, target));
    // A grow that left the particle as it was (the line out of reach: 97 % of them near
    // 300 curved holes): this round found no crossing, and the next would scan the same
    // particle for crossings only.
    if (!crossing && c.x == c_before.x && c.y == c_before.y && cand.size == size_before) return Fit::ok;
    upper = cand.size;
  }
  return Fit::reject;  // still crossing after fit_max_lines re-fits
}

// Can the particle, grown to size `hi` and placed touching d and e, reach the line of
// segment s? Its reference point then lies in both d ⊕ (-Q) and e ⊕ (-Q), so its
// height over the line is at least max(h_d, h_e) - max_b b.n (h_x: the lowest vertex
// of element x over the line, b: Q's offsets, n: the line's inner normal), and Q
// reaches the line only if that is at most -min_b b.n. Hence a necessary condition:
// max(h_d, h_e) <= Q's width along n. 97 % of the grow attempts near 300 curved holes
// cannot reach (one placement each, at hi, to find out); most fail this test.
template <class K>
bool Front_packer<K>::can_reach_line(int d, int e, const Candidate& cand, int s, double hi) {
  const Vec2 a = m_segs[s].a, n = inner_normal(s);
  double lo = HUGE_VAL, up = -HUGE_VAL;
  for (Vec2 b : cand.offsets) lo = std::min(lo, dot(b, n)), up = std::max(up, dot(b, n));
  const double width = (up - lo) * (hi / cand.size);
  double h = -HUGE_VAL;
  for (int el : {d, e}) {
    pieces(el, m_pd);
    double he = HUGE_VAL;
    for (const Element& x : m_pd)
      for (int i = 0; i < x.poly.n; ++i) he = std::min(he, dot(x.poly[i] - a, n));
    h = std::max(h, he);
  }
  // A margin far above the rounding of either side (relative 1e-9 of the magnitudes).
  const double margin = 1e-9 * (width + std::fabs(h) + norm(a) + cand.radius);
  return h <= width + margin;
}

// The same question answered from the two loci of the placement at the current size
// (the placement scratch still holds them). Growing Q about its reference point (inside
// Q) by f = hi / size makes each locus L ⊕ -(f - 1)Q, so every point of the grown
// locus's boundary lies within delta = (f - 1) max|b| of L's boundary: the position at
// hi is within delta of both loci's boundaries, and on the front line's empty side
// (Alg. 3's side rule, to within its tie). Q at hi reaches the line only if its
// reference point is at most top = -f min b.n above it. So some edge of each locus,
// both reaching below top + delta and both to within delta on the empty side, must come
// within 2 delta of each other; else the placement at hi cannot reach the line.
// 300 holes: the bound of can_reach_line left 2 990 grow attempts, 119 of which reached
// the line; the others, each a placement, are mostly particles 1.5 size above the line
// beside a neighbour that touches it.
template <class K>
bool Front_packer<K>::loci_may_reach_line(int d, int e, const Candidate& cand, int s, double hi) {
  pieces(d, m_pd);
  pieces(e, m_pe);
  if (m_pd.size() != 1 || m_pe.size() != 1) return true;  // compound P0: several piece pairs
  const auto* ld = cached_locus(m_scratch, m_pd[0].poly, cand.view());
  const auto* le = cached_locus(m_scratch, m_pe[0].poly, cand.view());
  if (!ld || !le) return true;
  const Vec2 a = m_segs[s].a, n = inner_normal(s);
  const double f = hi / cand.size;
  double bmin = HUGE_VAL, r = 0;
  for (Vec2 b : cand.offsets) bmin = std::min(bmin, dot(b, n)), r = std::max(r, norm(b));
  const double delta = (f - 1) * r, top = -f * bmin;
  Vec2 rd, re;
  const bool side = front_line(m_pd[0], m_pe[0], rd, re);
  const Vec2 dir = re - rd;
  // Far above the rounding of the loci's vertices, the candidate and these sums.
  const double mg = 1e-9 * (norm(a) + norm(rd) + norm(re) + r + 1);
  const double hmax = top + delta + mg, smin = -tol::placement_tie * norm2(dir) - (delta + mg) * norm(dir);
  auto low_edges = [&](const std::vector<typename K::Point_2>& l, std::vector<std::pair<Vec2, Vec2>>& out) {
    out.clear();
    const int m = static_cast<int>(l.size());
    for (int i = 0; i < m; ++i) {
      const auto& pi = l[i];
      const auto& qi = l[next_index(i, m)];
      const Vec2 p{CGAL::to_double(pi.x()), CGAL::to_double(pi.y())}, q{CGAL::to_double(qi.x()), CGAL::to_double(qi.y())};
      if (std::min(dot(p - a, n), dot(q - a, n)) > hmax) continue;
      if (side && std::max(cross(p - rd, dir), cross(q - rd, dir)) < smin) continue;
      out.push_back({p, q});
    }
  };
  low_edges(*ld, m_low_d);
  low_edges(*le, m_low_e);
  const double reach = 2 * delta + mg;
  for (const auto& [p, q] : m_low_d)
    for (const auto& [u, v] : m_low_e) {
      if (std::min(u.x, v.x) - std::max(p.x, q.x) > reach || std::min(p.x, q.x) - std::max(u.x, v.x) > reach ||
          std::min(u.y, v.y) - std::max(p.y, q.y) > reach || std::min(p.y, q.y) - std::max(u.y, v.y) > reach)
        continue;
      if (segments_within(p, q, u, v, reach)) return true;
    }
  return false;
}

// When the front segment's particle cannot be fitted near the boundary, place it
// against one of the two front particles and the nearest boundary line instead
// (Fig. 4B), on the front's empty side: this fills the gaps the fits leave.
// Near a hole it is placed against the hole's convex piece (its locus, Alg. 1) rather
// than one segment: beside a short segment of a fine curved ring a particle touching
// only that segment mostly crosses the next one (300 holes of 64 vertices: 526 of
// 20 000 such placements were valid). The wall it then touches is the piece's segment
// nearest to it, and the piece joins the front beside the new particle (run()): the
// particles after it are placed against the piece directly.
template <class K>
bool Front_packer<K>::wall_fallback(int d, int e, Candidate& cand, Vec2 c0, Vec2& c) {
  near_segments(c0, 2 * cand.radius, m_walls);
  if (m_walls.empty()) return false;
  instance(cand, c0, m_tmp);
  // The three nearest walls by (line distance, wall), kept as they come. A wall's key is
  // at least (its line height, wall), so one whose height does not beat the third key
  // needs no active-area test (most of the walls near a fine curved ring).
  const Poly_view v0{m_tmp.data(), (int)m_tmp.size()};
  std::pair<double, int> order[3];
  std::size_t kept = 0;
  for (int s : m_walls) {
    const double h = this->line_height(v0, s);
    if (kept == 3 && !(std::pair<double, int>{h, s} < order[2])) continue;
    const std::pair<double, int> key{this->in_active_area(v0, s) ? h : HUGE_VAL, s};
    if (kept == 3 && !(key < order[2])) continue;
    std::size_t k = kept < 3 ? kept++ : 2;
    for (; k > 0 && key < order[k - 1]; --k) order[k] = order[k - 1];
    order[k] = key;
  }
  const Vec2 rd = ref(d, e), re = ref(e, d);
  int tried[3] = {-1, -1, -1};
  for (std::size_t k = 0; k < kept; ++k) {
    const int w = order[k].second, piece = hole_piece(w);
    if (piece >= 0 && std::count(tried, tried + 3, piece)) continue;  // that piece again
    if (piece >= 0 && (piece == piece_of(d) || piece == piece_of(e))) continue;  // place_on's own pair
    tried[k] = piece;
    const Vec2 two[2] = {m_segs[w].a, m_segs[w].b};
    const Element obstacle =
        piece >= 0 ? Element::polygon({m_hole_pieces[piece].ring.data(), (int)m_hole_pieces[piece].ring.size()},
                                      m_hole_pieces[piece].ref)
                   : Element::segment(two);
    for (int el : {d, e}) {
      if (el <= -10 || wall_of(el) == w) continue;  // against particles (or P0) only
      pieces(el, m_pd);
      for (const Element& x : m_pd)
        for (int flip = 0; flip < 2; ++flip) {
          const auto pc = flip ? place_rounded<K>(obstacle, x, cand.view(), m_scratch)
                               : place_rounded<K>(x, obstacle, cand.view(), m_scratch);
          if (!pc) continue;
          Vec2 q = *pc;
          if (cross(re - rd, q - rd) >= 0) continue;  // not on the front's empty side
          // Most of these points overlap a third particle (300 curved holes: 6 042 of 7 808):
          // certify() would find it overlapped too, and the next point is tried.
          instance(cand, q, m_tmp);
          const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
          if (blocked(v, q, cand.radius, el, -2)) continue;
          int wq = w;
          if (piece >= 0) {  // the piece's segment it touches: the nearest of those near
            Vec2 lo, hi;
            bounding_box(v, lo, hi);
            const double m = 1e-9 * cand.radius;  // rounding keeps the touched one this close
            near_segments(q, cand.radius, m_segs_near);
            double best = HUGE_VAL;
            for (int s : m_segs_near) {
              if (m_seg_piece[s] != piece || box_apart(lo, hi, m_segs[s].a, m_segs[s].b, m)) continue;
              const double g = this->segment_gap(v, s);
              if (g < best) best = g, wq = s;
            }
          }
          if (certify(cand, q, el, -2, wq) && m_over.empty()) {
            c = q;
            m_fb_el = el;
            m_fb_wall = wq;
            m_fb_piece = piece;
            return true;
          }
        }
    }
  }
  return false;
}

}  // namespace afpack::detail
