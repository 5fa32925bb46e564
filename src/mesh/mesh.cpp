// build_mesh: contacts -> weld -> exact check (re-opening contacts that fail) ->
// void faces and their cuts -> cells, contacts list and spaces graph.
#include "afpack/mesh/mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "afpack/core/error.h"
#include "afpack/core/shape.h"
#include "afpack/packing/grid.h"
#include "mesh_internal.h"

namespace afpack {

using namespace mesh_detail;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

constexpr int max_rollbacks = 8;

// Exact incidences of boundary vertices on other boundary rings' edge interiors.
std::vector<Contact_feature> boundary_vertex_on_edge(const Ring_table& t) {
  std::vector<Contact_feature> out;
  const std::uint32_t nbv = t.first[t.boundary_rings];
  if (t.boundary_rings < 2) return out;
  std::vector<std::pair<Vec2, Vec2>> segs;
  Vec2 lo = t.pos[0], hi = t.pos[0];
  double len = 0;
  for (std::uint32_t v = 0; v < nbv; ++v) {
    segs.push_back({t.pos[v], t.pos[t.next(v)]});
    lo = {std::min(lo.x, t.pos[v].x), std::min(lo.y, t.pos[v].y)};
    hi = {std::max(hi.x, t.pos[v].x), std::max(hi.y, t.pos[v].y)};
    len += norm(segs.back().second - segs.back().first);
  }
  Segment_grid g;
  g.init(lo, hi, 2 * len / nbv, segs);
  for (std::uint32_t v = 0; v < nbv; ++v) {
    const Vec2 p = t.pos[v];
    g.query(p, 0, [&](int s) {
      const std::uint32_t w = static_cast<std::uint32_t>(s);
      if (t.ring_of[w] == t.ring_of[v]) return;
      const Vec2 a = segs[s].first, b = segs[s].second;
      if (p == a || p == b || exact_orientation(a, b, p) != 0) return;
      // collinear: strictly between a and b by coordinates (exact)
      const bool inside = a.x != b.x ? (p.x > std::min(a.x, b.x) && p.x < std::max(a.x, b.x))
                                     : (p.y > std::min(a.y, b.y) && p.y < std::max(a.y, b.y));
      if (!inside) return;
      Contact_feature f;
      f.v = v, f.w = w, f.ring_v = t.ring_of[v], f.ring_w = t.ring_of[w], f.vertex_vertex = false, f.dist = 0;
      out.push_back(f);
    });
  }
  return out;
}

}  // namespace

void Polygon_list::add(const Ring& r) {
  const double a = polygon_area({r.data(), static_cast<int>(r.size())});
  if (a >= 0) verts.insert(verts.end(), r.begin(), r.end());
  else verts.insert(verts.end(), r.rbegin(), r.rend());
  first.push_back(static_cast<std::uint32_t>(verts.size()));
}

void Spaces_graph::build(std::vector<Edge_record> edges) {
  // Bucket by the smaller node (linear), then sort each small bucket.
  for (auto& e : edges)
    if (e.a > e.b) std::swap(e.a, e.b);
  std::vector<std::uint32_t> start(nodes() + 1, 0);
  for (const auto& e : edges) ++start[e.a + 1];
  for (std::size_t i = 0; i < nodes(); ++i) start[i + 1] += start[i];
  std::vector<Edge_record> sorted(edges.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& e : edges) sorted[fill[e.a]++] = e;
  }
  links.clear();
  for (std::size_t n = 0; n < nodes(); ++n) {
    auto* b = sorted.data() + start[n];
    auto* e = sorted.data() + start[n + 1];
    std::sort(b, e, [](const Edge_record& x, const Edge_record& y) { return std::tie(x.b, x.bridge) < std::tie(y.b, y.bridge); });
    for (auto* r = b; r != e; ++r) {
      if (links.empty() || links.back().a != r->a || links.back().b != r->b || links.back().bridge != r->bridge)
        links.push_back({r->a, r->b, 0, 0, r->bridge});
      links.back().length += r->length;
      links.back().edges += 1;
    }
  }
  first.assign(nodes() + 1, 0);
  for (const auto& l : links) ++first[l.a + 1], ++first[l.b + 1];
  for (std::size_t i = 0; i < nodes(); ++i) first[i + 1] += first[i];
  adjacent.resize(2 * links.size());
  std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
  for (std::uint32_t k = 0; k < links.size(); ++k) {
    adjacent[fill[links[k].a]++] = k;
    adjacent[fill[links[k].b]++] = k;
  }
}

