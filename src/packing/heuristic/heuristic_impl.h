// Torres et al.'s heuristics (seed 001, §4): each polygon of a list, in list order and
// translated only, goes to the best valid position touching two sources, a source
// being a boundary wall or an active packed polygon; with none valid it is discarded.
//   gravity: the lowest centroid along `gravity`; ties (within 1e-9 of the domain's
//            scale) go to the smallest coordinate across gravity, then to the first
//            found in the search order below.
//   density: the smallest score min(area h1, area h2), h1 and h2 the two spaces the
//            polygon cuts its space into (Torres §4.2, "minimise the area generated"),
//            from the spaces of the packing so far, kept incrementally
//            (Incremental_spaces: O(log n) per score); ties go to the lower centroid,
//            then across gravity, then to the first found. Every active source is
//            visited (there is no order in which the score could stop the search);
//            the candidates are validated in score order and the first valid one wins.
// A strategy over the placement engine: the candidates are the intersection points of
// the two sources' loci (Alg. 1-2, locus_intersections), validated and certified by
// the engine's certify() like every front placement.
//
// Near-linear instead of Torres's O(p^3) pair scan:
//  - every source has a key, a lower bound of the centroid height of any polygon still
//    to come that can touch it validly. It starts as its lowest point minus the largest
//    circumradius, and is raised lazily to the lowest point within R_max of the source
//    whose clearance is >= the smallest inradius (about the centroid) of the polygons
//    still to come (lowest_room): a valid polygon's centroid is such a point. Keys only
//    rise as particles are added, so a stale key is still a bound; it is refreshed when
//    the source is reached and a particle was placed near it since;
//  - a source with no such point at all is retired (sound: no polygon still to come can
//    touch it without overlapping);
//  - gravity keeps these keys in tiers where the list's inradii span 3x or more (below,
//    tier_span): tier k's floors ask for clearance 1.5^k times the
//    smallest inradius to come, and a polygon whose own inradius (about its centroid)
//    is at least that walks tier k's queue (its centroid needs that much clearance). With
//    a wide size range a large polygon then skips the low sources where only small ones
//    fit (sizes 0.6-2.5 in a circle: 506 sources visited per polygon in one tier). A
//    source retired in tier k is retired in the tiers above it; retired in tier 0, it is
//    no source at all. Tier k > 0 starts from tier 0's keys, all to be refreshed;
//  - sources are reached in key order; their pairs' touching points go to a heap by
//    height, and a point is validated only once every source not yet reached has a
//    key above it: the first valid point is the lowest, and the search stops when the
//    keys pass it (plus the tie band);
//  - a source's partners come from the particle grid and the boundary locator (only
//    those closer than the polygon's diameter can both be touched); in gravity a pair of
//    particles is evaluated when the walk reaches the later of the two, and only the loci edges
//    within the pair's height band (its keys to the best so far) are intersected; density
//    keeps each source's partners without its dead pairs (Partner_list);
//  - walls enter the queue in chunks of at most 2 R_max, so that a long wall's
//    partners and room are found locally; a pair still uses the whole wall's locus;
//  - gravity computes the floors placements dirtied during the next polygon that walks
//    their tier, on the idle core, and they take effect after its walk (start_floors
//    below).
// Included only by packing/instantiate_<mode>.cpp.
#pragma once
#include <deque>
#include <queue>
#include <set>

#include "../engine/engine_impl.h"
#include "helper_thread.h"
#include "stamped_table.h"
#include "afpack/geometry/hull.h"
#include "afpack/geometry/locus.h"
#include "afpack/packing/incremental_spaces.h"
#include "afpack/stats/empty_disc.h"

namespace afpack::detail {


template <class K>
class Heuristic_packer : Placement_engine<K> {
  using E = Placement_engine<K>;
  using typename E::P;
  using E::fast, E::wall_elem, E::wall_of, E::pieces, E::instance, E::near_segments, E::certify, E::blocked,
      E::accept, E::out_of_time;
  using E::m_dom, E::m_p, E::m_out, E::m_tmp, E::m_segs_near, E::m_over, E::m_segs, E::m_seg_pts, E::m_loc,
      E::m_grid, E::m_dom_mag, E::m_rmax;

 public:
  Heuristic_packer(const Domain& dom, const Pack_params& p)
      : E(dom, p), m_density(p.method == "density"), m_spaces(Vec2{}, 1) {
    this->m_repair_wall_rounding = true;
  }
  Packing run();

 private:
  // A source's last room test: while its witness cell holds, with the same threshold
  // and reach, a new test would return the same floor (lowest_room).
  struct Room_memo {
    Room_witness cell;
    double threshold = -1, reach = -1, floor = 0, found = -HUGE_VAL;  // found: lowest_room's result
  };
  // Source ids: a particle id (>= 0) or -1 - k for wall chunk k.
  struct Chunk {
    int seg;
    Vec2 a, b;
    bool active = true;
  };
  // One tier of keys (see the file comment): per particle and per wall chunk, the key,
  // whether a particle was placed near it since its last room test, and that test.
  struct Tier {
    double factor = 1;  // of the smallest inradius to come: the clearance its floors ask for
    std::vector<double> pkey, ckey;
    std::vector<char> pdirty, cdirty;
    std::vector<Room_memo> pmemo, cmemo;
    std::set<std::pair<double, int>> queue;  // its active sources by (key, id)
    // Of source sid (a particle >= 0, or wall chunk -1 - sid).
    double& key(int sid) { return sid >= 0 ? pkey[sid] : ckey[-1 - sid]; }
    char& dirty(int sid) { return sid >= 0 ? pdirty[sid] : cdirty[-1 - sid]; }
    Room_memo& memo(int sid) { return sid >= 0 ? pmemo[sid] : cmemo[-1 - sid]; }
  };
  static constexpr int max_tiers = 8;
  // Tier k asks for 1.5^k: sizes 0.6-2.5 (h13 of my random scenes) took 3.3 s with 2^k,
  // 2.9 with 1.5^k, 3.2 with 1.25^k (more tiers, more floors to refresh), 7.5 with one tier.
  static double tier_factor(int k) { return std::pow(1.5, k); }
  // Tiers only where the list's inradii span 3x or more: each tier refreshes floors of
  // its own, and where they span 2x (Torres's 5vds, R 10 and 20: 2 064 pentagons in a
  // 1200 box) the visits they save (134 323 -> 89 590) cost more room tests (9 707 ->
  // 17 371; 0.63 -> 0.75 s).
  static constexpr double tier_span = 3;
  double height(Vec2 p) const { return -dot(p, m_p.gravity); }
  double across(Vec2 p) const { return dot(p, Vec2{-m_p.gravity.y, m_p.gravity.x}); }
  Tier& tier() { return m_tiers[m_tier]; }
  double& key_of(int sid) { return tier().key(sid); }

