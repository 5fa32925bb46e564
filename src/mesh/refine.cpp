// Refinement of the medium (afpack/mesh/refine.h).
#include "afpack/mesh/refine.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "afpack/core/error.h"

namespace afpack {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<long, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: constraints that cross make CGAL throw instead of constructing
// a point; a conforming mesh has none.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

double tri_area(const std::vector<Vec2>& p, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  return 0.5 * ((p[b].x - p[a].x) * (p[c].y - p[a].y) - (p[c].x - p[a].x) * (p[b].y - p[a].y));
}

// Tags one cell's faces of a constrained triangulation (untagged faces carry -1): for
// each of its counter-clockwise edges v[i] -> v[i+1] (indices into vh), the face left of
// it and those reachable from there without crossing a constraint. Throws Input_error
// (`where`: the message's start) when an edge is not the triangulation's or the fill
// meets the outside or another cell's face.
void fill_cell(const Cdt& cdt, const std::vector<Cdt::Vertex_handle>& vh, const std::uint32_t* v, std::size_t n,
               long tag, std::vector<Cdt::Face_handle>& stack, const std::string& where) {
  const std::string cell = "cell " + std::to_string(tag);
  for (std::size_t i = 0; i < n; ++i) {
    Cdt::Face_handle f;
    int idx = 0;
    if (!cdt.is_edge(vh[v[i]], vh[v[(i + 1) % n]], f, idx))
      throw Input_error(where + "an edge of " + cell + " is split by a point (T-junction)");
    if (f->vertex(f->ccw(idx)) != vh[v[i]]) f = f->neighbor(idx);  // the face left of v[i] -> v[i+1]
    if (f->info() == tag) continue;
    if (cdt.is_infinite(f) || f->info() >= 0) throw Input_error(where + cell + " overlaps another cell or the outside");
    f->info() = tag;
    stack.push_back(f);
    while (!stack.empty()) {
      const Cdt::Face_handle g = stack.back();
      stack.pop_back();
      for (int j = 0; j < 3; ++j) {
        if (g->is_constrained(j)) continue;
        const Cdt::Face_handle h = g->neighbor(j);
        if (h->info() == tag) continue;
        if (cdt.is_infinite(h) || h->info() >= 0) throw Input_error(where + cell + " is not closed by its edges");
        h->info() = tag;
        stack.push_back(h);
      }
    }
  }
}

}  // namespace

std::vector<std::array<int, 3>> cell_triangles(const Mesh& m, std::size_t c) {
  const std::uint32_t* v = m.cell(c);
  const std::size_t n = m.cell_size(c);
  const std::string where = "mesh: ";
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> vh(n);
  std::vector<std::uint32_t> local(n);
  for (std::size_t i = 0; i < n; ++i) {
    vh[i] = cdt.insert(K::Point_2(m.points[v[i]].x, m.points[v[i]].y));
    vh[i]->info() = local[i] = static_cast<std::uint32_t>(i);
  }
  if (cdt.number_of_vertices() != n) throw Input_error(where + "cell " + std::to_string(c) + " has coinciding points");
  try {
    for (std::size_t i = 0; i < n; ++i) cdt.insert_constraint(vh[i], vh[(i + 1) % n]);
  } catch (const std::exception&) {
    throw Input_error(where + "two edges of cell " + std::to_string(c) + " cross");
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::vector<Cdt::Face_handle> stack;
  fill_cell(cdt, vh, local.data(), n, static_cast<long>(c), stack, where);
  std::vector<std::array<int, 3>> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() == static_cast<long>(c))
      out.push_back({static_cast<int>(f->vertex(0)->info()), static_cast<int>(f->vertex(1)->info()),
                     static_cast<int>(f->vertex(2)->info())});
  return out;
}

double refined_triangles(const Mesh& m, int levels) {
  double t = 0;
  for (std::size_t c = 0; c < m.cells(); ++c) t += static_cast<double>(m.cell_size(c)) - 2;
  return t * std::pow(4.0, levels);
}

