#include "afpack/stats/empty_disc.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <thread>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace afpack {

// Signed distance from q to the convex CCW polygon p: minus the distance to its
// boundary inside (the nearest edge line), the distance to it outside. 1-Lipschitz, so
// cells deep inside a particle are pruned by it as well as empty ones are found.
double signed_polygon_distance(Vec2 q, Poly_view p) {
  // Outside, the nearest point lies on an edge that faces q (q strictly right of it):
  // only those are measured.
  bool inside = true;
  double best = HUGE_VAL;
  for (int i = 0; i < p.n; ++i) {
    const Vec2 a = p[i], t = p[next_index(i, p.n)] - a;
    if (!(cross(t, q - a) < 0)) continue;
    inside = false;  // t != 0 here (a zero edge has cross 0)
    best = std::min(best, norm2(q - nearest_on_segment(q, a, p[next_index(i, p.n)])));
  }
  if (!inside) return std::sqrt(best);
  double depth2 = HUGE_VAL;  // squared distance to the nearest edge line
  for (int i = 0; i < p.n; ++i) {
    const Vec2 t = p[next_index(i, p.n)] - p[i];
    const double c = cross(t, q - p[i]), l2 = norm2(t);
    if (l2 > 0) depth2 = std::min(depth2, c * c / l2);
  }
  return -std::sqrt(depth2);
}

namespace {

// q in the closed convex CCW polygon p (the sign of signed_polygon_distance, without
// its divisions).
bool in_convex(Vec2 q, Poly_view p) {
  for (int i = 0; i < p.n; ++i)
    if (cross(p[next_index(i, p.n)] - p[i], q - p[i]) < 0) return false;
  return true;
}

struct Cell {
  Vec2 c;
  double half;  // half side
  double g;     // clearance value at c (>= true g)
  double ub;    // upper bound of g over the cell
  int j;        // the particle nearest its centre (-1: none or the boundary), a hint for its children
  int block = -1;  // find_room: the block (room_blocks) it lies in, -1 when searched from the root
  bool pending = false;  // lowest_room: g and ub not evaluated yet (j: the parent's hint)
  double key = 0;        // lowest_room: its lowest corner along gravity (the heap's order)
  double upper() const { return ub; }
  bool operator<(const Cell& o) const {  // max-heap on the upper bound, then position
    if (upper() != o.upper()) return upper() < o.upper();
    if (c.x != o.c.x) return c.x > o.c.x;
    return c.y > o.c.y;
  }
};

// Root square over the domain's bounding box.
void root_square(const Clearance_field& f, Vec2& c, double& half) {
  Vec2 lo, hi;
  f.locator().domain().bbox(lo, hi);
  half = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) * (1 + 1e-12);
  c = 0.5 * (lo + hi);
}
// The centre of child k of the square (c, half): the one rule every search uses, so that
// cells reached by different paths (rounds, restarts, the root) are the same doubles.
Vec2 child_centre(Vec2 c, double half, int k) {
  const double h = 0.5 * half;
  return {c.x + (k & 1 ? h : -h), c.y + (k & 2 ? h : -h)};
}
// A square's column and row among the 2^level x 2^level of its level: child k of (ix, iy)
// is (2 ix + k & 1, 2 iy + k >> 1 & 1), and a block's id is row * 2^level + column. The one
// numbering room_blocks and the search at the end share.
struct Square_index {
  int ix = 0, iy = 0;
  Square_index child(int k) const { return {2 * ix + (k & 1), 2 * iy + (k >> 1 & 1)}; }
  int block(int level) const { return (iy << level) + ix; }
};
Cell root(const Clearance_field& f) {
  Vec2 c;
  double half;
  root_square(f, c, half);
  double g;
  int j = -1;
  const double ub = f.cell_bound(c, half, -HUGE_VAL, g, j);
  return {c, half, g, ub, j};
}

double margin(const Clearance_field& f) {
  Vec2 lo, hi;
  f.locator().domain().bbox(lo, hi);
  return 1e-12 * std::max({std::fabs(lo.x), std::fabs(lo.y), std::fabs(hi.x), std::fabs(hi.y), f.locator().diameter()});
}

}  // namespace

