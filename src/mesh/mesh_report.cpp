// Queries on a built mesh (its edges, coordination) and the report's "mesh" object.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "afpack/mesh/mesh.h"

namespace afpack {

// Every undirected edge once: the cells' and the boundary's.
std::vector<std::pair<std::uint32_t, std::uint32_t>> mesh_edges(const Mesh& m) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
  auto ring = [&](const std::uint32_t* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) e.push_back({std::min(r[i], r[(i + 1) % n]), std::max(r[i], r[(i + 1) % n])});
  };
  for (std::size_t c = 0; c < m.cells(); ++c) ring(m.cell(c), m.cell_size(c));
  for (std::size_t r = 0; r + 1 < m.boundary_first.size(); ++r)
    ring(m.boundary_verts.data() + m.boundary_first[r], m.boundary_first[r + 1] - m.boundary_first[r]);
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

std::vector<int> coordination(const Mesh& m) {
  std::vector<int> z(m.particles, 0);
  for (const Contact& c : m.contacts) {
    z[c.i] += 1;
    if (c.j >= 0) z[c.j] += 1;
  }
  return z;
}

std::string mesh_report_json(const Mesh& m, const Domain& domain) {
  using json = nlohmann::ordered_json;
  json r;
  long pp = 0, pb = 0, type[3] = {0, 0, 0};
  for (const Contact& c : m.contacts) {
    (c.j < 0 ? pb : pp) += 1;
    type[static_cast<int>(c.type)] += 1;
  }
  const std::vector<int> z = coordination(m);
  double a_part = 0, a_void = 0, mean_d = 0;
  std::vector<double> va;
  for (std::size_t c = 0; c < m.cells(); ++c) {
    if (m.kind[c] == Mesh::particle) {
      a_part += m.area[c];
      mean_d += std::sqrt(4 * m.area[c] / M_PI);
    } else {
      a_void += m.area[c];
      va.push_back(m.area[c]);
    }
  }
  mean_d = m.particles ? mean_d / static_cast<double>(m.particles) : 0;
  const double A = domain.area();
  r["cells"] = m.cells();
  r["particle_cells"] = m.particles;
  r["voids"] = m.voids;
  r["bridges"] = m.bridges;
  r["contacts"] = {{"total", m.contacts.size()}, {"particle_particle", pp}, {"particle_boundary", pb},
                   {"vertex_edge", type[0]}, {"vertex_vertex", type[1]}, {"edge_edge", type[2]},
                   {"open", m.open_contacts}};
  r["porosity"] = a_void / A;
  r["one_minus_density"] = 1 - a_part / A;
  r["area_closure"] = (a_part + a_void - A) / A;  // 0 up to rounding: cells tile the domain
  json vj;
  std::sort(va.begin(), va.end());
  if (!va.empty()) {
    vj["min"] = va.front();
    vj["median"] = va[va.size() / 2];
    vj["max"] = va.back();
    // Log-binned histogram: decades split in 4, from the smallest void up.
    const double lo = std::floor(4 * std::log10(std::max(va.front(), 1e-300))) / 4;
    const double hi = std::floor(4 * std::log10(va.back())) / 4 + 0.25;
    const int nbin = std::max(1, static_cast<int>(std::lround((hi - lo) * 4)));
    std::vector<long> counts(nbin, 0);
    for (double a : va) {
      const int b = std::clamp(static_cast<int>(std::floor((std::log10(std::max(a, 1e-300)) - lo) * 4)), 0, nbin - 1);
      ++counts[b];
    }
    std::vector<double> edges;
    for (int b = 0; b <= nbin; ++b) edges.push_back(std::pow(10.0, lo + 0.25 * b));
    vj["histogram"] = {{"edges", edges}, {"counts", counts}};
    vj["largest_equivalent_diameter_over_mean_particle"] = mean_d > 0 ? std::sqrt(4 * va.back() / M_PI) / mean_d : 0;
  }
  r["void_area"] = vj;
  int zmax = 0;
  long rattlers = 0;
  double zsum = 0;
  for (int k : z) zmax = std::max(zmax, k), zsum += k, rattlers += k < 2;
  std::vector<long> zh(zmax + 1, 0);
  for (int k : z) ++zh[k];
  r["coordination"] = {{"mean", m.particles ? zsum / static_cast<double>(m.particles) : 0},
                       {"mean_particle_particle", m.particles ? 2.0 * static_cast<double>(pp) / static_cast<double>(m.particles) : 0},
                       {"histogram", zh},
                       {"note", "contacts per particle, boundary contacts included; histogram index = contacts"}};
  r["rattlers"] = rattlers;
  r["weld_tolerance"] = m.weld_tolerance;
  r["max_vertex_move"] = m.max_vertex_move;
  r["tolerance_floor"] = m.tolerance_floor;
  r["rollbacks"] = m.rollbacks;
  r["spaces_graph"] = {{"nodes", m.graph.nodes()}, {"links", m.graph.links.size()}};
  r["times"] = {{"contacts_s", m.times.contacts_s}, {"weld_s", m.times.weld_s},
                {"topology_s", m.times.topology_s}, {"check_s", m.times.check_s},
                {"voids_s", m.times.voids_s},       {"cells_s", m.times.cells_s},
                {"graph_s", m.times.graph_s},       {"contact_list_s", m.times.contact_list_s},
                {"total_s", m.times.total_s}};
  return r.dump();
}

}  // namespace afpack
