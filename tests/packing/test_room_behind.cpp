// The completeness pass's room search behind the front (room_behind.h): rounds
// restarted from each other's rooms report what the search from the root reports, the
// background thread included, and a packing is the same with it or without. Not in the
// slow label, so the sanitized build runs the thread too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <thread>

#include "afpack/core/rng.h"
#include "afpack/domain/locator.h"
#include "afpack/io/outputs.h"
#include "afpack/packing/particle_source.h"
#include "afpack/packing/room_behind.h"
#include "afpack/scene/scene.h"
#include "afpack/stats/empty_disc.h"

using namespace afpack;

namespace {
const std::string src = AFPACK_SOURCE_DIR;
}  // namespace

// The completeness pass's first room search runs behind the front, round after round,
// each restarted from the last one's rooms (room_behind.h). The claim: over the final
// particles, the last restart reports exactly the cells the search from the root does.
// Oracle: the root search itself. Packings with room left (particles around three points
// and a strip removed) and without; rounds from a single particle up.
namespace {

Particle_set without_discs(const Particle_set& ps, const std::vector<std::pair<Vec2, double>>& holes) {
  Particle_set q;
  for (std::size_t i = 0; i < ps.count(); ++i) {
    bool keep = true;
    for (const auto& [c, r] : holes) keep = keep && norm(ps.center[i] - c) > r;
    if (keep) q.add(ps.poly(i), ps.center[i], ps.size[i], ps.angle_deg[i], ps.shape[i], ps.fitted[i], ps.radius[i]);
  }
  return q;
}

Obstacles prefix(const Particle_set& ps, std::size_t n) {
  return {ps.verts.data(), ps.first.data(), ps.center.data(), ps.radius.data(), n};
}

// The room-floor tests' setting: Torres's 5-7v packed by gravity, R = 10 pentagons and
// heptagons, floors for a clearance of 7.5 at the heuristic's resolution; and the box
// around a source's polygon grown by R on every side (where a polygon touching it has its
// centroid).
struct Floor_setting {
  Scene s = load_scene(src + "/data/torres/gravity_5-7v.json");
  Packing pk = pack(s.domain, s.params);
  const Particle_set& ps = pk.particles;
  const double R = 10, threshold = 7.5, resolution = 0.02 * threshold;
  const Domain_locator loc{s.domain, 2 * R};
};
void box_around(Poly_view p, double R, Vec2& lo, Vec2& hi) {
  lo = hi = p[0];
  for (int k = 1; k < p.n; ++k) lo = {std::min(lo.x, p[k].x), std::min(lo.y, p[k].y)}, hi = {std::max(hi.x, p[k].x), std::max(hi.y, p[k].y)};
  lo = lo - Vec2{R, R}, hi = hi + Vec2{R, R};
}

void expect_same_rooms(const std::vector<Room>& a, const std::vector<Room>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].centre.x, b[i].centre.x) << what << " room " << i;
    EXPECT_EQ(a[i].centre.y, b[i].centre.y) << what << " room " << i;
    EXPECT_EQ(a[i].clearance, b[i].clearance) << what << " room " << i;
    EXPECT_EQ(a[i].half, b[i].half) << what << " room " << i;
  }
}

}  // namespace