  // One list entry: the polygon and what the search needs of it.
  struct Polygon_entry {
    Candidate cand;
    double diameter = 0;  // two sources farther apart than this cannot both be touched
  };
  // Loci of the current polygon, built once per polygon (per thread).
  struct Locus_cache {
    std::vector<unsigned> stamp_p, stamp_w;
    std::vector<int> slot_p, slot_w;
    std::deque<std::vector<P>> pool;  // a deque: references stay valid as it grows
    std::size_t used = 0;
  };
  /// The locus of element el for the current polygon.
  const std::vector<P>& locus(int el, const Candidate& cand, Locus_cache& cache);
  struct Point_entry;
  // One thread's scratch for evaluating pairs: its loci, points, polygon, what-if walk
  // of the spaces, and counts (added to the stats by flush(), once per polygon).
  struct Pair_scratch {
    Locus_cache loci;
    std::vector<P> points;
    std::vector<Vec2> tmp;
    Incremental_spaces::Walk walk;
    long evaluated = 0, without_room = 0, room_tests = 0, room_evaluations = 0, too_tight = 0, clearance_tests = 0;
  };
  Pair_scratch m_main, m_second;  // the packer's thread's, the helper's
  void flush(Pair_scratch& S) {
    m_out.stats.pairs_evaluated += S.evaluated;
    m_out.stats.pairs_without_room += S.without_room;
    m_out.stats.pair_room_tests += S.room_tests;
    m_out.stats.room_evaluations += S.room_evaluations;
    m_out.stats.pairs_too_tight += S.too_tight;
    m_out.stats.pair_clearance_tests += S.clearance_tests;
    S.evaluated = S.without_room = S.room_tests = S.room_evaluations = S.too_tight = S.clearance_tests = 0;
  }
  /// The pair (el_a, el_b), once per polygon: gravity puts its touching points in the
  /// heap at once; density queues it (evaluate_jobs).
  void evaluate(int el_a, int el_b, Polygon_entry& q);
  /// The touching points of pair (el_a, el_b) (key: its pair key) to `out`, in order; reads
  /// the packing and writes only the pair's room memo and S, so that two threads may
  /// evaluate different pairs at once.
  /// ka, kb: the sources' keys (-inf for a wall) as the walk had them when it met the pair.
  void evaluate_pair(int el_a, int el_b, std::uint64_t key, double ka, double kb, const Polygon_entry& q,
                     Pair_scratch& S, std::vector<Point_entry>& out);
  // Density evaluates every pair of every active source per polygon. The walk queues them
  // in the order it finds them, with the sources' keys as they were then (a key raised
  // later in the walk, or a source retired there by its spaces, would drop a candidate's
  // copy found from this pair: a point touching three elements then won from another
  // pair, an ulp away, in 1 of 80 random scenes); then both threads take them in chunks,
  // and their points go to the heap in that order, numbered as if evaluated one after
  // the other: the same packing whoever evaluated what. 3 000 pentagons: 6.82 -> 4.83 s.
  struct Pair_job {
    int a, b;
    std::uint64_t key;
    double ka, kb;
  };
  double key_or_wall(int el) { return el >= 0 ? tier().pkey[el] : -HUGE_VAL; }
  std::vector<Pair_job> m_jobs;
  std::vector<std::vector<Point_entry>> m_job_points;
  std::atomic<std::size_t> m_job_next{0};
  const Polygon_entry* m_job_q = nullptr;
  void run_jobs(Pair_scratch& S);
  void evaluate_jobs(const Polygon_entry& q);
  // Gravity after a discard queues its pairs the same way (m_jobs_mode), with their room
  // and clearance tests and the blocked test of their points: the packing stands still
  // (the list's tail, where nearly every polygon is discarded: 23 065 of the 23 093 that
  // follow a discard at 10^5), so each polygon walks every source and validates every
  // candidate, and both cores can share that. The walk then runs without settling on the
  // way (no early stop), and its points are validated after it, in the heap's order: the
  // lowest valid point and its tie band's choice are the same, the points it adds all lie
  // above that band or are blocked. The helper's job is the floors' batch or the pairs.
  bool m_jobs_mode = false;  // this polygon's pairs are queued (density, or gravity after a discard)
  std::atomic<bool> m_helper_on_jobs{false};
  // Density: a pair's room, the points within R_max of both sources whose clearance is at
  // least the smallest inradius to come (lowest_room with both as Room_near). A valid
  // polygon touching both has its centroid there, so a pair without any is dead for every
  // polygon still to come (clearance only falls, the inradius to come only rises) and is
  // never intersected again: density meets every pair of every active source once per
  // polygon, and about half of them are dead (10^3 pentagons: 48 %). A pair is tested
  // only after an evaluation without an unblocked candidate, then again once a particle
  // was placed near either source or the threshold changed, unless its witness cell
  // still holds. (Gravity meets a pair once per polygon within a height band only: the
  // tests cost it more than they save.)
  struct Pair_room {
    Room_witness cell;
    double threshold = -1;  // of the last test
    unsigned tested = 0;    // the m_stamp of the last test (0: none)
    bool dead = false;
    bool fruitful = true;   // its last evaluation had an unblocked candidate: no test due
    unsigned cap_tested = 0;  // the m_stamp of its clearance test (pair_fits; 0: none)
    double cap = HUGE_VAL;    // the highest clearance within reach of both, bounded above
  };
  Stamped_table<Pair_room> m_pair_room;  // by pair key; never cleared
  // A pair's key, whichever source comes first (elements: see Placement_engine).
  static std::uint64_t pair_key(int el_a, int el_b) {
    return std::uint64_t{static_cast<std::uint32_t>(std::min(el_a, el_b))} << 32 |
           static_cast<std::uint32_t>(std::max(el_a, el_b));
  }
  // The clearance a room test asks for: a little below the smallest inradius to come (of
  // the tier), so that the rounding of the clearance never prunes a valid centroid.
  double room_threshold() { return m_inradius_min * tier().factor * (1 - 1e-9); }
  // Gravity tests its pairs' room only while the packing stands still: after a discard
  // (a full container's tail of the list, where each polygon meets the same pairs and a
  // dead pair's test, once, spares its loci and points for every later one). While
  // polygons are placed, a pair is met once per polygon within a height band, and its
  // test would be redone after every placement near it. A dead pair has no valid point
  // (a valid centroid is room for both sources), so the packing is the same. The pairs
  // are then queued and tested as density's are (m_jobs_mode).
  bool m_pair_tests = false;
  // With the pair tests, a pair whose highest clearance within reach of both is below the
  // polygon's own inradius (about its centroid) is skipped for it: a valid centroid has
  // that much clearance. The bound is kept until a polygon is placed near either source
  // (it stays one: clearance only falls). 10^4 pentagons: a third of the pairs met after
  // the discards, whose inradii run 7.4-8.3 against the list's least.
  bool pair_fits(int el_a, int el_b, Pair_room& m, Pair_scratch& S);
  double m_inradius_q = 0;  // the current polygon's, about its centroid, a little less
  std::vector<unsigned> m_near_stamp_p, m_near_stamp_s;  // per particle, wall segment: the last polygon placed near it
  unsigned near_stamp(int el) const { return el >= 0 ? m_near_stamp_p[el] : m_near_stamp_s[wall_of(el)]; }
  bool pair_has_room(int el_a, int el_b, Pair_room& m, Pair_scratch& S);
  // Where a polygon touching both sources has its centroid: within the largest
  // circumradius to come of each (a, b), in the box [lo, hi] (empty: none).
  struct Pair_region {
    Room_near a, b;
    Vec2 lo, hi;
    bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y); }
  };
  Pair_region pair_region(int el_a, int el_b) const;
  /// The clearance field over every particle placed so far (before a room search).
  /// Nothing is written when nothing was placed since: the helper thread may be reading
  /// the field (a lazy floor in the walk while the helper computes the batch's).
  void update_field() {
    const auto& ps = m_out.particles;
    if (ps.count() == m_field_count) return;  // the particles only grow, and only between walks
    m_field_count = ps.count();
    m_field->update(Obstacles{ps.verts.data(), ps.first.data(), ps.center.data(), ps.radius.data(), ps.count()});
  }
  std::size_t m_field_count = static_cast<std::size_t>(-1);
  /// Room_near of source element el (a particle, or a whole wall segment) with reach r.
  Room_near near_of(int el, double r) const;
  /// Validates the heap's points below `bound` in height order (every point not yet in
  /// the heap is at or above it).
  void settle(double bound, Polygon_entry& q);
  struct Point_entry {
    double score;  // density; 0 for gravity
    double h, t;
    long seq;
    Vec2 c;
    int a, b;
    bool operator<(const Point_entry& o) const {  // std::priority_queue: a max-heap
      if (score != o.score) return score > o.score;
      if (h != o.h) return h > o.h;
      if (t != o.t) return t > o.t;
      return seq > o.seq;
    }
  };
  std::priority_queue<Point_entry> m_heap;
  long m_seq = 0;
  bool behind(int el, Vec2 c) const {
    if (el > -10) return false;
    const auto& w = m_seg_pts[wall_of(el)];
    return !(cross(w[1] - w[0], c - w[0]) > 0);
  }
  bool lid_ok(const Candidate& cand, Vec2 c) const {
    if (m_lid == HUGE_VAL && m_floor == -HUGE_VAL) return true;
    for (const Vec2& o : cand.offsets) {
      const double h = height(c + o);
      if (h > m_lid || h < m_floor) return false;
    }
    return true;
  }
  /// Places one polygon (or discards it); true if placed.
  bool place_one(Polygon_entry& q);
  /// Source sid's key from the clearance (see the file comment); +inf: retire. Reads the
  /// field as the last update_field() left it and writes only sid's memo and n, so the
  /// helper thread may run it for other sources.
  struct Floor_counts {
    long sweeps = 0, reuses = 0, evaluations = 0;
  };
  double room_floor(int sid, Floor_counts& n);
  void add_counts(const Floor_counts& n) {
    m_out.stats.room_sweeps += n.sweeps;
    m_out.stats.room_reuses += n.reuses;
    m_out.stats.room_evaluations += n.evaluations;
  }
  // Gravity: the floors of the sources placements dirtied since the tier's last polygon
  // are computed during its next one, all of them (eagerly), each once: by the helper
  // thread on the idle core in key order while the packer walks, and those it has not
  // reached by the walk's end by whichever of the two claims them first. They take
  // effect after that walk, which uses the sources' old keys (lower bounds: keys only
  // rise). The same keys whoever computed what, so the packing does not depend on the
  // timing (test Gravity.HelperThreadChangesNoPacking). Why not refresh them as the
  // walk reaches them: the first it needs (beside the last placement, the lowest) are
  // the helper's first too, so the walk waited for them (README, Torres's heuristics).
  // Eager rather than when first reached (the lazy way, kept for density and a new
  // tier's first floors): at 10^4 pentagons the same packing, 1 % more room searches,
  // 5 % fewer visits.
  bool m_eager = false;
  std::vector<std::vector<int>> m_dirtied;  // per tier: sources placements dirtied since its last batch
  std::vector<int> m_pslot, m_cslot;   // per particle / chunk: its batch slot, or -1
  std::vector<std::pair<double, int>> m_order;  // start_floors' scratch
  struct Floor_batch {
    std::vector<int> sid;
    std::vector<double> floor;
    std::vector<Floor_counts> counts;
    std::unique_ptr<std::atomic<int>[]> state;  // 0 free, 1 claimed, 2 done
    std::size_t cap = 0;
  } m_batch;
  std::unique_ptr<Helper_thread> m_helper;
  bool m_helper_running = false;
  int& slot_of(int sid) { return sid >= 0 ? m_pslot[sid] : m_cslot[-1 - sid]; }
  // Marks source sid dirty in every tier, listing it for each tier's next batch where it
  // was clean.
  void mark_dirty(int sid) {
    for (std::size_t k = 0; k < m_tiers.size(); ++k) {
      char& d = m_tiers[k].dirty(sid);
      if (!d && m_eager) m_dirtied[k].push_back(sid);
      d = 1;
    }
  }
  void start_floors();
  void compute_slot(std::size_t i) {
    m_batch.floor[i] = room_floor(m_batch.sid[i], m_batch.counts[i]);
    m_batch.state[i].store(2, std::memory_order_release);
  }
  bool claim(std::size_t i) {
    int expected = 0;
    return m_batch.state[i].compare_exchange_strong(expected, 1, std::memory_order_acq_rel);
  }
  // Slot i done: computed here if neither thread has claimed it, else waited for.
  void complete_slot(std::size_t i) {
    if (claim(i)) compute_slot(i);
    else while (m_batch.state[i].load(std::memory_order_acquire) != 2) cpu_relax();
  }
  void finish_floors(std::vector<std::pair<int, double>>& rekey);
  /// Refreshes a dirty source's floor in the walk (one not in the batch: density, or a
  /// new tier's first).
  double floor_in_walk(int sid) {
    update_field();
    Floor_counts n;
    const double f = room_floor(sid, n);
    add_counts(n);
    return f;
  }
  void add_source(int sid);
  /// The tier a polygon of inradius `inr` walks (gravity; density: 0), created on first use.
  int tier_for(double inr);
  void mark_dirty_near(Vec2 c, double r);
  /// f(s, k0, k1) for each segment s near c (within reach) with its chunks k0..k1 that
  /// lie within reach of c along it.
  template <class F>
  void chunks_near(Vec2 c, double reach, F&& f);
  // Density's retirement test of particle sid (see place_one): due, and if so, the next
  // one is scheduled.
  // Polygons are counted by m_stamp (one per list entry tried).
  static constexpr unsigned space_test_period = 8;
  // Only where every hole is convex: around a star-shaped hole the exact oracle found a
  // valid position touching a particle this test had retired (a space's area is then not
  // a bound of what fits next to the particle), so density there keeps every particle.
  bool m_space_retire = false;
  std::vector<unsigned> m_space_next;  // per particle: the polygon from which its next test is due
  std::vector<double> m_space_amin;    // per particle: m_area_min at its last test
  bool space_test_due(int sid) {
    if (m_stamp < m_space_next[sid] && m_space_amin[sid] == m_area_min) return false;
    m_space_next[sid] = m_stamp + space_test_period;
    m_space_amin[sid] = m_area_min;
    return true;
  }
  // Density: the spaces element and edge (a ring's wall) of source el.
  std::pair<int, int> space_of(int el) const {
    return el >= 0 ? std::pair<int, int>{m_part_elem[el], -1} : m_seg_elem[wall_of(el)];
  }
  /// The score of the polygon v (placed) touching el_a and el_b.
  double density_score(Poly_view v, int el_a, int el_b, Incremental_spaces::Walk& w) const;

  std::vector<Chunk> m_chunks;
  // Two wall segments that are edges of one convex piece of a hole (the engine's
  // hole_piece: the hole itself if convex) and share no end point are never touched
  // together: a convex polygon touching a convex obstacle touches it in one point or along
  // one edge (the segment between two contact points lies in both; flush along a third
  // edge it touches the two at that edge's ends, points its own pairs with them find),
  // so such a pair is skipped (around a round hole every segment lies within a polygon's
  // diameter of the others).
  bool one_hole_piece(int sa, int sb) {
    const int pa = this->hole_piece(sa);
    if (pa < 0 || pa != this->hole_piece(sb)) return false;
    const auto &a = m_seg_pts[sa], &b = m_seg_pts[sb];
    return !(a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1]);
  }
  std::vector<int> m_seg_active;  // per segment: active chunks
  std::vector<int> m_seg_chunk;   // chunks of segment s: [m_seg_chunk[s], m_seg_chunk[s + 1])
  std::vector<char> m_pactive;
  // Per particle: no boundary segment within its radius plus the largest diameter still
  // to come when it was placed (a visit's reach for walls; that diameter only falls), so
  // its visits skip the segment grid (3 % of a gravity run in a box, most of whose
  // particles are far from the walls).
  std::vector<char> m_walls_far;
  // The active particles only, in the engine grid's cells and order: a source's partner
  // search skips the retired ones (most of a density cluster's inside) without a visit.
  Particle_grid m_active;
  // Density on a dense grid: per source (a particle or a wall chunk), its particle
  // partners as m_active's query reports them (row-major cells, newest first), for any
  // polygon still to come (within 2 m_reach), without the pairs dead then (dead stays
  // dead: clearance only falls, the inradius to come only rises). A visit takes those in
  // the cells of its own query, which are among the list's: the same pairs in the same
  // order, without the grid's cells and the dead pairs (3 000 pentagons: 3.46 M of the
  // 7.20 M pairs met, 0.23 M of 3.97 M with the lists). Rebuilt after a particle is placed near (any that could enter its cells
  // or be a partner), or when the visit's query reaches beyond the list's.
  struct Partner_list {
    std::vector<int> ids;
    double r = -1;  // the query radius it was built with (-1: to rebuild)
  };
  std::vector<Partner_list> m_partners, m_chunk_partners;  // per particle, per wall chunk
  bool m_lists = false;  // density, partner_lists, a dense grid
  double m_reach0 = 0;  // the largest circumradius of the whole list
  double m_chunk_half = 0;  // the longest wall chunk's half length
  /// Source sid's list (a particle, or wall chunk -1 - sid: centre, half length) for a
  /// query of radius r about c.
  const std::vector<int>& live_partners(int sid, Vec2 c, double half, double r);
  /// f(j) for the active particles m_active.query(c, r) reports near source sid (centre c,
  /// half length or radius `half`), in its order: from sid's list where there are lists.
  template <class F>
  void partners_of(int sid, Vec2 c, double half, double r, F&& f) {
    if (!m_lists) return m_active.query(c, r, f);
    for (int j : live_partners(sid, c, half, r))
      if (m_active.reports(m_out.particles.center[j], c, r)) f(j);
  }
  void stale_partners_near(int id);
  std::vector<Tier> m_tiers;
  int m_tier = 0;  // the current polygon's
  bool m_tiered = false;  // the list's inradii span tier_span or more (gravity)
  // Per polygon: loci cache (stamp per element), visited sources, evaluated pairs.
  unsigned m_stamp = 0;
  std::vector<unsigned> m_visited;  // per particle: m_stamp once visited by this polygon's walk
  // Gravity on a dense grid: the particles this walk has visited, by grid cell (per cell
  // the head of a list, newest first as the grid reports them, +1: 0 is none), so that a
  // visit finds its visited partners without walking every particle near it.
  Stamped_table<int> m_visited_cells;
  std::vector<std::pair<int, int>> m_vnodes;  // (particle, next in its cell's list + 1)
  void mark_visited(int sid);
  Stamped_table<char> m_pairs_done;
  std::vector<Point_entry> m_found;  // gravity: a pair's points
  std::vector<int> m_near;
  // The best candidate of the current polygon.
  bool m_has_best = false;
  double m_best_h = 0, m_best_t = 0, m_best_size = 0;
  Vec2 m_best_c;
  int m_best_a = -2, m_best_b = -2;
  double m_tie = 0;
  double m_lid = HUGE_VAL, m_floor = -HUGE_VAL;  // layers: the container's top, and the band's bottom (confine)
  // Deactivation.
  std::unique_ptr<Clearance_field> m_field;
  double m_inradius_min = 0;  // of the polygons still to come
  double m_reach = 0;         // the largest circumradius still to come
  double m_area_min = 0;      // the smallest area still to come
  // Density.
  const bool m_density;
  Incremental_spaces m_spaces;
  std::vector<int> m_part_elem;                 // per particle: its spaces element
  std::vector<std::pair<int, int>> m_seg_elem;  // per wall segment: (ring element, edge)
  double m_no_cut = 0;
  std::chrono::steady_clock::time_point m_t0;  // the packing's start (--time-limit)
};

