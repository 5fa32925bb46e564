// The half-edge structure of the welded rings: edges with the owner of each side, the
// rotation system (outgoing edges sorted by angle with exact predicates), its exact
// consistency check, and the void faces traced from the unclaimed sides.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "afpack/core/error.h"
#include "afpack/packing/grid.h"
#include "mesh_internal.h"

namespace afpack::mesh_detail {

thread_local bool exact_only = false;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
P2 pt(Vec2 v) { return {v.x, v.y}; }

int orient(Vec2 a, Vec2 b, Vec2 c) {
  const double l = (b.x - a.x) * (c.y - a.y), r = (b.y - a.y) * (c.x - a.x);
  const double d = l - r, e = 1e-15 * (std::abs(l) + std::abs(r));
  if (!exact_only && d > e) return 1;
  if (!exact_only && d < -e) return -1;
  return static_cast<int>(CGAL::orientation(pt(a), pt(b), pt(c)));
}

// Upper half-plane [0, pi) is 0, lower [pi, 2 pi) is 1, for the direction d = q - p.
int half(Vec2 p, Vec2 q) { return (q.y > p.y || (q.y == p.y && q.x > p.x)) ? 0 : 1; }

// Angle order around p, counter-clockwise from +x; 0 for the same direction.
int compare_dir(Vec2 p, Vec2 a, Vec2 b) {
  const int ha = half(p, a), hb = half(p, b);
  if (ha != hb) return ha < hb ? -1 : 1;
  return -orient(p, a, b);
}

}  // namespace

int exact_orientation(Vec2 a, Vec2 b, Vec2 c) { return orient(a, b, c); }

int cycle_orientation(const std::vector<Vec2>& pts, const std::uint32_t* ids, std::size_t n, double& area) {
  const Vec2 o = pts[ids[0]];
  double s = 0, m = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double c = cross(pts[ids[i]] - o, pts[ids[i + 1]] - o);
    s += c;
    m += std::abs(c);
  }
  area = 0.5 * s;
  if (!exact_only && std::abs(s) > 1e-13 * m * static_cast<double>(n)) return s > 0 ? 1 : -1;
  CGAL::Exact_rational e(0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = pts[ids[i]], b = pts[ids[(i + 1) % n]];
    e += CGAL::Exact_rational(a.x) * CGAL::Exact_rational(b.y) - CGAL::Exact_rational(a.y) * CGAL::Exact_rational(b.x);
  }
  return CGAL::sign(e);
}

