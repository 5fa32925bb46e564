// Contact features on the stored doubles. Each decision is made in double when a
// forward error bound makes it certain, and otherwise by CGAL's exact predicates
// (Epick: exact predicates on double input), so the outcome is the exact one.
#include "afpack/mesh/contacts.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "afpack/packing/grid.h"
#include "mesh_internal.h"

namespace afpack {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
// Relative bound on the error of the few double operations below (a few ulps each),
// with a wide margin: a decision inside it goes to the exact predicate.
constexpr double eps = 1e-14;

P2 pt(Vec2 v) { return {v.x, v.y}; }

// sign(dot(p - q, r - q)), exact.
int dot_sign(Vec2 p, Vec2 q, Vec2 r) {
  const double ax = p.x - q.x, ay = p.y - q.y, bx = r.x - q.x, by = r.y - q.y;
  const double d = ax * bx + ay * by, s = std::abs(ax * bx) + std::abs(ay * by);
  if (!mesh_detail::exact_only && d > eps * s) return 1;
  if (!mesh_detail::exact_only && d < -eps * s) return -1;
  const CGAL::Angle a = CGAL::angle(pt(p), pt(q), pt(r));
  return a == CGAL::ACUTE ? 1 : (a == CGAL::OBTUSE ? -1 : 0);
}

// |p - q|^2 <= T, exact; d2 receives the double estimate.
bool near_vertex(Vec2 p, Vec2 q, double T, double& d2) {
  const double dx = p.x - q.x, dy = p.y - q.y;
  d2 = dx * dx + dy * dy;
  if (!mesh_detail::exact_only && d2 > T * (1 + eps)) return false;
  if (!mesh_detail::exact_only && d2 < T * (1 - eps)) return true;
  return CGAL::compare_squared_distance(pt(p), pt(q), T) != CGAL::LARGER;
}

// Distance from p to the line through a, b squared <= T (projection known to be
// inside the segment, where it equals the distance to the segment), exact.
bool near_edge(Vec2 p, Vec2 a, Vec2 b, double T, double& d2) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = p.x - a.x, vy = p.y - a.y;
  const double c = ux * vy - uy * vx, err = eps * (std::abs(ux * vy) + std::abs(uy * vx));
  const double L2 = ux * ux + uy * uy;
  d2 = c * c / L2;
  const double lo = std::max(0.0, std::abs(c) - err), hi = std::abs(c) + err;
  if (!mesh_detail::exact_only && lo * lo > T * L2 * (1 + eps)) return false;
  if (!mesh_detail::exact_only && hi * hi < T * L2 * (1 - eps)) return true;
  // Exact: cross^2 <= T * |b - a|^2 in rationals (rare: only near the threshold).
  using Q = CGAL::Exact_rational;
  const Q Ux = Q(b.x) - Q(a.x), Uy = Q(b.y) - Q(a.y), Vx = Q(p.x) - Q(a.x), Vy = Q(p.y) - Q(a.y);
  const Q C = Ux * Vy - Uy * Vx;
  return C * C <= Q(T) * (Ux * Ux + Uy * Uy);
}

struct Box {
  double x0, y0, x1, y1;
  bool contains(Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};
Box ring_box(const Ring_table& t, int r, double grow) {
  Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::uint32_t v = t.first[r]; v < t.first[r + 1]; ++v) {
    b.x0 = std::min(b.x0, t.pos[v].x), b.y0 = std::min(b.y0, t.pos[v].y);
    b.x1 = std::max(b.x1, t.pos[v].x), b.y1 = std::max(b.y1, t.pos[v].y);
  }
  b.x0 -= grow, b.y0 -= grow, b.x1 += grow, b.y1 += grow;
  return b;
}

// Vertex v against the edge starting at w and, with `vertices`, against w itself (each
// vertex pair is tested from one side only).
void test_vertex(const Ring_table& t, std::uint32_t v, std::uint32_t w, double T, bool vertices,
                 std::vector<Contact_feature>& out) {
  const Vec2 p = t.pos[v], a = t.pos[w], b = t.pos[t.next(w)];
  double d2 = 0;
  if (vertices && near_vertex(p, a, T, d2)) {
    Contact_feature f;
    f.v = std::min(v, w), f.w = std::max(v, w);
    f.ring_v = t.ring_of[f.v], f.ring_w = t.ring_of[f.w];
    f.vertex_vertex = true, f.dist = std::sqrt(d2);
    out.push_back(f);
  }
  // Quick reject on the edge's box before the projection tests.
  const double tau = std::sqrt(T) * (1 + 1e-6);
  if (p.x < std::min(a.x, b.x) - tau || p.x > std::max(a.x, b.x) + tau || p.y < std::min(a.y, b.y) - tau ||
      p.y > std::max(a.y, b.y) + tau)
    return;
  if (dot_sign(p, a, b) <= 0 || dot_sign(p, b, a) <= 0) return;
  if (near_edge(p, a, b, T, d2)) {
    Contact_feature f;
    f.v = v, f.w = w, f.ring_v = t.ring_of[v], f.ring_w = t.ring_of[w];
    f.vertex_vertex = false, f.dist = std::sqrt(d2);
    out.push_back(f);
  }
}

}  // namespace

const char* to_string(Contact_type t) {
  switch (t) {
    case Contact_type::vertex_edge: return "vertex-edge";
    case Contact_type::vertex_vertex: return "vertex-vertex";
    case Contact_type::edge_edge: return "edge-edge";
  }
  return "?";
}