template <class K>
const std::vector<typename Heuristic_packer<K>::P>& Heuristic_packer<K>::locus(int el, const Candidate& cand,
                                                                              Locus_cache& L) {
  const bool wall = el <= -10;
  const std::size_t idx = wall ? static_cast<std::size_t>(wall_of(el)) : static_cast<std::size_t>(el);
  auto& stamps = wall ? L.stamp_w : L.stamp_p;
  auto& slots = wall ? L.slot_w : L.slot_p;
  if (stamps.size() <= idx) {
    stamps.resize(idx + 1024, 0);
    slots.resize(idx + 1024, -1);
  }
  if (stamps[idx] == m_stamp) return L.pool[slots[idx]];
  if (L.used == L.pool.size()) L.pool.emplace_back();
  const int slot = static_cast<int>(L.used++);
  const Poly_view a = wall ? Poly_view{m_seg_pts[idx].data(), 2} : m_out.particles.poly(idx);
  minkowski_locus<K>(a, cand.view(), L.pool[slot]);  // Alg. 1 (a polygon) or Alg. 2 (a wall)
  stamps[idx] = m_stamp;
  slots[idx] = slot;
  return L.pool[slot];
}

template <class K>
void Heuristic_packer<K>::evaluate(int el_a, int el_b, Polygon_entry& q) {
  const std::uint64_t key = pair_key(el_a, el_b);
  if (!m_pairs_done.insert(key).second) return;  // found from both sources (walls)
  if (el_a <= -10 && el_b <= -10 && one_hole_piece(wall_of(el_a), wall_of(el_b))) return;
  if (m_jobs_mode) {
    m_pair_room.insert(key);  // here: evaluate_pair only looks it up
    m_jobs.push_back({el_a, el_b, key, key_or_wall(el_a), key_or_wall(el_b)});
    return;
  }
  m_found.clear();
  evaluate_pair(el_a, el_b, key, key_or_wall(el_a), key_or_wall(el_b), q, m_main, m_found);
  for (Point_entry& e : m_found) {
    e.seq = m_seq++;
    m_heap.push(e);
  }
}

