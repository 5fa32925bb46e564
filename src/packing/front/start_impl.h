// The initial fronts: three touching particles at the inner centre or a seed point
// (Fig. 7A), the ring around an interior boundary P0 (Fig. 8), and the open form's
// loop of walls from the outer rings (Alg. 7). Member definitions of Front_packer;
// included by front_impl.h.
#pragma once

namespace afpack::detail {

template <class K>
bool Front_packer<K>::place_first(Candidate& cand, Vec2 c, int touching) {
  instance(cand, c, m_tmp);
  const Poly_view v{m_tmp.data(), (int)m_tmp.size()};
  // contained() checks every boundary segment near the particle (P0's ring included) and,
  // if there is one, the centre; with none near, the first particles have no neighbour
  // inside to vouch for them, so the centre is checked here.
  if (!contained(v, c, cand.radius) || (m_segs_near.empty() && m_loc->side(c) <= 0)) return false;
  overlapped(v, c, cand.radius, touching, -2, m_over);
  if (!m_over.empty()) return false;
  accept(cand, c, false);
  return true;
}

template <class K>
bool Front_packer<K>::start_front() {
  Candidate cand;
  const std::string& mode = m_p.initial_front;
  const bool has_holes = [&] {
    for (const Region& g : m_dom.regions)
      if (!g.holes.empty()) return true;
    return false;
  }();
  const bool use_ib = mode == "hole" || (mode == "auto" && has_holes);
  if (use_ib) {  // §3.2.2: P0 -> P1 -> P2 -> P0
    if (m_p.ib_region < 0 || m_p.ib_region >= (int)m_dom.regions.size() || m_p.ib_hole < 0 ||
        m_p.ib_hole >= (int)m_dom.regions[m_p.ib_region].holes.size())
      throw Input_error("initial_front: hole " + std::to_string(m_p.ib_hole) + " of polygon " +
                        std::to_string(m_p.ib_region) + " does not exist");
    const Ring& hole = m_dom.regions[m_p.ib_region].holes[m_p.ib_hole];
    m_ib_pieces = convex_partition(hole);
    Ring ccw(hole.rbegin(), hole.rend());
    m_ib_ref = polygon_centroid({ccw.data(), (int)ccw.size()});
    for (int attempt = 0; attempt < 64; ++attempt) {
      m_src.next(cand);
      // P1 on the ray from P0's centroid, downwards first, then turning by 30 degrees.
      bool ok = false;
      for (int k = 0; k < 12 && !ok; ++k) {
        const double th = -detmath::pi / 2 + k * detmath::pi / 6;
        double s, co;
        detmath::sincos(th, s, co);
        Vec2 lo, hi;
        m_dom.bbox(lo, hi);
        const double L = 2 * norm(hi - lo) + 4 * cand.radius;
        bool got = false;
        Vec2 best;
        double bt = 0;
        for (const Ring& r : m_ib_pieces) {
          const auto pc = place_along_ray<K>(Element::polygon({r.data(), (int)r.size()}, m_ib_ref), cand.view(),
                                             m_ib_ref, Vec2{L * co, L * s}, m_scratch);
          if (!pc) continue;
          const Vec2 q{CGAL::to_double(pc->x()), CGAL::to_double(pc->y())};
          const double t = dot(q - m_ib_ref, Vec2{co, s});
          if (!got || t > bt) { got = true; bt = t; best = q; }
        }
        if (got && !overlaps_compound_piece(best, cand)) {
          instance(cand, best, m_tmp);
          ok = place_first(cand, best);
          if (!ok && !fast && repair(cand, best, -1, -1)) ok = place_first(cand, best);
        }
      }
      if (ok) break;
    }
    if (m_out.particles.count() < 1) return false;
    const int p0 = new_node(-1), p1 = new_node(0);
    link(p0, p1);
    link(p1, p0);
    m_front_size = 2;
    m_cursor = p1;  // segment P1 -> P0 places P2 (P0, P1, P2 counter-clockwise)
    m_c0 = m_ib_ref;
  } else {  // §3.2.1: three mutually touching particles, P1 -> P2 -> P3 -> P1
    Vec2 c0 = mode == "seed" ? m_p.seed_point : inner_centre(*m_loc);
    if (mode == "seed" && m_loc->side(c0) <= 0)
      throw Input_error("initial_front.seed: the seed point is not inside the domain");
    if (!seed_front(cand, c0)) return false;
  }
  // Eq. 17: inscribed radius about c0 = distance to the nearest boundary segment.
  m_r_eb = m_loc->side(m_c0) > 0 ? m_loc->distance(m_c0, HUGE_VAL) : 0;  // c0 outside (an IB centroid): no shortcut
  return true;
}

template <class K>
bool Front_packer<K>::seed_front(Candidate& cand, Vec2 c0, double room) {
  const std::size_t n0 = m_out.particles.count();
  // With a room radius, a draw larger than the room is shrunk to fit if its own size
  // range allows; the room is at least the smallest circumradius, so some draw fits.
  auto fit = [&] {
    if (cand.radius <= room) return true;
    const Shape_spec& sp = m_p.particles.shapes[cand.shape];
    const double smin = sp.has_size ? sp.size.min : m_p.particles.size.min;
    const double s = cand.size * (room / cand.radius) * (1 - 1e-12);
    if (s < smin) return false;
    cand.resize(s);
    return cand.radius <= room;
  };
  for (int attempt = 0; attempt < 64 && m_out.particles.count() == n0; ++attempt) {
    m_src.next(cand);
    if (fit()) place_first(cand, c0);
  }
  if (m_out.particles.count() == n0) return false;
  const int p1 = static_cast<int>(n0);
  // P2 beside P1, along +x first, then turning by 45 degrees (a pocket may be narrow).
  for (int attempt = 0; attempt < 64 && m_out.particles.count() == n0 + 1; ++attempt) {
    m_src.next(cand);
    double sn, cs;
    detmath::sincos((attempt % 8) * detmath::pi / 4, sn, cs);
    const double L = 4 * (m_out.particles.radius[p1] + cand.radius);
    const auto pc = place_along_ray<K>(Element::polygon(m_out.particles.poly(p1), m_out.particles.center[p1]),
                                       cand.view(), m_out.particles.center[p1], Vec2{L * cs, L * sn}, m_scratch);
    if (!pc) continue;
    Vec2 q{CGAL::to_double(pc->x()), CGAL::to_double(pc->y())};
    if (!place_first(cand, q, p1) && !fast && repair(cand, q, p1, p1)) place_first(cand, q, p1);
  }
  m_c0 = c0;
  if (m_out.particles.count() < n0 + 2) return true;  // a lone particle: no front, but progress
  const int n1 = new_node(p1), n2 = new_node(p1 + 1);
  link(n1, n2);
  link(n2, n1);
  m_front_size = 2;
  m_cursor = n2;  // segment P2 -> P1 places P3 (P1, P2, P3 counter-clockwise)
  return true;
}

template <class K>
std::unique_ptr<Clearance_field> Front_packer<K>::end_behind(std::vector<Room>& rooms, bool& valid,
                                                             Room_search_control& control, bool cancel) {
  std::unique_ptr<Clearance_field> field = m_behind->finish(rooms, valid, cancel);
  control = m_behind->final_control();
  m_out.stats.room_background_rounds = m_behind->rounds();
  m_out.stats.room_background_evaluations = m_behind->evaluations();
  m_behind.reset();
  return field;
}

template <class K>
bool Front_packer<K>::reseed(Candidate& cand) {
  const double T = smallest_circumradius(m_p.particles);
  const auto& ps = m_out.particles;
  auto obstacles = [&] {
    return Obstacles{ps.verts.data(), ps.first.data(), ps.center.data(), ps.radius.data(), ps.count()};
  };
  // The first search may restart from the rooms the background rounds left (see
  // room_behind.h): the same answer, most of the work already done on the other core.
  std::vector<Room> behind;
  bool behind_valid = false;
  Room_search_control behind_control;
  if (!m_field) {
    if (m_behind) {
      m_field = end_behind(behind, behind_valid, behind_control, false);
    } else {
      m_field = std::make_unique<Clearance_field>(*m_loc, 2 * m_src.max_radius());
    }
  }
  for (;;) {
    while (m_room_next < m_room.size()) {
      const Room r = m_room[m_room_next++];
      m_field->update(obstacles());
      const double g = m_field->eval(r.centre, T);
      if (g < T) continue;  // filled since the sweep
      // The old front is dead: a new one starts here, on its own.
      for (Node& nd : m_nodes) nd.alive = false;
      m_front_size = 0;
      m_heap = {};
      m_revivals = 0;
      m_consecutive_dead = 0;
      m_layer_wall = -2;
      m_particle_front = true;
      ++m_out.stats.reseeds;
      if (m_trace) std::fprintf(stderr, "reseed at (%g, %g), clearance %g\n", r.centre.x, r.centre.y, g);
      if (!seed_front(cand, r.centre, g)) continue;
      m_r_eb = g;  // Eq. 17 about the new centre: the empty disc is inside the domain
      if (m_open) {
        m_lowest = true;  // a pocket fills lowest first
        for (int k = 0; k < static_cast<int>(m_nodes.size()); ++k)
          if (m_nodes[k].alive) schedule(k);
      }
      m_src.next(cand);
      return true;
    }
    if (m_out.stats.room_sweeps >= tol::max_room_sweeps) {
      m_out.stats.room_left = true;
      return false;
    }
    ++m_out.stats.room_sweeps;
    const auto t0 = std::chrono::steady_clock::now();
    m_field->update(obstacles());
    long evals = 0;
    // After the first search only its room cells can still hold room.
    const std::vector<Room> last = std::move(m_room);
    // The first sweep restarts from the background rounds' rooms if there are any (the
    // same rooms as from the root: room_behind.h), later ones from the last sweep's.
    if (behind_valid) m_room = find_room(*m_field, T, &evals, &behind, &behind_control);
    else m_room = find_room(*m_field, T, &evals, m_out.stats.room_sweeps > 1 ? &last : nullptr);
    behind_valid = false;
    m_out.stats.room_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    m_room_next = 0;
    m_out.stats.room_evaluations += evals;
    if (m_room.empty()) return false;
  }
}

template <class K>
void Front_packer<K>::start_open_front() {
  // Each outer ring, reversed, is a loop of walls with the domain on its right.
  for (std::size_t g = 0; g < m_dom.regions.size(); ++g) {
    std::vector<int> walls;
    for (std::size_t s = 0; s < m_segs.size(); ++s)
      if (m_segs[s].region == (int)g && m_segs[s].ring == 0) walls.push_back(static_cast<int>(s));
    std::vector<int> nodes;
    for (auto it = walls.rbegin(); it != walls.rend(); ++it) nodes.push_back(new_node(wall_elem(*it)));
    for (std::size_t k = 0; k < nodes.size(); ++k) link(nodes[k], nodes[(k + 1) % nodes.size()]);
    m_front_size += static_cast<int>(nodes.size());
    if (m_lowest) {
      for (int n : nodes) {
        m_nodes[n].dead = ceiling_corner(n);
        schedule(n);
      }
      continue;
    }
    // Layers (Alg. 7): only the corner at the lowest vertex along gravity is open; the
    // first layer runs along the wall leaving it (Fig. 4C, then Fig. 4B).
    if (g != 0) {  // one region is packed in layers; others take the lowest-first order
      for (int n : nodes) {
        m_nodes[n].dead = ceiling_corner(n);
        schedule(n);
      }
      continue;
    }
    int best = nodes[0];
    double bh = HUGE_VAL, ba = HUGE_VAL;
    const Vec2 gv = m_p.gravity, across{-gv.y, gv.x};
    for (int n : nodes) {
      // Segment (n, next): walls s_k -> s_{k-1} meet at the start of s_k.
      const Vec2 v = m_seg_pts[wall_of(m_nodes[n].elem)][0];
      const double h = -dot(v, gv), t = dot(v, across);
      if (h < bh || (h == bh && t < ba)) { bh = h; ba = t; best = n; }
    }
    for (int n : nodes) m_nodes[n].dead = n != best;
    m_cursor = best;
    m_layer_wall = m_nodes[best].elem;
  }
  m_r_eb = 0;  // no Eq. 18 shortcut: the walls are the front
}

}  // namespace afpack::detail
