// Effect "effective_conductivity": a unit macroscopic gradient along x or y (u = 0 on
// the domain's low side, u = L on the high side, insulated elsewhere); k_eff is the mean
// flux over the gradient, reported with the two-phase Hashin-Shtrikman and Wiener bounds.
#include <chrono>
#include <cmath>
#include <limits>

#include "afpack/core/error.h"
#include "afpack/effects/vem.h"
#include "effects_internal.h"

namespace afpack {

namespace {

// The domain's extent along the gradient's axis, and the band at each end within which a
// point counts as on that side (relative to the extent, and above the rounding of the
// coordinates).
struct Axis_ends {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, tol = 0;
  template <class Points>
  Axis_ends(const Points& pts, int axis) {
    double ext = 0;
    for (const Vec2& p : pts) {
      const double c = axis == 0 ? p.x : p.y;
      lo = std::min(lo, c), hi = std::max(hi, c);
      ext = std::max({ext, std::abs(p.x), std::abs(p.y)});
    }
    tol = 1e-9 * (hi - lo) + 16 * std::numeric_limits<double>::epsilon() * ext;
  }
};

class Effective_conductivity : public Effect {
 public:
  Conductivity k;
  int axis = 0;  // 0 = x, 1 = y
  int refine = 0;
  std::string field;

  const char* type() const override { return "effective_conductivity"; }

  Input_error no_sides() const {
    return Input_error(field + ".direction: the domain has no straight sides normal to " + (axis ? "y" : "x") +
                       " to hold the gradient (needs boundary points at both extremes)");
  }

  // A boundary segment on each end (both its vertices within the band): the mesh then
  // has at least those two boundary points there (the domain's vertices are its points,
  // and the particles lie within the domain's extent). Checked before packing: a circle
  // or a rotated box would otherwise fail only after the packing and the mesh.
  void check_domain(const Domain& d) const override {
    std::vector<Vec2> pts;
    const std::vector<Boundary_segment> segs = d.segments();
    for (const auto& s : segs) pts.push_back(s.a);
    const Axis_ends ends(pts, axis);
    // Per polygon: a polygon of a MULTIPOLYGON that does not reach both sides carries no
    // flux (insulated, or held at one side's value) but weighs in the mean: k_eff would
    // fall below Wiener's lower bound, to 0 for two polygons side by side.
    std::vector<char> at_lo(d.regions.size(), 0), at_hi(d.regions.size(), 0);
    for (const auto& s : segs) {
      const double a = axis == 0 ? s.a.x : s.a.y, b = axis == 0 ? s.b.x : s.b.y;
      at_lo[s.region] |= a <= ends.lo + ends.tol && b <= ends.lo + ends.tol;
      at_hi[s.region] |= a >= ends.hi - ends.tol && b >= ends.hi - ends.tol;
    }
    if (d.regions.size() == 1 && (!at_lo[0] || !at_hi[0])) throw no_sides();
    for (std::size_t r = 0; r < d.regions.size(); ++r)
      if (!at_lo[r] || !at_hi[r])
        throw Input_error(field + ".direction: polygon " + std::to_string(r + 1) + " of the domain has no straight side on the " +
                          (at_lo[r] ? "upper" : "lower") + " end, " + (axis ? "y" : "x") + " = " +
                          message_number(at_lo[r] ? ends.hi : ends.lo) + ": it would carry no flux between the two ends; every " +
                          "polygon must span the axis");
  }

  Effect_result run(const Effect_context& ctx, const std::function<bool(const std::string&)>&) const override {
    const auto t0 = std::chrono::steady_clock::now();
    const Solve_mesh sm = make_solve_mesh(ctx.mesh, refine, field);
    const Mesh& m = sm.mesh();
    auto coord = [&](Vec2 p) { return axis == 0 ? p.x : p.y; };
    const Axis_ends ends(m.points, axis);
    const double lo = ends.lo, hi = ends.hi, L = hi - lo, tol = ends.tol;
    Vem_problem p;
    p.k = sm.per_solve_cell(k.per_cell(ctx));
    p.fixed.assign(m.points.size(), 0);
    p.g.assign(m.points.size(), 0);
    long n_lo = 0, n_hi = 0;
    for (std::uint32_t v : m.boundary_verts) {
      const double c = coord(m.points[v]);
      if (c <= lo + tol) p.fixed[v] = 1, p.g[v] = 0, ++n_lo;
      else if (c >= hi - tol) p.fixed[v] = 1, p.g[v] = L, ++n_hi;
    }
    if (n_lo < 2 || n_hi < 2) throw no_sides();
    const Vem_solution s = solve_vem(m, p);
    double A = 0, q = 0, a_part = 0;
    for (std::size_t c = 0; c < m.cells(); ++c) {
      A += m.area[c];
      q += m.area[c] * p.k[c] * (axis == 0 ? s.grad[c].x : s.grad[c].y);
      if (m.kind[c] == Mesh::particle) a_part += m.area[c];
    }
    const double keff = q / A;  // mean of k du/dn over the unit gradient
    nlohmann::ordered_json r;
    r["direction"] = axis ? "y" : "x";
    r["k_eff"] = keff;
    const double f_p = a_part / A, f_v = 1 - f_p;
    r["fractions"] = {{"particle", f_p}, {"void", f_v}};
    bool two_phase = true;
    for (double v : k.per_shape) two_phase = two_phase && v < 0;
    if (two_phase) {
      // Two isotropic phases, k1 <= k2 with fractions f1, f2 (2D: the term is f / (2 k)).
      double k1 = k.void_, k2 = k.particle, f1 = f_v, f2 = f_p;
      if (k1 > k2) std::swap(k1, k2), std::swap(f1, f2);
      const double lower = k1 == k2 ? k1 : k1 + f2 / (1 / (k2 - k1) + f1 / (2 * k1));
      const double upper = k1 == k2 ? k2 : k2 + f1 / (1 / (k1 - k2) + f2 / (2 * k2));
      r["k"] = {{"particle", k.particle}, {"void", k.void_}};
      r["hashin_shtrikman"] = {{"lower", lower}, {"upper", upper}};
      r["wiener"] = {{"harmonic", 1 / (f1 / k1 + f2 / k2)}, {"arithmetic", f1 * k1 + f2 * k2}};
      r["within_hashin_shtrikman"] = keff >= lower * (1 - 1e-9) && keff <= upper * (1 + 1e-9);
    } else {
      r["hashin_shtrikman"] = nullptr;  // more than two phases
    }
    r["refine"] = refine;
    r["cells_solved"] = m.cells();
    r["unknowns"] = s.unknowns;
    r["solver"] = s.solver;
    r["residual"] = s.residual;
    r["triangulated_cells"] = s.triangulated_cells;
    r["time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Effect_result out;
    out.report_json = r.dump();
    return out;
  }
};

}  // namespace

std::unique_ptr<Effect> make_effective_conductivity(const nlohmann::json& j, const std::string& path,
                                                    const std::string& src, const std::vector<std::string>& shapes) {
  const Obj o(j, path, src, {"type", "conductivity", "direction", "refine"});
  auto e = std::make_unique<Effective_conductivity>();
  e->field = src + ": " + path;
  e->k = Conductivity::parse(o, "conductivity", shapes);
  const std::string d = o.str("direction", "x");
  if (d != "x" && d != "y") throw Input_error(src + ": " + o.field("direction") + ": must be \"x\" or \"y\"");
  e->axis = d == "y";
  e->refine = parse_refine(o);
  return e;
}

}  // namespace afpack