Topology build_topology(const Ring_table& t, const Welded& w,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bridges, std::vector<char>& bad) {
  Topology topo;
  const std::size_t nr = t.rings();
  // Compact points: the representatives that appear in welded rings.
  topo.point_of.assign(t.pos.size(), std::numeric_limits<std::uint32_t>::max());
  for (std::uint32_t v : w.verts)
    if (topo.point_of[v] == std::numeric_limits<std::uint32_t>::max()) topo.point_of[v] = 0;
  for (std::uint32_t v = 0; v < t.pos.size(); ++v)
    if (topo.point_of[v] == 0) {
      topo.point_of[v] = static_cast<std::uint32_t>(topo.points.size());
      topo.points.push_back(t.pos[v]);
    }
  // Directed claims: key (min, max), direction bit (1 = max->min), owner of the left side.
  struct Claim {
    std::uint64_t key;
    int dir, owner;
  };
  std::vector<Claim> cl;
  cl.reserve(w.verts.size() + 2 * bridges.size());
  auto claim = [&](std::uint32_t a, std::uint32_t b, int owner) {
    const std::uint32_t u = std::min(a, b), v = std::max(a, b);
    cl.push_back({(static_cast<std::uint64_t>(u) << 32) | v, a == u ? 0 : 1, owner});
  };
  for (std::size_t r = 0; r < nr; ++r) {
    const std::uint32_t b0 = w.first[r], n = w.first[r + 1] - b0;
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = topo.point_of[w.verts[b0 + i]], b = topo.point_of[w.verts[b0 + (i + 1) % n]];
      if (static_cast<int>(r) < t.boundary_rings) claim(b, a, outside_of(static_cast<int>(r)));  // domain on the left of a->b
      else claim(a, b, static_cast<int>(r));
    }
  }
  for (const auto& br : bridges) {
    claim(br.first, br.second, void_side);
    claim(br.second, br.first, void_side);
  }
  std::sort(cl.begin(), cl.end(), [](const Claim& a, const Claim& b) { return std::tie(a.key, a.dir) < std::tie(b.key, b.dir); });
  auto mark = [&](int owner) {
    if (owner >= t.boundary_rings) bad[owner] = 1;
  };
  for (std::size_t i = 0; i < cl.size();) {
    std::size_t j = i;
    while (j < cl.size() && cl[j].key == cl[i].key) ++j;
    const std::uint32_t e = static_cast<std::uint32_t>(topo.eu.size());
    topo.eu.push_back(static_cast<std::uint32_t>(cl[i].key >> 32));
    topo.ev.push_back(static_cast<std::uint32_t>(cl[i].key & 0xffffffffu));
    topo.owner.push_back(void_side);
    topo.owner.push_back(void_side);
    bool is_bridge = false;
    for (std::size_t k = i; k < j; ++k) {
      int& o = topo.owner[2 * e + cl[k].dir];
      if (cl[k].owner == void_side) {
        is_bridge = true;
        continue;
      }
      if (o != void_side) mark(o), mark(cl[k].owner);  // a side claimed twice: overlap
      o = cl[k].owner;
    }
    topo.bridge.push_back(is_bridge);
    i = j;
  }
  // Rotation system.
  const std::size_t np = topo.points.size(), nh = 2 * topo.eu.size();
  topo.rot_first.assign(np + 1, 0);
  for (std::uint32_t h = 0; h < nh; ++h) ++topo.rot_first[topo.origin(h) + 1];
  for (std::size_t p = 0; p < np; ++p) topo.rot_first[p + 1] += topo.rot_first[p];
  topo.rot.resize(nh);
  {
    std::vector<std::uint32_t> fill(topo.rot_first.begin(), topo.rot_first.end() - 1);
    for (std::uint32_t h = 0; h < nh; ++h) topo.rot[fill[topo.origin(h)]++] = h;
  }
  topo.rot_pos.resize(nh);
  std::vector<char> bad_point(np, 0);
  for (std::size_t p = 0; p < np; ++p) {
    const Vec2 o = topo.points[p];
    auto* b = topo.rot.data() + topo.rot_first[p];
    auto* e = topo.rot.data() + topo.rot_first[p + 1];
    std::sort(b, e, [&](std::uint32_t x, std::uint32_t y) {
      return compare_dir(o, topo.points[topo.target(x)], topo.points[topo.target(y)]) < 0;
    });
    for (auto* q = b; q != e; ++q) {
      topo.rot_pos[*q] = static_cast<std::uint32_t>(q - b);
      if (q + 1 != e && compare_dir(o, topo.points[topo.target(*q)], topo.points[topo.target(q[1])]) == 0) bad_point[p] = 1;
    }
  }
  // Every particle ring and every outside cycle must be a face of the rotation system.
  auto halfedge = [&](std::uint32_t a, std::uint32_t b) {
    // outgoing halfedges of a, linear in the degree (small)
    for (std::uint32_t i = topo.rot_first[a]; i < topo.rot_first[a + 1]; ++i)
      if (topo.target(topo.rot[i]) == b) return topo.rot[i];
    return std::numeric_limits<std::uint32_t>::max();
  };
  for (std::size_t r = 0; r < nr; ++r) {
    const std::uint32_t b0 = w.first[r], n = w.first[r + 1] - b0;
    const bool boundary = static_cast<int>(r) < t.boundary_rings;
    for (std::uint32_t i = 0; i < n; ++i) {
      std::uint32_t a = topo.point_of[w.verts[b0 + i]], b = topo.point_of[w.verts[b0 + (i + 1) % n]],
                    c = topo.point_of[w.verts[b0 + (i + 2) % n]];
      if (boundary) std::swap(a, c);  // outside cycle: c -> b -> a
      const std::uint32_t h = halfedge(a, b), g = halfedge(b, c);
      if (h == std::numeric_limits<std::uint32_t>::max() || g == std::numeric_limits<std::uint32_t>::max()) {
        bad_point[b] = 1;
        continue;
      }
      if (topo.next(h) == g) continue;
      // At a point two boundary rings share (polygons of a MULTIPOLYGON touching at a
      // corner) the outside is one face with the other ring's: between h and g lie that
      // ring's edges and what is inside it. Fine if the outside continues there: the face
      // after h, and the one before g, are outside too.
      const std::uint32_t deg = topo.rot_first[b + 1] - topo.rot_first[b];
      const std::uint32_t before_g = topo.rot[topo.rot_first[b] + (topo.rot_pos[g] + 1) % deg] ^ 1u;  // next(before_g) == g
      if (!boundary || topo.owner[topo.next(h)] > outside_of(0) || topo.owner[before_g] > outside_of(0)) bad_point[b] = 1;
    }
  }
  for (std::size_t p = 0; p < np; ++p)
    if (bad_point[p])
      for (std::uint32_t i = topo.rot_first[p]; i < topo.rot_first[p + 1]; ++i) {
        mark(topo.owner[topo.rot[i]]);
        mark(topo.owner[topo.rot[i] ^ 1u]);
      }
  return topo;
}

