#include "afpack/domain/locator.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace afpack {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;
P pt(Vec2 v) { return P(v.x, v.y); }
}  // namespace

Domain_locator::Domain_locator(const Domain& d, double h) : m_dom(d), m_segs(d.segments()) {
  d.bbox(m_lo, m_hi);
  m_diam = norm(m_hi - m_lo);
  std::vector<std::pair<Vec2, Vec2>> sp;
  sp.reserve(m_segs.size());
  for (const auto& s : m_segs) sp.push_back({s.a, s.b});
  m_grid.init(m_lo, m_hi, h, sp);
  m_seen.assign(m_segs.size(), 0);
  const Cell_index& ci = m_grid.index();
  m_centre.assign(static_cast<std::size_t>(ci.cells()), 0);
  // Each row: from a point left of the bounding box (outside), centre to centre; the
  // connector between two centres lies in their two cells, so only their segments can
  // cross it. A degenerate connector (through a vertex, along a segment) is replaced by
  // a detour through a point off the row's line, still in the two cells; if every
  // detour is degenerate too, or the previous centre is on the boundary, the exact
  // global test decides for that centre. (A row through the top vertices of a row of
  // circular holes made 20 global tests of 19 200 segments each, most of the locator's
  // construction time in the 300-hole domain.)
  constexpr double detour[] = {0.3183, -0.2718, 0.1414, -0.4142};  // of the cell side, off the row
  for (int iy = 0; iy < ci.ny(); ++iy) {
    Vec2 u{m_lo.x - ci.side(), ci.centre(0, iy).y};
    int prev = -1;
    for (int ix = 0; ix < ci.nx(); ++ix) {
      const Vec2 v = ci.centre(ix, iy);
      const int cells[2] = {ci.cell(ix, iy), ix > 0 ? ci.cell(ix - 1, iy) : -1};
      const int ncells = ix > 0 ? 2 : 1;
      bool degenerate = prev == 0;
      int n = degenerate ? 0 : crossings(u, v, cells, ncells, degenerate);
      for (std::size_t k = 0; prev != 0 && degenerate && k < std::size(detour); ++k) {
        // Off the middle too: the cells' common side may be a wall (the bounding box's).
        const Vec2 w{u.x + (0.5 + 0.29 * detour[k]) * (v.x - u.x), v.y + detour[k] * ci.side()};
        degenerate = false;
        n = crossings(u, w, cells, ncells, degenerate);
        if (!degenerate) n += crossings(w, v, cells, ncells, degenerate);
      }
      m_global_centres += degenerate;
      const int here = degenerate ? domain_side(d, v) : (n % 2 ? -prev : prev);
      m_centre[static_cast<std::size_t>(cells[0])] = static_cast<std::int8_t>(here);
      prev = here;
      u = v;
    }
  }
}

// Proper crossings of segment u -> v with the segments of the given cells (each counted
// once); `degenerate` is set if the closed segments touch in any other way.
// One cell lists a segment once; two cells (the constructor's row walk, single-threaded)
// are deduplicated, so side() from several threads never writes shared state.
int Domain_locator::crossings(Vec2 u, Vec2 v, const int* cells, int ncells, bool& degenerate) const {
  if (ncells > 1) ++m_stamp;
  int n = 0;
  const P pu = pt(u), pv = pt(v);
  const Vec2 lo{std::min(u.x, v.x), std::min(u.y, v.y)}, hi{std::max(u.x, v.x), std::max(u.y, v.y)};
  for (int c = 0; c < ncells; ++c)
    for (const int* it = m_grid.cell_begin(cells[c]); it != m_grid.cell_end(cells[c]); ++it) {
      const Vec2 sa = m_segs[*it].a, sb = m_segs[*it].b;
      // Disjoint bounding boxes: the closed segments cannot meet (exact; most of a
      // cell's segments are rejected here, before four orientation tests). A segment
      // of both cells is rejected in both; only one that passes is deduplicated.
      if (std::max(sa.x, sb.x) < lo.x || std::min(sa.x, sb.x) > hi.x || std::max(sa.y, sb.y) < lo.y ||
          std::min(sa.y, sb.y) > hi.y)
        continue;
      if (ncells > 1) {
        if (m_seen[*it] == m_stamp) continue;
        m_seen[*it] = m_stamp;
      }
      const P a = pt(sa), b = pt(sb);
      const auto o1 = CGAL::orientation(a, b, pu), o2 = CGAL::orientation(a, b, pv);
      const auto o3 = CGAL::orientation(pu, pv, a), o4 = CGAL::orientation(pu, pv, b);
      if (o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR) {
        if (o1 != o2 && o3 != o4) ++n;
        continue;
      }
      if (CGAL::do_intersect(K::Segment_2(a, b), K::Segment_2(pu, pv))) {
        degenerate = true;
        return n;
      }
    }
  return n;
}

int Domain_locator::side(Vec2 p) const {
  if (p.x < m_lo.x || p.x > m_hi.x || p.y < m_lo.y || p.y > m_hi.y) return -1;
  const Cell_index& ci = m_grid.index();
  const int ix = ci.cx(p.x), iy = ci.cy(p.y), k = ci.cell(ix, iy);
  const int s = m_centre[static_cast<std::size_t>(k)];
  if (s == 0) return domain_side(m_dom, p);
  if (m_grid.cell_begin(k) == m_grid.cell_end(k)) return s;  // no segment: the centre's side
  const P pp = pt(p);
  for (const int* it = m_grid.cell_begin(k); it != m_grid.cell_end(k); ++it) {
    const Vec2 sa = m_segs[*it].a, sb = m_segs[*it].b;
    if (p.x < std::min(sa.x, sb.x) || p.x > std::max(sa.x, sb.x) || p.y < std::min(sa.y, sb.y) ||
        p.y > std::max(sa.y, sb.y))
      continue;  // outside the segment's box: not on it (exact)
    const P a = pt(sa), b = pt(sb);
    if (CGAL::orientation(a, b, pp) == CGAL::COLLINEAR && CGAL::collinear_are_ordered_along_line(a, pp, b)) return 0;
  }
  bool degenerate = false;
  const int n = crossings(ci.centre(ix, iy), p, &k, 1, degenerate);
  if (degenerate) return domain_side(m_dom, p);
  return n % 2 ? -s : s;
}

double Domain_locator::distance(Vec2 p, double limit) const {
  // In growing discs, the same minimum: the nearest segment is usually near, and a disc
  // as wide as the domain visits every segment (19 200 in the 300-hole domain: 40 us a
  // call, and verifying one particle there took 1.1 s in the empty-disc search).
  auto within = [&](double r) {
    double best = r;
    const double cells = std::pow(std::min(2 * r, m_diam) / m_grid.index().side() + 2, 2);
    if (cells > static_cast<double>(m_segs.size())) {  // a box wider than there are segments
      for (const auto& s : m_segs) best = std::min(best, segment_distance(p, s.a, s.b));
      return best;
    }
    m_grid.query(p, r, [&](int s) { best = std::min(best, segment_distance(p, m_segs[s].a, m_segs[s].b)); });
    return best;
  };
  for (double r = std::min(limit, 4 * m_grid.index().side());; r = std::min(4 * r, limit)) {
    const double d = within(r);
    if (d < r || r >= limit) return d;
  }
}

}  // namespace afpack
