// The advancing front, closed form (Xia §3, Alg. 6) and open form (§4, Alg. 7): a
// strategy over the placement engine (engine/engine_impl.h). Included only by
// packing/instantiate_<mode>.cpp.
//
// Front: cyclic doubly linked lists of nodes; a node is a particle, the interior
// boundary P0 (a compound of convex pieces) or a boundary segment (a wall). New
// particles go on the right of each oriented front segment (d -> e); the filled region
// is on the left. The closed form starts from three particles or a ring around P0 and
// walks the front (§3.3); the open form starts from the outer ring's walls and always
// takes the lowest segment along gravity next, which fills layer by layer from the
// lowest corner (Alg. 7) in any domain.
#pragma once
#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <queue>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <vector>

#include "../engine/engine_impl.h"
#include "../inner_centre.h"
#include "afpack/packing/room_behind.h"
#include "afpack/stats/empty_disc.h"

namespace afpack::detail {

template <class K>
class Front_packer : Placement_engine<K> {
  using E = Placement_engine<K>;
  using E::fast, E::wall_elem, E::wall_of, E::pieces, E::ref, E::instance, E::overlaps_compound_piece,
      E::near_segments, E::crosses, E::contained, E::line_distance, E::touches_by_construction, E::inner_normal,
      E::hole_piece, E::piece_of, E::piece_elem, E::overlapped, E::blocked, E::repair, E::certify, E::accept, E::out_of_time;
  using E::m_dom, E::m_p, E::m_src, E::m_out, E::m_scratch, E::m_pd, E::m_pe, E::m_tmp, E::m_segs_near, E::m_over,
      E::m_segs, E::m_seg_pts, E::m_loc, E::m_grid, E::m_dom_mag, E::m_ib_pieces, E::m_ib_ref, E::m_max_verts,
      E::m_hole_pieces, E::m_seg_piece;

 public:
  Front_packer(const Domain& dom, const Pack_params& p) : E(dom, p) {}

  Packing run();

 private:
  struct Node {
    int elem;  // >= 0: particle id; -1: the interior boundary P0; <= -10: wall -10 - s
    int next, prev;
    bool dead;
    bool alive = true;       // still on the front
    unsigned version = 0;    // bumped when the segment (this, next) changes (open form heap)
  };
  enum class Fit { ok, reject };
  // What Alg. 4 drives into [0, fit_gap * size]: the gap between the particle and
  // segment s, or, when it crosses s, the Eq. 6 distance to the line (negative). Not
  // Eq. 6 alone: beside a short segment of a fine curved ring the particle can touch
  // its line's extension, off the ring, and the distance jumps to +inf past its end.
  double fit_gap_to(Poly_view v, int s) {
    if (this->crosses(v, s)) return std::min(line_distance(v, s), -DBL_MIN);
    return this->segment_gap(v, s);
  }

  // ---- Alg. 3 over compound elements: best admissible point over piece pairs --------
  bool place_on(int d, int e, const Candidate& cand, Vec2& c) {
    pieces(d, m_pd);
    pieces(e, m_pe);
    ++m_out.stats.attempts;
    bool found = false;
    double best = 0;
    const Vec2 rd = ref(d, e), dir = ref(e, d) - rd;
    // A point of one piece pair that lies inside another piece's locus does not touch
    // the compound; the pair's next-best point may (a curved, non-convex P0).
    const bool compound = m_pd.size() > 1 || m_pe.size() > 1;
    std::function<bool(Vec2)> admit;
    if (compound) admit = [&](Vec2 q) { return !overlaps_compound_piece(q, cand); };
    for (const Element& a : m_pd)
      for (const Element& b : m_pe) {
        const auto pc = place_rounded<K>(a, b, cand.view(), m_scratch, admit);
        if (!pc) continue;
        const Vec2 q = *pc;
        const double score = cross(q - rd, dir);
        if (!found || score > best) {
          found = true;
          best = score;
          c = q;
        }
      }
    if (!found) ++m_out.stats.no_placement;
    return found;
  }
  // ---- the boundary (fit_impl.h) -------------------------------------------------------
  Fit fit_to_line(int d, int e, Candidate& cand, Vec2& c, int s, double lo_bound, double hi_bound,
                  double& gap);  // Alg. 4
  Fit treat_boundary(int d, int e, Candidate& cand, Vec2& c, bool& fitted);  // Fig. 10, Eq. 17-18
  bool wall_fallback(int d, int e, Candidate& cand, Vec2 c0, Vec2& c);        // Fig. 4B
  bool can_reach_line(int d, int e, const Candidate& cand, int s, double hi);  // a bound for Alg. 4's growing
  bool loci_may_reach_line(int d, int e, const Candidate& cand, int s, double hi);  // a sharper one
  std::vector<std::pair<Vec2, Vec2>> m_low_d, m_low_e;  // its loci's edges low enough