void check_crossings(const Ring_table& t, const Welded& w, const Topology& topo, const Candidates& c,
                     std::vector<char>& bad) {
  auto edges_cross = [&](std::uint32_t a, std::uint32_t b, std::uint32_t p, std::uint32_t q) {
    if (a == p || a == q || b == p || b == q) return false;  // shared point: the rotation check covers it
    const Vec2 A = topo.points[a], B = topo.points[b], P = topo.points[p], Q = topo.points[q];
    if (std::max(A.x, B.x) < std::min(P.x, Q.x) || std::max(P.x, Q.x) < std::min(A.x, B.x) ||
        std::max(A.y, B.y) < std::min(P.y, Q.y) || std::max(P.y, Q.y) < std::min(A.y, B.y))
      return false;
    const int o1 = orient(A, B, P), o2 = orient(A, B, Q);
    if (o1 * o2 > 0) return false;
    const int o3 = orient(P, Q, A), o4 = orient(P, Q, B);
    if (o3 * o4 > 0) return false;
    if (o1 == 0 && o2 == 0) {  // collinear: overlap test along the line
      auto key = [&](Vec2 v) { return std::abs(B.x - A.x) >= std::abs(B.y - A.y) ? v.x : v.y; };
      const double a0 = std::min(key(A), key(B)), a1 = std::max(key(A), key(B));
      const double p0 = std::min(key(P), key(Q)), p1 = std::max(key(P), key(Q));
      return !(a1 < p0 || p1 < a0);
    }
    return true;
  };
  auto ring_edges = [&](int r, auto&& f) {
    const std::uint32_t b0 = w.first[r], n = w.first[r + 1] - b0;
    for (std::uint32_t i = 0; i < n; ++i) f(topo.point_of[w.verts[b0 + i]], topo.point_of[w.verts[b0 + (i + 1) % n]]);
  };
  auto ring_box = [&](int r, Vec2& lo, Vec2& hi) {
    lo = hi = topo.points[topo.point_of[w.verts[w.first[r]]]];
    for (std::uint32_t i = w.first[r]; i < w.first[r + 1]; ++i) {
      const Vec2 p = topo.points[topo.point_of[w.verts[i]]];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
  };
  auto check_pair = [&](int A, int B) {
    // Only edges of A that meet B's box can cross B (and the same for B).
    Vec2 alo, ahi, blo, bhi;
    ring_box(A, alo, ahi), ring_box(B, blo, bhi);
    auto meets = [](Vec2 p, Vec2 q, Vec2 lo, Vec2 hi) {
      return std::max(p.x, q.x) >= lo.x && std::min(p.x, q.x) <= hi.x && std::max(p.y, q.y) >= lo.y &&
             std::min(p.y, q.y) <= hi.y;
    };
    bool hit = false;
    ring_edges(A, [&](std::uint32_t a, std::uint32_t b) {
      if (hit || !meets(topo.points[a], topo.points[b], blo, bhi)) return;
      ring_edges(B, [&](std::uint32_t p, std::uint32_t q) {
        hit = hit || (meets(topo.points[p], topo.points[q], alo, ahi) && edges_cross(a, b, p, q));
      });
    });
    return hit;
  };
  for (const auto& pr : c.rings) {
    if (!w.modified[pr.first] && !w.modified[pr.second]) continue;  // certified as given
    if (check_pair(pr.first, pr.second)) bad[pr.first] = bad[pr.second] = 1;
  }
  // Self-crossings of modified particle rings.
  for (std::size_t r = t.boundary_rings; r < t.rings(); ++r) {
    if (!w.modified[r]) continue;
    const std::uint32_t b0 = w.first[r], n = w.first[r + 1] - b0;
    for (std::uint32_t i = 0; i < n && !bad[r]; ++i)
      for (std::uint32_t j = i + 2; j < n; ++j) {
        if (i == 0 && j + 1 == n) continue;
        if (edges_cross(topo.point_of[w.verts[b0 + i]], topo.point_of[w.verts[b0 + i + 1]],
                        topo.point_of[w.verts[b0 + j]], topo.point_of[w.verts[b0 + (j + 1) % n]])) {
          bad[r] = 1;
          break;
        }
      }
  }
  // Boundary: the welded sub-edges of each candidate segment against the particle.
  if (c.segments.empty()) return;
  // Where each input segment starts in its welded ring: by the segment, not by the point,
  // which two boundary rings touching at a vertex both hold (keyed by the point, the later
  // ring's place overwrote the earlier's, and a walk along the wrong sub-edges reported
  // crossings: two polygons of a MULTIPOLYGON sharing a corner).
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> where(t.pos.size(), none);
  for (int r = 0; r < t.boundary_rings; ++r)
    for (std::uint32_t i = w.first[r]; i < w.first[r + 1]; ++i)
      if (where[w.origin_edge[i]] == none) where[w.origin_edge[i]] = i;
  std::vector<std::uint32_t> crossed;  // segments (start vertices) found crossed, ascending
  for (const auto& sp : c.segments) {
    const int r = t.ring_of[sp.first], P = sp.second;
    if (!w.modified[P] && !w.modified[r]) continue;
    if (where[sp.first] == none || where[t.next(sp.first)] == none) continue;  // not in a valid boundary ring
    const std::uint32_t b0 = w.first[r], n = w.first[r + 1] - b0;
    std::uint32_t i = where[sp.first] - b0;
    const std::uint32_t end = where[t.next(sp.first)] - b0;
    bool hit = false;
    for (std::uint32_t guard = 0; guard < n && !hit; ++guard, i = (i + 1) % n) {
      if (i == end && guard > 0) break;
      const std::uint32_t a = topo.point_of[w.verts[b0 + i]], b = topo.point_of[w.verts[b0 + (i + 1) % n]];
      ring_edges(P, [&](std::uint32_t p, std::uint32_t q) { hit = hit || edges_cross(a, b, p, q); });
      if ((i + 1) % n == end) break;
    }
    if (hit) bad[P] = 1, crossed.push_back(sp.first);
  }
  // A crossed stretch of the boundary may have been bent by other particles' vertices
  // welded into it; the boundary is never re-opened, so those particles are (else a
  // re-opened particle would keep crossing the bent boundary, with nothing left to undo).
  if (!crossed.empty())
    for (const auto& sp : c.segments)
      if (w.modified[sp.second] && std::binary_search(crossed.begin(), crossed.end(), sp.first)) bad[sp.second] = 1;
}

// ---- voids ----------------------------------------------------------------------------
namespace {

struct Cycle {
  std::vector<std::uint32_t> h;  // halfedges
  int parent = -1;               // traced face it came from
};

// Traces the void faces and splits each at repeated points into simple sub-cycles:
// positive ones are cells (appended to `cells`, CSR), negative ones holes.
void trace(const Topology& topo, Void_cycles& cells, std::vector<Cycle>& holes, std::vector<int>& face_of) {
  const std::size_t nh = topo.owner.size();
  face_of.assign(nh, -1);
  cells.first.assign(1, 0);
  cells.halfedges.clear();
  std::vector<std::uint32_t> seen_at(topo.points.size(), std::numeric_limits<std::uint32_t>::max());
  int faces = 0;
  std::vector<std::uint32_t> ids, cyc, stack;
  auto emit = [&](int face, const std::uint32_t* b, const std::uint32_t* e) {
    ids.clear();
    for (const std::uint32_t* g = b; g != e; ++g) ids.push_back(topo.origin(*g));
    double a = 0;
    const int o = cycle_orientation(topo.points, ids.data(), ids.size(), a);
    if (o > 0) {
      cells.halfedges.insert(cells.halfedges.end(), b, e);
      cells.first.push_back(static_cast<std::uint32_t>(cells.halfedges.size()));
    } else if (o < 0) {
      holes.push_back({std::vector<std::uint32_t>(b, e), face});
    }  // 0: an edge walked both ways
  };
  for (std::uint32_t h0 = 0; h0 < nh; ++h0) {
    if (topo.owner[h0] != void_side || face_of[h0] >= 0) continue;
    const int face = faces++;
    cyc.clear();
    for (std::uint32_t h = h0; face_of[h] < 0; h = topo.next(h)) {
      face_of[h] = face;
      cyc.push_back(h);
    }
    // Split at repeated origins with a stack (each point's position on it).
    stack.clear();
    for (std::uint32_t h : cyc) {
      const std::uint32_t o = topo.origin(h);
      if (seen_at[o] != std::numeric_limits<std::uint32_t>::max()) {
        const std::uint32_t k = seen_at[o];
        for (std::size_t i = k; i < stack.size(); ++i) seen_at[topo.origin(stack[i])] = std::numeric_limits<std::uint32_t>::max();
        emit(face, stack.data() + k, stack.data() + stack.size());
        stack.resize(k);
      }
      seen_at[o] = static_cast<std::uint32_t>(stack.size());
      stack.push_back(h);
    }
    for (std::uint32_t g : stack) seen_at[topo.origin(g)] = std::numeric_limits<std::uint32_t>::max();
    emit(face, stack.data(), stack.data() + stack.size());
  }
}

// A ray from point m along +x (s = 1) or -x (s = -1), in a frame turned by 180 degrees
// for s = -1 (orientation-preserving), to the first edge or point it meets; then the
// visible point as in Eberly's / earcut's hole bridging.
class Ray_bridge {
 public:
  Ray_bridge(const Topology& topo, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& extra)
      : m_topo(topo), m_extra(extra) {
    Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}, hi = -lo;
    double len = 0;
    std::vector<std::pair<Vec2, Vec2>> segs;
    for (std::size_t e = 0; e < topo.eu.size(); ++e) {
      const Vec2 a = topo.points[topo.eu[e]], b = topo.points[topo.ev[e]];
      segs.push_back({a, b});
      len += norm(b - a);
      lo = {std::min({lo.x, a.x, b.x}), std::min({lo.y, a.y, b.y})};
      hi = {std::max({hi.x, a.x, b.x}), std::max({hi.y, a.y, b.y})};
    }
    m_grid.init(lo, hi, 2 * len / static_cast<double>(std::max<std::size_t>(1, segs.size())), segs);
  }

  // Point to bridge m to, or max() if the ray from m leaves every edge.
  std::uint32_t shoot(std::uint32_t m, int s) const {
    const Vec2 M = f(m, s);
    // Best hit: a point id (vertex hit) or an edge (a, b) crossed properly.
    bool found = false, is_vertex = false;
    std::uint32_t hv = 0, ha = 0, hb = 0;
    double approx = 0;
    auto better = [&](bool vert, std::uint32_t v, std::uint32_t a, std::uint32_t b) {
      if (!found) return true;
      // compare x of the new hit with the best one, at y = M.y
      const Vec2 nv = vert ? f(v, s) : Vec2{}, bv = is_vertex ? f(hv, s) : Vec2{};
      if (vert && is_vertex) return nv.x < bv.x;
      if (vert) return orient(lowpt(ha, hb, s), highpt(ha, hb, s), nv) > 0;   // left of the best edge
      if (is_vertex) return orient(lowpt(a, b, s), highpt(a, b, s), bv) < 0;   // best is right of it
      // x of both crossings at y = M.y: compare_y_at_x with the axes swapped.
      auto sw = [](Vec2 v) { return P2(v.y, v.x); };
      return CGAL::compare_y_at_x(sw(M), K::Segment_2(sw(lowpt(a, b, s)), sw(highpt(a, b, s))),
                                  K::Segment_2(sw(lowpt(ha, hb, s)), sw(highpt(ha, hb, s)))) == CGAL::SMALLER;
    };
    auto consider = [&](std::uint32_t a, std::uint32_t b) {
      if (a == m || b == m) return;
      const Vec2 A = f(a, s), B = f(b, s);
      const bool ao = A.y == M.y, bo = B.y == M.y;
      if (ao || bo) {
        for (int k = 0; k < 2; ++k) {
          const std::uint32_t v = k ? b : a;
          const Vec2 V = k ? B : A;
          if ((k ? bo : ao) && V.x > M.x && better(true, v, 0, 0)) found = true, is_vertex = true, hv = v, approx = V.x;
        }
        return;
      }
      if ((A.y > M.y) == (B.y > M.y)) return;
      const Vec2 L = A.y < B.y ? A : B, H = A.y < B.y ? B : A;
      if (orient(L, H, M) <= 0) return;  // M not left of the upward edge: crossing not to the right
      if (better(false, 0, a, b)) {
        found = true, is_vertex = false, ha = a, hb = b;
        approx = L.x + (H.x - L.x) * (M.y - L.y) / (H.y - L.y);
      }
    };
    for (const auto& e : m_extra) consider(e.first, e.second);
    const Cell_index& ix = m_grid.index();
    const Vec2 Mo = m_topo.points[m];
    const int row = ix.cy(Mo.y);
    for (int c = ix.cx(Mo.x); c >= 0 && c < ix.nx(); c += s) {
      // Cell c's near side along the ray, in the frame: stop when past the best hit.
      const double near = s > 0 ? ix.centre(c, row).x - 0.5 * ix.side() : -(ix.centre(c, row).x + 0.5 * ix.side());
      if (found && near > approx + 1e-9 * ix.side() + 1e-12 * std::abs(approx)) break;
      const int k = ix.cell(c, row);
      for (const int* q = m_grid.cell_begin(k); q != m_grid.cell_end(k); ++q) consider(m_topo.eu[*q], m_topo.ev[*q]);
    }
    if (!found) return std::numeric_limits<std::uint32_t>::max();
    if (is_vertex) return hv;
    // P: the end of the crossed edge farthest along the ray; then the point of smallest
    // angle to the ray inside the triangle (M, I, P), if any, is visible from M.
    const Vec2 A = f(ha, s), B = f(hb, s);
    std::uint32_t P = A.x > B.x ? ha : hb;
    const Vec2 Pf = f(P, s), L = A.y < B.y ? A : B, H = A.y < B.y ? B : A;
    const bool up = Pf.y > M.y;
    const double x0 = std::min(M.x, std::min(Pf.x, approx)), x1 = std::max(M.x, std::max(Pf.x, approx));
    const double y0 = std::min(M.y, Pf.y), y1 = std::max(M.y, Pf.y);
    // Box in original coordinates.
    const Vec2 c0 = s > 0 ? Vec2{x0, y0} : Vec2{-x1, -y1}, c1 = s > 0 ? Vec2{x1, y1} : Vec2{-x0, -y0};
    std::uint32_t best = P;
    auto inside = [&](std::uint32_t v) {
      if (v == m || v == P) return false;
      const Vec2 V = f(v, s);
      if (up ? !(V.y > M.y) : !(V.y < M.y)) return false;
      const int om = orient(M, Pf, V);
      if (up ? om > 0 : om < 0) return false;
      return orient(L, H, V) >= 0;
    };
    auto test = [&](std::uint32_t v) {
      if (!inside(v)) return;
      const Vec2 V = f(v, s), Bv = f(best, s);
      const int o = orient(M, V, Bv);  // up: V has a smaller angle if Bv is CCW of V
      if ((up ? o > 0 : o < 0) ||
          (o == 0 && CGAL::compare_distance_to_point(pt(M), pt(V), pt(Bv)) == CGAL::SMALLER))
        best = v;
    };
    for (int iy = ix.cy(c0.y); iy <= ix.cy(c1.y); ++iy)
      for (int jx = ix.cx(c0.x); jx <= ix.cx(c1.x); ++jx) {
        const int k = ix.cell(jx, iy);
        for (const int* q = m_grid.cell_begin(k); q != m_grid.cell_end(k); ++q) {
          test(m_topo.eu[*q]);
          test(m_topo.ev[*q]);
        }
      }
    for (const auto& e : m_extra) test(e.first), test(e.second);
    return best;
  }

 private:
  Vec2 f(std::uint32_t v, int s) const {
    const Vec2 p = m_topo.points[v];
    return s > 0 ? p : Vec2{-p.x, -p.y};
  }
  Vec2 lowpt(std::uint32_t a, std::uint32_t b, int s) const {
    return f(a, s).y < f(b, s).y ? f(a, s) : f(b, s);
  }
  Vec2 highpt(std::uint32_t a, std::uint32_t b, int s) const {
    return f(a, s).y < f(b, s).y ? f(b, s) : f(a, s);
  }
  const Topology& m_topo;
  const std::vector<std::pair<std::uint32_t, std::uint32_t>>& m_extra;
  Segment_grid m_grid;
};

// Is the ray direction (+x for s = 1, -x for s = -1) at point m inside the corner of
// face `face` (and along no edge)?
bool ray_in_face(const Topology& topo, const std::vector<int>& face_of, std::uint32_t m, int s, int face) {
  const std::uint32_t b = topo.rot_first[m], e = topo.rot_first[m + 1];
  const Vec2 M = topo.points[m];
  // First outgoing halfedge at or after the ray direction in CCW order.
  std::uint32_t i = b;
  for (; i < e; ++i) {
    const Vec2 T = topo.points[topo.target(topo.rot[i])];
    const int h = half(M, T);
    const int rh = s > 0 ? 0 : 1;
    if (h < rh) continue;
    if (h == rh && T.y == M.y && (s > 0 ? T.x > M.x : T.x < M.x)) return false;  // along an edge
    break;
  }
  const std::uint32_t before = topo.rot[i == b ? e - 1 : i - 1];
  return topo.owner[before] == void_side && face_of[before] == face;
}

}  // namespace