TEST(RoomSearch, RestartedRoundsReportTheRootSearchesRooms) {
  for (const char* scene : {"paper/ib_horseshoe.json", "hard/l_shape.json", "bench_box200.json"}) {
    Scene s = load_scene(src + "/data/" + scene);
    s.params.kernel = Kernel_mode::fast;
    s.params.max_particles = 20000;
    const Packing pk = pack(s.domain, s.params);
    Vec2 lo, hi;
    s.domain.bbox(lo, hi);
    const double T = smallest_circumradius(s.params.particles);
    double rmax = 0;
    for (float r : pk.particles.radius) rmax = std::max(rmax, static_cast<double>(r));
    const Domain_locator loc(s.domain, 2 * rmax);
    const Vec2 mid = 0.5 * (lo + hi);
    for (bool holes : {false, true}) {
      const Particle_set ps = holes ? without_discs(pk.particles, {{mid, 3 * T},
                                                                   {lo + 0.25 * (hi - lo), 2.2 * T},
                                                                   {Vec2{mid.x, lo.y + 0.8 * (hi.y - lo.y)}, 1.6 * T}})
                                    : pk.particles;
      const std::size_t n = ps.count();
      Clearance_field root_field(loc, 2 * rmax);
      root_field.update(prefix(ps, n));
      const std::vector<Room> want = find_room(root_field, T);
      if (holes) {
        EXPECT_FALSE(want.empty()) << scene;
      }
      for (const std::vector<std::size_t>& rounds :
           {std::vector<std::size_t>{n / 2}, std::vector<std::size_t>{1, n / 8, n / 3, n - 1},
            std::vector<std::size_t>{0, 5, n / 4, n / 2, 3 * n / 4, n}}) {
        // Rounds from the root, or (as the background runs them) from the blocks, the
        // levels above searched at the end.
        for (int level : {-1, 1, room_block_level(root_field, T)}) {
          Clearance_field f(loc, 2 * rmax);
          std::vector<Room> rooms = level >= 0 ? room_blocks(f, level) : std::vector<Room>{};
          bool valid = level >= 0;
          for (std::size_t k : rounds) {
            f.update(prefix(ps, k));
            const std::vector<Room> last = rooms;
            Room_search_control single;
            single.parallel = false;  // as the background thread runs it
            single.round = true;
            rooms = find_room(f, T, nullptr, valid ? &last : nullptr, &single);
            valid = true;
          }
          f.update(prefix(ps, n));
          const std::vector<Room> last = rooms;
          Room_search_control at_end;
          at_end.block_level = level;
          expect_same_rooms(find_room(f, T, nullptr, &last, &at_end), want,
                            std::string(scene) + (holes ? " with holes" : "") + ", " + std::to_string(rounds.size()) +
                                " rounds, block level " + std::to_string(level));
        }
      }
    }
  }
}

// The same through the background thread itself (Room_behind_front), fed as the packer
// feeds it, whatever rounds it gets through; and a packing is the same with it or without.
TEST(RoomSearch, BehindTheFrontFindsTheSameRoomsAndChangesNoPacking) {
  Scene s = load_scene(src + "/data/bench_box200.json");
  const double T = smallest_circumradius(s.params.particles);
  for (const char* method : {"closed", "open"}) {
    s.params.method = method;
    s.params.room_behind = false;
    const Packing at_end = pack(s.domain, s.params);
    s.params.room_behind = true;
    const Packing behind = pack(s.domain, s.params);
    EXPECT_EQ(particles_wkt(at_end.particles), particles_wkt(behind.particles)) << method;
    EXPECT_EQ(at_end.stats.reseeds, behind.stats.reseeds) << method;
    EXPECT_EQ(at_end.stats.room_background_rounds, 0) << method;
    if (std::thread::hardware_concurrency() >= 2) {
      EXPECT_GT(behind.stats.room_background_rounds, 0) << method;
    }
    EXPECT_GT(at_end.particles.count(), 2 * Room_behind_front::batch) << method;

    double rmax = 0;
    for (float r : at_end.particles.radius) rmax = std::max(rmax, static_cast<double>(r));
    const Domain_locator loc(s.domain, 2 * rmax);
    Vec2 lo, hi;
    s.domain.bbox(lo, hi);
    const Particle_set ps = without_discs(at_end.particles, {{0.5 * (lo + hi), 4 * T}, {lo + 0.1 * (hi - lo), 3 * T}});
    Clearance_field root_field(loc, 2 * rmax);
    root_field.update(prefix(ps, ps.count()));
    const std::vector<Room> want = find_room(root_field, T);
    EXPECT_FALSE(want.empty());
    Room_behind_front rb(loc, 2 * rmax, T, 6);
    Particle_set grow;
    grow.reserve(ps.count() + 1, ps.verts.size() + 64);  // poll() stops the rounds before a push could move the arrays
    for (std::size_t i = 0; i < ps.count(); ++i) {
      grow.add(ps.poly(i), ps.center[i], ps.size[i], ps.angle_deg[i], ps.shape[i], ps.fitted[i], ps.radius[i]);
      rb.poll(grow);
    }
    std::vector<Room> rooms;
    bool valid = false;
    std::unique_ptr<Clearance_field> f = rb.finish(rooms, valid);
    f->update(prefix(grow, grow.count()));
    if (std::thread::hardware_concurrency() >= 2) {
      EXPECT_TRUE(valid);
    }
    Room_search_control last_search = rb.final_control();
    expect_same_rooms(valid ? find_room(*f, T, nullptr, &rooms, &last_search) : find_room(*f, T), want,
                      std::string(method) + " behind");
  }
}