  // ---- front --------------------------------------------------------------------------
  int new_node(int elem) {
    m_nodes.push_back({elem, -1, -1, false});
    return static_cast<int>(m_nodes.size()) - 1;
  }
  void link(int a, int b) {
    m_nodes[a].next = b;
    m_nodes[b].prev = a;
  }
  void remove_between(int a, int b) {  // drop nodes strictly between a and b
    for (int k = m_nodes[a].next; k != b; k = m_nodes[k].next) {
      --m_front_size;
      m_nodes[k].alive = false;
    }
    link(a, b);
    m_nodes[a].dead = false;
  }
  // Front length over time (for the lifting-fix figure): every `stride` accepted
  // particles; when 1024 samples are held, every other one is dropped, stride doubles.
  void record_front() {
    if (m_out.particles.count() % m_front_stride) return;
    m_out.front_length.push_back({static_cast<long>(m_out.particles.count()), m_front_size});
    if (m_out.front_length.size() >= 1024) {
      std::vector<std::pair<long, long>> half;
      for (std::size_t i = 1; i < m_out.front_length.size(); i += 2) half.push_back(m_out.front_length[i]);
      m_out.front_length.swap(half);
      m_front_stride *= 2;
    }
  }
  // Only walls strictly between front nodes a and b: a bridge may cover walls (the
  // bottom wall at the end of the first layer), never particles still on the front.
  bool only_walls_between(int a, int b) const {
    for (int k = m_nodes[a].next; k != b; k = m_nodes[k].next)
      if (m_nodes[k].elem > -10) return false;
    return true;
  }
  // After wall_fallback: if its wall is on the front near the segment (dn, en), set
  // (a, b) to the front nodes the new particle goes between (it touches m_fb_el and the
  // wall, so the nodes between those two are covered). False if the wall is not near.
  bool bridge_wall(int dn, int en, int& a, int& b) {
    const int we = m_fb_piece >= 0 ? piece_elem(m_fb_piece) : wall_elem(m_fb_wall);
    const int el_node = m_fb_el == m_nodes[dn].elem ? dn : en;
    // Walk back from d (wall -> n -> el) or forward from e (el -> n -> wall).
    for (const bool back : {true, false}) {
      int k = back ? dn : en;
      for (int i = 0; i <= tol::front_window && m_nodes[k].alive; ++i) {
        if (m_nodes[k].elem == we) {
          const int from = back ? k : el_node, to = back ? el_node : k;
          if (k == el_node || !only_walls_between(from, to)) return false;
          a = from;
          b = to;
          return true;
        }
        if ((back ? m_nodes[k].prev : m_nodes[k].next) == (back ? en : dn)) break;
        k = back ? m_nodes[k].prev : m_nodes[k].next;
      }
    }
    return false;
  }

  // Every segment of the loop through node k is closed (the front is about to die).
  bool loop_dead(int k) const {
    int j = k;
    do {
      if (!m_nodes[j].dead) return false;
      j = m_nodes[j].next;
    } while (j != k);
    return true;
  }

