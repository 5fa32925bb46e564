// The largest empty disc of a packing, and "room": discs inside the domain that overlap
// no particle. Both are branch and bound over square cells with the clearance
//   g(q) = min(signed distance from q to each particle, signed distance to the boundary)
// (negative inside a particle or outside the domain), which is 1-Lipschitz, so its max
// over a cell of half-diagonal delta is <= g(centre) + delta; where g >= 0 it is the
// radius of the largest empty disc centred at q.
// Distances are computed in double; the bounds reported are widened by a rounding
// margin (1e-12 of the coordinates' magnitude), so [radius, upper] certainly holds
// the true largest radius.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "afpack/core/vec2.h"
#include "afpack/domain/locator.h"
#include "afpack/packing/grid.h"
#include <cmath>

namespace afpack {

/// Convex particles stored flat (as Particle_set stores them).
struct Obstacles {
  const Vec2* verts = nullptr;
  const std::uint32_t* first = nullptr;  ///< n + 1 offsets
  const Vec2* centre = nullptr;          ///< a point inside each particle
  const float* radius = nullptr;         ///< >= the farthest vertex from centre
  std::size_t n = 0;
  Poly_view poly(std::size_t i) const { return {verts + first[i], static_cast<int>(first[i + 1] - first[i])}; }
};

/// The clearance g over a growing set of particles (a grid of their centres).
/// Signed distance from q to the convex CCW polygon p: the distance to it outside, minus
/// the distance to its boundary inside (1-Lipschitz).
double signed_polygon_distance(Vec2 q, Poly_view p);

class Clearance_field {
 public:
  /// cell: grid side, about twice the largest particle radius.
  Clearance_field(const Domain_locator& loc, double cell);
  /// Indexes the particles of obs not yet indexed (obs may have grown or moved).
  void update(const Obstacles& obs);
  /// A value >= g(q), equal to g(q) (up to double rounding) unless it is < stop_below
  /// (outside the domain: capped at a few cells below zero).
  double eval(Vec2 q, double stop_below = -HUGE_VAL) const;
  /// The same, with the particle that attains it (-1: the boundary, or none); `nearest`
  /// comes in as a hint (a particle likely to contain q, or -1). Where g >= cap, the
  /// value may be any one in [cap, g] (for callers that only compare it with cap).
  double eval(Vec2 q, double stop_below, int& nearest, double cap = HUGE_VAL) const;
  /// An upper bound of g over the square of centre q and half side `half`, and g and j
  /// as eval(q, stop_below, j) sets them. Where g < stop_below the bound is the
  /// Lipschitz one only (the caller prunes such a cell anyway). With prune_at (callers
  /// that only ask "is the bound below prune_at?") a cheaper, weaker bound may be
  /// returned when it already answers yes; the answer is the same as without it.
  double cell_bound(Vec2 q, double half, double stop_below, double& g, int& j, double prune_at = HUGE_VAL,
                    double cap = HUGE_VAL) const;
  const Domain_locator& locator() const { return m_loc; }

