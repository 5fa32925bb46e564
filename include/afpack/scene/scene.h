// The scene file (JSON): what to pack, where, and how. Parsed strictly: an unknown
// field, a wrong type or an impossible value is an Input_error naming the file and
// the field path, so a typo never silently falls back to a default.
#pragma once
#include <string>

#include "afpack/domain/domain.h"
#include "afpack/packing/packing.h"

namespace afpack {

struct Scene {
  std::string path;  ///< the scene file, for messages and relative paths
  Domain domain;     ///< validated
  Pack_params params;
};

/// Reads and validates `path`. Throws Input_error.
Scene load_scene(const std::string& path);
/// Same, from text (paths inside are resolved against `base_dir`).
Scene parse_scene(const std::string& text, const std::string& source, const std::string& base_dir);

/// Reads a whole file; Input_error naming it if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace afpack