Clearance_field::Clearance_field(const Domain_locator& loc, double cell) : m_loc(loc) {
  Vec2 lo, hi;
  loc.domain().bbox(lo, hi);
  m_grid.init(lo, hi, cell, std::int64_t(1) << 22);
}

void Clearance_field::update(const Obstacles& obs) {
  for (std::size_t i = m_obs.n; i < obs.n; ++i) {
    m_grid.insert(static_cast<int>(i), obs.centre[i]);
    m_rmax = std::max(m_rmax, static_cast<double>(obs.radius[i]));
  }
  m_obs = obs;
}

double Clearance_field::eval(Vec2 q, double stop_below) const {
  int nearest = -1;
  return eval(q, stop_below, nearest);
}

// Two bounds, the smaller wins: Lipschitz, g(centre) + half-diagonal; and convexity:
// g <= sd_j for any particle j, and sd_j (signed distance to a convex set) is convex,
// so its maximum over the square is at a corner. The latter prunes cells that the
// nearest particle nearly covers, which the Lipschitz bound cannot; it is computed only
// when the Lipschitz bound does not already prune (g >= stop_below).
// With prune_at, a corner's distance to j's nearest vertex (>= sd_j, no division) is
// tried first: when all four are below prune_at the cell is pruned on them; otherwise
// the exact corner distances decide, so the prune decision is the same either way.
double Clearance_field::cell_bound(Vec2 q, double half, double stop_below, double& g, int& j, double prune_at,
                                   double cap) const {
  g = eval(q, stop_below, j, cap);
  double ub = g + half * std::sqrt(2.0) * (1 + 1e-15);
  if (j >= 0 && g >= stop_below && (prune_at == HUGE_VAL || !(ub < prune_at))) {
    const Poly_view p = m_obs.poly(j);
    auto corner = [&](int k) { return Vec2{q.x + (k & 1 ? half : -half), q.y + (k & 2 ? half : -half)}; };
    if (prune_at < HUGE_VAL) {
      double worst2 = 0;  // the largest over the corners of the squared nearest-vertex distance
      for (int k = 0; k < 4; ++k) {
        const Vec2 c = corner(k);
        double d2 = HUGE_VAL;
        for (int i = 0; i < p.n; ++i) d2 = std::min(d2, norm2(c - p[i]));
        worst2 = std::max(worst2, d2);
      }
      const double m = std::sqrt(worst2) * (1 + 1e-15);
      const double bound = m + 1e-13 * (m + half);
      if (bound < prune_at) return std::min(ub, bound);
    }
    double m = -HUGE_VAL;
    for (int k = 0; k < 4 && m < ub; ++k) m = std::max(m, signed_polygon_distance(corner(k), p));
    // Rounding of the corner distances: a relative margin far above double's error.
    ub = std::min(ub, m + 1e-13 * (std::fabs(m) + half));
  }
  return ub;
}

