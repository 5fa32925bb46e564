// CGAL Arrangement_2 of the mesh (CGAL-heavy: this is its only translation unit).
#include "afpack/mesh/arrangement.h"

#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_non_caching_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/Arr_iostream.h>
#include <CGAL/IO/Arr_text_formatter.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <tuple>
#include <sstream>

#include "afpack/core/error.h"
#include "arrangement_sweep.h"

namespace afpack {

namespace {

struct Face_tag {
  int kind = 2;  // 0 particle, 1 void, 2 outside or hole
  long id = -1;
};
std::ostream& operator<<(std::ostream& os, const Face_tag& t) { return os << t.kind << ' ' << t.id; }
std::istream& operator>>(std::istream& is, Face_tag& t) { return is >> t.kind >> t.id; }

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// The non-caching traits: their predicates are the kernel's on the segments' end points,
// exact with Epick. The caching Arr_segment_traits_2 compares slopes of supporting lines
// it constructs, inexactly with Epick: two edges leaving a point almost together (welds of
// 1e-2 make such slivers) were then misordered and the sweep stopped on a precondition.
using Traits = CGAL::Arr_non_caching_segment_traits_2<K>;
using Dcel = CGAL::Arr_face_extended_dcel<Traits, Face_tag>;
using Arr = CGAL::Arrangement_2<Traits, Dcel>;
using Formatter = CGAL::Arr_face_extended_text_formatter<Arr>;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double ccb_area(Arr::Ccb_halfedge_const_circulator c) {
  const auto start = c;
  const K::Point_2 o = c->source()->point();
  double s = 0;
  do {
    const K::Point_2 a = c->source()->point(), b = c->target()->point();
    s += (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  } while (++c != start);
  return 0.5 * s;
}

Arrangement_summary summarise(const Arr& arr, std::size_t particles, std::size_t cells) {
  Arrangement_summary s;
  s.vertices = arr.number_of_vertices();
  s.edges = arr.number_of_edges();
  s.faces = arr.number_of_faces();
  s.cell_area.assign(cells, -1);
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    const Face_tag& t = f->data();
    if (t.kind == 0) ++s.particle_faces;
    else if (t.kind == 1) ++s.void_faces;
    else ++s.outside_faces;
    if (f->is_unbounded()) continue;
    if (f->number_of_holes() > 0 && t.kind != 2) ++s.faces_with_holes;
    if (t.kind == 2) continue;
    const std::size_t c = t.kind == 0 ? static_cast<std::size_t>(t.id) : particles + static_cast<std::size_t>(t.id);
    if (c < cells) {
      double a = ccb_area(f->outer_ccb());
      for (auto h = f->holes_begin(); h != f->holes_end(); ++h) a += ccb_area(*h);
      s.cell_area[c] = a;
    }
  }
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) s.vertex_xy.push_back({v->point().x(), v->point().y()});
  std::sort(s.vertex_xy.begin(), s.vertex_xy.end());
  return s;
}

}  // namespace

Arrangement_summary mesh_arrangement(const Mesh& m, bool sweep, std::string* text) {
  // Every undirected edge once; the cell on the left of each directed cell edge, as
  // sorted (u << 32 | v, cell) pairs.
  std::vector<std::pair<std::uint64_t, long>> left;
  left.reserve(m.cell_verts.size());
  for (std::size_t c = 0; c < m.cells(); ++c) {
    const std::uint32_t* r = m.cell(c);
    const std::size_t n = m.cell_size(c);
    for (std::size_t i = 0; i < n; ++i)
      left.push_back({(static_cast<std::uint64_t>(r[i]) << 32) | r[(i + 1) % n], static_cast<long>(c)});
  }
  std::sort(left.begin(), left.end());
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> und = mesh_edges(m);
  std::vector<Traits::X_monotone_curve_2> curves;
  curves.reserve(und.size());
  for (const auto& e : und)
    curves.emplace_back(K::Point_2(m.points[e.first].x, m.points[e.first].y),
                        K::Point_2(m.points[e.second].x, m.points[e.second].y));

  if (sweep) return mesh_arrangement_sweep(m, und);
  const auto t0 = std::chrono::steady_clock::now();
  Arr arr;
  CGAL::insert_non_intersecting_curves(arr, curves.begin(), curves.end());
  const double build_s = seconds_since(t0);

  // Tag: a face's outer CCB has the face on its left; look that halfedge up.
  const auto t1 = std::chrono::steady_clock::now();
  // Point -> mesh point id: the points sorted by (x, y) (they are distinct).
  std::vector<std::uint32_t> by_xy(m.points.size());
  for (std::uint32_t i = 0; i < by_xy.size(); ++i) by_xy[i] = i;
  auto less_xy = [&](std::uint32_t a, std::uint32_t b) {
    return std::tie(m.points[a].x, m.points[a].y) < std::tie(m.points[b].x, m.points[b].y);
  };
  std::sort(by_xy.begin(), by_xy.end(), less_xy);
  auto find_id = [&](const K::Point_2& p) -> long {
    const auto it = std::lower_bound(by_xy.begin(), by_xy.end(), p, [&](std::uint32_t a, const K::Point_2& q) {
      return std::make_pair(m.points[a].x, m.points[a].y) < std::make_pair(q.x(), q.y());
    });
    return it != by_xy.end() && m.points[*it].x == p.x() && m.points[*it].y == p.y() ? static_cast<long>(*it) : -1;
  };
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    Face_tag t;
    if (!f->is_unbounded()) {
      const auto h = f->outer_ccb();
      const long u = find_id(h->source()->point()), v = find_id(h->target()->point());
      if (u >= 0 && v >= 0) {
        const std::uint64_t key = (static_cast<std::uint64_t>(u) << 32) | static_cast<std::uint64_t>(v);
        const auto c = std::lower_bound(left.begin(), left.end(), std::make_pair(key, -1L));
        if (c != left.end() && c->first == key) {
          const std::size_t cell = static_cast<std::size_t>(c->second);
          t.kind = cell < m.particles ? 0 : 1;
          t.id = static_cast<long>(cell < m.particles ? cell : cell - m.particles);
        }
      }
    }
    f->set_data(t);
  }
  const double tag_s = seconds_since(t1);
  if (text) {
    std::ostringstream os;
    os.precision(17);
    Formatter fmt;
    CGAL::IO::write(arr, os, fmt);
    *text = os.str();
  }
  Arrangement_summary s = summarise(arr, m.particles, m.cells());
  s.build_s = build_s;
  s.tag_s = tag_s;
  return s;
}

Arrangement_summary read_arrangement(const std::string& text, const std::string& source, std::size_t cells) {
  std::istringstream is(text);
  Arr arr;
  Formatter fmt;
  try {
    CGAL::IO::read(arr, is, fmt);
  } catch (const std::exception& e) {
    throw Input_error(source + ": not a CGAL arrangement text: " + e.what());
  }
  // CGAL's reader leaves the stream failed even after a complete read: check the
  // header's counts instead.
  auto header = [&](const std::string& key) {
    const auto at = text.find("# " + key + "\n");
    return at == std::string::npos ? -1L : std::atol(text.c_str() + at + key.size() + 3);
  };
  if (header("number_of_vertices") != static_cast<long>(arr.number_of_vertices()) ||
      header("number_of_edges") != static_cast<long>(arr.number_of_edges()) ||
      header("number_of_faces") != static_cast<long>(arr.number_of_faces()))
    throw Input_error(source + ": not a complete CGAL arrangement text (its counts do not match what was read)");
  std::size_t particles = 0;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) particles += f->data().kind == 0;
  return summarise(arr, particles, cells);
}

}  // namespace afpack