template <class K>
void Heuristic_packer<K>::evaluate_pair(int el_a, int el_b, std::uint64_t key, double ka, double kb,
                                        const Polygon_entry& q, Pair_scratch& S, std::vector<Point_entry>& out) {
  Pair_room* pr = nullptr;
  if (m_jobs_mode) {  // queued pairs: their room test (gravity: and clearance) first
    pr = m_pair_room.find(key);
    if (!pair_has_room(el_a, el_b, *pr, S)) {
      ++S.without_room;
      return;
    }
    pr->fruitful = false;  // gravity: its points are validated later (settle), the next such walk tests it
    if (!m_density && !pair_fits(el_a, el_b, *pr, S)) {
      ++S.too_tight;
      return;
    }
  }
  ++S.evaluated;
  const auto& la = locus(el_a, q.cand, S.loci);
  const auto& lb = locus(el_b, q.cand, S.loci);
  // Only points between the pair's keys and the best so far are kept below: the loci
  // edges wholly outside that band (with a tie band's margin) are not intersected.
  Height_band band{-1.0 * m_p.gravity};
  for (double k : {ka, kb})
    if (k > -HUGE_VAL) band.lo = std::max(band.lo, k - m_tie);
  if (m_has_best) band.hi = m_best_h + 2 * m_tie;
  locus_intersections<K>(la, lb, S.points, &band);
  for (const P& pt : S.points) {
    const Vec2 c{CGAL::to_double(pt.x()), CGAL::to_double(pt.y())};
    const double h = height(c);
    if (m_has_best && h > m_best_h + m_tie) continue;
    // Below a particle source's key: no polygon to come touches it validly there.
    if (h < ka || h < kb) continue;
    // A centroid on or behind a wall it touches is outside (a valid one is an inradius in).
    if (behind(el_a, c) || behind(el_b, c)) continue;
    double score = 0;
    if (m_jobs_mode) {
      // A candidate blocked by a particle would be skipped by settle() anyway: tested
      // here, on either core (density: before its score, which costs more).
      instance(q.cand, c, S.tmp);
      const Poly_view v{S.tmp.data(), (int)S.tmp.size()};
      if (blocked(v, c, q.cand.radius, el_a, el_b)) continue;
      if (m_density) {
        pr->fruitful = true;
        score = density_score(v, el_a, el_b, S.walk);
      }
    }
    out.push_back({score, h, across(c), 0, c, el_a, el_b});
  }
}

template <class K>
void Heuristic_packer<K>::run_jobs(Pair_scratch& S) {
  constexpr std::size_t chunk = 8;
  const std::size_t n = m_jobs.size();
  for (;;) {
    const std::size_t i0 = m_job_next.fetch_add(chunk, std::memory_order_relaxed);
    if (i0 >= n) return;
    for (std::size_t i = i0; i < std::min(n, i0 + chunk); ++i) {
      m_job_points[i].clear();
      const Pair_job& j = m_jobs[i];
      evaluate_pair(j.a, j.b, j.key, j.ka, j.kb, *m_job_q, S, m_job_points[i]);
    }
  }
}

