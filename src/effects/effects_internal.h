// What the effects share: conductivities per cell, expressions (muparser), the field
// picture, and the factories the registry calls.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "afpack/effects/effect.h"
#include "afpack/mesh/refine.h"
#include "afpack/scene/json_fields.h"

namespace mu {
class Parser;
}

namespace afpack {

std::unique_ptr<Effect> make_diffusion(const nlohmann::json& j, const std::string& path, const std::string& src,
                                       const std::vector<std::string>& shapes);
std::unique_ptr<Effect> make_effective_conductivity(const nlohmann::json& j, const std::string& path,
                                                    const std::string& src, const std::vector<std::string>& shapes);

/// "conductivity": {"particle": k_p, "void": k_v, "shapes": {"<shape name>": k}}.
struct Conductivity {
  double particle = 1, void_ = 1;
  std::vector<double> per_shape;  ///< by shape index; < 0: none (use `particle`)
  static Conductivity parse(const Obj& parent, const std::string& key, const std::vector<std::string>& shapes);
  std::vector<double> per_cell(const Effect_context& ctx) const;
};

/// f(x, y) from text, parsed by muparser (variables x, y; its functions and constants).
/// Errors name the field and what muparser says.
class Expression {
 public:
  Expression() = default;
  Expression(const std::string& text, const std::string& field);
  double operator()(double x, double y) const;
  bool empty() const { return !m_parser; }

 private:
  std::shared_ptr<mu::Parser> m_parser;
  std::shared_ptr<double> m_x, m_y;
};

/// A number or an expression field.
Expression number_or_expression(const Obj& o, const std::string& key);

/// The mesh an effect solves on: the medium itself, or its refinement by the effect's
/// "refine": L (0-6; each level splits every triangle into four). Results map back to the
/// medium: its points keep their numbers, a cell's gradient is the area-weighted mean.
struct Solve_mesh {
  const Mesh& medium;
  int levels = 0;
  Refined_mesh refined;  ///< empty at level 0
  const Mesh& mesh() const { return levels ? refined.mesh : medium; }
  std::vector<double> per_solve_cell(const std::vector<double>& per_medium_cell) const;
  std::vector<Vec2> per_medium_cell(const std::vector<Vec2>& per_solve_cell) const;
};
/// Reads "refine" from an effect's fields (default 0).
int parse_refine(const Obj& o);
/// Refines m by `levels`; `field` names the effect for the error when the refined mesh
/// would exceed 2e7 triangles.
Solve_mesh make_solve_mesh(const Mesh& m, int levels, const std::string& field);

/// SVG colour map of per-cell values over the mesh, with a colour bar and a title.
std::string cell_map_svg(const Mesh& m, const std::vector<double>& value, const std::string& title);

}  // namespace afpack