double Clearance_field::eval(Vec2 q, double stop_below, int& nearest, double cap) const {
  // A hint (the parent cell's particle) is tried first: a child's centre usually lies
  // in the same particle, found without a grid query.
  const int hint = nearest;
  nearest = -1;
  const int s = m_loc.side(q);
  if (s == 0) return 0;
  // Outside: minus the distance to the boundary, capped (a value >= the true g).
  if (s < 0) return -m_loc.distance(q, 4 * m_rmax + m_loc.grid().index().side());
  if (m_obs.n > 0) {
    // Most points lie inside a particle, whose centre is then within its radius: that
    // particle alone gives g (particles do not overlap), so look for it first.
    // With stop_below > 0, 0 will do for a point in a particle (it is >= g and below
    // stop_below): its depth is not needed.
    double inside = 1;
    const bool depth_needed = !(stop_below > 0);
    auto test = [&](int j) {
      if (inside <= 0) return;
      const double r = m_obs.radius[j];
      if (norm2(q - m_obs.centre[j]) > r * r) return;
      if (!depth_needed) {
        if (in_convex(q, m_obs.poly(j))) inside = 0, nearest = j;
        return;
      }
      const double d = signed_polygon_distance(q, m_obs.poly(j));
      if (d <= 0) {
        inside = d;
        nearest = j;
      }
    };
    if (hint >= 0 && static_cast<std::size_t>(hint) < m_obs.n) test(hint);
    if (inside > 0) m_grid.query(q, m_rmax, test);
    if (inside <= 0) return inside;
  }
  // Outside every particle: the nearest particle or boundary, searched in growing boxes
  // (a few), then by the R-tree.
  // Callers that only compare g with cap need no box wider than cap to tell g >= cap.
  const double lim0 = std::min(m_rmax > 0 ? 2 * m_rmax : m_loc.grid().index().side() / 2, cap > 0 ? cap : HUGE_VAL);
  double lim = lim0;
  for (;;) {
    // Far from every particle (a sparse packing) a box would scan mostly empty cells:
    // the R-tree's nearest-neighbour search is then cheaper (fuzz_scene: 30 particles in
    // a 910 x 300 box spent 0.7 ms per evaluation under ASan scanning empty cells).
    if (lim > 64 * lim0 || m_grid.box_cells(q, lim + m_rmax) > 4.0 * static_cast<double>(m_obs.n) + 64)
      return far_eval(q, nearest);
    double best = lim;
    bool done = false;
    if (m_obs.n > 0)
      m_grid.query(q, best + m_rmax, [&](int j) {
        if (done) return;
        const double reach = best + m_obs.radius[j];
        if (norm2(q - m_obs.centre[j]) >= reach * reach) return;
        const double d = signed_polygon_distance(q, m_obs.poly(j));
        if (d < best) {
          best = d;
          nearest = j;
        }
        if (best < stop_below) done = true;
      });
    if (done) return best;
    const double db = m_loc.distance(q, best);
    if (db < best) {
      best = db;
      nearest = -1;  // the boundary is nearest
    }
    // best >= lim: nothing nearer than lim, so g >= lim; past the cap that is all we need.
    if (best < lim || lim >= m_loc.diameter() || best >= cap) return best;
    lim *= 4;
  }
}

struct Clearance_field::Far_index {
  using Point = boost::geometry::model::point<double, 2, boost::geometry::cs::cartesian>;
  using Value = std::pair<Point, int>;
  boost::geometry::index::rtree<Value, boost::geometry::index::rstar<16>> tree;
};

double Clearance_field::far_eval(Vec2 q, int& nearest) const {
  std::shared_ptr<Far_index> far;
  {
    std::lock_guard<std::mutex> lock(m_far_mutex);
    if (!m_far || m_far_n != m_obs.n) {
      std::vector<Far_index::Value> v;
      v.reserve(m_obs.n);
      for (std::size_t i = 0; i < m_obs.n; ++i)
        v.push_back({Far_index::Point(m_obs.centre[i].x, m_obs.centre[i].y), static_cast<int>(i)});
      m_far = std::make_shared<Far_index>(Far_index{decltype(Far_index::tree)(v.begin(), v.end())});  // bulk load
      m_far_n = m_obs.n;
    }
    far = m_far;
  }
  nearest = -1;
  double best = m_loc.distance(q, HUGE_VAL);
  namespace bgi = boost::geometry::index;
  // The k nearest centres; if the k-th could still hold a nearer particle, 4k.
  std::vector<Far_index::Value> near;
  for (std::size_t k = 4;; k *= 4) {
    near.clear();
    far->tree.query(bgi::nearest(Far_index::Point(q.x, q.y), static_cast<unsigned>(std::min(k, m_obs.n))),
                    std::back_inserter(near));
    double farthest = 0;
    for (const auto& v : near) {
      const double dc = norm(q - m_obs.centre[v.second]);
      farthest = std::max(farthest, dc);
      if (dc - m_obs.radius[v.second] >= best) continue;
      const double d = signed_polygon_distance(q, m_obs.poly(static_cast<std::size_t>(v.second)));
      if (d < best || (d == best && v.second < nearest)) {
        best = d;
        nearest = v.second;
      }
    }
    // Every centre not returned is at least `farthest` away.
    if (near.size() >= m_obs.n || farthest - m_rmax >= best) return best;
  }
}