template <class K>
void Heuristic_packer<K>::evaluate_jobs(const Polygon_entry& q) {
  const std::size_t n = m_jobs.size();
  if (m_job_points.size() < n) m_job_points.resize(n);
  update_field();  // before the pairs' room tests read it
  m_job_q = &q;
  m_job_next.store(0, std::memory_order_relaxed);
  const bool helped = m_helper && n >= 16;
  m_helper_on_jobs.store(true, std::memory_order_relaxed);  // published by start()
  if (helped) m_helper->start();
  run_jobs(m_main);
  if (helped) m_helper->wait();
  m_helper_on_jobs.store(false, std::memory_order_relaxed);
  for (std::size_t i = 0; i < n; ++i)
    for (Point_entry& e : m_job_points[i]) {
      e.seq = m_seq++;
      m_heap.push(e);
    }
  m_jobs.clear();
}

template <class K>
Room_near Heuristic_packer<K>::near_of(int el, double r) const {
  if (el >= 0) {
    const auto& ps = m_out.particles;
    return {ps.poly(el), r, ps.center[el], ps.radius[el]};
  }
  const auto& w = m_seg_pts[wall_of(el)];
  return {{w.data(), 2}, r, 0.5 * (w[0] + w[1]), 0.5 * norm(w[1] - w[0]) * (1 + 1e-12)};
}

template <class K>
typename Heuristic_packer<K>::Pair_region Heuristic_packer<K>::pair_region(int el_a, int el_b) const {
  const double r = m_reach * (1 + 1e-9);
  Pair_region g{near_of(el_a, r), near_of(el_b, r), {}, {}};
  Vec2 lo_a, hi_a, lo_b, hi_b;
  bounding_box(g.a.poly, lo_a, hi_a);
  bounding_box(g.b.poly, lo_b, hi_b);
  g.lo = {std::max(lo_a.x, lo_b.x) - r, std::max(lo_a.y, lo_b.y) - r};
  g.hi = {std::min(hi_a.x, hi_b.x) + r, std::min(hi_a.y, hi_b.y) + r};
  return g;
}

template <class K>
bool Heuristic_packer<K>::pair_has_room(int el_a, int el_b, Pair_room& m, Pair_scratch& S) {
  const double threshold = room_threshold();
  if (m.dead && threshold >= m.threshold) return false;
  if (m.fruitful) return true;
  if (m.tested > near_stamp(el_a) && m.tested > near_stamp(el_b) && m.threshold == threshold) return true;
  m.tested = m_stamp;
  m.threshold = threshold;
  if (m.cell.holds(*m_field, threshold)) return true;
  const Pair_region g = pair_region(el_a, el_b);
  ++S.room_tests;
  m.dead = g.empty() || lowest_room(*m_field, threshold, g.lo, g.hi, m_p.gravity,
                                    tol::room_floor_resolution * m_inradius_min, &S.room_evaluations, &m.cell,
                                    -HUGE_VAL, &g.a, &g.b) == HUGE_VAL;
  if (m.dead) m.cell = {};
  return !m.dead;
}

template <class K>
bool Heuristic_packer<K>::pair_fits(int el_a, int el_b, Pair_room& m, Pair_scratch& S) {
  if (!(m.cap_tested > near_stamp(el_a) && m.cap_tested > near_stamp(el_b))) {
    m.cap_tested = m_stamp;
    ++S.clearance_tests;
    const Pair_region g = pair_region(el_a, el_b);
    m.cap = g.empty() ? -HUGE_VAL
                      : highest_clearance(*m_field, g.lo, g.hi, tol::pair_clearance_resolution * m_inradius_min,
                                          &S.room_evaluations, &g.a, &g.b);
  }
  // The margin, as the room tests' thresholds, far above the rounding of g.
  return !(m_inradius_q * (1 - 1e-9) > m.cap);
}

template <class K>
void Heuristic_packer<K>::settle(double bound, Polygon_entry& q) {
  const double size0 = q.cand.size;
  while (!m_heap.empty() && m_heap.top().h < bound) {
    const Point_entry e = m_heap.top();
    m_heap.pop();
    // Popped in height order: past the first valid point's tie band nothing can win
    // (density: in score order, the first valid point wins).
    if (m_has_best && (m_density || e.h > m_best_h + m_tie)) {
      m_heap = {};
      return;
    }
    if (m_has_best && !(e.t < m_best_t)) continue;
    ++m_out.stats.attempts;
    Vec2 c = e.c;
    instance(q.cand, c, m_tmp);
    // Queued pairs' points were tested in evaluate_pair, on the packing as it still is.
    if (!m_jobs_mode && blocked({m_tmp.data(), (int)m_tmp.size()}, c, q.cand.radius, e.a, e.b)) continue;
    const bool ok = certify(q.cand, c, e.a, e.b) && m_over.empty() && lid_ok(q.cand, c);
    if (ok) {
      if (!m_has_best) m_best_h = height(c);  // the band is measured from the lowest valid point
      m_has_best = true;
      m_best_t = across(c);
      m_best_c = c;
      m_best_size = q.cand.size;
      m_best_a = e.a;
      m_best_b = e.b;
    }
    if (q.cand.size != size0) q.cand.resize(size0);  // a repair may have shrunk it
  }
}

template <class K>
double Heuristic_packer<K>::density_score(Poly_view v, int el_a, int el_b, Incremental_spaces::Walk& w) const {
  const auto [ea, wa] = space_of(el_a);
  const auto [eb, wb] = space_of(el_b);
  m_spaces.set_polygon(v, w);
  return m_spaces.score(ea, m_spaces.touch(ea, wa, w), eb, m_spaces.touch(eb, wb, w), m_no_cut, w);
}

template <class K>
void Heuristic_packer<K>::add_source(int sid) {
  tier().queue.insert({key_of(sid), sid});
}

template <class K>
int Heuristic_packer<K>::tier_for(double inr) {
  if (!m_tiered) return 0;
  int k = 0;
  while (k + 1 < max_tiers && m_inradius_min * tier_factor(k + 1) <= inr) ++k;
  while (static_cast<int>(m_tiers.size()) <= k) {
    Tier t = m_tiers[0];  // its keys are lower bounds here too; each is refreshed on first use
    t.factor = tier_factor(static_cast<int>(m_tiers.size()));
    std::fill(t.pdirty.begin(), t.pdirty.end(), 1);
    std::fill(t.cdirty.begin(), t.cdirty.end(), 1);
    std::fill(t.pmemo.begin(), t.pmemo.end(), Room_memo{});
    std::fill(t.cmemo.begin(), t.cmemo.end(), Room_memo{});
    m_tiers.push_back(std::move(t));
    // Its floors, all dirty, are refreshed as its walks reach them (lazily: all of them
    // at once would be a search per source); those placements dirty from now on go to
    // its batches.
    if (m_eager) m_dirtied.emplace_back();
  }
  return k;
}

template <class K>
const std::vector<int>& Heuristic_packer<K>::live_partners(int sid, Vec2 c, double half, double r) {
  Partner_list& L = sid >= 0 ? m_partners[sid] : m_chunk_partners[-1 - sid];
  if (L.r >= r) return L.ids;
  const auto& ps = m_out.particles;
  const int el = sid >= 0 ? sid : wall_elem(m_chunks[-1 - sid].seg);  // as evaluate() pairs it
  // partner()'s distance test with the largest diameter to come: a superset of its pairs.
  const double rq = half + 2 * m_reach, threshold = room_threshold();
  L.ids.clear();
  L.r = std::max(r, rq + m_rmax);
  m_active.query(c, L.r, [&](int j) {
    if (j == sid || !m_pactive[j] || norm(ps.center[j] - c) > (rq + ps.radius[j]) * (1 + 1e-9)) return;
    const Pair_room* m = m_pair_room.find(pair_key(el, j));
    if (!(m && m->dead && threshold >= m->threshold)) L.ids.push_back(j);  // as pair_has_room's first test
  });
  return L.ids;
}

