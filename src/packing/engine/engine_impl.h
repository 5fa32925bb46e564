// The placement engine every packing strategy shares, templated on the kernel: the
// elements a particle is placed against (particles, boundary segments, the interior
// boundary P0), the particle grid and the domain locator, containment and overlap
// checks, and certification with the rounding repair. The strategies (the advancing
// front, closed and open; the gravity and density heuristics) differ only in which
// placement they try next. Included only by packing/instantiate_<mode>.cpp.
#pragma once
#include <algorithm>
#include <array>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "afpack/core/detmath.h"
#include "afpack/core/error.h"
#include "afpack/core/memory.h"
#include "afpack/core/tolerances.h"
#include "afpack/domain/locator.h"
#include "afpack/domain/partition.h"
#include "afpack/geometry/contact.h"
#include "afpack/geometry/gjk.h"
#include "afpack/geometry/penetration.h"
#include "afpack/geometry/placement.h"
#include "afpack/packing/grid.h"
#include "afpack/packing/packing.h"
#include "filters.h"

namespace afpack::detail {

template <class K>
class Placement_engine {
 protected:
  using P = typename K::Point_2;
  static constexpr bool fast = std::is_same<K, CGAL::Simple_cartesian<double>>::value;

  Placement_engine(const Domain& dom, const Pack_params& p) : m_dom(dom), m_p(p), m_src(p.particles, p.seed) {}

  /// Sets up the locator, the boundary segments and the particle grid, and reserves
  /// room for the most particles the domain can hold; returns that count.
  std::size_t init_engine();

