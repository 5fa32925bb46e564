// Effect "diffusion": -div(k grad u) = f with u = g on the boundary (Torres et al. §6),
// lowest-order VEM on every cell of the medium.
#include <chrono>
#include <cmath>

#include "afpack/core/error.h"
#include "afpack/effects/vem.h"
#include "effects_internal.h"

namespace afpack {

namespace {

class Diffusion : public Effect {
 public:
  Conductivity k;
  Expression source;                 // empty: 0
  std::vector<Expression> dirichlet; // one for all rings, or one per ring
  std::string field;                 // for messages
  int refine = 0;

  const char* type() const override { return "diffusion"; }

  Effect_result run(const Effect_context& ctx, const std::function<bool(const std::string&)>& wants) const override {
    const auto t0 = std::chrono::steady_clock::now();
    const Mesh& medium = ctx.mesh;
    const Solve_mesh sm = make_solve_mesh(medium, refine, field);
    const Mesh& m = sm.mesh();
    const std::size_t rings = m.boundary_first.size() - 1;
    if (dirichlet.size() > 1 && dirichlet.size() != rings)
      throw Input_error(field + ".boundary.dirichlet: " + std::to_string(dirichlet.size()) + " values for " +
                        std::to_string(rings) + " boundary rings");
    Vem_problem p;
    const std::vector<double> k_medium = k.per_cell(ctx);
    p.k = sm.per_solve_cell(k_medium);
    if (!source.empty()) p.f = [&](double x, double y) { return source(x, y); };
    p.fixed.assign(m.points.size(), 0);
    p.g.assign(m.points.size(), 0);
    for (std::size_t r = 0; r < rings; ++r)
      for (std::uint32_t i = m.boundary_first[r]; i < m.boundary_first[r + 1]; ++i) {
        const std::uint32_t v = m.boundary_verts[i];
        p.fixed[v] = 1;
        p.g[v] = dirichlet[dirichlet.size() == 1 ? 0 : r](m.points[v].x, m.points[v].y);
      }
    const Vem_solution s = solve_vem(m, p);
    Effect_result out;
    // Means over the cells solved on; the pictures and mesh.vtu over the medium's cells.
    double umin = s.u.empty() ? 0 : s.u[0], umax = umin, sum[2] = {0, 0}, area[2] = {0, 0};
    for (double u : s.u) umin = std::min(umin, u), umax = std::max(umax, u);
    for (std::size_t c = 0; c < m.cells(); ++c) {
      double cu = 0;
      for (std::size_t i = 0; i < m.cell_size(c); ++i) cu += s.u[m.cell(c)[i]];
      cu /= static_cast<double>(m.cell_size(c));
      const int ph = m.kind[c] == Mesh::particle ? 0 : 1;
      sum[ph] += cu * m.area[c], area[ph] += m.area[c];
    }
    const std::vector<double> u(s.u.begin(), s.u.begin() + static_cast<std::ptrdiff_t>(medium.points.size()));
    const std::vector<Vec2> grad = sm.per_medium_cell(s.grad);
    std::vector<double> cell_u(medium.cells(), 0), flux_mag(medium.cells(), 0);
    std::vector<Vec2> flux(medium.cells());
    for (std::size_t c = 0; c < medium.cells(); ++c) {
      for (std::size_t i = 0; i < medium.cell_size(c); ++i) cell_u[c] += u[medium.cell(c)[i]];
      cell_u[c] /= static_cast<double>(medium.cell_size(c));
      flux[c] = -k_medium[c] * grad[c];
      flux_mag[c] = norm(flux[c]);
    }
    nlohmann::ordered_json r;
    r["refine"] = refine;
    r["cells_solved"] = m.cells();
    r["unknowns"] = s.unknowns;
    r["nonzeros"] = s.nonzeros;
    r["solver"] = s.solver;
    r["residual"] = s.residual;
    r["triangulated_cells"] = s.triangulated_cells;
    r["u_min"] = umin;
    r["u_max"] = umax;
    r["u_mean"] = (sum[0] + sum[1]) / (area[0] + area[1]);
    r["u_mean_particles"] = area[0] > 0 ? sum[0] / area[0] : 0;
    r["u_mean_voids"] = area[1] > 0 ? sum[1] / area[1] : 0;
    r["assembly_s"] = s.assembly_s;
    r["solve_s"] = s.solve_s;
    if (wants("field.svg")) out.files.push_back({"field.svg", cell_map_svg(medium, cell_u, "u (diffusion), mean over each cell")});
    if (wants("flux.svg")) out.files.push_back({"flux.svg", cell_map_svg(medium, flux_mag, "|k grad u| (diffusion flux)")});
    out.fields.point_scalars.push_back({"u", u});
    out.fields.cell_vectors.push_back({"flux", flux});
    r["time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.report_json = r.dump();
    return out;
  }
};

}  // namespace

std::unique_ptr<Effect> make_diffusion(const nlohmann::json& j, const std::string& path, const std::string& src,
                                       const std::vector<std::string>& shapes) {
  const Obj o(j, path, src, {"type", "conductivity", "source", "boundary", "refine"});
  auto d = std::make_unique<Diffusion>();
  d->field = src + ": " + path;
  d->k = Conductivity::parse(o, "conductivity", shapes);
  d->refine = parse_refine(o);
  if (o.has("source")) d->source = number_or_expression(o, "source");
  const Obj b = o.sub("boundary", {"dirichlet"});
  const auto& g = b.raw("dirichlet");
  if (g.is_array()) {
    if (g.empty()) b.fail("dirichlet: an empty list (give one value, or one per boundary ring)");
    for (std::size_t i = 0; i < g.size(); ++i) {
      const std::string f = src + ": " + b.field("dirichlet") + "[" + std::to_string(i) + "]";
      if (g[i].is_number()) d->dirichlet.emplace_back(std::to_string(g[i].get<double>()), f);
      else if (g[i].is_string()) d->dirichlet.emplace_back(g[i].get<std::string>(), f);
      else throw Input_error(f + ": must be a number or an expression in x and y");
    }
  } else {
    d->dirichlet.push_back(number_or_expression(b, "dirichlet"));
  }
  return d;
}

}  // namespace afpack