// The gravity heuristic's room floors (lowest_room) re-searched from the last floor
// (known_floor): cells wholly below it are skipped, and the claim is that the search
// returns exactly what it returns without the skip, the same floor and witness cell.
// Oracle: the search without it. Boxes around every 7th particle of a gravity packing,
// first searched over a prefix of the particles, then over longer ones.
TEST(RoomSearch, LowestRoomFromTheLastFloorIsTheSameSearch) {
  const Floor_setting fs;
  const auto& [s, pk, ps, R, threshold, resolution, loc] = fs;
  const std::size_t n = ps.count();
  ASSERT_GT(n, 60u);
  long with = 0, without = 0, compared = 0;
  for (std::size_t i = 0; i < n; i += 7) {
    Vec2 lo, hi;
    box_around(ps.poly(i), R, lo, hi);
    Clearance_field f(loc, 2 * R);
    f.update(prefix(ps, i / 2));
    double known = lowest_room(f, threshold, lo, hi, s.params.gravity, resolution);
    for (std::size_t m : {i, (i + n) / 2, n}) {
      f.update(prefix(ps, m));
      Room_witness w0, w1;
      long e0 = 0, e1 = 0;
      const double plain = lowest_room(f, threshold, lo, hi, s.params.gravity, resolution, &e0, &w0);
      const double skipped = lowest_room(f, threshold, lo, hi, s.params.gravity, resolution, &e1, &w1, known);
      EXPECT_EQ(plain, skipped) << "particle " << i << ", " << m << " particles";
      EXPECT_EQ(w0.centre.x, w1.centre.x);
      EXPECT_EQ(w0.centre.y, w1.centre.y);
      EXPECT_EQ(w0.half, w1.half);
      EXPECT_LE(e1, e0);
      with += e1, without += e0, ++compared;
      known = plain;
    }
  }
  EXPECT_GT(compared, 20);
  EXPECT_LT(with, without);  // the skip did skip
  std::printf("room floors: %ld evaluations from the last floor, %ld from none (%ld searches)\n", with, without,
              compared);
}

// lowest_room evaluates a cell only when it is popped (the heap's order is geometric),
// and goes straight to a child that the next pop would return. The claim: the same
// floor and witness cell as evaluating every child when it is pushed, with fewer
// evaluations. Oracle: that eager best-first search, written out here on the field's
// cell_bound (children at +-half/2, bounds capped at the threshold, the parent's nearest
// particle as the hint), over boxes around every 5th particle of a gravity packing,
// searched with all particles and with half of them, unrestricted and within reach.
namespace {
double eager_lowest_room(const Clearance_field& f, double threshold, Vec2 lo, Vec2 hi, Vec2 down, double resolution,
                         const Room_near* near, Room_witness& w, long& evals) {
  struct C {
    Vec2 c;
    double half, ub;
    int j;
  };
  const double spread = std::fabs(down.x) + std::fabs(down.y);
  auto low = [&](const C& c) { return -dot(c.c, down) - c.half * spread; };
  auto later = [&](const C& a, const C& b) {
    if (low(a) != low(b)) return low(a) > low(b);
    return a.c.x != b.c.x ? a.c.x > b.c.x : a.c.y > b.c.y;
  };
  std::priority_queue<C, std::vector<C>, decltype(later)> q(later);
  double g;
  int j = -1;
  const double half = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) * (1 + 1e-12);
  const Vec2 c = 0.5 * (lo + hi);
  q.push({c, half, f.cell_bound(c, half, -HUGE_VAL, g, j), j});
  evals = 1;
  while (!q.empty()) {
    const C cell = q.top();
    q.pop();
    if (cell.ub < threshold) continue;
    if (cell.half <= resolution) {
      w = {cell.c, cell.half};
      return low(cell);
    }
    const double h = 0.5 * cell.half;
    for (int k = 0; k < 4; ++k) {
      const Vec2 p{cell.c.x + (k & 1 ? h : -h), cell.c.y + (k & 2 ? h : -h)};
      if (near) {
        const double dc = norm(p - near->centre), hd = h * std::sqrt(2.0), lim = near->reach * (1 + 1e-12);
        if (dc - near->radius - hd > lim) continue;
        if (dc + hd > lim && signed_polygon_distance(p, near->poly) - hd > lim) continue;
      }
      int jj = cell.j;
      const double b = f.cell_bound(p, h, threshold - h * std::sqrt(2.0) * (1 + 1e-15), g, jj, threshold, threshold);
      ++evals;
      q.push({p, h, b, jj});
    }
  }
  return HUGE_VAL;
}
}  // namespace

