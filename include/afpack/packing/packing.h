// The packer's public interface: parameters in, particles and statistics out. No CGAL
// here; pack() dispatches once on the kernel mode into explicitly instantiated code.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "afpack/domain/domain.h"
#include "afpack/geometry/kernel_mode.h"
#include "afpack/packing/particle_source.h"

namespace afpack {

/// One layer of a multi-layer heuristic packing (Torres §4.3).
struct Layer_params {
  Particle_params particles;
  double height = 0;    ///< the container's top rises by this before the layer
  int shape_offset = 0; ///< index of its first shape in Pack_params::particles.shapes
};

struct Pack_params {
  Particle_params particles;
  Kernel_mode kernel = Kernel_mode::filtered;
  /// exact kernel: each placement is tried in interval arithmetic first, with the same
  /// result bit for bit (false: Epeck throughout; the tests' oracle for that claim).
  bool interval_first = true;
  /// Front forms: the completeness pass's first room search runs behind the front on a
  /// second core (with 2+ cores), with the same result (false: all of it at the end; the
  /// tests' oracle for that claim).
  bool room_behind = true;
  /// Heuristics, with 2+ cores: a second thread computes gravity's room floors that a
  /// placement dirtied ahead of the walk that needs them, and evaluates half of density's
  /// source pairs, with the same packing (false: all on the packer's thread; the tests'
  /// oracle for that claim).
  bool helper_thread = true;
  /// Density: each source keeps the partners a visit pairs it with, without the pairs
  /// already dead, instead of a grid query per visit, with the same pairs in the same
  /// order (false: the grid query; the tests' oracle for that claim).
  bool partner_lists = true;
  /// "closed" (Alg. 6), "open" (Alg. 7), or Torres's "gravity" or "density" heuristic.
  std::string method = "closed";
  std::uint64_t seed = 1;
  long max_particles = 1000000;
  /// Initial front (Xia §3.2): "auto" = conform to hole `ib_hole` if the domain has
  /// holes, else three particles at the inner centre; "center"; "seed" (at seed_point);
  /// "hole" (conform to hole ib_hole of polygon ib_region).
  std::string initial_front = "auto";
  Vec2 seed_point;
  int ib_region = 0, ib_hole = 0;
  /// Alg. 4 bounds on the size near the boundary (§3.5.2); <= 0 means the size
  /// distribution's min / max.
  double lambda_l = 0, lambda_u = 0;
  /// Alg. 4, branch d1 > 0: grow a particle near the boundary up to lambda_u so that it
  /// touches the boundary (as the paper). Off: only shrink overlapping particles.
  bool grow_to_boundary = true;
  /// Where the boundary is finer than the particles, runs of its vertices are replaced
  /// by chords inside the domain (domain/simplify.h) that depart from it by at most this
  /// times the smallest circumradius (or lambda_l if smaller); 0: off.
  double boundary_simplify = 1e-3;
  /// Alg. 4's growing skips the placement at lambda_u where the loci of the placement at
  /// the current size show it cannot reach the line, with the same result (false: it
  /// always places; the tests' oracle for that claim).
  bool grow_bound = true;
  /// Open form: gravity direction (unit), "bottom" is where it points.
  Vec2 gravity{0, -1};
  /// Open form: fit a particle that touches one wall and crosses another by Alg. 4
  /// (Eq. 19), the fix of the one-sided lifting (Fig. 14-15). Off: re-place it against
  /// its neighbour and the crossed wall, as without the fix.
  bool lifting_fix = true;
  /// Open form order: "layers" (Alg. 7: from the lowest corner along the bottom wall,
  /// then along the front, layer after layer) or "lowest" (always the lowest front
  /// segment along gravity next; suits curved and non-convex domains).
  std::string open_order = "layers";
  /// Heuristics: the layers, in order (empty: one list of `particles` over the domain);
  /// confine keeps each layer in its band.
  std::vector<Layer_params> layers;
  bool confine = false;
  /// Heuristics: the list's total polygon area (0: the domain's area, as in Torres).
  double list_area = 0;
  /// Called every 4096 placements with the particles placed and the area fraction they
  /// cover (the CLI's progress bar); never changes the packing.
  std::function<void(long placed, double area_fraction)> progress;
  /// Seconds after which the packing stops cleanly with what it has (0: no limit); the
  /// result is certified like any other and marked incomplete (Pack_stats::time_limited).
  double time_limit_s = 0;
};

/// Placed particles, stored flat (no per-particle allocation).
struct Particle_set {
  std::vector<Vec2> verts;        ///< all vertices, particle after particle
  std::vector<std::uint32_t> first;  ///< first vertex of particle i; size n+1
  std::vector<Vec2> center;       ///< reference point (area centroid of the reference shape)
  std::vector<double> size, angle_deg;
  std::vector<std::uint16_t> shape;
  std::vector<std::uint8_t> fitted;  ///< 1 if fitted (Alg. 4) or placed (Fig. 4B) against a boundary line
  std::vector<float> radius;      ///< circumscribed radius, rounded up (broad phase, Fig. 13)