// Appends bridge edges (void on both sides) and re-sorts the rotation only where they
// start or end.
void add_bridges(Topology& topo, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& br) {
  const std::size_t np = topo.points.size();
  std::vector<char> touched(np, 0);
  for (const auto& b : br) {
    topo.eu.push_back(std::min(b.first, b.second));
    topo.ev.push_back(std::max(b.first, b.second));
    topo.owner.push_back(void_side);
    topo.owner.push_back(void_side);
    topo.bridge.push_back(1);
    touched[b.first] = touched[b.second] = 1;
  }
  const std::size_t nh = topo.owner.size();
  std::vector<std::uint32_t> first(np + 1, 0), rot(nh);
  for (std::uint32_t h = 0; h < nh; ++h) ++first[topo.origin(h) + 1];
  for (std::size_t p = 0; p < np; ++p) first[p + 1] += first[p];
  std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
  for (std::size_t p = 0; p < np; ++p)
    for (std::uint32_t i = topo.rot_first[p]; i < topo.rot_first[p + 1]; ++i) rot[fill[p]++] = topo.rot[i];
  for (std::uint32_t h = static_cast<std::uint32_t>(2 * (topo.eu.size() - br.size())); h < nh; ++h)
    rot[fill[topo.origin(h)]++] = h;
  topo.rot_first.swap(first);
  topo.rot.swap(rot);
  topo.rot_pos.resize(nh);
  for (std::size_t p = 0; p < np; ++p) {
    auto* b = topo.rot.data() + topo.rot_first[p];
    auto* e = topo.rot.data() + topo.rot_first[p + 1];
    if (touched[p]) {
      const Vec2 o = topo.points[p];
      std::sort(b, e, [&](std::uint32_t x, std::uint32_t y) {
        return compare_dir(o, topo.points[topo.target(x)], topo.points[topo.target(y)]) < 0;
      });
      for (auto* q = b; q + 1 < e; ++q)
        if (compare_dir(o, topo.points[topo.target(*q)], topo.points[topo.target(q[1])]) == 0)
          throw Input_error("mesh: internal: a bridge runs along an edge");
    }
    for (auto* q = b; q != e; ++q) topo.rot_pos[*q] = static_cast<std::uint32_t>(q - b);
  }
}