TEST(RoomSearch, LowestRoomEvaluatesCellsWhenPoppedWithTheSameResult) {
  const Floor_setting fs;
  const auto& [s, pk, ps, R, threshold, resolution, loc] = fs;
  const std::size_t n = ps.count();
  ASSERT_GT(n, 60u);
  long lazy = 0, eager = 0, compared = 0, found = 0;
  for (std::size_t m : {n / 2, n}) {
    Clearance_field f(loc, 2 * R);
    f.update(prefix(ps, m));
    for (std::size_t i = 0; i < n; i += 5) {
      Vec2 lo, hi;
      box_around(ps.poly(i), R, lo, hi);
      Room_near near;
      near.reach = R, near.poly = ps.poly(i), near.centre = ps.center[i], near.radius = ps.radius[i];
      const Room_near* restrictions[2] = {nullptr, &near};
      for (const Room_near* np : restrictions) {
        Room_witness w0, w1;
        long e0 = 0, e1 = 0;
        const double ref = eager_lowest_room(f, threshold, lo, hi, s.params.gravity, resolution, np, w0, e0);
        const double got = lowest_room(f, threshold, lo, hi, s.params.gravity, resolution, &e1, &w1, -HUGE_VAL, np);
        EXPECT_EQ(got, ref) << "particle " << i << ", " << m << " particles";
        if (ref < HUGE_VAL) {
          ++found;
          EXPECT_EQ(w0.centre.x, w1.centre.x);
          EXPECT_EQ(w0.centre.y, w1.centre.y);
          EXPECT_EQ(w0.half, w1.half);
        }
        EXPECT_LE(e1, e0);
        lazy += e1, eager += e0, ++compared;
      }
    }
  }
  EXPECT_GT(compared, 40);
  EXPECT_GT(found, compared / 4);
  EXPECT_LT(lazy, eager);
  std::printf("room floors: %ld evaluations when popped, %ld when pushed (%ld searches, %ld with room)\n", lazy, eager,
              compared, found);
}

// lowest_room restricted to the points within reach of a source (Room_near: the gravity
// heuristic's keys, where a polygon touching the source has its centroid). The claim:
// the floor is still a lower bound of the height of every point within reach that has
// room, and never lower than the unrestricted floor. Oracle: a grid of sample points,
// their distance to the source computed here (edge by edge), their clearance by the
// field. Sources: every 5th particle of half a gravity packing (the rest is room), and
// random segments (walls).
namespace {
double distance_to(Vec2 q, Poly_view p) {
  bool inside = p.n > 2;
  double best = HUGE_VAL;
  for (int i = 0; i < p.n; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.n];
    inside = inside && cross(b - a, q - a) >= 0;
    const double t = std::clamp(dot(q - a, b - a) / norm2(b - a), 0.0, 1.0);
    best = std::min(best, norm(q - (a + t * (b - a))));
  }
  return inside ? 0 : best;
}
// The pairs of the tests below: every particle of the packing's first 60 % with each later
// neighbour whose centre is within 2 R + both radii, with the box where a point within R
// of both can lie; f(i, j, near i, near j, lo, hi).
template <class F>
void for_each_near_pair(const Floor_setting& fs, F&& f) {
  const std::size_t sources = fs.ps.count() * 3 / 5;
  auto near_of = [&fs](std::size_t i) {
    Room_near n;
    n.reach = fs.R, n.poly = fs.ps.poly(i), n.centre = fs.ps.center[i], n.radius = fs.ps.radius[i];
    return n;
  };
  for (std::size_t i = 0; i < sources; i += 3)
    for (std::size_t j = i + 1; j < sources; ++j) {
      if (norm(fs.ps.center[i] - fs.ps.center[j]) > 2 * fs.R + fs.ps.radius[i] + fs.ps.radius[j]) continue;
      const Room_near a = near_of(i), b = near_of(j);
      Vec2 lo_a, hi_a, lo_b, hi_b;
      box_around(a.poly, fs.R, lo_a, hi_a);
      box_around(b.poly, fs.R, lo_b, hi_b);
      const Vec2 lo{std::max(lo_a.x, lo_b.x), std::max(lo_a.y, lo_b.y)}, hi{std::min(hi_a.x, hi_b.x), std::min(hi_a.y, hi_b.y)};
      if (lo.x <= hi.x && lo.y <= hi.y) f(i, j, a, b, lo, hi);
    }
}
}  // namespace

