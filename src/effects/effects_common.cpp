#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "afpack/core/error.h"
#include "afpack/io/svg_plot.h"
#include "effects_internal.h"

namespace afpack {

Conductivity Conductivity::parse(const Obj& parent, const std::string& key, const std::vector<std::string>& shapes) {
  Conductivity c;
  c.per_shape.assign(shapes.size(), -1);
  if (!parent.has(key)) return c;
  const Obj o = parent.sub(key, {"particle", "void", "shapes"});
  c.particle = o.positive("particle", 1);
  c.void_ = o.positive("void", 1);
  if (o.has("shapes")) {
    const auto& js = o.raw("shapes");
    if (!js.is_object()) o.fail("shapes: must be an object {\"shape name\": k}");
    for (auto it = js.begin(); it != js.end(); ++it) {
      const auto f = std::find(shapes.begin(), shapes.end(), it.key());
      std::string all;
      for (const auto& s : shapes) all += (all.empty() ? "" : ", ") + s;
      if (f == shapes.end())
        throw Input_error(o.src() + ": " + o.field("shapes." + it.key()) + ": no such shape (the scene's shapes: " + all + ")");
      if (!it.value().is_number() || !(it.value().get<double>() > 0))
        throw Input_error(o.src() + ": " + o.field("shapes." + it.key()) + ": must be a number > 0");
      c.per_shape[static_cast<std::size_t>(f - shapes.begin())] = it.value().get<double>();
    }
  }
  return c;
}

std::vector<double> Conductivity::per_cell(const Effect_context& ctx) const {
  std::vector<double> k(ctx.mesh.cells(), void_);
  for (std::size_t c = 0; c < ctx.mesh.particles; ++c) {
    k[c] = particle;
    if (ctx.particle_shape && c < ctx.particle_shape->size()) {
      const int s = (*ctx.particle_shape)[c];
      if (s >= 0 && static_cast<std::size_t>(s) < per_shape.size() && per_shape[s] > 0) k[c] = per_shape[s];
    }
  }
  return k;
}

std::vector<double> Solve_mesh::per_solve_cell(const std::vector<double>& v) const {
  if (!levels) return v;
  std::vector<double> out(refined.parent.size());
  for (std::size_t t = 0; t < out.size(); ++t) out[t] = v[refined.parent[t]];
  return out;
}

std::vector<Vec2> Solve_mesh::per_medium_cell(const std::vector<Vec2>& v) const {
  if (!levels) return v;
  std::vector<Vec2> out(medium.cells(), Vec2{0, 0});
  for (std::size_t t = 0; t < v.size(); ++t) out[refined.parent[t]] = out[refined.parent[t]] + refined.mesh.area[t] * v[t];
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = (1 / medium.area[c]) * out[c];
  return out;
}

int parse_refine(const Obj& o) { return static_cast<int>(o.integer("refine", 0, 6, 0)); }

Solve_mesh make_solve_mesh(const Mesh& m, int levels, const std::string& field) {
  if (levels > 0) {
    const double n = refined_triangles(m, levels);
    if (n > 2e7) {
      char b[160];
      std::snprintf(b, sizeof b, ".refine: %d levels would solve on %.3g triangles, above the limit of 2e7", levels, n);
      throw Input_error(field + b);
    }
  }
  return Solve_mesh{m, levels, levels ? refine_mesh(m, levels) : Refined_mesh{}};
}

Expression::Expression(const std::string& text, const std::string& field)
    : m_parser(std::make_shared<mu::Parser>()), m_x(std::make_shared<double>(0.5)), m_y(std::make_shared<double>(0.5)) {
  try {
    m_parser->DefineVar("x", m_x.get());
    m_parser->DefineVar("y", m_y.get());
    m_parser->SetExpr(text);
    const double v = m_parser->Eval();  // parses now: errors belong to the scene
    (void)v;
  } catch (const mu::Parser::exception_type& e) {
    throw Input_error(field + ": cannot parse \"" + text + "\": " + e.GetMsg());
  }
}

double Expression::operator()(double x, double y) const {
  *m_x = x, *m_y = y;
  return m_parser->Eval();
}

Expression number_or_expression(const Obj& o, const std::string& key) {
  const auto& v = o.raw(key);
  if (v.is_number()) return Expression(std::to_string(o.num(key)), o.src() + ": " + o.field(key));
  if (v.is_string()) return Expression(v.get<std::string>(), o.src() + ": " + o.field(key));
  throw Input_error(o.src() + ": " + o.field(key) + ": must be a number or an expression in x and y");
}

std::string cell_map_svg(const Mesh& m, const std::vector<double>& value, const std::string& title) {
  if (m.points.empty()) return {};
  Vec2 lo = m.points[0], hi = m.points[0];
  for (const Vec2& p : m.points) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  double vmin = *std::min_element(value.begin(), value.end()), vmax = *std::max_element(value.begin(), value.end());
  if (!(vmax > vmin)) vmax = vmin + 1;
  const double w = hi.x - lo.x, h = hi.y - lo.y, px = 800.0 / std::max(w, h);
  const double W = w * px, H = h * px;
  auto colour = [&](double v) { return viridis((v - vmin) / (vmax - vmin)); };
  char buf[256];
  std::snprintf(buf, sizeof buf, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\">\n", W + 140, H + 60);
  std::string s = buf;
  std::snprintf(buf, sizeof buf, "<text x=\"10\" y=\"22\" font-family=\"sans-serif\" font-size=\"16\">%s</text>\n", title.c_str());
  s += buf;
  std::snprintf(buf, sizeof buf, "<g transform=\"translate(10,40) scale(%.9g,%.9g) translate(%.9g,%.9g)\">\n", px, -px, -lo.x, -hi.y);
  s += buf;
  for (std::size_t c = 0; c < m.cells(); ++c) {
    const std::string col = colour(value[c]);
    s += "<polygon fill=\"" + col + "\" stroke=\"" + col + "\" stroke-width=\"" + std::to_string(0.3 / px) + "\" points=\"";
    for (std::size_t i = 0; i < m.cell_size(c); ++i) {
      std::snprintf(buf, sizeof buf, "%.7g,%.7g ", m.points[m.cell(c)[i]].x, m.points[m.cell(c)[i]].y);
      s += buf;
    }
    s += "\"/>\n";
  }
  s += "</g>\n";
  // Colour bar with five labelled ticks.
  const double bx = W + 30, by = 40, bh = H;
  for (int k = 0; k < 100; ++k) {
    std::snprintf(buf, sizeof buf, "<rect x=\"%.1f\" y=\"%.2f\" width=\"20\" height=\"%.2f\" fill=\"%s\"/>\n", bx,
                  by + bh * (99 - k) / 100.0, bh / 100.0 + 0.5, colour(vmin + (vmax - vmin) * (k + 0.5) / 100).c_str());
    s += buf;
  }
  for (int k = 0; k <= 4; ++k) {
    std::snprintf(buf, sizeof buf,
                  "<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"12\">%.4g</text>\n", bx + 26,
                  by + bh * (1 - k / 4.0) + 4, vmin + (vmax - vmin) * k / 4.0);
    s += buf;
  }
  return s + "</svg>\n";
}

}  // namespace afpack
