// Weld: vertex-vertex contacts become one vertex, vertex-edge contacts split the edge.
// No construction: every welded vertex is an input vertex, so the mesh is exact on the
// stored doubles and a vertex moves at most by the gap it closes (<= the tolerance).
#include <algorithm>
#include <numeric>
#include <tuple>

#include "mesh_internal.h"

namespace afpack::mesh_detail {

namespace {

std::uint32_t find(std::vector<std::uint32_t>& p, std::uint32_t x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}

}  // namespace

Welded weld(const Ring_table& t, const std::vector<Contact_feature>& f, const std::vector<char>& blocked) {
  const std::size_t nv = t.pos.size(), nr = t.rings();
  Welded w;
  w.used.assign(f.size(), 0);
  w.modified.assign(nr, 0);
  w.bad.assign(nr, 0);
  auto allowed = [&](const Contact_feature& c) { return !blocked[c.ring_v] && !blocked[c.ring_w]; };

  // 1. Vertex-vertex clusters by union-find; the representative is the lowest id.
  std::vector<std::uint32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const Contact_feature& c : f) {
    if (!c.vertex_vertex || !allowed(c)) continue;
    const std::uint32_t a = find(parent, c.v), b = find(parent, c.w);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  w.rep.resize(nv);
  for (std::uint32_t v = 0; v < nv; ++v) w.rep[v] = find(parent, v);
  // A member stays only if it has its own feature with the representative (so it moves
  // by at most the tolerance) and no other vertex of its ring is in the cluster.
  std::vector<char> direct(nv, 0);
  for (std::uint32_t v = 0; v < nv; ++v) direct[v] = w.rep[v] == v;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const Contact_feature& c = f[k];
    if (!c.vertex_vertex || !allowed(c)) continue;
    if (w.rep[c.w] == c.v) direct[c.w] = 1;  // c.v < c.w
  }
  {
    // (cluster, ring) pairs already taken: sort members by (rep, ring, id).
    std::vector<std::uint32_t> members;
    for (std::uint32_t v = 0; v < nv; ++v)
      if (w.rep[v] != v) members.push_back(v);
    std::sort(members.begin(), members.end(), [&](std::uint32_t a, std::uint32_t b) {
      return std::make_tuple(w.rep[a], t.ring_of[a], a) < std::make_tuple(w.rep[b], t.ring_of[b], b);
    });
    for (std::size_t i = 0; i < members.size(); ++i) {
      const std::uint32_t v = members[i], r = w.rep[v];
      const bool same_ring_as_rep = t.ring_of[v] == t.ring_of[r];
      const bool dup = i > 0 && w.rep[members[i - 1]] == r && t.ring_of[members[i - 1]] == t.ring_of[v] &&
                       w.rep[members[i - 1]] != members[i - 1];
      if (!direct[v] || same_ring_as_rep || dup) w.rep[v] = v;  // detached: its contacts stay open
    }
  }
  // Vertices at exactly one point that both kept their own place (their contact re-opened
  // with a failing ring, or detached above) become one point: that moves nothing, where
  // two points at one place would give the voids' bridges two targets in one direction.
  // A ring this makes visit a point twice is bad below.
  {
    std::vector<std::uint32_t> same;  // union-find, allocated at the first such pair (rare)
    bool any = false;
    for (const Contact_feature& c : f)
      if (c.vertex_vertex && w.rep[c.v] == c.v && w.rep[c.w] == c.w && t.pos[c.v].x == t.pos[c.w].x &&
          t.pos[c.v].y == t.pos[c.w].y) {
        if (same.empty()) {
          same.resize(nv);
          std::iota(same.begin(), same.end(), 0u);
        }
        const std::uint32_t a = find(same, c.v), b = find(same, c.w);
        if (a != b) same[std::max(a, b)] = std::min(a, b), any = true;
      }
    if (any)
      for (std::uint32_t v = 0; v < nv; ++v) w.rep[v] = find(same, w.rep[v]);
    for (std::size_t k = 0; any && k < f.size(); ++k) {
      const Contact_feature& c = f[k];
      if (c.vertex_vertex && w.rep[c.v] == w.rep[c.w]) {
        w.used[k] = 1;
        w.modified[c.ring_v] = w.modified[c.ring_w] = 1;
      }
    }
  }
  for (std::size_t k = 0; k < f.size(); ++k) {
    const Contact_feature& c = f[k];
    if (c.vertex_vertex && allowed(c) && w.rep[c.w] == c.v) {
      w.used[k] = 1;
      w.modified[c.ring_v] = w.modified[c.ring_w] = 1;
    }
  }
  // Members welded to each other through a shared representative count as used too.
  for (std::size_t k = 0; k < f.size(); ++k) {
    const Contact_feature& c = f[k];
    if (c.vertex_vertex && allowed(c) && w.rep[c.v] == w.rep[c.w]) w.used[k] = 1;
  }