TEST(RoomSearch, LowestRoomNearASourceBoundsTheRoomWithinReach) {
  const Floor_setting fs;
  const auto& [s, pk, ps, R, threshold, resolution, loc] = fs;
  const std::size_t m = ps.count() / 2;
  ASSERT_GT(m, 30u);
  Clearance_field f(loc, 2 * R);
  f.update(prefix(ps, m));
  const Vec2 down = s.params.gravity;
  Rng rng(5);
  Vec2 dlo, dhi;
  s.domain.bbox(dlo, dhi);
  long samples = 0, tighter = 0, cases = 0;
  std::vector<Vec2> seg(2);
  for (std::size_t i = 0; i < m + 40; i += (i < m ? 5 : 1)) {
    Room_near near;
    near.reach = R;
    if (i < m) {
      near.poly = ps.poly(i), near.centre = ps.center[i], near.radius = ps.radius[i];
    } else {  // a random segment, as a wall chunk
      for (Vec2& v : seg) v = {dlo.x + (dhi.x - dlo.x) * rng.uniform01(), dlo.y + (dhi.y - dlo.y) * rng.uniform01()};
      near.poly = {seg.data(), 2}, near.centre = 0.5 * (seg[0] + seg[1]), near.radius = 0.5 * norm(seg[1] - seg[0]);
    }
    Vec2 lo, hi;
    box_around(near.poly, R, lo, hi);
    const double plain = lowest_room(f, threshold, lo, hi, down, resolution);
    const double restricted = lowest_room(f, threshold, lo, hi, down, resolution, nullptr, nullptr, -HUGE_VAL, &near);
    EXPECT_GE(restricted, plain) << "source " << i;
    if (restricted > plain + resolution) ++tighter;
    ++cases;
    const double step = 0.25;
    for (double x = lo.x; x <= hi.x; x += step)
      for (double y = lo.y; y <= hi.y; y += step) {
        const Vec2 q{x, y};
        if (distance_to(q, near.poly) > R || f.eval(q) < threshold) continue;
        ++samples;
        EXPECT_GE(-dot(q, down), restricted) << "source " << i << " at " << x << ", " << y;
      }
  }
  EXPECT_GT(samples, 1000);
  EXPECT_GT(tighter, cases / 10);  // the restriction did raise floors
  std::printf("room floors near a source: %ld of %ld raised, %ld sample points with room\n", tighter, cases, samples);
}