Empty_disc largest_empty_disc(const Clearance_field& f, double tolerance, long max_evaluations) {
  const double eps = margin(f);
  tolerance = std::max(tolerance, 16 * eps);
  // One search: its best (radius, centre), and the largest bound left unrefined.
  struct Best {
    double radius = 0, upper = 0;
    Vec2 centre;
    long evaluations = 0;
    bool capped = false;
  };
  // Each thread gets half the budget, shared among its blocks; each block's work is its
  // own, so where the search stops does not depend on timing.
  const long budget = max_evaluations < 0 ? -1 : std::max(1L, max_evaluations / 2);
  auto consider = [](Best& b, const Cell& c) {
    if (c.g > b.radius) {
      b.radius = c.g;
      b.centre = c.c;
    }
  };
  auto children = [&](const Cell& top, Best& b, auto&& push) {
    const double h = 0.5 * top.half;
    for (int k = 0; k < 4; ++k) {
      const Vec2 c = child_centre(top.c, top.half, k);
      // Below radius - half-diagonal a child can neither raise the radius nor survive.
      double g;
      int j = top.j;
      const double ub = f.cell_bound(c, h, b.radius - h * std::sqrt(2.0) * (1 + 1e-15), g, j);
      const Cell ch{c, h, g, ub, j};
      ++b.evaluations;
      consider(b, ch);
      if (ch.upper() > b.radius + tolerance) push(ch);
      else b.upper = std::max(b.upper, ch.upper());  // pruned: its bound still counts
    }
  };
  // Best-first within one block, carrying the best found so far: a small queue per
  // block instead of one over the whole domain (cache-friendly at millions of cells).
  // Past the budget a cell is not refined: its bound (the queue's largest) is recorded,
  // so the bounds stay certified, only wider than the tolerance.
  long per_block = -1;  // each block's share of the budget, set once the blocks are known
  auto block = [&](const Cell& c0, Best& b) {
    const long start = b.evaluations;
    std::priority_queue<Cell> q;
    if (c0.upper() > b.radius + tolerance) q.push(c0);
    else b.upper = std::max(b.upper, c0.upper());
    while (!q.empty()) {
      const Cell top = q.top();
      if (top.upper() <= b.radius + tolerance) break;
      if (per_block >= 0 && b.evaluations - start >= per_block) {
        b.capped = true;
        break;
      }
      q.pop();
      children(top, b, [&](const Cell& ch) { q.push(ch); });
    }
    if (!q.empty()) b.upper = std::max(b.upper, q.top().upper());
  };
  // Blocks: the cells of the first level with at least 256, by level from the root.
  Best main;
  std::vector<Cell> level{root(f)};
  main.evaluations = 1;
  consider(main, level[0]);
  while (!level.empty() && level.size() < 256) {
    std::vector<Cell> next;
    for (const Cell& c : level)
      if (c.upper() > main.radius + tolerance) children(c, main, [&](const Cell& ch) { next.push_back(ch); });
      else main.upper = std::max(main.upper, c.upper());
    level.swap(next);
  }
  // Two threads, odd and even blocks, each in order with its own best: deterministic.
  // A share of the budget per block, so that a ridge in one block leaves the others
  // refined (their bounds tight) rather than unvisited.
  if (budget >= 0) per_block = std::max(64L, 2 * budget / std::max<long>(1, static_cast<long>(level.size())));
  Best other = main;
  other.evaluations = 0;
  {
    std::thread t([&] {
      for (std::size_t i = 1; i < level.size(); i += 2) block(level[i], other);
    });
    for (std::size_t i = 0; i < level.size(); i += 2) block(level[i], main);
    t.join();
  }
  const Best& w = other.radius > main.radius ? other : main;
  Empty_disc r;
  r.radius = w.radius;
  r.centre = w.centre;
  r.evaluations = main.evaluations + other.evaluations;
  r.converged = !main.capped && !other.capped;
  // Every cell was refined or pruned with its bound recorded; pruning used a best <=
  // the final radius, so the largest recorded bound is <= radius + tolerance.
  r.upper = std::max({main.upper, other.upper, r.radius}) + eps;
  r.radius = std::max(0.0, r.radius - eps);
  return r;
}

bool Room_witness::holds(const Clearance_field& f, double threshold) const {
  if (half < 0) return false;
  double g;
  int j = -1;
  // Capped at the threshold as in lowest_room: only "below it?" is asked.
  return !(f.cell_bound(centre, half, threshold - half * std::sqrt(2.0) * (1 + 1e-15), g, j, threshold, threshold) <
           threshold);
}