  // ---- elements: >= 0 a particle id; -1 the interior boundary P0; <= -10 wall -10 - s
  // for the segments s, then the holes' convex pieces k (hole_piece) at -10 - nsegs - k.
  static int wall_elem(int s) { return -10 - s; }
  int wall_of(int elem) const { return elem <= -10 && -10 - elem < nsegs() ? -10 - elem : -1; }
  int piece_elem(int k) const { return -10 - nsegs() - k; }
  int piece_of(int elem) const { return elem <= -10 - nsegs() ? -10 - nsegs() - elem : -1; }
  int nsegs() const { return static_cast<int>(m_segs.size()); }
  void pieces(int elem, std::vector<Element>& out) const {
    out.clear();
    if (elem >= 0) out.push_back(Element::polygon(m_out.particles.poly(elem), m_out.particles.center[elem]));
    else if (const int k = piece_of(elem); k >= 0)
      out.push_back(Element::polygon({m_hole_pieces[k].ring.data(), (int)m_hole_pieces[k].ring.size()}, m_hole_pieces[k].ref));
    else if (elem <= -10) out.push_back(Element::segment(m_seg_pts[wall_of(elem)].data()));
    else
      for (const Ring& r : m_ib_pieces) out.push_back(Element::polygon({r.data(), (int)r.size()}, m_ib_ref));
  }
  // Reference point of el for the side rule against `other` (a wall: its point nearest
  // to other's reference; two walls: the wall's midpoint), as place() defines it.
  Vec2 ref(int el, int other = -2) const {
    if (el >= 0) return m_out.particles.center[el];
    if (el == -1) return m_ib_ref;
    if (const int k = piece_of(el); k >= 0) return m_hole_pieces[k].ref;
    const auto& w = m_seg_pts[wall_of(el)];
    if (other == -2 || wall_of(other) >= 0) return 0.5 * (w[0] + w[1]);
    return nearest_on_segment(ref(other), w[0], w[1]);
  }
  static void instance(const Candidate& cand, Vec2 c, std::vector<Vec2>& v) {
    v.resize(cand.offsets.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = c + cand.offsets[i];  // Eq. 13
  }
  // A point touching one convex piece of P0 may lie inside another piece's locus. An
  // overlap of rounding depth (the point touches two pieces at their shared vertex or
  // diagonal, and was rounded to double) is a touch: certification repairs it.
  bool overlaps_compound_piece(Vec2 c, const Candidate& cand) {
    instance(cand, c, m_tmp);
    const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
    for (const Ring& r : m_ib_pieces) {
      const Poly_view w{r.data(), (int)r.size()};
      if (polygon_contact<K>(v, w) == Contact_state::overlap &&
          (fast || penetrates_at_least(v, w, tol::rounding_depth * cand.radius)))
        return true;
    }
    return false;
  }

  // ---- the boundary (boundary_impl.h) -------------------------------------------------
  void near_segments(Vec2 c, double r, std::vector<int>& out);
  bool crosses(Poly_view v, int s);
  // The same, with v's bounding box [lo, hi] computed once by a caller that tests many
  // segments (its first filter; a fine curved ring's segments are mostly beside v).
  bool crosses(Poly_view v, int s, Vec2 lo, Vec2 hi);
  bool contained(Poly_view v, Vec2 c, double r);
  double line_distance(Poly_view v, int s) const;  // Eq. 6-10
  // Its two parts: the Eq. 6 height of the particle's lowest vertex over the line, and
  // whether the particle is in the segment's active area (Eq. 8-10).
  double line_height(Poly_view v, int s) const;
  bool in_active_area(Poly_view v, int s) const;
  double segment_gap(Poly_view v, int s) const;
  bool touches_by_construction(int s, int d, int e) const;
  // The convex piece of a hole (convex_partition) that has segment s as an edge, -1 for
  // the outer ring's segments; built at the first call.
  int hole_piece(int s);
  struct Hole_piece {
    Ring ring;  // CCW
    Vec2 ref;   // its centroid
  };
  std::vector<Hole_piece> m_hole_pieces;
  std::vector<int> m_seg_piece;  // per segment: index into m_hole_pieces or -1
  Vec2 inner_normal(int s) const;

  // ---- certification (certify_impl.h) -------------------------------------------------
  void overlapped(Poly_view v, Vec2 c, double r, int d, int e, std::vector<int>& out);
  Vec2 away(Vec2 c, int d, int e, int wall) const;
  bool still_overlaps(const Candidate& cand, Vec2 c, int d, int e, int wall);
  bool repair(Candidate& cand, Vec2& c, int d, int e, int wall = -1);
  bool certify(Candidate& cand, Vec2& c, int d, int e, int wall = -1);
  /// A particle other than d and e overlaps the candidate deeper than any rounding
  /// (penetration >= tol::rounding_depth * r): certify() would find it blocked. Stops at
  /// the first; a cheap pre-check for strategies that try many candidates.
  bool blocked(Poly_view v, Vec2 c, double r, int d, int e);
  /// inradius_about(v, c), rounded down far more than its rounding (0 outside).
  static double disc_radius(Poly_view v, Vec2 c) { return std::max(0.0, inradius_about(v, c)) * (1 - 1e-12); }
  /// Do the inscribed discs of the candidate v (about c, circumradius r; rv its disc
  /// radius, computed here when < 0) and particle j (its centre at squared distance
  /// dist2) overlap by more than `depth`? Then v and j overlap by more (inradius_about).
  /// A margin far above the rounding of the exact tests this one answers for.
  bool discs_overlap(Poly_view v, Vec2 c, double r, double& rv, int j, double dist2, double depth) const {
    if (rv < 0) rv = disc_radius(v, c);
    const double deep = rv + m_inradius[j] - depth - 1e-12 * (r + std::fabs(c.x) + std::fabs(c.y));
    return deep > 0 && dist2 < deep * deep;
  }

  /// Adds the particle cand at c (its vertices in m_tmp) to the packing and the grid.
  void accept(const Candidate& cand, Vec2 c, bool fitted) {
    const int id = static_cast<int>(m_out.particles.count());
    m_out.particles.add({m_tmp.data(), (int)m_tmp.size()}, c, cand.size, cand.angle_deg, cand.shape, fitted,
                        cand.radius);
    m_grid.insert(id, c);
    m_inradius.push_back(disc_radius({m_tmp.data(), (int)m_tmp.size()}, c));
    m_rmax = std::max(m_rmax, cand.radius);
    if (m_p.progress) {
      m_area_placed += polygon_area({m_tmp.data(), (int)m_tmp.size()});
      if (((id + 1) & 4095) == 0) m_p.progress(id + 1, m_area_placed / m_dom.area());
    }
  }
  bool out_of_time(std::chrono::steady_clock::time_point t0) const {
    return m_p.time_limit_s > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > m_p.time_limit_s;
  }

  const Domain& m_dom;
  const Pack_params& m_p;
  Particle_source m_src;
  Packing m_out;
  Placement_scratch<K> m_scratch;
  std::vector<Element> m_pd, m_pe;
  std::vector<Vec2> m_tmp;
  std::vector<int> m_segs_near, m_over, m_tiny;  // m_tiny: rounding overlaps to repair
  std::vector<int> m_near_cache;                 // near_segments' last answer, for m_near_cells
  Segment_grid::Cell_box m_near_cells{};
  bool m_near_valid = false;
  std::vector<double> m_inradius;  // per particle: disc_radius about its reference point
  std::vector<int> m_tiny_walls;  // walls crossed by rounding only, to repair
  int m_last_outside = -1;        // the segment certify() last found crossed
  // Repair rounding crossings of walls other than d and e (a touch at two walls' common
  // vertex). The heuristics need it: their exact oracle finds such positions valid. The
  // fronts keep their outputs: on the 10 paper and hard scenes it changes, it is
  // neutral (summed density 7.471 without, 7.460 with).
  bool m_repair_wall_rounding = false;
  std::vector<Boundary_segment> m_segs;
  std::vector<std::array<Vec2, 2>> m_seg_pts;  // the same, as 2-gons for Element::segment
  struct Seg_frame {
    Vec2 t, n;   // b - a, and the unit inner normal (the domain on the left)
    double len;  // |b - a|
  };
  std::vector<Seg_frame> m_seg_frame;  // per segment: line_distance's frame, once
  std::unique_ptr<Domain_locator> m_loc;  // boundary segments binned, local exact point location
  std::size_t m_max_verts = 0;            // the most vertices one particle can have
  Particle_grid m_grid;
  double m_rmax = 0;
  double m_dom_mag = 0;  // largest coordinate magnitude of the domain
  std::vector<Ring> m_ib_pieces;  // P0's convex pieces (closed form, conforming start)
  Vec2 m_ib_ref;
  double m_area_placed = 0;  // for the progress callback only
};

template <class K>
std::size_t Placement_engine<K>::init_engine() {
  Vec2 lo, hi;
  m_dom.bbox(lo, hi);
  const double rmax = m_src.max_radius();
  m_loc = std::make_unique<Domain_locator>(m_dom, 2 * rmax);
  m_segs = m_loc->segments();
  m_seg_pts.reserve(m_segs.size());
  m_seg_frame.reserve(m_segs.size());
  for (const auto& b : m_segs) {
    m_seg_pts.push_back({b.a, b.b});
    const Vec2 t = b.b - b.a;
    const double len = norm(t);
    m_seg_frame.push_back({t, Vec2{-t.y / len, t.x / len}, len});
  }
  m_grid.init(lo, hi, 2 * rmax, std::max<std::int64_t>(1 << 16, 4 * m_p.max_particles));
  m_dom_mag = std::max({std::fabs(lo.x), std::fabs(lo.y), std::fabs(hi.x), std::fabs(hi.y)});
  m_out.particles.first.push_back(0);
  m_scratch.interval_first = m_p.interval_first;
  // Reserve for the most particles the domain can hold (smallest size, density 1):
  // untouched reserved pages cost no memory, and growth would copy everything.
  double amin = HUGE_VAL;  // smallest particle area: random shapes hold >= 5% of their circle
  for (const auto& sh : m_p.particles.shapes) {
    const double smin = sh.has_size ? sh.size.min : m_p.particles.size.min;
    amin = std::min(amin, (sh.random_min > 0 ? 0.05 * detmath::pi : polygon_area(sh.ref.view())) * smin * smin);
  }
  const double most = std::min<double>(static_cast<double>(m_p.max_particles), m_dom.area() / std::max(amin, 1e-300) + 16);
  const std::size_t np = static_cast<std::size_t>(std::min(most, 2e8));
  std::size_t nv = 0;
  for (const auto& sh : m_p.particles.shapes) nv = std::max<std::size_t>(nv, sh.random_min > 0 ? sh.random_max : sh.ref.v.size());
  m_max_verts = nv;
  m_out.particles.reserve(np, np * nv);
  m_inradius.reserve(np);
  return np;
}

}  // namespace afpack::detail

#include "boundary_impl.h"
#include "certify_impl.h"