template <class K>
void Heuristic_packer<K>::stale_partners_near(int id) {
  // A source's list covers its centre's cells to within L.r <= its radius + 2 m_reach0 +
  // m_rmax, and its partners lie within its radius + 2 m_reach0 + theirs: a new particle
  // farther than that (per axis, a cell more) changes neither.
  const auto& ps = m_out.particles;
  const double r = (ps.radius[id] + 2 * m_rmax + 2 * m_reach0 + 2 * m_active.cell_size()) * (1 + 1e-6);
  m_active.query(ps.center[id], r, [&](int j) { m_partners[j].r = -1; });
  // A chunk's the same about its middle, a half length for its radius: the chunks whose
  // middles lie within that (per axis) times sqrt 2.
  chunks_near(ps.center[id], 1.5 * (r + m_chunk_half), [&](int, int k0, int k1) {
    for (int k = k0; k <= k1; ++k) m_chunk_partners[k].r = -1;
  });
}

template <class K>
void Heuristic_packer<K>::mark_dirty_near(Vec2 c, double r) {
  const auto& ps = m_out.particles;
  const double reach = r + 2 * m_reach;
  m_active.query(c, reach + m_rmax, [&](int j) {
    if (m_pactive[j] && norm(ps.center[j] - c) <= reach + ps.radius[j]) {
      mark_dirty(j);
      m_near_stamp_p[j] = m_stamp;
      if (m_density) m_space_next[j] = 0;
    }
  });
  chunks_near(c, reach, [&](int s, int k0, int k1) {
    m_near_stamp_s[s] = m_stamp;
    for (int k = k0; k <= k1; ++k) mark_dirty(-1 - k);
  });
}

template <class K>
template <class F>
void Heuristic_packer<K>::chunks_near(Vec2 c, double reach, F&& f) {
  near_segments(c, reach, m_near);
  for (int s : m_near) {
    const int k0 = m_seg_chunk[s], n = m_seg_chunk[s + 1] - k0;
    const Vec2 a = m_segs[s].a, t = m_segs[s].b - a;
    const double len = norm(t), u = dot(c - a, t) / len, w = reach + len / n;
    // Clamped in double first: a short segment far from c gives ratios beyond int.
    const int lo = static_cast<int>(std::clamp(std::floor((u - w) / len * n), 0.0, n - 1.0));
    const int hi = static_cast<int>(std::clamp(std::ceil((u + w) / len * n), 0.0, n - 1.0));
    f(s, k0 + lo, k0 + hi);
  }
}

template <class K>
double Heuristic_packer<K>::room_floor(int sid, Floor_counts& n) {
  // A polygon touching the source has its centroid within its circumradius of it: the
  // room counts only there (Room_near), not in the whole box around it. Gravity only:
  // density visits every source whatever its key, and a different key changes the order
  // in which a pair is found (wall first or particle first), which decides the order of
  // the two sources the polygon is linked to in its spaces.
  const double r = m_reach * (1 + 1e-9);
  Room_near near{{}, r, {}, 0};
  Vec2 wall[2];
  if (sid >= 0) {
    near = near_of(sid, r);
  } else {
    wall[0] = m_chunks[-1 - sid].a, wall[1] = m_chunks[-1 - sid].b;
    near.poly = {wall, 2};
    near.centre = 0.5 * (wall[0] + wall[1]), near.radius = 0.5 * norm(wall[1] - wall[0]) * (1 + 1e-12);
  }
  Vec2 lo, hi;
  bounding_box(near.poly, lo, hi);
  // The floor a tie band lower than found, so that the rounding of g never prunes a
  // valid centroid.
  const double threshold = room_threshold();
  Room_memo& memo = tier().memo(sid);
  const bool same_search = memo.threshold == threshold && memo.reach == m_reach;
  if (same_search && memo.cell.holds(*m_field, threshold)) {
    ++n.reuses;
    ++n.evaluations;
    return memo.floor;
  }
  ++n.sweeps;
  // The same box, threshold and resolution as last time: nothing below the last floor
  // can hold room now, so the search skips it (lowest_room's known_floor).
  const double f = lowest_room(*m_field, threshold, lo - Vec2{r, r}, hi + Vec2{r, r}, m_p.gravity,
                               tol::room_floor_resolution * m_inradius_min, &n.evaluations, &memo.cell,
                               same_search ? memo.found : -HUGE_VAL, m_density ? nullptr : &near);
  memo.threshold = threshold, memo.reach = m_reach, memo.floor = f - m_tie, memo.found = f;
  return f - m_tie;
}

template <class K>
void Heuristic_packer<K>::start_floors() {
  // The batch: the sources dirtied since the last one that are still queued, in key
  // order (the walk's), each once.
  auto& order = m_order;
  order.clear();
  for (int sid : m_dirtied[m_tier])
    if (tier().dirty(sid) && slot_of(sid) < 0 && key_of(sid) < HUGE_VAL) {
      slot_of(sid) = 0;  // taken (its slot below)
      order.push_back({key_of(sid), sid});
    }
  m_dirtied[m_tier].clear();
  std::sort(order.begin(), order.end());
  const std::size_t n = order.size();
  if (m_batch.cap < n) {
    m_batch.cap = std::max<std::size_t>(2 * n, 64);
    m_batch.state = std::make_unique<std::atomic<int>[]>(m_batch.cap);
  }
  m_batch.sid.resize(n);
  m_batch.floor.assign(n, 0);
  m_batch.counts.assign(n, Floor_counts{});
  for (std::size_t i = 0; i < n; ++i) {
    m_batch.sid[i] = order[i].second;
    slot_of(order[i].second) = static_cast<int>(i);
    m_batch.state[i].store(0, std::memory_order_relaxed);
  }
  if (n == 0) return;
  update_field();  // before the helper reads it
  m_helper_running = m_helper && n > 1;
  if (m_helper_running) m_helper->start();
}

template <class K>
void Heuristic_packer<K>::finish_floors(std::vector<std::pair<int, double>>& rekey) {
  const std::size_t n = m_batch.sid.size();
  // From the back: the helper takes the slots from the front, one at a time, so below the
  // first slot it holds (waited for) every slot is done. In order, the packer's thread
  // waited at the helper's slot while the slots after it were left to the helper too: at
  // 10^5 it computed none of them and spent a tenth of its time waiting.
  for (std::size_t i = n; i-- > 0;) complete_slot(i);
  if (m_helper_running) m_helper->wait();               // it reads nothing once this returns
  m_helper_running = false;
  for (std::size_t i = 0; i < n; ++i) {
    const int sid = m_batch.sid[i];
    add_counts(m_batch.counts[i]);
    slot_of(sid) = -1;
    tier().dirty(sid) = 0;
    if (m_batch.floor[i] > key_of(sid)) {
      rekey.push_back({sid, key_of(sid)});
      key_of(sid) = m_batch.floor[i];
    }
  }
  m_batch.sid.clear();
}

template <class K>
void Heuristic_packer<K>::mark_visited(int sid) {
  m_visited[sid] = m_stamp;
  if (m_density || !m_grid.dense()) return;
  int* head = m_visited_cells.insert(static_cast<std::uint64_t>(m_grid.dense_cell(m_out.particles.center[sid]))).first;
  // Newest (largest id) first, as the grid's own list: after node `at` (1-based; 0: the
  // head). The node is added before linking, so no reference into m_vnodes is held.
  int at = 0;
  for (int n = *head; n > 0 && m_vnodes[n - 1].first > sid; n = m_vnodes[n - 1].second) at = n;
  m_vnodes.push_back({sid, at ? m_vnodes[at - 1].second : *head});
  (at ? m_vnodes[at - 1].second : *head) = static_cast<int>(m_vnodes.size());
}

