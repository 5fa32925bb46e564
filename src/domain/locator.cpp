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
  // min(limit, the nearest segment's distance), over the same values as a scan of all:
  // the cells in square rings around p's cell, nearest first. A segment binned in no
  // cell of the rings scanned lies wholly beyond one side of their block (binning is by
  // the segment's box), so once the best is within p's distance to the nearest side
  // that still has cells beyond it, the minimum is found. (Growing boxes of 100 cells
  // or more per call scanned every segment in them: a ring of 3 000 vertices, 30-60
  // segments a cell, spent 60 % of a gravity packing here.)
  // Squared distances: the square root is monotone and correctly rounded, so the root
  // of the least square is the least root, exactly. A segment whose box is farther than
  // the best so far by more than the rounding of both distances is skipped unmeasured.
  const Cell_index& ci = m_grid.index();
  const double h = ci.side();
  const int ix = ci.cx(p.x), iy = ci.cy(p.y);
  // Far above the rounding of the cell edges and of the distances.
  const double margin = 1e-12 * (std::fabs(p.x) + std::fabs(p.y) + m_diam + std::fabs(m_lo.x) + std::fabs(m_lo.y));
  double best2 = HUGE_VAL, cut2 = limit < HUGE_VAL ? (limit + margin) * (limit + margin) : HUGE_VAL;
  // Inlined by force: GCC left it a call per segment (three call sites), a third of a
  // deep point's scan of a fine ring.
  auto consider = [&](const Boundary_segment& s) __attribute__((always_inline)) {
    const double bx = std::max({std::min(s.a.x, s.b.x) - p.x, p.x - std::max(s.a.x, s.b.x), 0.0});
    const double by = std::max({std::min(s.a.y, s.b.y) - p.y, p.y - std::max(s.a.y, s.b.y), 0.0});
    if (bx * bx + by * by > cut2) return;
    const double d2 = norm2(p - nearest_on_segment(p, s.a, s.b));
    if (d2 < best2) {
      best2 = d2;
      const double c = std::sqrt(d2) + margin;
      cut2 = c * c;
    }
  };
  auto cell = [&](int x, int y) {
    const int k = ci.cell(x, y);
    for (const int* it = m_grid.cell_begin(k); it != m_grid.cell_end(k); ++it) consider(m_segs[static_cast<std::size_t>(*it)]);
  };
  // min(limit, the least root): limit itself when no segment is nearer.
  auto result = [&] { return std::min(limit, std::sqrt(best2)); };
  for (int k = 0;; ++k) {
    const int x0 = ix - k, x1 = ix + k, y0 = iy - k, y1 = iy + k;
    // The ring's cells within the grid.
    for (int x = std::max(x0, 0); x <= std::min(x1, ci.nx() - 1); ++x) {
      if (y0 >= 0) cell(x, y0);
      if (y1 < ci.ny() && y1 != y0) cell(x, y1);
    }
    for (int y = std::max(y0 + 1, 0); y <= std::min(y1 - 1, ci.ny() - 1); ++y) {
      if (x0 >= 0) cell(x0, y);
      if (x1 < ci.nx() && x1 != x0) cell(x1, y);
    }
    // Distance from p to the block's sides that have cells beyond them.
    double bound = HUGE_VAL;
    if (x0 > 0) bound = std::min(bound, p.x - (m_lo.x + x0 * h));
    if (x1 < ci.nx() - 1) bound = std::min(bound, (m_lo.x + (x1 + 1) * h) - p.x);
    if (y0 > 0) bound = std::min(bound, p.y - (m_lo.y + y0 * h));
    if (y1 < ci.ny() - 1) bound = std::min(bound, (m_lo.y + (y1 + 1) * h) - p.y);
    if (bound == HUGE_VAL || result() <= bound - margin) return result();
    // Past a quarter as many cells as there are segments, scan the segments instead: a
    // cell costs about a quarter of a segment, so a point never costs more than about
    // twice a full scan (a box's four segments: after its own cell and the first ring; a
    // ring of 30 000 vertices: never, the rings reach it first).
    const double scanned = static_cast<double>(2 * k + 1) * (2 * k + 1);
    if (4 * scanned > static_cast<double>(m_segs.size())) {
      for (const auto& s : m_segs) consider(s);
      return result();
    }
  }
}

}  // namespace afpack