namespace {
// The square of centre p and half side h lies wholly beyond reach of n (distance is
// 1-Lipschitz; a relative margin for rounding).
bool beyond(const Room_near& n, Vec2 p, double h) {
  // The disc around the polygon first: most cells are decided by it alone.
  const double dc = norm(p - n.centre), hd = h * std::sqrt(2.0), lim = n.reach * (1 + 1e-12);
  if (dc - n.radius - hd > lim) return true;
  return dc + hd > lim && signed_polygon_distance(p, n.poly) - hd > lim;
}
}  // namespace

double lowest_room(const Clearance_field& f, double threshold, Vec2 lo, Vec2 hi, Vec2 down, double resolution,
                   long* evaluations, Room_witness* witness, double known_floor, const Room_near* near,
                   const Room_near* near2) {
  const double spread = std::fabs(down.x) + std::fabs(down.y);
  auto low = [&](const Cell& c) { return -dot(c.c, down) - c.half * spread; };
  auto later = [](const Cell& a, const Cell& b) {  // min-heap on the lowest corner
    if (a.key != b.key) return a.key > b.key;
    return a.c.x != b.c.x ? a.c.x > b.c.x : a.c.y > b.c.y;
  };
  // A heap over a reused vector: one search per source visit, no allocation each.
  struct Heap {
    std::vector<Cell>& v;
    decltype(later) cmp;
    bool empty() const { return v.empty(); }
    const Cell& top() const { return v.front(); }
    void push(const Cell& c) {
      v.push_back(c);
      std::push_heap(v.begin(), v.end(), cmp);
    }
    void pop() {
      std::pop_heap(v.begin(), v.end(), cmp);
      v.pop_back();
    }
  };
  thread_local std::vector<Cell> storage;
  storage.clear();
  Heap q{storage, later};
  const double half = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) * (1 + 1e-12);
  double g;
  int j = -1;
  const Vec2 c = 0.5 * (lo + hi);
  const double ub = f.cell_bound(c, half, -HUGE_VAL, g, j);
  Cell root{c, half, g, ub, j};
  root.key = low(root);
  q.push(root);
  long evals = 1;
  double result = HUGE_VAL;
  // The heap's order is geometric (the lowest corner), so a cell is evaluated only when
  // it is popped: the cells left in the heap when the lowest room is found (most of the
  // children pushed) are never evaluated. The cells popped, their bounds and the result
  // are those of evaluating every child when pushed.
  Cell cell;
  bool have = false;  // `cell` is the next to process, taken without a push and a pop
  while (have || !q.empty()) {
    if (!have) {
      cell = q.top();
      q.pop();
    }
    have = false;
    if (cell.pending) {
      // Capped at the threshold: a cell whose centre clears it is kept whatever g is there.
      cell.ub = f.cell_bound(cell.c, cell.half, threshold - cell.half * std::sqrt(2.0) * (1 + 1e-15), cell.g, cell.j,
                             threshold, threshold);
      ++evals;
    }
    if (cell.upper() < threshold) continue;
    if (cell.half <= resolution) {
      result = low(cell);
      if (witness) *witness = {cell.c, cell.half};
      break;
    }
    const double h = 0.5 * cell.half;
    Cell kids[4];
    int nk = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec2 p = child_centre(cell.c, cell.half, k);
      if (-dot(p, down) + h * spread < known_floor) continue;  // wholly below: pruned before
      if ((near && beyond(*near, p, h)) || (near2 && beyond(*near2, p, h))) continue;
      kids[nk] = Cell{p, h, NAN, NAN, cell.j};  // the parent's nearest particle: the child's hint
      kids[nk].pending = true;
      kids[nk].key = low(kids[nk]);
      ++nk;
    }
    // The first child in the heap's order goes next if it precedes the heap's top (the
    // pop would return it); the others are pushed.
    int first = -1;
    for (int k = 0; k < nk; ++k)
      if (first < 0 || later(kids[first], kids[k])) first = k;
    for (int k = 0; k < nk; ++k)
      if (k != first) q.push(kids[k]);
    if (first >= 0) {
      if (q.empty() || later(q.top(), kids[first])) {
        cell = kids[first];
        have = true;
      } else {
        q.push(kids[first]);
      }
    }
  }
  if (evaluations) *evaluations += evals;
  return result;
}