  // ---- initial fronts (start_impl.h) and the main loop (below) -------------------
  bool start_front();
  void start_open_front();
  // Open form: corners that may start a layer are those between two walls facing up or
  // sideways (floors), or at a vertex that is a local minimum along gravity (the base
  // corners of a triangle). The others (an apex, a corner under an overhang) are not
  // opened: a layer hanging there would wall off the space below it.
  bool ceiling_corner(int node) const {
    const int a = wall_of(m_nodes[node].elem), b = wall_of(m_nodes[m_nodes[node].next].elem);
    if (a < 0 || b < 0) return false;
    const Vec2 g = m_p.gravity;
    if (dot(inner_normal(a), g) <= 1e-12 && dot(inner_normal(b), g) <= 1e-12) return false;  // floors
    // The walls meet at the start of a (= the end of b): the front runs against the ring.
    auto h = [&](Vec2 p) { return -dot(p, g); };
    const Vec2 v = m_segs[a].a;
    const double eps = 1e-12 * (m_dom_mag + 1);
    return h(m_segs[a].b) < h(v) - eps || h(m_segs[b].a) < h(v) - eps;
  }
  int next_segment();    // the next front segment's first node, or -1 when done
  void schedule(int node);  // (re)queue the segment (node, next) after it changed
  /// Places one of the initial particles at c; `touching` (or -2) is the particle it
  /// touches by construction.
  bool place_first(Candidate& cand, Vec2 c, int touching = -2);
  /// §3.2.1 from a given point: P1 at c, P2 touching it; the two-node front. False if
  /// not even P1 fits.
  bool seed_front(Candidate& cand, Vec2 c0, double room = HUGE_VAL);
  /// Completeness pass: a new front at the first point with room left (an empty disc of
  /// at least the smallest circumradius); false when there is none.
  bool reseed(Candidate& cand);
  /// Stops the background room search (letting its round finish unless `cancel`), puts
  /// its counts in the report; its field, last rooms and the control to restart them.
  std::unique_ptr<Clearance_field> end_behind(std::vector<Room>& rooms, bool& valid, Room_search_control& control,
                                              bool cancel);

  std::vector<int> m_walls;
  std::vector<unsigned> m_mark;  // per particle: == m_stamp when in m_over
  unsigned m_stamp = 0;
  std::unique_ptr<Clearance_field> m_field;  // completeness pass: clearance over the particles
  std::unique_ptr<Room_behind_front> m_behind;  // its first search, run behind the front (2+ cores)
  std::vector<Room> m_room;                  // room points of the last sweep
  std::size_t m_room_next = 0;               // the next one to try
  Vec2 m_c0;          // Eq. 17 centre
  double m_r_eb = 0;  // Eq. 17 inscribed radius about m_c0
  std::vector<Node> m_nodes;
  int m_front_size = 0, m_cursor = -1, m_consecutive_dead = 0;
  int m_revivals = 0;         // small-front reopenings so far (bounded)
  bool m_particle_front = false;  // the front grows from particles (closed form, reseeds), not from walls
  long m_front_stride = 16;
  bool m_open = false;
  bool m_lowest = false;  // open form: lowest-first order (from the start, or after the layers ran dry)
  struct Heap_entry {
    double height, across;
    int node;
    unsigned version;
    bool operator<(const Heap_entry& o) const {  // std::priority_queue is a max-heap
      if (height != o.height) return height > o.height;
      if (across != o.across) return across > o.across;
      return node > o.node;
    }
  };
  std::priority_queue<Heap_entry> m_heap;
  int m_fb_el = -2, m_fb_wall = -1;  // what the last wall_fallback placed against
  int m_fb_piece = -1;               // ... and the hole piece that wall is an edge of (or -1)
  int m_layer_wall = -2;             // open form, layers: the first layer's wall element (-2: none)
  const bool m_trace = std::getenv("AFPACK_TRACE") != nullptr;  // front-update log on stderr
};

}  // namespace afpack::detail

