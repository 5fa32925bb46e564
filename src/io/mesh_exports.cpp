#include "afpack/io/mesh_exports.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <vector>

#include "afpack/io/wkt.h"

namespace afpack {

namespace {

long count_close_points(const Mesh& m, double d) {
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
  auto key = [](std::int64_t x, std::int64_t y) { return x * 73856093 ^ y * 19349663; };
  auto cx = [&](double v) { return static_cast<std::int64_t>(std::floor(v / d)); };
  for (std::uint32_t i = 0; i < m.points.size(); ++i) grid[key(cx(m.points[i].x), cx(m.points[i].y))].push_back(i);
  long n = 0;
  for (std::uint32_t i = 0; i < m.points.size(); ++i) {
    const Vec2 p = m.points[i];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find(key(cx(p.x) + dx, cx(p.y) + dy));
        if (it == grid.end()) continue;
        for (std::uint32_t j : it->second)
          if (j > i && norm(m.points[j] - p) < d) ++n;
      }
  }
  return n;
}

}  // namespace

std::string mesh_vtu(const Mesh& m, const Mesh_fields* fields) {
  std::string s;
  s += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  s += "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" + std::to_string(m.points.size()) + "\" NumberOfCells=\"" +
       std::to_string(m.cells()) + "\">\n";
  s += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec2& p : m.points) s += format_double(p.x) + " " + format_double(p.y) + " 0\n";
  s += "</DataArray>\n</Points>\n";
  if (fields && !fields->point_scalars.empty()) {
    s += "<PointData>\n";
    for (const auto& f : fields->point_scalars) {
      s += "<DataArray type=\"Float64\" Name=\"" + f.first + "\" format=\"ascii\">\n";
      for (double v : f.second) s += format_double(v) + "\n";
      s += "</DataArray>\n";
    }
    s += "</PointData>\n";
  }
  s += "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < m.cells(); ++c) {
    for (std::size_t i = 0; i < m.cell_size(c); ++i) s += (i ? " " : "") + std::to_string(m.cell(c)[i]);
    s += "\n";
  }
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < m.cells(); ++c) s += std::to_string(m.cell_first[c + 1]) + "\n";
  s += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < m.cells(); ++c) s += "7\n";  // VTK_POLYGON
  s += "</DataArray>\n</Cells>\n<CellData Scalars=\"kind\">\n<DataArray type=\"Int32\" Name=\"kind\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < m.cells(); ++c) s += m.kind[c] == Mesh::particle ? "0\n" : "1\n";
  s += "</DataArray>\n<DataArray type=\"Int32\" Name=\"id\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < m.cells(); ++c) s += std::to_string(c < m.particles ? c : c - m.particles) + "\n";
  s += "</DataArray>\n<DataArray type=\"Float64\" Name=\"area\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < m.cells(); ++c) s += format_double(m.area[c]) + "\n";
  s += "</DataArray>\n";
  if (fields)
    for (const auto& f : fields->cell_vectors) {
      s += "<DataArray type=\"Float64\" Name=\"" + f.first + "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const Vec2& v : f.second) s += format_double(v.x) + " " + format_double(v.y) + " 0\n";
      s += "</DataArray>\n";
    }
  s += "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return s;
}

std::string particles_vtu(const Polygon_list& ps, const std::vector<int>& shape, const std::vector<double>& size,
                          const std::vector<double>& angle_deg, const std::vector<int>& coordination) {
  const std::size_t n = ps.count();
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  s += "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" + std::to_string(ps.verts.size()) + "\" NumberOfCells=\"" +
       std::to_string(n) + "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec2& p : ps.verts) s += format_double(p.x) + " " + format_double(p.y) + " 0\n";
  s += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) {
    for (std::uint32_t i = ps.first[k]; i < ps.first[k + 1]; ++i) s += (i > ps.first[k] ? " " : "") + std::to_string(i);
    s += "\n";
  }
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) s += std::to_string(ps.first[k + 1]) + "\n";
  s += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) s += "7\n";
  s += "</DataArray>\n</Cells>\n<CellData Scalars=\"coordination\">\n";
  auto ints = [&](const char* name, auto get) {
    s += std::string("<DataArray type=\"Int32\" Name=\"") + name + "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) s += std::to_string(get(k)) + "\n";
    s += "</DataArray>\n";
  };
  auto reals = [&](const char* name, const std::vector<double>& v) {
    s += std::string("<DataArray type=\"Float64\" Name=\"") + name + "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) s += format_double(k < v.size() ? v[k] : 0.0) + "\n";
    s += "</DataArray>\n";
  };
  ints("id", [](std::size_t k) { return static_cast<long>(k); });
  ints("shape", [&](std::size_t k) { return k < shape.size() ? shape[k] : -1; });
  reals("size", size);
  reals("angle", angle_deg);
  ints("coordination", [&](std::size_t k) { return k < coordination.size() ? coordination[k] : 0; });
  s += "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return s;
}

std::string mesh_off(const Mesh& m) {
  std::string s = "OFF\n" + std::to_string(m.points.size()) + " " + std::to_string(m.cells()) + " 0\n";
  for (const Vec2& p : m.points) s += format_double(p.x) + " " + format_double(p.y) + " 0\n";
  for (std::size_t c = 0; c < m.cells(); ++c) {
    s += std::to_string(m.cell_size(c));
    for (std::size_t i = 0; i < m.cell_size(c); ++i) s += " " + std::to_string(m.cell(c)[i]);
    s += "\n";
  }
  return s;
}