Void_cycles trace_voids(const Ring_table& t, const Welded& w, Topology& topo) {
  Void_cycles out;
  (void)t;
  (void)w;
  for (int round = 0;; ++round) {
    std::vector<Cycle> holes;
    std::vector<int> face_of;
    trace(topo, out, holes, face_of);
    if (holes.empty()) return out;
    if (round == 4) {
      const Vec2 p = topo.points[topo.origin(holes[0].h[0])];
      throw Input_error("mesh: a void face with a hole near (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                        ") could not be cut into simple cells");
    }
    // Extreme points of each hole: max (x, y) for the +x ray, min for the -x ray.
    struct Job {
      std::uint32_t m;
      int s, face;
    };
    std::vector<Job> jobs;
    for (int s : {1, -1}) {
      std::vector<Job> side;
      for (const Cycle& c : holes) {
        std::uint32_t m = topo.origin(c.h[0]);
        for (std::uint32_t g : c.h) {
          const std::uint32_t o = topo.origin(g);
          const Vec2 a = topo.points[o], b = topo.points[m];
          if (s > 0 ? (a.x > b.x || (a.x == b.x && a.y > b.y)) : (a.x < b.x || (a.x == b.x && a.y < b.y))) m = o;
        }
        side.push_back({m, s, c.parent});
      }
      // +x rays from the rightmost hole first: each then meets the face's outer
      // boundary or a hole already joined to it.
      std::sort(side.begin(), side.end(), [&](const Job& a, const Job& b) {
        const Vec2 p = topo.points[a.m], q = topo.points[b.m];
        return s > 0 ? std::tie(q.x, q.y) < std::tie(p.x, p.y) : std::tie(p.x, p.y) < std::tie(q.x, q.y);
      });
      jobs.insert(jobs.end(), side.begin(), side.end());
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> added;
    std::unordered_set<std::uint64_t> added_keys;  // unordered pairs: no scan of `added` per job
    {
      Ray_bridge rb(topo, added);
      for (const Job& j : jobs) {
        if (!ray_in_face(topo, face_of, j.m, j.s, j.face)) continue;  // pinched there: next round
        const std::uint32_t p = rb.shoot(j.m, j.s);
        if (p == std::numeric_limits<std::uint32_t>::max()) continue;
        // A bridge along an edge already there, or one this round already added (the two
        // rays of two holes meeting): not a cut. The hole is left for the next round
        // (a swarm of small domain holes among touching particles met the first).
        bool there = false;
        for (std::uint32_t i = topo.rot_first[j.m]; i < topo.rot_first[j.m + 1] && !there; ++i)
          there = topo.target(topo.rot[i]) == p;
        const std::uint64_t key = std::uint64_t(std::min(j.m, p)) << 32 | std::max(j.m, p);
        if (there || !added_keys.insert(key).second) continue;
        added.push_back({j.m, p});
      }
    }
    if (added.empty()) {
      const Vec2 p = topo.points[topo.origin(holes[0].h[0])];
      throw Input_error("mesh: a void face with a hole near (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                        ") has no bridge");
    }
    // Bridges are between compact points; build_topology takes input-vertex ids.
    std::vector<std::uint32_t> vertex_of(topo.points.size());
    for (std::uint32_t v = 0; v < topo.point_of.size(); ++v)
      if (topo.point_of[v] != std::numeric_limits<std::uint32_t>::max()) vertex_of[topo.point_of[v]] = v;
    for (const auto& a : added) out.bridges.push_back({vertex_of[a.first], vertex_of[a.second]});
    add_bridges(topo, added);
  }
}

}  // namespace afpack::mesh_detail