Candidates candidate_pairs(const Ring_table& t, double grow) {
  Candidates c;
  const int nb = t.boundary_rings, nr = static_cast<int>(t.rings());
  if (nr == nb) return c;
  std::vector<Vec2> centre(nr - nb);
  std::vector<double> radius(nr - nb);
  double rmax = 0, tmax = 0;
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi = -lo;
  for (int r = nb; r < nr; ++r) {
    const Box b = ring_box(t, r, 0);
    centre[r - nb] = {0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1)};
    radius[r - nb] = 0.5 * std::hypot(b.x1 - b.x0, b.y1 - b.y0);
    rmax = std::max(rmax, radius[r - nb]);
    tmax = std::max(tmax, t.tol[r]);
    lo = {std::min(lo.x, b.x0), std::min(lo.y, b.y0)};
    hi = {std::max(hi.x, b.x1), std::max(hi.y, b.y1)};
  }
  Particle_grid grid;
  grid.init(lo, hi, 2 * rmax, static_cast<std::int64_t>(4 * (nr - nb) + 1024));
  for (int k = 0; k < nr - nb; ++k) grid.insert(k, centre[k]);
  for (int k = 0; k < nr - nb; ++k) {
    const Box bk = ring_box(t, k + nb, grow * t.tol[k + nb]);
    grid.query(centre[k], radius[k] + rmax + 2 * grow * tmax, [&](int j) {
      if (j <= k) return;
      const Box bj = ring_box(t, j + nb, grow * t.tol[j + nb]);
      if (bj.x0 > bk.x1 || bk.x0 > bj.x1 || bj.y0 > bk.y1 || bk.y0 > bj.y1) return;
      c.rings.push_back({k + nb, j + nb});
    });
  }
  // Boundary segments against particle boxes.
  if (nb > 0) {
    std::vector<std::pair<Vec2, Vec2>> segs;
    std::vector<std::uint32_t> start;
    for (int r = 0; r < nb; ++r)
      for (std::uint32_t v = t.first[r]; v < t.first[r + 1]; ++v) {
        segs.push_back({t.pos[v], t.pos[t.next(v)]});
        start.push_back(v);
      }
    Segment_grid sg;
    sg.init(lo, hi, 2 * rmax, segs);
    std::vector<int> seen(segs.size(), -1);
    for (int k = 0; k < nr - nb; ++k) {
      const double tw = std::max(t.tol[k + nb], t.wall_tol);
      const Box bk = ring_box(t, k + nb, grow * tw);
      sg.query(centre[k], radius[k] + grow * tw, [&](int s) {
        if (seen[s] == k) return;
        seen[s] = k;
        const Vec2 a = segs[s].first, b = segs[s].second;
        if (std::min(a.x, b.x) > bk.x1 || std::max(a.x, b.x) < bk.x0 || std::min(a.y, b.y) > bk.y1 ||
            std::max(a.y, b.y) < bk.y0)
          return;
        c.segments.push_back({start[s], k + nb});
      });
    }
  }
  std::sort(c.rings.begin(), c.rings.end());
  std::sort(c.segments.begin(), c.segments.end());
  return c;
}

std::vector<Contact_feature> find_features(const Ring_table& t, const Candidates& c) {
  std::vector<Contact_feature> out;
  for (const auto& pr : c.rings) {
    const double tau = std::min(t.tol[pr.first], t.tol[pr.second]), T = tau * tau;
    const Box ba = ring_box(t, pr.first, tau), bb = ring_box(t, pr.second, tau);
    for (int side = 0; side < 2; ++side) {
      const int A = side ? pr.second : pr.first, B = side ? pr.first : pr.second;
      const Box& bB = side ? ba : bb;
      for (std::uint32_t v = t.first[A]; v < t.first[A + 1]; ++v) {
        if (!bB.contains(t.pos[v])) continue;
        // Vertex pairs are tested once (side 0); edges from both sides.
        for (std::uint32_t w = t.first[B]; w < t.first[B + 1]; ++w) test_vertex(t, v, w, T, side == 0, out);
      }
    }
  }
  for (const auto& sp : c.segments) {
    const std::uint32_t w = sp.first;
    const int P = sp.second;
    const double tau = std::max(t.tol[P], t.wall_tol), T = tau * tau;
    for (std::uint32_t v = t.first[P]; v < t.first[P + 1]; ++v) test_vertex(t, v, w, T, true, out);
    // The segment's start vertex against the particle's edges (its end vertex is the
    // next segment's start).
    const Box bp = ring_box(t, P, tau);
    if (!bp.contains(t.pos[w])) continue;
    // (the vertex pairs were found from the particle's side)
    for (std::uint32_t e = t.first[P]; e < t.first[P + 1]; ++e) test_vertex(t, w, e, T, false, out);
  }
  std::sort(out.begin(), out.end(), [](const Contact_feature& a, const Contact_feature& b) {
    return std::tie(a.v, a.w, a.vertex_vertex) < std::tie(b.v, b.w, b.vertex_vertex);
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const Contact_feature& a, const Contact_feature& b) {
                          return a.v == b.v && a.w == b.w && a.vertex_vertex == b.vertex_vertex;
                        }),
            out.end());
  return out;
}

}  // namespace afpack