double highest_clearance(const Clearance_field& f, Vec2 lo, Vec2 hi, double resolution, long* evaluations,
                         const Room_near* near, const Room_near* near2) {
  // Best-first by the cells' upper bounds (Cell's order, a max-heap): the first cell
  // popped at the resolution has the largest bound of all cells left, and the cells
  // dropped lie beyond reach or below a clearance attained within reach.
  thread_local std::vector<Cell> heap;
  heap.clear();
  const double half = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) * (1 + 1e-12);
  Cell root{0.5 * (lo + hi), half, 0, 0, -1};
  root.ub = f.cell_bound(root.c, half, -HUGE_VAL, root.g, root.j);
  long evals = 1;
  heap.push_back(root);
  double attained = -HUGE_VAL;  // the largest g at a centre within reach (a lower bound of the maximum)
  auto within = [&](Vec2 p) { return !(near && beyond(*near, p, 0)) && !(near2 && beyond(*near2, p, 0)); };
  if (within(root.c)) attained = root.g;
  double result = -HUGE_VAL;  // no cell within reach: no point there at all
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end());
    const Cell cell = heap.back();
    heap.pop_back();
    if (cell.half <= resolution) {
      result = cell.ub;
      break;
    }
    const double h = 0.5 * cell.half;
    for (int k = 0; k < 4; ++k) {
      const Vec2 p = child_centre(cell.c, cell.half, k);
      if ((near && beyond(*near, p, h)) || (near2 && beyond(*near2, p, h))) continue;
      Cell kid{p, h, 0, 0, cell.j};
      kid.ub = f.cell_bound(p, h, -HUGE_VAL, kid.g, kid.j);
      ++evals;
      if (within(p)) attained = std::max(attained, kid.g);
      if (kid.ub < attained) continue;  // the maximum is at least `attained`, above anything here
      heap.push_back(kid);
      std::push_heap(heap.begin(), heap.end());
    }
  }
  // Every cell pruned: none within reach, or all below the clearance attained at a
  // centre within reach (the maximum, to rounding).
  if (result == -HUGE_VAL) result = attained;
  if (evaluations) *evaluations += evals;
  return result;
}

int room_block_level(const Clearance_field& f, double threshold) {
  Vec2 c;
  double half;
  root_square(f, c, half);
  int level = 0;
  while (level < 8 && half > 16 * threshold) {
    half *= 0.5;
    ++level;
  }
  return level;
}

std::vector<Room> room_blocks(const Clearance_field& f, int level) {
  struct Square {
    Vec2 c;
    double half;
    Square_index at;
  };
  std::vector<Square> sq(1);
  root_square(f, sq[0].c, sq[0].half);
  for (int l = 0; l < level; ++l) {
    std::vector<Square> next;
    for (const Square& s : sq)
      for (int k = 0; k < 4; ++k) next.push_back({child_centre(s.c, s.half, k), 0.5 * s.half, s.at.child(k)});
    sq.swap(next);
  }
  std::vector<Room> out;
  for (const Square& s : sq) out.push_back({s.c, 0, s.half, s.at.block(level)});
  return out;
}