#include "fit_impl.h"
#include "start_impl.h"

namespace afpack::detail {

template <class K>
int Front_packer<K>::next_segment() {
  if (m_front_size < 2) return -1;
  if (!m_open || !m_lowest) {  // walk the loop; done after a dead lap
    bool done = false;
    while (m_nodes[m_cursor].dead) {
      if (++m_consecutive_dead > m_front_size) {
        done = true;
        break;
      }
      m_cursor = m_nodes[m_cursor].next;
    }
    if (!done) return m_cursor;
    if (!m_open) return -1;
    // Open form: the layer walk has run dry (in a curved or non-convex domain it can,
    // with corners not yet reached). Once, reopen every segment still on the front and
    // continue lowest first, so that no reachable part of the domain is left empty.
    m_lowest = true;
    for (int k = 0; k < static_cast<int>(m_nodes.size()); ++k)
      if (m_nodes[k].alive) {
        m_nodes[k].dead = ceiling_corner(k);
        schedule(k);
      }
  }
  while (!m_heap.empty()) {  // open form: the lowest live segment
    const Heap_entry h = m_heap.top();
    m_heap.pop();
    const Node& nd = m_nodes[h.node];
    if (nd.alive && !nd.dead && nd.version == h.version) return h.node;
  }
  return -1;
}

template <class K>
void Front_packer<K>::schedule(int node) {
  if (!m_open || !m_lowest) return;
  Node& nd = m_nodes[node];
  ++nd.version;
  // Height of a segment: the lower of its two reference points along gravity; ties go
  // to the smaller coordinate across gravity, then to the older node.
  const int d = nd.elem, e = m_nodes[nd.next].elem;
  const Vec2 a = ref(d, e), b = ref(e, d);
  const Vec2 g = m_p.gravity, across{-g.y, g.x};
  const double ha = -dot(a, g), hb = -dot(b, g);
  const Vec2 low = ha <= hb ? a : b;
  m_heap.push({std::min(ha, hb), dot(low, across), node, nd.version});
}

template <class K>
Packing Front_packer<K>::run() {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t np = this->init_engine();
  m_open = m_p.method == "open";
  m_particle_front = !m_open;
  m_lowest = m_p.open_order == "lowest";
  m_nodes.reserve(np + 64);
  advise_huge_pages(m_nodes.data(), m_nodes.capacity() * sizeof(Node));
  if (m_p.room_behind && std::thread::hardware_concurrency() >= 2)
    m_behind = std::make_unique<Room_behind_front>(*m_loc, 2 * m_src.max_radius(), smallest_circumradius(m_p.particles),
                                                   m_max_verts);

  bool started = false;
  if (m_p.max_particles > 0) {
    if (m_open) {
      start_open_front();
      started = true;
    } else {
      started = start_front();
    }
  }
  Candidate cand;
  m_src.next(cand);
  const long cap = 64 * m_p.max_particles + 100000;
  long it = 0;
  // The front runs until it dies; then the completeness pass (reseed) starts a new front
  // where room is left, until there is none or the particle limit is reached.
  for (;;) {
    if (started) {
    int failures = 0;
    for (; (long)m_out.particles.count() < m_p.max_particles; ++it) {
      if (it > cap) { m_out.stats.iteration_cap = true; break; }
      if ((it & 15) == 0 && out_of_time(t0)) {
        m_out.stats.time_limited = true;
        break;
      }
      const int dn = next_segment();
      if (dn < 0) break;
      const int d = m_nodes[dn].elem, e_node = m_nodes[dn].next, e = m_nodes[e_node].elem;
      auto close_segment = [&] {
        if (m_trace) std::fprintf(stderr, "dead d=%d e=%d front=%d\n", d, e, m_front_size);
        m_nodes[dn].dead = true;
        ++m_out.stats.dead_segments;
        m_cursor = e_node;
        ++m_consecutive_dead;
        if (++failures >= tol::candidate_max_failures) {
          m_src.next(cand);
          ++m_out.stats.resampled;
          failures = 0;
        } else if (m_particle_front && m_front_size <= 2 * tol::candidate_max_failures &&
                   m_revivals < tol::small_front_revivals && loop_dead(e_node)) {
          // A candidate that fails on every segment of a small front would kill it (one
          // large elongated particle among small ones at the start): it is redrawn and the
          // loop reopens for the next one, a bounded number of times per front.
          m_src.next(cand);
          ++m_out.stats.resampled;
          failures = 0;
          ++m_revivals;
          int k = e_node;
          do {
            m_nodes[k].dead = false;
            schedule(k);
            k = m_nodes[k].next;
          } while (k != e_node);
          m_consecutive_dead = 0;
        }
      };
      const double size0 = cand.size;
      Vec2 c;
      if (!place_on(d, e, cand, c)) {
        if (m_trace) std::fprintf(stderr, "no placement\n");
        close_segment();
        continue;
      }
      bool fitted = false;
      const Vec2 c_placed = c;
      bool ok = treat_boundary(d, e, cand, c, fitted) == Fit::ok;
      if (!ok) ++m_out.stats.boundary_rejects;
      if (m_trace && !ok) std::fprintf(stderr, "boundary reject at (%g, %g)\n", c.x, c.y);
      ok = ok && certify(cand, c, d, e);
      if (m_trace && !ok) std::fprintf(stderr, "not certified at (%g, %g), %zu overlapped\n", c.x, c.y, m_over.size());
      bool fallback = false;
      if (!ok) {
        cand.resize(size0);
        fallback = true;
        if (!wall_fallback(d, e, cand, c_placed, c)) {
          close_segment();
          continue;
        }
        ++m_out.stats.wall_placements;
        fitted = true;
        m_over.clear();
      }
      if (m_over.empty()) {  // accept (Fig. 9A)
        fitted = fitted || d < 0 || e < 0;  // touches P0 or a wall by construction
        instance(cand, c, m_tmp);
        accept(cand, c, fitted);
        if (m_behind) m_behind->poll(m_out.particles);
        const int n = new_node(static_cast<int>(m_out.particles.count()) - 1);
        // Normally n goes between d and e. A particle placed against a front particle and
        // a wall that is itself on the front bridges them: the nodes between go (as in
        // Fig. 9), e.g. at the end of the open form's first layer B_r -> B_b -> P_i
        // becomes B_r -> n -> P_i.
        int a = dn, b = e_node;
        const bool bridged = fallback && bridge_wall(dn, e_node, a, b);
        if (m_trace)
          std::fprintf(stderr, "accept %d on d=%d e=%d between %d %d%s at (%g, %g)\n", m_nodes[n].elem, d, e,
                       m_nodes[a].elem, m_nodes[b].elem, fallback ? " (wall fallback)" : "", c.x, c.y);
        remove_between(a, b);
        link(a, n);
        link(n, b);
        ++m_front_size;
        // P0, when the front conforms to it, is an element of its own (-1): not twice.
        auto p0 = [&] {
          return !m_ib_pieces.empty() && m_segs[m_fb_wall].region == m_p.ib_region &&
                 m_segs[m_fb_wall].ring == m_p.ib_hole + 1;
        };
        if (fallback && !bridged && m_fb_piece >= 0 && !p0()) {
          // The hole piece joins the front beside n, on the side away from the particle
          // n was placed against (d -> n -> H -> e, or d -> H -> n -> e): the next
          // particles go against it directly (place_on), around the hole, instead of
          // each crossing it, failing its fit and falling back again.
          const int h = new_node(piece_elem(m_fb_piece));
          if (m_fb_el == d) link(n, h), link(h, b);
          else link(a, h), link(h, n);
          ++m_front_size;
          schedule(h);
        }
        m_nodes[a].dead = false;
        schedule(a);
        schedule(n);
        if (m_open) {
          // Layers (Alg. 7): stay on the first layer's wall while it takes particles,
          // then walk the front.
          if (bridged || d != m_layer_wall) m_layer_wall = -2;
          m_cursor = m_layer_wall <= -10 && d == m_layer_wall ? dn : (fallback ? n : b);
        } else {
          // Closed form, §3.2.2: while P0 is on the front, keep placing against it so the
          // ring around the interior boundary closes first (d -> n -> P0: next n -> P0;
          // P0 -> n: P0 -> n). Otherwise move on along the front (§3.3: after P1 -> P2,
          // the segment P2 -> P3).
          m_cursor = e == -1 ? n : (d == -1 ? dn : (fallback ? n : b));
        }
        m_consecutive_dead = 0;
        failures = 0;
        record_front();
        m_src.next(cand);
        continue;
      }
      // Fig. 9B-D: the nearest overlapped front node after e and before d, within the window.
      cand.resize(size0);
      ++m_stamp;  // m_mark[j] == m_stamp: particle j is overlapped (O(1) front search)
      if (m_mark.size() < m_out.particles.count()) m_mark.resize(m_out.particles.count() + 1024, 0);
      for (int j : m_over) m_mark[j] = m_stamp;
      auto hit = [&](int node) {
        const int el = m_nodes[node].elem;
        return el >= 0 && m_mark[el] == m_stamp;
      };
      // The two searches cover disjoint halves of the loop, so 9D means two nodes.
      int after = -1, before = -1;
      const int window = std::min(tol::front_window, (m_front_size - 2) / 2);
      {
        int k = m_nodes[e_node].next;
        for (int i = 0; i < window && k != dn; ++i, k = m_nodes[k].next)
          if (hit(k)) { after = k; break; }
        k = m_nodes[dn].prev;
        for (int i = 0; i < window && k != e_node; ++i, k = m_nodes[k].prev)
          if (hit(k)) { before = k; break; }
      }
      if (m_trace) {
        std::fprintf(stderr, "overlap d=%d e=%d front=%d over:", d, e, m_front_size);
        for (int j : m_over) std::fprintf(stderr, " %d", j);
        std::fprintf(stderr, " after=%d before=%d\n", after >= 0 ? m_nodes[after].elem : -9,
                     before >= 0 ? m_nodes[before].elem : -9);
      }
      if (after < 0 && before < 0) { close_segment(); continue; }
      ++m_out.stats.front_updates;
      m_consecutive_dead = 0;
      const int from = before >= 0 ? before : dn;  // 9C/9D start before d; 9B at d
      const int to = after >= 0 ? after : e_node;  // 9B/9D end after e; 9C at e
      remove_between(from, to);
      schedule(from);
      m_cursor = from;
    }
    }
    if ((long)m_out.particles.count() >= m_p.max_particles || m_out.stats.iteration_cap || m_out.stats.time_limited) break;
    // Each reseed starts a short front (in a cramped domain, a few iterations each), so
    // the loop's every-256-iterations check alone let a run overrun its limit several
    // times (fuzz_scene: a 2 s limit, 10 s under ASan).
    if (out_of_time(t0)) {
      m_out.stats.time_limited = true;
      break;
    }
    if (!reseed(cand)) break;
    started = true;
  }
  if (m_behind) {  // not needed (the particle limit or the time limit came first): stopped
    std::vector<Room> unused;
    bool valid = false;
    Room_search_control control;
    end_behind(unused, valid, control, true);
  }
  m_out.stats.loci_built = m_scratch.loci_built;
  m_out.stats.loci_reused = m_scratch.loci_reused;
  m_out.stats.interval_placements = m_scratch.interval_tries;
  m_out.stats.interval_fallbacks = m_scratch.interval_fallbacks;
  m_out.stats.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::move(m_out);
}

}  // namespace afpack::detail