 private:
  // Far from every particle the grid's growing boxes would scan all occupied cells per
  // step; an R-tree of the centres (Boost.Geometry, built on first need) finds the
  // nearest ones in order instead.
  double far_eval(Vec2 q, int& nearest) const;
  struct Far_index;
  const Domain_locator& m_loc;
  Obstacles m_obs;
  Particle_grid m_grid;
  double m_rmax = 0;
  mutable std::shared_ptr<Far_index> m_far;  // for m_far_n particles
  mutable std::size_t m_far_n = 0;
  mutable std::mutex m_far_mutex;
};

struct Empty_disc {
  double radius = 0;  ///< certified lower bound: a disc of this radius at `centre` is empty
  double upper = 0;   ///< certified upper bound on the largest empty disc
  Vec2 centre;
  long evaluations = 0;
  bool converged = true;  ///< false: stopped at max_evaluations, upper - radius may exceed the tolerance
};

/// Largest empty disc to within `tolerance` (absolute): upper - radius <= tolerance
/// plus the rounding margin. With max_evaluations >= 0 the search stops near that many
/// clearance evaluations (a long strip of free space is a ridge of equal clearance that
/// the tolerance would have it refine along its whole length); [radius, upper] still
/// holds the true value, `converged` says whether it is within the tolerance.
Empty_disc largest_empty_disc(const Clearance_field& g, double tolerance, long max_evaluations = -1);

struct Room {
  Vec2 centre;
  double clearance;  ///< g(centre) >= the threshold asked for
  double half;       ///< half side of the search cell it was found in
  int block = -1;    ///< the block (room_blocks) its cell lies in; -1: searched from the root
};

/// Relative resolution of find_room: cells whose half-diagonal is below this times the
/// threshold are not refined further. A finer one costs cells along ridges of the
/// clearance that lie just below the threshold (parallel edges), without end.
constexpr double room_resolution = 1e-4;

/// Points whose clearance is >= threshold. Cells are refined until their half-diagonal
/// is below room_resolution * threshold, so every empty disc of radius >=
/// threshold * (1 + room_resolution) has its centre in a cell that reported a point.
/// Sorted by clearance, largest first; at most one point per cell of the search.
/// `restart`: search only the cells of an earlier search's room. g only falls as
/// particles are added, so every cell that search pruned stays without room: a later
/// search over the same field need not look there again.
/// `control` (optional): one thread instead of two (a search running beside the packer),
/// and a flag polled every 256 cells that abandons the search (`cancelled` is then set
/// and the result is incomplete: the caller must not use it). With block_level > 0 and
/// `restart`: the search runs from the root by the usual rules down to that level, and
/// each block it reaches there is replaced by the restart cells in that block (blocks
/// searched on their own, in rounds, from room_blocks: see room_behind.h).
struct Room_search_control {
  bool parallel = true;
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled = false;
  int block_level = -1;
  /// A background round: the rooms' clearances are only known to be >= threshold (the
  /// next search evaluates them again).
  bool round = false;
};
std::vector<Room> find_room(const Clearance_field& g, double threshold, long* evaluations = nullptr,
                            const std::vector<Room>* restart = nullptr, Room_search_control* control = nullptr);

/// The squares of the search tree at `level` below the root (4^level, with the search's
/// own arithmetic), each its own block, as restart cells for find_room.
std::vector<Room> room_blocks(const Clearance_field& g, int level);
/// The block level of background rounds: squares of half side <= 16 threshold (so that a
/// block whose centre is still empty, which a round reports without refining, is a few
/// dozen particles), at most 8 levels below the root.
int room_block_level(const Clearance_field& g, double threshold);

/// A lower bound of the height -dot(p, down) over the points p of the square around the
/// box [lo, hi] whose clearance is >= threshold; +inf if there is none. Best-first over
/// square cells by their lowest corner: cells whose bound of g is below the threshold
/// are pruned (sound), and the first cell left with half side <= resolution gives the
/// bound (its lowest corner). g only falls as particles are added, so the bound only
/// rises: a stale one stays a lower bound. `witness` (optional) receives that cell.
/// While the witness cell still passes (Room_witness::holds), every cell the search
/// pruned stays pruned and it would return the same bound again.
/// `known_floor`: what an earlier search over the same box, threshold and resolution
/// returned. Every cell below it was pruned then (the queue's cells all lay at or above
/// it), so it still is: cells wholly below it are skipped unevaluated, with the same
/// result.
/// `near` (optional): only points within `reach` of this convex polygon (or segment,
/// two vertices) count; cells wholly farther are pruned before g is evaluated. `near2`
/// (optional, with `near`): only points within reach of both count.
struct Room_near {
  Poly_view poly;
  double reach = HUGE_VAL;
  Vec2 centre;        ///< with radius: a disc that holds poly
  double radius = 0;
};
struct Room_witness {
  Vec2 centre;
  double half = -1;  ///< < 0: none (no room)
  bool holds(const Clearance_field& g, double threshold) const;
};
double lowest_room(const Clearance_field& g, double threshold, Vec2 lo, Vec2 hi, Vec2 down, double resolution,
                   long* evaluations = nullptr, Room_witness* witness = nullptr,
                   double known_floor = -HUGE_VAL, const Room_near* near = nullptr,
                   const Room_near* near2 = nullptr);

/// An upper bound of g over the points of the square around the box [lo, hi] within
/// reach of `near` (and of `near2`, if given), at most the largest g there plus about
/// 1.5 `resolution`; -inf where no point is within reach. g only falls as particles are
/// added (and the reach only shrinks), so the bound stays one.
double highest_clearance(const Clearance_field& g, Vec2 lo, Vec2 hi, double resolution, long* evaluations = nullptr,
                         const Room_near* near = nullptr, const Room_near* near2 = nullptr);

}  // namespace afpack
