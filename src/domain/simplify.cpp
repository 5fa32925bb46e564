#include "afpack/domain/simplify.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "afpack/core/error.h"
#include "afpack/packing/grid.h"

namespace afpack {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
CGAL::Orientation orient(Vec2 a, Vec2 b, Vec2 c) {
  return CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y));
}

// A run longer than this is cut: the checks of one extension cost its length.
constexpr int max_run = 256;

}  // namespace

Simplified_domain simplify_boundary(const Domain& d, double tol, double max_len) {
  Simplified_domain out;
  if (!(tol > 0) || !(max_len > 0)) return out;
  // The rings in Domain::segments() order, and whether any has two consecutive short
  // edges (else nothing can be dropped and no grid is built).
  std::vector<const Ring*> rings;
  bool fine = false;
  for (const Region& g : d.regions)
    for (std::size_t k = 0; k <= g.holes.size(); ++k) {
      const Ring& r = k == 0 ? g.outer : g.holes[k - 1];
      rings.push_back(&r);
      const std::size_t n = r.size();
      for (std::size_t i = 0; i < n && !fine; ++i)
        fine = norm(r[i] - r[(i + n - 1) % n]) <= max_len && norm(r[(i + 1) % n] - r[i]) <= max_len;
    }
  if (!fine) return out;
  // Every segment in a grid, built when a run first gets to the box test (the rings of
  // most domains have no run within the tolerance).
  std::vector<std::pair<Vec2, Vec2>> segs;
  std::vector<int> seg_ring, seg_edge;
  Segment_grid grid;
  auto build_grid = [&] {
    for (std::size_t q = 0; q < rings.size(); ++q)
      for (std::size_t i = 0; i < rings[q]->size(); ++i) {
        segs.push_back({(*rings[q])[i], (*rings[q])[(i + 1) % rings[q]->size()]});
        seg_ring.push_back(static_cast<int>(q));
        seg_edge.push_back(static_cast<int>(i));
      }
    Vec2 lo, hi;
    d.bbox(lo, hi);
    grid.init(lo, hi, max_len, segs);
  };

  std::vector<Ring> result;
  for (std::size_t q = 0; q < rings.size(); ++q) {
    const Ring& R = *rings[q];
    const int n = static_cast<int>(R.size());
    int remaining = n;
    auto vert = [&](int k) { return R[k % n]; };
    // No segment of the domain but the run's own and the two next to it (edges i-1 and
    // e, which meet the run's box at its ends) within the run's box.
    auto box_clear = [&](int i, int e, Vec2 blo, Vec2 bhi) {
      if (segs.empty()) build_grid();
      bool clear = true;
      const Vec2 c = 0.5 * (blo + bhi);
      const double r = 0.5 * std::max(bhi.x - blo.x, bhi.y - blo.y);
      grid.query(c, r, [&](int s) {
        if (!clear) return;
        if (seg_ring[s] == static_cast<int>(q)) {
          const int k = seg_edge[s];
          const int rel = ((k - i) % n + n) % n;  // edge k's position from edge i
          if (rel <= e - i || rel == n - 1) return;  // the run's edges, edge e, edge i-1
        }
        const auto& [u, v] = segs[s];
        if (std::max(u.x, v.x) >= blo.x && std::min(u.x, v.x) <= bhi.x && std::max(u.y, v.y) >= blo.y &&
            std::min(u.y, v.y) <= bhi.y)
          clear = false;
      });
      return clear;
    };
    Ring ring;           // the ring as simplified so far
    Vec2 after0;         // its vertex after vertex 0 (the end of the first run, or its corner)
    Vec2 in = R[n - 1];  // its vertex before the run's start
    for (int i = 0; i < n;) {
      ring.push_back(R[i]);
      const Vec2 a = R[i];
      int end = i + 1, type = 0;  // type +1: a chord; -1: a corner (see the header)
      bool corner = false;
      Vec2 corner_at, blo = a, bhi = a;
      double end_dev = 0;
      for (int e = i + 2; e <= n && e - i <= max_run && remaining - (e - i - 1) >= 3; ++e) {
        const Vec2 b = vert(e);
        const double len = norm(b - a);
        if (!(len <= max_len) || !(len > 0)) break;
        if (type == 0) type = orient(a, b, R[i + 1]) == CGAL::LEFT_TURN ? -1 : 1;
        if (type < 0 && e == i + 2) continue;  // a corner for one vertex saves none
        // The distances first (in double: they only bound the departure), then the
        // exact side of every dropped vertex.
        bool ok = true;
        double dev = 0;
        Vec2 p = b;  // the vertex after a in the replacement
        if (type > 0) {
          // A chord: every dropped vertex on its outer side (or on it) and within tol.
          for (int k = i + 1; k < e && dev <= tol; ++k) dev = std::max(dev, std::fabs(cross(b - a, R[k] - a)) / len);
          if (!(dev <= tol)) break;
          for (int k = i + 1; k < e && ok; ++k) ok = orient(a, b, R[k]) != CGAL::LEFT_TURN;
        } else {
          // A corner where the boundary bulges into the domain: the first and last edges'
          // lines meet at p, nudged further into the domain so that rounding leaves the
          // two edges' own vertices on the outer side; every dropped vertex must be there.
          const Vec2 u = R[i + 1] - a, w = b - vert(e - 1);
          const double den = cross(u, w);
          if (!(std::fabs(den) > 0)) break;
          p = a + (cross(vert(e - 1) - a, w) / den) * u;
          const Vec2 mid = 0.5 * (a + b), away = p - mid;
          const double nudge = 1e-9 * len + 64 * std::numeric_limits<double>::epsilon() * (std::fabs(p.x) + std::fabs(p.y));
          if (!(norm(away) > 0)) break;
          p = p + (nudge / norm(away)) * away;
          if (!(dot(p - a, u) > 0) || !(dot(b - p, w) > 0) || !(norm(p - a) <= max_len) || !(norm(b - p) <= max_len)) break;
          double to_chain = HUGE_VAL;
          for (int k = i; k < e; ++k) to_chain = std::min(to_chain, segment_distance(p, R[k], vert(k + 1)));
          dev = to_chain;
          for (int k = i + 1; k < e && dev <= tol; ++k)
            dev = std::max(dev, std::min(segment_distance(R[k], a, p), segment_distance(R[k], p, b)));
          if (!(dev <= tol)) break;
          for (int k = i + 1; k < e && ok; ++k)
            ok = orient(a, p, R[k]) != CGAL::LEFT_TURN && orient(p, b, R[k]) != CGAL::LEFT_TURN;
        }
        if (!ok || !(dev <= tol)) break;
        // The replacement strictly inside the domain's angle at a and at b, as the ring
        // is now: where the corner is convex the new edge from a must turn left from the
        // edge into a, and the edge out of b left from the new edge into b (at a reflex
        // corner any direction on the run's side is inside).
        const Vec2 out_next = e == n ? after0 : vert(e + 1);
        const Vec2 into_b = type > 0 ? a : p;
        if (orient(in, a, R[i + 1]) != CGAL::RIGHT_TURN && orient(in, a, p) != CGAL::LEFT_TURN) break;
        if (orient(vert(e - 1), b, out_next) != CGAL::RIGHT_TURN && orient(into_b, b, out_next) != CGAL::LEFT_TURN)
          break;
        Vec2 lo2 = blo, hi2 = bhi;
        for (int k = end; k <= e; ++k) {
          const Vec2 v = vert(k);
          lo2 = {std::min(lo2.x, v.x), std::min(lo2.y, v.y)};
          hi2 = {std::max(hi2.x, v.x), std::max(hi2.y, v.y)};
        }
        Vec2 lo3 = {std::min(lo2.x, p.x), std::min(lo2.y, p.y)}, hi3 = {std::max(hi2.x, p.x), std::max(hi2.y, p.y)};
        if (!box_clear(i, e, lo3, hi3)) break;
        blo = lo2, bhi = hi2;
        end = e;
        end_dev = dev;
        corner = type < 0;
        corner_at = p;
      }
      if (corner) ring.push_back(corner_at);
      remaining -= end - i - 1 - (corner ? 1 : 0);
      out.max_deviation = std::max(out.max_deviation, end_dev);
      if (i == 0) after0 = corner ? corner_at : vert(end);
      in = corner ? corner_at : a;  // the next run starts where this one's chord (or edge) ends
      i = end;
    }
    out.dropped += n - remaining;
    result.push_back(std::move(ring));
  }
  if (out.dropped == 0) return out;
  out.domain = d;
  std::size_t q = 0;
  for (Region& g : out.domain.regions) {
    g.outer = std::move(result[q++]);
    for (Ring& h : g.holes) h = std::move(result[q++]);
  }
  // The checks above are local; the sweep makes sure the chords cross nothing either
  // (a chord against another run's chord). A domain that fails is not simplified.
  try {
    out.domain.validate("simplified boundary");
  } catch (const Input_error&) {
    return {};
  }
  return out;
}

}  // namespace afpack