// The same restricted to the points within reach of two sources (the density
// heuristic's dead pairs: heuristic_impl.h, pair_has_room). The floor is a lower bound of
// the height of every sample point within reach of both that has room, so a pair with
// no floor at all has no such point.
// Pairs: every particle of the packing's first 60 % with each later neighbour whose
// centre is within 2 R + both radii, searched over the first half.
TEST(RoomSearch, LowestRoomNearTwoSourcesBoundsTheRoomWithinReachOfBoth) {
  const Floor_setting fs;
  const auto& [s, pk, ps, R, threshold, resolution, loc] = fs;
  const std::size_t m = ps.count() / 2;
  ASSERT_GT(m, 30u);
  Clearance_field f(loc, 2 * R);
  f.update(prefix(ps, m));
  const Vec2 down = s.params.gravity;
  long samples = 0, pairs = 0, dead = 0, dead_but_not_alone = 0;
  // fs, not its bindings: C++17 lambdas cannot capture those.
  for_each_near_pair(fs, [&](std::size_t i, std::size_t j, const Room_near& a, const Room_near& b, Vec2 lo, Vec2 hi) {
    Vec2 lo_a, hi_a, lo_b, hi_b;
    box_around(a.poly, fs.R, lo_a, hi_a);
    box_around(b.poly, fs.R, lo_b, hi_b);
    const double fa = lowest_room(f, fs.threshold, lo_a, hi_a, down, fs.resolution, nullptr, nullptr, -HUGE_VAL, &a);
    const double fb = lowest_room(f, fs.threshold, lo_b, hi_b, down, fs.resolution, nullptr, nullptr, -HUGE_VAL, &b);
    const double fab = lowest_room(f, fs.threshold, lo, hi, down, fs.resolution, nullptr, nullptr, -HUGE_VAL, &a, &b);
    ++pairs;
    if (fab == HUGE_VAL) {
      ++dead;
      if (fa < HUGE_VAL && fb < HUGE_VAL) ++dead_but_not_alone;
    }
    const double step = 0.25;
    for (double x = lo.x; x <= hi.x; x += step)
      for (double y = lo.y; y <= hi.y; y += step) {
        const Vec2 q{x, y};
        if (distance_to(q, a.poly) > fs.R || distance_to(q, b.poly) > fs.R || f.eval(q) < fs.threshold) continue;
        ++samples;
        EXPECT_GE(-dot(q, down), fab) << "pair " << i << ", " << j << " at " << x << ", " << y;
      }
  });
  EXPECT_GT(samples, 1000);
  EXPECT_GT(dead, pairs / 10);
  EXPECT_GT(dead_but_not_alone, 0) << "some pair should be dead where both sources have room of their own";
  std::printf("room near two sources: %ld pairs, %ld without room (%ld of them with room near each alone), %ld sample points\n",
              pairs, dead, dead_but_not_alone, samples);
}

// highest_clearance over the points within reach of two sources (the gravity heuristic's
// pair_fits after a discard: a pair is skipped for a polygon whose inradius exceeds the
// bound). The claims: the bound is at least the clearance of every sample point within
// reach of both, and (for most pairs: where the points within reach of both form a thin
// lens the samples miss its best part) at most the largest sampled clearance plus 1.5
// resolutions and the samples' spacing (g is 1-Lipschitz). Same pairs and oracle as above.
TEST(RoomSearch, HighestClearanceNearTwoSourcesBoundsEverySampleWithinReach) {
  const Floor_setting fs;
  const std::size_t m = fs.ps.count() / 2;
  Clearance_field f(fs.loc, 2 * fs.R);
  f.update(prefix(fs.ps, m));
  const double res = 0.005 * fs.threshold, step = 0.25;
  long samples = 0, pairs = 0, sampled = 0, tight = 0, below = 0;
  for_each_near_pair(fs, [&](std::size_t i, std::size_t j, const Room_near& a, const Room_near& b, Vec2 lo, Vec2 hi) {
    const double u = highest_clearance(f, lo, hi, res, nullptr, &a, &b);
    ++pairs;
    double best = -HUGE_VAL;
    for (double x = lo.x; x <= hi.x; x += step)
      for (double y = lo.y; y <= hi.y; y += step) {
        const Vec2 q{x, y};
        if (distance_to(q, a.poly) > fs.R || distance_to(q, b.poly) > fs.R) continue;
        const double g = f.eval(q);
        ++samples;
        best = std::max(best, g);
        EXPECT_LE(g, u + 1e-9 * fs.R) << "pair " << i << ", " << j << " at " << x << ", " << y;
      }
    if (best > -HUGE_VAL) {
      ++sampled;
      tight += u <= best + 1.5 * res + step;
    }
    below += u < fs.threshold;
  });
  EXPECT_GT(samples, 1000);
  EXPECT_GT(below, pairs / 10);  // pairs where no polygon of the list's least inradius fits
  EXPECT_GT(sampled, pairs / 2);
  EXPECT_GE(tight, sampled * 3 / 4);
  std::printf("highest clearance near two sources: %ld pairs, %ld below the threshold, %ld of %ld sampled ones within "
              "1.5 resolutions and a spacing of a sample, %ld samples\n", pairs, below, tight, sampled, samples);
}