template <class K>
bool Heuristic_packer<K>::place_one(Polygon_entry& q) {
  ++m_stamp;
  m_visited_cells.clear();
  m_vnodes.clear();
  m_main.loci.used = m_second.loci.used = 0;
  m_pairs_done.clear();
  m_heap = {};
  m_has_best = false;
  m_jobs_mode = m_density || m_pair_tests;
  const double D = q.diameter;
  const auto& ps = m_out.particles;
  std::vector<std::pair<int, double>> rekey;  // (source, old key): re-queued after the walk
  long visits = 0;
  if (m_eager) start_floors();
  for (auto it = tier().queue.begin(); it != tier().queue.end(); ++it) {
    // --time-limit inside a polygon too: with many wall chunks (a long thin domain) one
    // polygon's walk may take long. The polygon is then neither placed nor discarded.
    if ((++visits & 255) == 0 && out_of_time(m_t0)) {
      m_out.stats.time_limited = true;
      break;
    }
    const int sid = it->second;
    double key = it->first;
    if (m_has_best && key > m_best_h + m_tie) break;
    char& dirty = tier().dirty(sid);
    // A source in the batch keeps its old key (a lower bound) through this walk.
    if (dirty && !(m_eager && slot_of(sid) >= 0)) {
      dirty = 0;
      const double f = floor_in_walk(sid);
      if (f > key) {
        rekey.push_back({sid, key});
        key_of(sid) = f;
        if (f == HUGE_VAL || (m_has_best && f > m_best_h + m_tie)) continue;
        key = f;
      }
    }
    // Density: a particle whose spaces are all smaller than any polygon to come is
    // retired (Torres's test; spaces only shrink; only where every hole is convex, see
    // m_space_retire). Tested when a polygon was
    // placed near it or the smallest area to come changed since its last test, else
    // every few polygons: a polygon touching a source lies in one of its spaces, so a
    // source retired late only costs its pairs' candidates, none of them valid, and the
    // packing is the same (its cycles' areas are a walk up a treap per arc).
    if (m_space_retire && sid >= 0 && space_test_due(sid) && m_spaces.largest_adjacent(m_part_elem[sid]) < m_area_min) {
      if (key_of(sid) == it->first) rekey.push_back({sid, it->first});  // else queued for rekeying above
      key_of(sid) = HUGE_VAL;
      continue;
    }
    if (!m_jobs_mode) settle(it->first, q);  // every source from here on has a key >= this one
    if (m_has_best && key > m_best_h + m_tie) continue;
    ++m_out.stats.sources_visited;

    if (sid >= 0) {
      mark_visited(sid);
      const Vec2 c = ps.center[sid];
      const double rq = ps.radius[sid] + D;
      // Gravity: a pair of particles waits for the later of the two in key order: a
      // valid point touching j lies at or above j's key, and the walk reaches j before
      // it passes that key, or never needs it. Walls pair at once. Density visits every
      // source and pairs at once: the order in which a point touching three elements is
      // found decides which two the polygon is linked to (its spaces).
      auto partner = [&](int j) {  // j visited already, or density
        if (j == sid || !m_pactive[j]) return;
        if (norm(ps.center[j] - c) > (rq + ps.radius[j]) * (1 + 1e-9)) return;
        evaluate(sid, j, q);
      };
      if (!m_density && m_grid.dense()) {  // the visited ones, in the grid's order
        m_grid.dense_cells(c, rq + m_rmax, [&](std::int64_t k) {
          if (const int* head = m_visited_cells.find(static_cast<std::uint64_t>(k)))
            for (int n = *head; n > 0; n = m_vnodes[n - 1].second) partner(m_vnodes[n - 1].first);
        });
      } else {
        partners_of(sid, c, ps.radius[sid], rq + m_rmax, [&](int j) {
          if (m_density || m_visited[j] == m_stamp) partner(j);
        });
      }
      if (!m_walls_far[sid]) {
        near_segments(c, rq, m_near);
        for (int s : m_near)
          if (m_seg_active[s]) evaluate(sid, wall_elem(s), q);
      }
    } else {
      const Chunk& ch = m_chunks[-1 - sid];
      const Vec2 mid = 0.5 * (ch.a + ch.b);
      const double half = 0.5 * norm(ch.b - ch.a), rq = half + D;
      auto partner = [&](int j) {
        if (!m_pactive[j]) return;
        if (norm(ps.center[j] - mid) > (rq + ps.radius[j]) * (1 + 1e-9)) return;
        evaluate(wall_elem(ch.seg), j, q);
      };
      partners_of(sid, mid, half, rq + m_rmax, partner);
      near_segments(mid, rq, m_near);
      for (int s : m_near)
        if (s != ch.seg && m_seg_active[s]) evaluate(wall_elem(ch.seg), wall_elem(s), q);
    }
  }
  if (m_jobs_mode) {
    if (m_eager) finish_floors(rekey);  // gravity: the helper's batch first, then the pairs
    if (m_out.stats.time_limited) m_jobs.clear();
    else evaluate_jobs(q);
  }
  if (!m_out.stats.time_limited) settle(HUGE_VAL, q);
  if (m_eager && !m_jobs_mode) finish_floors(rekey);
  flush(m_main);  // once per polygon, not per pair
  flush(m_second);
  for (const auto& [sid, old] : rekey) {
    tier().queue.erase({old, sid});
    if (key_of(sid) == HUGE_VAL) {  // no room near it: retired here and in the tiers above
      for (std::size_t k = m_tier + 1; k < m_tiers.size(); ++k) {
        double& key = m_tiers[k].key(sid);
        m_tiers[k].queue.erase({key, sid});
        key = HUGE_VAL;
      }
      if (m_tier > 0) continue;
      ++m_out.stats.deactivated;  // in tier 0: no source at all
      if (sid >= 0) {
        m_pactive[sid] = 0;
        m_active.remove(sid, ps.center[sid]);
      }
      else {
        m_chunks[-1 - sid].active = false;
        --m_seg_active[m_chunks[-1 - sid].seg];
      }
      continue;
    }
    add_source(sid);
  }
  if (!m_has_best || m_out.stats.time_limited) return false;
  q.cand.resize(m_best_size);
  instance(q.cand, m_best_c, m_tmp);
  const bool fitted = m_best_a <= -10 || m_best_b <= -10;
  if (m_density) {  // link the polygon to its two sources (Torres §3.3)
    const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
    const auto [ea, wa] = space_of(m_best_a);
    const auto [eb, wb] = space_of(m_best_b);
    Incremental_spaces::Walk& w = m_main.walk;
    m_spaces.set_polygon(v, w);
    m_part_elem.push_back(m_spaces.insert(ea, m_spaces.touch(ea, wa, w), eb, m_spaces.touch(eb, wb, w), w));
  }
  m_out.sources.push_back({m_best_a <= -10 ? -1 - wall_of(m_best_a) : m_best_a,
                           m_best_b <= -10 ? -1 - wall_of(m_best_b) : m_best_b});
  accept(q.cand, m_best_c, fitted);
  const int id = static_cast<int>(ps.count()) - 1;
  double lowest = HUGE_VAL;
  for (const Vec2& v : m_tmp) lowest = std::min(lowest, height(v));
  m_pactive.push_back(1);
  m_active.insert(id, ps.center[id]);
  if (m_lists) {
    m_partners.emplace_back();
    stale_partners_near(id);
  }
  if (m_density) {
    m_space_next.push_back(0);
    m_space_amin.push_back(-1);
  }
  m_visited.push_back(0);
  {
    // A margin for the distance's rounding (of the coordinates' magnitude too).
    const double reach = ps.radius[id] + 2 * m_reach, margin = 1e-9 * (reach + m_dom_mag);
    m_walls_far.push_back(m_loc->distance(ps.center[id], 2 * reach) > reach + margin);
  }
  m_near_stamp_p.push_back(0);
  for (Tier& t : m_tiers) {
    t.pkey.push_back(lowest - m_reach - m_tie);
    t.pdirty.push_back(1);
    t.pmemo.emplace_back();
  }
  m_pslot.push_back(-1);
  if (m_eager)
    for (auto& d : m_dirtied) d.push_back(id);
  mark_dirty_near(m_best_c, q.cand.radius);
  for (Tier& t : m_tiers) t.queue.insert({t.pkey.back(), id});
  return true;
}

