// Effects: what a scene asks to simulate on the medium (the scene's "effects" list).
// Each effect type is one file in src/effects/ and one line in src/effects/registry.cpp;
// it parses its own fields (errors name them), runs on the mesh of particles and voids,
// and returns its report object and any files it was asked for.
#pragma once
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "afpack/domain/domain.h"
#include "afpack/mesh/mesh.h"

namespace afpack {

struct Effect_context {
  const Domain& domain;
  const Mesh& mesh;
  const std::vector<int>* particle_shape = nullptr;   ///< per particle: its shape index
  const std::vector<std::string>* shape_names = nullptr;
};

struct Effect_result {
  std::string report_json;                                ///< the report's effects.<type> object
  std::vector<std::pair<std::string, std::string>> files; ///< (name, content) asked for
  Mesh_fields fields;
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual const char* type() const = 0;
  /// `wants(name)`: whether the scene's outputs ask for that file.
  virtual Effect_result run(const Effect_context& ctx, const std::function<bool(const std::string&)>& wants) const = 0;
  /// What the effect needs of the domain, checked when the scene is read (before any
  /// packing); throws Input_error naming the field.
  virtual void check_domain(const Domain&) const {}
};

/// Parses one entry of "effects" (`path` is "effects[i]", `src` the scene file).
/// `shape_names` lets per-shape values be checked. Throws Input_error.
std::unique_ptr<Effect> parse_effect(const nlohmann::json& j, const std::string& path, const std::string& src,
                                     const std::vector<std::string>& shape_names);
/// The type names parse_effect knows, for messages.
const std::vector<std::string>& effect_types();

}  // namespace afpack