Mesh build_mesh(const Domain& domain, const Polygon_list& particles, const Mesh_params& params) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(params.weld_tolerance >= 0) || !std::isfinite(params.weld_tolerance))
    throw Input_error("mesh.weld_tolerance: must be a finite number >= 0");
  if (!(params.boundary_gap >= 0) || !std::isfinite(params.boundary_gap))
    throw Input_error("mesh: the boundary gap must be a finite number >= 0");
  struct Exact_guard {
    explicit Exact_guard(bool on) { exact_only = on; }
    ~Exact_guard() { exact_only = false; }
  } guard(params.kernel == Kernel_mode::exact);
  Mesh m;
  m.weld_tolerance = params.weld_tolerance;
  // Rings: boundary first (domain on the left), then the particles.
  Ring_table t;
  t.wall_tol = params.boundary_gap;
  for (std::size_t g = 0; g < domain.regions.size(); ++g) {
    const Region& reg = domain.regions[g];
    for (std::size_t k = 0; k <= reg.holes.size(); ++k) {
      const Ring& r = k == 0 ? reg.outer : reg.holes[k - 1];
      for (const Vec2& p : r) t.pos.push_back(p), t.ring_of.push_back(static_cast<int>(t.rings()));
      t.first.push_back(static_cast<std::uint32_t>(t.pos.size()));
      t.tol.push_back(std::numeric_limits<double>::infinity());
      m.boundary_ring.push_back({static_cast<int>(g), static_cast<int>(k)});
    }
  }
  t.boundary_rings = static_cast<int>(t.rings());
  for (std::size_t k = 0; k < particles.count(); ++k) {
    const Poly_view p = particles.poly(k);
    Vec2 c;
    for (int i = 0; i < p.n; ++i) c = c + p[i];
    c = (1.0 / p.n) * c;
    double r = 0;
    for (int i = 0; i < p.n; ++i) r = std::max(r, norm(p[i] - c));
    for (int i = 0; i < p.n; ++i) t.pos.push_back(p[i]), t.ring_of.push_back(static_cast<int>(t.rings()));
    t.first.push_back(static_cast<std::uint32_t>(t.pos.size()));
    t.tol.push_back(params.weld_tolerance * r);
  }
  // Floor: a gap below the coordinates' own resolution is a contact. Far from the
  // origin a placement rounds to gaps of a few ulps, and its rounding repair nudges a
  // particle 4 ulps * 2^k of its coordinates off what it touches, which no relative
  // tolerance sees; the floor covers the first six nudges (k <= 5). With 16 ulps, at
  // (1e5, -2e5), 151 of 467 contacts of sliver triangles stayed open (test
  // MeshKnown.RepairedTouchesFarFromTheOriginWeld).
  double cmax = 0;
  for (const Vec2& p : t.pos) cmax = std::max({cmax, std::abs(p.x), std::abs(p.y)});
  m.tolerance_floor = 128 * std::numeric_limits<double>::epsilon() * cmax;
  for (std::size_t r = t.boundary_rings; r < t.rings(); ++r) t.tol[r] = std::max(t.tol[r], m.tolerance_floor);
  const int nb = t.boundary_rings;
  m.particles = particles.count();

  // 1. Contacts (grown pairs: every pair that a weld could make overlap).
  Candidates cand = candidate_pairs(t, 2.0);
  std::vector<Contact_feature> feat = find_features(t, cand);
  {
    // Boundary rings that touch at a vertex (a validated domain allows it) share it.
    std::vector<std::uint32_t> bv(t.first[nb]);
    for (std::uint32_t v = 0; v < bv.size(); ++v) bv[v] = v;
    std::sort(bv.begin(), bv.end(), [&](std::uint32_t a, std::uint32_t b) {
      return std::tie(t.pos[a].x, t.pos[a].y, a) < std::tie(t.pos[b].x, t.pos[b].y, b);
    });
    bool added = false;
    for (std::size_t i = 0; i < bv.size();) {
      std::size_t j = i + 1;
      while (j < bv.size() && t.pos[bv[j]] == t.pos[bv[i]]) ++j;
      for (std::size_t a = i; a < j; ++a)
        for (std::size_t b = a + 1; b < j; ++b) {
          Contact_feature f;
          f.v = std::min(bv[a], bv[b]), f.w = std::max(bv[a], bv[b]);
          f.ring_v = t.ring_of[f.v], f.ring_w = t.ring_of[f.w], f.vertex_vertex = true, f.dist = 0;
          feat.push_back(f);
          added = true;
        }
      i = j;
    }
    // A vertex of one boundary ring on an edge of another (exactly): split that edge.
    for (const Contact_feature& f : boundary_vertex_on_edge(t)) feat.push_back(f), added = true;
    if (added)
      std::sort(feat.begin(), feat.end(), [](const Contact_feature& a, const Contact_feature& b) {
        return std::tie(a.v, a.w, a.vertex_vertex) < std::tie(b.v, b.w, b.vertex_vertex);
      });
  }
  m.times.contacts_s = seconds_since(t0);

  // 2-3. Weld, check exactly, re-open the contacts of failing rings.
  auto t1 = std::chrono::steady_clock::now();
  std::vector<char> blocked(t.rings(), 0);
  Welded w;
  Topology topo;
  double topo_s = 0, check_s = 0;
  for (int round = 0;; ++round) {
    w = weld(t, feat, blocked);
    std::vector<char> bad = w.bad;
    const auto tc = std::chrono::steady_clock::now();
    topo = build_topology(t, w, {}, bad);
    const auto tx = std::chrono::steady_clock::now();
    topo_s += std::chrono::duration<double>(tx - tc).count();
    check_crossings(t, w, topo, cand, bad);
    check_s += seconds_since(tx);
    bool any = false, fresh = false;
    for (std::size_t r = nb; r < t.rings(); ++r)
      if (bad[r]) {
        any = true;
        fresh = fresh || !blocked[r];
        blocked[r] = 1;
      }
    if (!any) break;
    if (!fresh || round == max_rollbacks) {
      for (std::size_t r = nb; r < t.rings(); ++r)
        if (bad[r])
          throw Input_error("mesh: particle " + std::to_string(r - nb) +
                            " cannot be meshed: it touches or overlaps a neighbour or the boundary in a way no weld "
                            "within the tolerance (" + message_number(params.weld_tolerance) +
                            " of the smaller circumradius) resolves: the packing overlaps (certify it first), or "
                            "the tolerance is too large for it (welds that wide close gaps into crossings; try a "
                            "smaller one, the default is 1e-9)");
    }
    ++m.rollbacks;
  }
  cand = Candidates();  // no longer needed: free it before the larger structures below
  m.times.weld_s = seconds_since(t1) - check_s - topo_s;
  m.times.topology_s = topo_s;
  m.times.check_s = check_s;

  // 4. Voids.
  t1 = std::chrono::steady_clock::now();
  const Void_cycles vc = trace_voids(t, w, topo);
  m.bridges = static_cast<long>(vc.bridges.size());
  m.times.voids_s = seconds_since(t1);

  // 5. Cells.
  t1 = std::chrono::steady_clock::now();
  // The rotation system is not needed past the voids; the points move to the mesh.
  m.points = std::move(topo.points);
  std::vector<std::uint32_t>().swap(topo.rot);
  std::vector<std::uint32_t>().swap(topo.rot_pos);
  std::vector<std::uint32_t>().swap(topo.rot_first);
  const std::size_t nv = vc.first.size() - 1;
  m.voids = nv;
  m.kind.assign(m.particles, Mesh::particle);
  m.kind.resize(m.particles + nv, Mesh::void_cell);
  m.cell_verts.reserve(w.verts.size() + vc.halfedges.size());
  for (std::size_t k = 0; k < m.particles; ++k) {
    for (std::uint32_t i = w.first[nb + k]; i < w.first[nb + k + 1]; ++i) m.cell_verts.push_back(topo.point_of[w.verts[i]]);
    m.cell_first.push_back(static_cast<std::uint32_t>(m.cell_verts.size()));
  }
  std::vector<int> void_of(topo.owner.size(), -1);  // halfedge -> void cell
  for (std::size_t j = 0; j < nv; ++j) {
    for (std::uint32_t i = vc.first[j]; i < vc.first[j + 1]; ++i) {
      m.cell_verts.push_back(topo.origin(vc.halfedges[i]));
      void_of[vc.halfedges[i]] = static_cast<int>(j);
    }
    m.cell_first.push_back(static_cast<std::uint32_t>(m.cell_verts.size()));
  }
  m.area.resize(m.cells());
  for (std::size_t c = 0; c < m.cells(); ++c) cycle_orientation(m.points, m.cell(c), m.cell_size(c), m.area[c]);
  for (int r = 0; r < nb; ++r) {
    for (std::uint32_t i = w.first[r]; i < w.first[r + 1]; ++i) m.boundary_verts.push_back(topo.point_of[w.verts[i]]);
    m.boundary_first.push_back(static_cast<std::uint32_t>(m.boundary_verts.size()));
  }
  for (std::uint32_t v = 0; v < t.pos.size(); ++v)
    m.max_vertex_move = std::max(m.max_vertex_move, norm(t.pos[w.rep[v]] - t.pos[v]));

  m.times.cells_s = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();
  // 6. Spaces graph: one record per mesh edge, by the owners of its two sides.
  m.graph.particles = m.particles, m.graph.voids = nv, m.graph.boundaries = static_cast<std::size_t>(nb);
  auto node = [&](std::uint32_t h) {
    const int o = topo.owner[h];
    if (o >= nb) return m.graph.particle_node(static_cast<std::size_t>(o - nb));
    if (o <= -2) return m.graph.boundary_node(static_cast<std::size_t>(-2 - o));
    return void_of[h] >= 0 ? m.graph.void_node(static_cast<std::size_t>(void_of[h])) : -1;
  };
  std::vector<Spaces_graph::Edge_record> rec;
  rec.reserve(topo.eu.size());
  for (std::uint32_t e = 0; e < topo.eu.size(); ++e) {
    const int a = node(2 * e), b = node(2 * e + 1);
    if (a < 0 || b < 0 || a == b) continue;  // a cut inside one cell
    rec.push_back({a, b, norm(m.points[topo.ev[e]] - m.points[topo.eu[e]]), topo.bridge[e] != 0});
  }
  m.graph.build(std::move(rec));
  m.times.graph_s = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();

  // 7. Contacts: one per touching pair of particles, and one per particle and
  // boundary segment (a particle in a corner has two), classified from the topology.
  // Key: (a, b) with a = the other particle's ring, or -1 - (segment start vertex).
  struct Pair_info {
    std::int64_t a, b;
    double gap;
    bool used, vv;
    std::uint32_t vertex;  // the feature's vertex (input id)
    std::uint32_t edge;    // vertex-edge: the edge's start; else max
    int edge_ring;
  };
  std::vector<Pair_info> info;
  info.reserve(feat.size());
  for (std::size_t k = 0; k < feat.size(); ++k) {
    const Contact_feature& f = feat[k];
    if (f.ring_v < nb && f.ring_w < nb) continue;  // two boundary rings sharing a vertex
    std::int64_t a, b;
    if (f.ring_v < nb || f.ring_w < nb) {
      const std::uint32_t bvert = f.ring_v < nb ? f.v : f.w;  // a boundary vertex starts its segment
      a = -1 - static_cast<std::int64_t>(bvert);
      b = f.ring_v < nb ? f.ring_w : f.ring_v;
    } else {
      a = std::min(f.ring_v, f.ring_w), b = std::max(f.ring_v, f.ring_w);
    }
    info.push_back({a, b, f.dist, w.used[k] != 0, f.vertex_vertex, f.v,
                    f.vertex_vertex ? std::numeric_limits<std::uint32_t>::max() : f.w, f.ring_w});
  }
  std::sort(info.begin(), info.end(), [](const Pair_info& x, const Pair_info& y) {
    return std::tie(x.a, x.b, x.gap, x.vertex) < std::tie(y.a, y.b, y.gap, y.vertex);
  });
  // Shared edges: (a, b, edge) with the same keys.
  struct Shared {
    std::int64_t a, b;
    std::uint32_t e;
  };
  std::vector<Shared> shared;
  {
    // Welded boundary sub-edges -> their segment (the original start vertex).
    std::vector<std::pair<std::uint64_t, std::uint32_t>> seg_of;
    for (int r = 0; r < nb; ++r) {
      const std::uint32_t b0 = w.first[r], n = w.first[r + 1] - b0;
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t u = topo.point_of[w.verts[b0 + i]], v = topo.point_of[w.verts[b0 + (i + 1) % n]];
        seg_of.push_back({(static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v), w.origin_edge[b0 + i]});
      }
    }
    std::sort(seg_of.begin(), seg_of.end());
    for (std::uint32_t e = 0; e < topo.eu.size(); ++e) {
      const int oa = topo.owner[2 * e], ob = topo.owner[2 * e + 1];
      const bool pa = oa >= nb, pb = ob >= nb;
      if (pa && pb) {
        shared.push_back({std::min(oa, ob), std::max(oa, ob), e});
      } else if ((pa && ob <= -2) || (pb && oa <= -2)) {
        const std::uint64_t key = (static_cast<std::uint64_t>(topo.eu[e]) << 32) | topo.ev[e];
        const auto it = std::lower_bound(seg_of.begin(), seg_of.end(), std::make_pair(key, std::uint32_t(0)));
        if (it != seg_of.end() && it->first == key)
          shared.push_back({-1 - static_cast<std::int64_t>(it->second), pa ? oa : ob, e});
      }
    }
    std::sort(shared.begin(), shared.end(), [](const Shared& x, const Shared& y) {
      return std::tie(x.a, x.b, x.e) < std::tie(y.a, y.b, y.e);
    });
  }
  auto centroid = [&](int r) {
    Vec2 c;
    for (std::uint32_t v = t.first[r]; v < t.first[r + 1]; ++v) c = c + t.pos[v];
    return (1.0 / (t.first[r + 1] - t.first[r])) * c;
  };
  auto unit = [](Vec2 v) {
    const double l = norm(v);
    return l > 0 ? (1.0 / l) * v : Vec2{0, 0};
  };
  std::size_t sh = 0;
  for (std::size_t i = 0; i < info.size();) {
    std::size_t j = i;
    bool used = false, vv_used = false, any_ve = false;
    std::size_t ve = i;
    while (j < info.size() && info[j].a == info[i].a && info[j].b == info[i].b) {
      used = used || info[j].used;
      if (info[j].vv) vv_used = vv_used || info[j].used;
      else if (!any_ve) any_ve = true, ve = j;
      ++j;
    }
    const Pair_info& p = info[i];  // smallest gap first
    const bool boundary = p.a < 0;
    const int ri = static_cast<int>(p.b), rj = boundary ? -1 : static_cast<int>(p.a);
    Contact c;
    // i < j for particle pairs: a < b, so the particle with the lower ring is i.
    const int ci = boundary ? ri : rj, cj = boundary ? -1 : ri;
    c.i = ci - nb, c.j = boundary ? -1 : cj - nb;
    c.gap = p.gap, c.welded = used;
    while (sh < shared.size() && std::tie(shared[sh].a, shared[sh].b) < std::tie(p.a, p.b)) ++sh;
    std::size_t se = sh;
    while (se < shared.size() && shared[se].a == p.a && shared[se].b == p.b) ++se;
    const Vec2 from = centroid(ci);
    if (se > sh) {
      c.type = Contact_type::edge_edge;
      // The shared piece: the extreme points of the shared edges along the first one.
      const std::uint32_t e0 = shared[sh].e;
      const Vec2 a0 = m.points[topo.eu[e0]], d = m.points[topo.ev[e0]] - a0;
      double lo = 0, hi = 0;
      c.a = c.b = a0;
      for (std::size_t k = sh; k < se; ++k)
        for (std::uint32_t q : {topo.eu[shared[k].e], topo.ev[shared[k].e]}) {
          const double u = dot(m.points[q] - a0, d);
          if (u < lo) lo = u, c.a = m.points[q];
          if (u > hi) hi = u, c.b = m.points[q];
        }
      const Vec2 dir = unit(c.b - c.a);
      c.normal = Vec2{dir.y, -dir.x};
      if (dot(c.normal, (boundary ? 0.5 * (c.a + c.b) : centroid(cj)) - from) < 0) c.normal = -c.normal;
    } else {
      c.type = (vv_used || !any_ve) ? Contact_type::vertex_vertex : Contact_type::vertex_edge;
      const Pair_info& q = c.type == Contact_type::vertex_edge ? info[ve] : p;
      c.a = c.b = t.pos[w.rep[q.vertex]];
      if (c.type == Contact_type::vertex_edge) {
        const Vec2 dir = unit(t.pos[t.next(q.edge)] - t.pos[q.edge]);
        // Right normal: out of a particle (CCW) or out of the domain (boundary ring).
        c.normal = Vec2{dir.y, -dir.x};
        if (!boundary && q.edge_ring == cj) c.normal = -c.normal;
      } else {
        c.normal = unit((boundary ? c.a : centroid(cj)) - from);
      }
    }
    sh = se;
    if (!c.welded) ++m.open_contacts;
    m.contacts.push_back(c);
    i = j;
  }
  std::sort(m.contacts.begin(), m.contacts.end(), [](const Contact& a, const Contact& b) {
    const int aj = a.j < 0 ? std::numeric_limits<int>::max() : a.j, bj = b.j < 0 ? std::numeric_limits<int>::max() : b.j;
    return std::tie(a.i, aj) < std::tie(b.i, bj);
  });
  m.times.contact_list_s = seconds_since(t1);
  m.times.total_s = seconds_since(t0);
  return m;
}

}  // namespace afpack