std::vector<Room> find_room(const Clearance_field& f, double threshold, long* evaluations,
                            const std::vector<Room>* restart, Room_search_control* control) {
  const std::atomic<bool>* cancel = control ? control->cancel : nullptr;
  // Rounds need only know whether g >= threshold (their rooms are evaluated again):
  // empty space far from every particle is then not searched to its nearest one.
  const double cap = control && control->round ? threshold : HUGE_VAL;
  const double resolution = room_resolution * threshold;
  // One cell: room (kept, not refined), pruned, or its four children's centres handed to
  // child(p, half, k). Pruned cells stay pruned whatever the order, so subtrees are
  // independent and the result does not depend on how they are shared out.
  auto split = [&](const Cell& c, std::vector<Room>& out, auto&& child) {
    if (c.g >= threshold) {
      out.push_back({c.c, c.g, c.half, c.block});
      return;
    }
    if (c.upper() < threshold || c.half < resolution) return;
    for (int k = 0; k < 4; ++k) child(child_centre(c.c, c.half, k), 0.5 * c.half, k);
  };
  auto evaluate = [&](const Cell& parent, Vec2 p, double h, long& evals) -> Cell {
    // Below threshold - half-diagonal the child cannot reach the threshold: the
    // evaluation may stop as soon as it knows that.
    double g;
    int j = parent.j;
    const double ub = f.cell_bound(p, h, threshold - h * std::sqrt(2.0) * (1 + 1e-15), g, j, threshold, cap);
    ++evals;
    return {p, h, g, ub, j, parent.block};
  };
  auto step = [&](const Cell& c, std::vector<Cell>& next, std::vector<Room>& out, long& evals) {
    split(c, out, [&](Vec2 p, double h, int) { next.push_back(evaluate(c, p, h, evals)); });
  };
  auto search = [&](std::vector<Cell> stack, std::vector<Room>& out, long& evals) {
    for (long k = 0; !stack.empty(); ++k) {
      if (cancel && (k & 255) == 0 && cancel->load(std::memory_order_relaxed)) return;
      const Cell c = stack.back();
      stack.pop_back();
      step(c, stack, out, evals);
    }
  };
  std::vector<Room> out;
  long evals = 0;
  std::vector<Cell> start;
  auto restart_cell = [&](const Room& r) {
    double g;
    int j = -1;
    const double ub = f.cell_bound(r.centre, r.half, -HUGE_VAL, g, j, HUGE_VAL, cap);
    start.push_back({r.centre, r.half, g, ub, j, r.block});
    ++evals;
  };
  const int blocks = control && restart ? control->block_level : -1;
  if (blocks > 0) {
    // From the root by the usual rules down to the block level; a block reached there is
    // replaced by the cells of `restart` in it (its rounds' rooms: the same answer as
    // searching it, see room_behind.h).
    std::vector<std::vector<const Room*>> in_block(std::size_t(1) << (2 * blocks));
    for (const Room& r : *restart) in_block[static_cast<std::size_t>(r.block)].push_back(&r);
    struct Top {
      Cell c;
      Square_index at;
    };
    std::vector<Top> level{{root(f), {}}};
    ++evals;
    for (int l = 0; l < blocks; ++l) {
      std::vector<Top> next;
      for (const Top& t : level)
        split(t.c, out, [&](Vec2 p, double h, int k) {
          const Square_index at = t.at.child(k);
          if (l + 1 < blocks) next.push_back({evaluate(t.c, p, h, evals), at});
          else
            for (const Room* r : in_block[static_cast<std::size_t>(at.block(blocks))]) restart_cell(*r);
        });
      level.swap(next);
    }
  } else if (restart) {
    for (const Room& r : *restart) restart_cell(r);
  } else {
    start.push_back(root(f));
    ++evals;
  }
  // Level by level until there are enough cells of one size to share, then the odd and
  // even ones on two threads, each with its own output; merged and sorted, the result
  // is the same as one thread's.
  std::vector<Cell> level = std::move(start);
  while (!level.empty() && level.size() < 64) {
    std::vector<Cell> next;
    for (const Cell& c : level) step(c, next, out, evals);
    level.swap(next);
  }
  std::vector<Room> out2;
  long evals2 = 0;
  if (control && !control->parallel) {
    search(std::move(level), out, evals);
  } else {
    std::vector<Cell> a, b;
    for (std::size_t i = 0; i < level.size(); ++i) (i % 2 ? b : a).push_back(level[i]);
    std::thread t([&] { search(std::move(b), out2, evals2); });
    search(std::move(a), out, evals);
    t.join();
  }
  if (cancel && cancel->load()) {
    control->cancelled = true;
    return {};
  }
  out.insert(out.end(), out2.begin(), out2.end());
  evals += evals2;
  if (evaluations) *evaluations = evals;
  std::sort(out.begin(), out.end(), [](const Room& a, const Room& b) {
    if (a.clearance != b.clearance) return a.clearance > b.clearance;
    return a.centre.x != b.centre.x ? a.centre.x < b.centre.x : a.centre.y < b.centre.y;
  });
  return out;
}

}  // namespace afpack