std::string mesh_veamy(const Mesh& m, long* close_points) {
  if (close_points) *close_points = count_close_points(m, 1e-5);
  std::string s = std::to_string(m.points.size()) + "\n";
  for (const Vec2& p : m.points) s += format_double(p.x) + " " + format_double(p.y) + "\n";
  s += std::to_string(m.cells()) + "\n";
  for (std::size_t c = 0; c < m.cells(); ++c) {
    s += std::to_string(m.cell_size(c));
    for (std::size_t i = 0; i < m.cell_size(c); ++i) s += " " + std::to_string(m.cell(c)[i] + 1);
    s += "\n";
  }
  return s;
}

std::string mesh_torres(const Mesh& m) {
  const auto edges = mesh_edges(m);
  std::vector<std::uint32_t> border;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bsegs;
  for (std::size_t r = 0; r + 1 < m.boundary_first.size(); ++r) {
    const std::uint32_t b = m.boundary_first[r], n = m.boundary_first[r + 1] - b;
    for (std::uint32_t i = 0; i < n; ++i) {
      border.push_back(m.boundary_verts[b + i]);
      bsegs.push_back({m.boundary_verts[b + i], m.boundary_verts[b + (i + 1) % n]});
    }
  }
  std::string s = std::to_string(m.points.size()) + " " + std::to_string(edges.size()) + " 1 " +
                  std::to_string(m.particles) + " " + std::to_string(m.voids) + " " + std::to_string(border.size()) +
                  " " + std::to_string(bsegs.size()) + "\n";
  for (const Vec2& p : m.points) s += format_double(p.x) + " " + format_double(p.y) + "\n";
  for (const auto& e : edges) s += std::to_string(e.first) + " " + std::to_string(e.second) + "\n";
  s += "area\n";
  for (std::size_t c = 0; c < m.cells(); ++c) {
    s += std::to_string(m.cell_size(c));
    for (std::size_t i = 0; i < m.cell_size(c); ++i) s += " " + std::to_string(m.cell(c)[i]);
    s += " " + format_double(m.area[c]) + "\n";
  }
  for (std::uint32_t b : border) s += std::to_string(b) + "\n";
  for (const auto& e : bsegs) s += std::to_string(e.first) + " " + std::to_string(e.second) + "\n";
  return s;
}

std::string mesh_svg(const Mesh& m, std::size_t max_cells) {
  if (m.cells() > max_cells || m.points.empty()) return {};
  Vec2 lo = m.points[0], hi = m.points[0];
  for (const Vec2& p : m.points) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  const double w = hi.x - lo.x, h = hi.y - lo.y, mg = 0.02 * std::max(w, h), px = 900.0 / std::max(w, h);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"%.9g %.9g %.9g %.9g\">\n",
                (w + 2 * mg) * px, (h + 2 * mg) * px, lo.x - mg, -hi.y - mg, w + 2 * mg, h + 2 * mg);
  std::string s = buf;
  std::snprintf(buf, sizeof buf, "<g transform=\"scale(1,-1)\" stroke=\"#222\" stroke-width=\"%.6g\">\n", 0.4 / px);
  s += buf;
  for (std::size_t c = 0; c < m.cells(); ++c) {
    // Voids get a light edge so that neighbouring void cells stay apart.
    s += m.kind[c] == Mesh::particle ? "<polygon fill=\"#4e79a7\" points=\""
                                     : "<polygon fill=\"#f28e2b\" stroke=\"#fff4e6\" points=\"";
    for (std::size_t i = 0; i < m.cell_size(c); ++i) {
      const Vec2 p = m.points[m.cell(c)[i]];
      std::snprintf(buf, sizeof buf, "%.7g,%.7g ", p.x, p.y);
      s += buf;
    }
    s += "\"/>\n";
  }
  std::snprintf(buf, sizeof buf, "</g>\n<g transform=\"scale(1,-1)\" fill=\"none\" stroke=\"#000\" stroke-width=\"%.6g\">\n", 1.2 / px);
  s += buf;
  for (std::size_t r = 0; r + 1 < m.boundary_first.size(); ++r) {
    s += "<polygon points=\"";
    for (std::uint32_t i = m.boundary_first[r]; i < m.boundary_first[r + 1]; ++i) {
      const Vec2 p = m.points[m.boundary_verts[i]];
      std::snprintf(buf, sizeof buf, "%.7g,%.7g ", p.x, p.y);
      s += buf;
    }
    s += "\"/>\n";
  }
  return s + "</g>\n</svg>\n";
}

std::string contacts_csv(const Mesh& m) {
  std::string s = "i,j,type,ax,ay,bx,by,nx,ny,gap,welded\n";
  for (const Contact& c : m.contacts) {
    s += std::to_string(c.i) + "," + std::to_string(c.j) + "," + to_string(c.type) + "," + format_double(c.a.x) + "," +
         format_double(c.a.y) + "," + format_double(c.b.x) + "," + format_double(c.b.y) + "," +
         format_double(c.normal.x) + "," + format_double(c.normal.y) + "," + format_double(c.gap) + "," +
         (c.welded ? "1" : "0") + "\n";
  }
  return s;
}

}  // namespace afpack