  std::size_t count() const { return center.size(); }
  Poly_view poly(std::size_t i) const {
    return {verts.data() + first[i], static_cast<int>(first[i + 1] - first[i])};
  }
  void add(Poly_view p, Vec2 c, double size, double angle, int shape, bool fitted, double radius);
  void reserve(std::size_t particles, std::size_t vertices);
};

struct Pack_stats {
  long attempts = 0;            ///< placements tried (front: Alg. 3 calls; heuristics: candidates validated)
  long no_placement = 0;        ///< loci did not meet on the admissible side
  long boundary_fits = 0;       ///< Alg. 4 runs
  long fit_placements = 0;      ///< placements Alg. 4 made (its steps), part of attempts
  long grows_excluded = 0;      ///< Alg. 4 grow attempts the loci showed cannot reach the line (no placement made)
  long boundary_rejects = 0;    ///< rejected near the boundary (even lambda_l overlaps)
  long wall_placements = 0;     ///< placed against a front particle and a boundary line instead
  long front_updates = 0;       ///< Fig. 9 cases B-D
  long dead_segments = 0;       ///< segments closed without a particle
  long rounding_repairs = 0;    ///< rounded particles nudged off a touching neighbour
  long exact_handoffs = 0;      ///< decisions handed to an exact predicate
  long interval_placements = 0; ///< exact kernel: placements tried in interval arithmetic first
  long interval_fallbacks = 0;  ///< ... of which undecided on intervals and repeated with Epeck
  long loci_built = 0, loci_reused = 0;  ///< front forms, fast and filtered: loci merged, and taken from the last attempt's
  long resampled = 0;           ///< candidates dropped after failing on 8 segments in a row
  bool iteration_cap = false;   ///< safety cap hit (should never happen)
  long reseeds = 0;             ///< completeness pass: new fronts started where room was left
  long room_sweeps = 0;         ///< completeness pass (heuristics: deactivation tests): searches for room
  long room_evaluations = 0;    ///< clearance evaluations of those searches
  long room_reuses = 0;         ///< heuristics: room floors kept, their witness cell still holding
  double room_time_s = 0;       ///< time in those searches (part of time_s)
  long room_background_rounds = 0;       ///< completeness pass: rounds of its first search run behind the front
  long room_background_evaluations = 0;  ///< ... their clearance evaluations (on the idle core; vary with timing)
  bool room_left = false;       ///< the pass gave up with room left (should never happen)
  bool time_limited = false;    ///< stopped by Pack_params::time_limit_s
  long list_polygons = 0;       ///< heuristics: polygons in the list(s)
  long discarded = 0;           ///< heuristics: polygons with no valid candidate
  long pairs_evaluated = 0;     ///< heuristics: source pairs whose loci were intersected
  long pairs_without_room = 0;  ///< heuristics: pairs not intersected, no room near both sources
  long pairs_too_tight = 0;      ///< gravity after a discard: pairs not intersected, their clearance below the polygon's inradius
  long pair_clearance_tests = 0;  ///< gravity: highest-clearance searches for those
  long pair_room_tests = 0;     ///< heuristics: room searches of pairs (their evaluations in room_evaluations)
  long deactivated = 0;         ///< heuristics: sources retired (no room near them)
  long sources_visited = 0;     ///< heuristics: sources whose pairs were evaluated
  long key_tiers = 0;           ///< gravity: tiers of source keys, by the clearance their room floors ask for
  long boundary_vertices_dropped = 0;  ///< boundary vertices the packing domain left out (Pack_params::boundary_simplify)
  double boundary_max_deviation = 0;   ///< the largest distance of one from the chord that replaced it
  double time_s = 0;
};

struct Packing {
  Particle_set particles;
  Pack_stats stats;
  std::vector<std::pair<long, long>> front_length;  ///< (particles placed, front nodes) samples
  /// Heuristics: per particle, the two sources it was placed touching: a particle id,
  /// or -1 - s for wall segment s (Domain::segments() order).
  std::vector<std::array<int, 2>> sources;
};

/// The methods pack() knows; the heuristics (Torres §4) pack a list, translation only.
inline bool heuristic_method(const std::string& m) { return m == "gravity" || m == "density"; }
inline bool known_method(const std::string& m) { return m == "closed" || m == "open" || heuristic_method(m); }

/// Throws Input_error for parameters the domain cannot satisfy (e.g. an IB hole index
/// that does not exist).
Packing pack(const Domain& domain, const Pack_params& params);

}  // namespace afpack