  // 2. Vertex-edge insertions: (edge start, parameter, inserted rep, feature).
  struct Ins {
    std::uint32_t edge;
    double t;
    std::uint32_t p;
    std::size_t feature;
  };
  std::vector<Ins> ins;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const Contact_feature& c = f[k];
    if (c.vertex_vertex) continue;
    const std::uint32_t p = w.rep[c.v], a = w.rep[c.w], b = w.rep[t.next(c.w)];
    // A re-opened ring still takes a vertex lying exactly on its edge, or gives one
    // lying exactly on another's, when neither has moved: that insertion moves nothing,
    // and the exact touch left open would count as a crossing again.
    if (!allowed(c) && !(t.pos[p] == t.pos[c.v] && t.pos[a] == t.pos[c.w] && t.pos[b] == t.pos[t.next(c.w)] &&
                         exact_orientation(t.pos[a], t.pos[b], t.pos[p]) == 0))
      continue;
    if (p == a || p == b) {  // already welded to an end point
      w.used[k] = 1;
      continue;
    }
    if (t.ring_of[p] == c.ring_w) continue;  // would repeat a vertex of the ring
    const Vec2 A = t.pos[a], B = t.pos[b], P = t.pos[p];
    const Vec2 d = B - A;
    ins.push_back({c.w, dot(P - A, d) / dot(d, d), p, k});
  }
  // One point into at most one edge of a ring (a point near two edges of a sharp corner
  // would repeat): such insertions stay open.
  std::sort(ins.begin(), ins.end(), [&](const Ins& a, const Ins& b) {
    return std::make_tuple(t.ring_of[a.edge], a.p, a.edge) < std::make_tuple(t.ring_of[b.edge], b.p, b.edge);
  });
  std::vector<char> drop(ins.size(), 0);
  for (std::size_t i = 0; i + 1 < ins.size(); ++i)
    if (ins[i].p == ins[i + 1].p && t.ring_of[ins[i].edge] == t.ring_of[ins[i + 1].edge] &&
        ins[i].edge != ins[i + 1].edge)
      drop[i] = drop[i + 1] = 1;
  {
    std::size_t o = 0;
    for (std::size_t i = 0; i < ins.size(); ++i)
      if (!drop[i]) ins[o++] = ins[i];
    ins.resize(o);
  }
  std::sort(ins.begin(), ins.end(), [](const Ins& a, const Ins& b) {
    return std::tie(a.edge, a.t, a.p) < std::tie(b.edge, b.t, b.p);
  });
  for (const Ins& i : ins) {
    w.used[i.feature] = 1;
    w.modified[f[i.feature].ring_v] = w.modified[f[i.feature].ring_w] = 1;
  }

  // 3. Welded rings.
  w.first.assign(nr + 1, 0);
  w.verts.reserve(nv + ins.size());
  std::size_t k = 0;
  for (std::size_t r = 0; r < nr; ++r) {
    w.first[r] = static_cast<std::uint32_t>(w.verts.size());
    for (std::uint32_t v = t.first[r]; v < t.first[r + 1]; ++v) {
      w.verts.push_back(w.rep[v]);
      w.origin_edge.push_back(v);
      for (; k < ins.size() && ins[k].edge == v; ++k)
        if (ins[k].p != w.verts.back()) w.verts.push_back(ins[k].p), w.origin_edge.push_back(v);
    }
    // A ring that visits a point twice, or has fewer than 3, is degenerate.
    std::vector<std::uint32_t> ring(w.verts.begin() + w.first[r], w.verts.end());
    if (ring.size() > 1 && ring.front() == ring.back()) w.verts.pop_back(), w.origin_edge.pop_back(), ring.pop_back();
    std::sort(ring.begin(), ring.end());
    if (ring.size() < 3 || std::adjacent_find(ring.begin(), ring.end()) != ring.end()) w.bad[r] = 1;
  }
  w.first[nr] = static_cast<std::uint32_t>(w.verts.size());
  return w;
}

}  // namespace afpack::mesh_detail
