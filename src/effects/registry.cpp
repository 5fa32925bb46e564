// The effect types: one line each.
#include "afpack/core/error.h"
#include "afpack/scene/json_fields.h"
#include "effects_internal.h"

namespace afpack {

const std::vector<std::string>& effect_types() {
  static const std::vector<std::string> v = {"diffusion", "effective_conductivity"};
  return v;
}

std::unique_ptr<Effect> parse_effect(const nlohmann::json& j, const std::string& path, const std::string& src,
                                     const std::vector<std::string>& shapes) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    throw Input_error(src + ": " + path + ": must be an object with a \"type\" string");
  const std::string type = j["type"].get<std::string>();
  if (type == "diffusion") return make_diffusion(j, path, src, shapes);
  if (type == "effective_conductivity") return make_effective_conductivity(j, path, src, shapes);
  std::string all;
  for (const auto& t : effect_types()) all += (all.empty() ? "" : ", ") + t;
  throw Input_error(src + ": " + path + ".type: unknown effect '" + type + "' (one of: " + all + ")");
}

}  // namespace afpack