template <class K>
Packing Heuristic_packer<K>::run() {
  m_t0 = std::chrono::steady_clock::now();
  this->init_engine();
  m_active = m_grid;  // empty, the same cells
  Vec2 lo, hi;
  m_dom.bbox(lo, hi);
  m_tie = 1e-9 * std::max(m_dom_mag, norm(hi - lo));
  // Layers (Torres §4.3): one list each, the container's top rising by each height.
  std::vector<Layer_params> layers = m_p.layers;
  if (layers.empty()) layers.push_back({m_p.particles, 0, 0});
  double h0 = HUGE_VAL;
  for (const auto& s : m_segs) h0 = std::min({h0, height(s.a), height(s.b)});
  // Walls in chunks of at most 2 R_max.
  double rmax = 0;
  for (const auto& L : layers) rmax = std::max(rmax, Particle_source(L.particles, 0).max_radius());
  m_seg_active.assign(m_segs.size(), 0);
  m_space_retire = m_density;
  for (const Region& rg : m_dom.regions)
    for (const Ring& h : rg.holes) {
      const std::vector<Vec2> ccw(h.rbegin(), h.rend());  // holes are CW
      m_space_retire = m_space_retire && is_strictly_convex_ccw({ccw.data(), static_cast<int>(ccw.size())});
    }
  m_near_stamp_s.assign(m_segs.size(), 0);
  m_tiers.assign(1, Tier{});
  m_tier = 0;
  for (std::size_t s = 0; s < m_segs.size(); ++s) {
    m_seg_chunk.push_back(static_cast<int>(m_chunks.size()));
    const Vec2 a = m_segs[s].a, b = m_segs[s].b;
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / (2 * rmax))));
    for (int k = 0; k < n; ++k) {
      const Vec2 p = a + (static_cast<double>(k) / n) * (b - a), r = a + (static_cast<double>(k + 1) / n) * (b - a);
      // The rounded chunk ends are off the line by ulps: the key is lowered by a margin.
      const double key = std::min(height(p), height(r)) - rmax - m_tie;
      m_chunks.push_back({static_cast<int>(s), p, r, true});
      tier().ckey.push_back(key);
      tier().cdirty.push_back(1);
      tier().cmemo.emplace_back();
      ++m_seg_active[s];
    }
  }
  m_seg_chunk.push_back(static_cast<int>(m_chunks.size()));
  for (std::size_t k = 0; k < m_chunks.size(); ++k) add_source(-1 - static_cast<int>(k));
  for (const Chunk& ch : m_chunks) m_chunk_half = std::max(m_chunk_half, 0.5 * norm(ch.b - ch.a));
  m_chunk_partners.assign(m_chunks.size(), {});
  m_lists = m_density && m_p.partner_lists && m_active.dense();
  m_field = std::make_unique<Clearance_field>(*m_loc, 2 * rmax);
  if (m_density) {  // the rings in Domain::segments() order
    m_spaces = Incremental_spaces(0.5 * (lo + hi), norm(hi - lo));
    m_no_cut = m_dom.area();
    for (const Region& rg : m_dom.regions)
      for (std::size_t k = 0; k <= rg.holes.size(); ++k) {
        const Ring& r = k == 0 ? rg.outer : rg.holes[k - 1];
        const int e = m_spaces.add_ring(r);
        for (std::size_t i = 0; i < r.size(); ++i) m_seg_elem.push_back({e, static_cast<int>(i)});
      }
  }

  double lid = h0;
  // The lists, one per layer: drawn until their area reaches the layer's share of the
  // container (the domain, or the layer's band of it), or max_particles in all. A first
  // pass finds their lengths and, over all of them in order, the smallest inradius and
  // the largest circumradius still to come (suffix minima and maxima): the room floors
  // must hold for every later layer's polygons too.
  const bool layered = !m_p.layers.empty();
  std::vector<std::size_t> length(layers.size());
  std::vector<float> inr_suffix, reach_suffix, area_suffix;
  {
    double top = lid;
    for (std::size_t li = 0; li < layers.size(); ++li) {
      top += layers[li].height;
      const double target = layered ? band_area(m_dom, m_p.gravity, top - layers[li].height, top)
                                    : (m_p.list_area > 0 ? m_p.list_area : m_dom.area());
      Particle_source src(layers[li].particles, m_p.seed + 1000003ull * li);
      Candidate c;
      double area = 0;
      while (area < target && static_cast<long>(inr_suffix.size()) < m_p.max_particles) {
        src.next(c);
        area += polygon_area(c.view());
        inr_suffix.push_back(static_cast<float>(inradius_about(c.view())));
        area_suffix.push_back(static_cast<float>(polygon_area(c.view())));
        reach_suffix.push_back(static_cast<float>(c.radius));
        ++length[li];
      }
    }
    if (!inr_suffix.empty()) {
      const auto [lo_inr, hi_inr] = std::minmax_element(inr_suffix.begin(), inr_suffix.end());
      m_tiered = !m_density && *hi_inr >= tier_span * *lo_inr;
    }
    m_eager = !m_density;
    if (m_eager) {
      m_cslot.assign(m_chunks.size(), -1);
      m_dirtied.assign(1, {});
      for (std::size_t k = 0; k < m_chunks.size(); ++k) m_dirtied[0].push_back(-1 - static_cast<int>(k));
    }
    // The idle core: gravity's room floors, density's pairs.
    if (m_p.helper_thread && std::thread::hardware_concurrency() >= 2)
      m_helper = std::make_unique<Helper_thread>([this] {
        if (m_helper_on_jobs.load(std::memory_order_relaxed)) return run_jobs(m_second);
        for (std::size_t i = 0; i < m_batch.sid.size(); ++i)
          if (claim(i)) compute_slot(i);
      });
    for (std::size_t i = inr_suffix.size(); i-- > 1;) {
      inr_suffix[i - 1] = std::min(inr_suffix[i - 1], inr_suffix[i]);
      area_suffix[i - 1] = std::min(area_suffix[i - 1], area_suffix[i]);
      reach_suffix[i - 1] = std::max(reach_suffix[i - 1], reach_suffix[i]);
    }
  }
  m_out.stats.list_polygons = static_cast<long>(inr_suffix.size());
  if (!reach_suffix.empty()) m_reach0 = std::nextafter(reach_suffix[0], HUGE_VALF);  // as m_reach below
  std::size_t next = 0;  // the list entry, over all layers
  for (std::size_t li = 0; li < layers.size() && !m_out.stats.time_limited; ++li) {
    const Layer_params& L = layers[li];
    if (layered) {
      if (m_p.confine) m_floor = lid;
      lid += L.height;
      m_lid = lid;
    }
    Particle_source src(L.particles, m_p.seed + 1000003ull * li);
    Polygon_entry q;
    for (std::size_t i = 0; i < length[li]; ++i, ++next) {
      if (out_of_time(m_t0)) {  // per polygon: one may take milliseconds (density, fine curved walls)
        m_out.stats.time_limited = true;
        break;
      }
      src.next(q.cand);
      q.cand.shape += L.shape_offset;
      q.diameter = 2 * q.cand.radius;
      // Rounded down to float: still a lower bound (inradius) / raised (reach).
      m_inradius_min = std::nextafter(inr_suffix[next], 0.0f);
      m_area_min = std::nextafter(area_suffix[next], 0.0f) * (1 - 1e-9);
      m_reach = std::nextafter(reach_suffix[next], HUGE_VALF);
      // Its own inradius, less far more than a rounding repair's shrinking (< 4e-9).
      m_inradius_q = inradius_about(q.cand.view()) * (1 - 1e-8);
      m_tier = tier_for(m_inradius_q);
      const bool placed = place_one(q);
      m_pair_tests = !m_density && !placed;
      if (!placed) {
        if (m_out.stats.time_limited) break;
        ++m_out.stats.discarded;
      }
    }
  }
  m_out.stats.key_tiers = static_cast<long>(m_tiers.size());
  m_out.stats.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_t0).count();
  return std::move(m_out);
}

}  // namespace afpack::detail
