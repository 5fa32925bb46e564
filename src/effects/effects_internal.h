// What the effects share: conductivities per cell, expressions (muparser), the field
// picture, and the factories the registry calls.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "afpack/effects/effect.h"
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

/// SVG colour map of per-cell values over the mesh, with a colour bar and a title.
std::string cell_map_svg(const Mesh& m, const std::vector<double>& value, const std::string& title);

}  // namespace afpack