Refined_mesh refine_mesh(const Mesh& m, int levels) {
  Refined_mesh out;
  Mesh& r = out.mesh;
  r.points = m.points;
  std::vector<std::uint32_t> tri;  // 3 per triangle
  {
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> vh(m.points.size());
    Cdt::Face_handle hint;
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      const std::size_t before = cdt.number_of_vertices();
      vh[i] = cdt.insert(K::Point_2(m.points[i].x, m.points[i].y), hint);
      if (cdt.number_of_vertices() == before)
        throw Input_error("mesh refinement: points " + std::to_string(vh[i]->info()) + " and " + std::to_string(i) +
                          " coincide");
      vh[i]->info() = static_cast<std::uint32_t>(i);
      hint = vh[i]->face();
    }
    try {
      for (const auto& e : mesh_edges(m)) cdt.insert_constraint(vh[e.first], vh[e.second]);
    } catch (const std::exception&) {
      throw Input_error("mesh refinement: two mesh edges cross (the mesh is not conforming)");
    }
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
    // Each cell is the flood fill, within constrained edges, from the faces left of its
    // (counter-clockwise) edges.
    std::vector<Cdt::Face_handle> stack;
    for (std::size_t c = 0; c < m.cells(); ++c)
      fill_cell(cdt, vh, m.cell(c), m.cell_size(c), static_cast<long>(c), stack, "mesh refinement: ");
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info() < 0) continue;  // a hole or outside the domain
      for (int j = 0; j < 3; ++j) tri.push_back(f->vertex(j)->info());
      out.parent.push_back(static_cast<std::uint32_t>(f->info()));
    }
  }
  // The triangles of each cell add up to its area (they tile it).
  std::vector<double> sum(m.cells(), 0);
  for (std::size_t t = 0; t < out.parent.size(); ++t) sum[out.parent[t]] += tri_area(r.points, tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]);
  for (std::size_t c = 0; c < m.cells(); ++c) {
    double ext = 0;  // rounding of the shoelace sums grows with the coordinates squared
    for (std::size_t i = 0; i < m.cell_size(c); ++i)
      ext = std::max({ext, std::fabs(m.points[m.cell(c)[i]].x), std::fabs(m.points[m.cell(c)[i]].y)});
    if (!(std::fabs(sum[c] - m.area[c]) <= 1e-9 * std::fabs(m.area[c]) + 1e-13 * ext * ext * m.cell_size(c)))
      throw Input_error("mesh refinement: the triangles of cell " + std::to_string(c) + " cover " +
                        std::to_string(sum[c]) + ", not its area " + std::to_string(m.area[c]));
  }
  r.boundary_first = m.boundary_first;
  r.boundary_verts = m.boundary_verts;
  r.boundary_ring = m.boundary_ring;
  for (int level = 0; level < levels; ++level) {
    std::unordered_map<std::uint64_t, std::uint32_t> mid;
    mid.reserve(tri.size() * 2);
    auto key = [](std::uint32_t a, std::uint32_t b) {
      return a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
    };
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto ins = mid.emplace(key(a, b), static_cast<std::uint32_t>(r.points.size()));
      if (ins.second) r.points.push_back({0.5 * (r.points[a].x + r.points[b].x), 0.5 * (r.points[a].y + r.points[b].y)});
      return ins.first->second;
    };
    std::vector<std::uint32_t> next;
    std::vector<std::uint32_t> parent;
    next.reserve(tri.size() * 4);
    parent.reserve(out.parent.size() * 4);
    for (std::size_t t = 0; t < out.parent.size(); ++t) {
      const std::uint32_t a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      for (std::uint32_t v : {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca}) next.push_back(v);
      for (int k = 0; k < 4; ++k) parent.push_back(out.parent[t]);
    }
    std::vector<std::uint32_t> first{0}, verts;
    for (std::size_t g = 0; g + 1 < r.boundary_first.size(); ++g) {
      const std::uint32_t b0 = r.boundary_first[g], b1 = r.boundary_first[g + 1];
      for (std::uint32_t i = b0; i < b1; ++i) {
        const std::uint32_t u = r.boundary_verts[i], v = r.boundary_verts[i + 1 < b1 ? i + 1 : b0];
        verts.push_back(u);
        const auto it = mid.find(key(u, v));
        if (it == mid.end()) throw Input_error("mesh refinement: a boundary edge is not an edge of the triangles");
        verts.push_back(it->second);
      }
      first.push_back(static_cast<std::uint32_t>(verts.size()));
    }
    r.boundary_first = std::move(first);
    r.boundary_verts = std::move(verts);
    tri = std::move(next);
    out.parent = std::move(parent);
  }
  r.cell_verts = std::move(tri);
  const std::size_t nt = out.parent.size();
  r.cell_first.resize(nt + 1);
  for (std::size_t t = 0; t <= nt; ++t) r.cell_first[t] = static_cast<std::uint32_t>(3 * t);
  r.kind.resize(nt);
  r.area.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    r.kind[t] = m.kind[out.parent[t]];
    r.area[t] = tri_area(r.points, r.cell_verts[3 * t], r.cell_verts[3 * t + 1], r.cell_verts[3 * t + 2]);
    // A sliver split at rounded midpoints (far from the origin) can fold to nothing: say
    // whose triangle it is, not the refined mesh's number.
    if (!(r.area[t] > 0)) {
      const std::uint32_t c = out.parent[t];
      throw Input_error("mesh refinement: at " + std::to_string(levels) + " level" + (levels == 1 ? "" : "s") +
                        " a triangle of cell " + std::to_string(c) + " (" +
                        (m.kind[c] == Mesh::particle ? "particle " + std::to_string(c)
                                                     : "void " + std::to_string(c - m.particles)) +
                        ") rounds to zero area: the coordinates cannot resolve it (a lower refine solves on it)");
    }
  }
  r.weld_tolerance = m.weld_tolerance;
  r.tolerance_floor = m.tolerance_floor;
  return out;
}

}  // namespace afpack
