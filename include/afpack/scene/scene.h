// The scene file (JSON): what to pack, where, and how. Parsed strictly: an unknown
// field, a wrong type or an impossible value is an Input_error naming the file and
// the field path, so a typo never silently falls back to a default.
#pragma once
#include <string>

#include "afpack/domain/domain.h"
#include <memory>
#include <vector>

#include "afpack/effects/effect.h"
#include "afpack/io/outputs.h"
#include "afpack/mesh/mesh.h"
#include "afpack/packing/packing.h"

namespace afpack {

struct Scene {
  std::string path;  ///< the scene file, for messages and relative paths
  Domain domain;     ///< validated
  Pack_params params;
  Mesh_params mesh;                  ///< "mesh": {"weld_tolerance": t}
  Packing_svg_options packing_svg;   ///< "packing_svg": {"color": ..., "max_particles": N}
  /// "outputs": the files to write besides report.json; "mesh" stands for every mesh
  /// file. Default: particles.wkt, particles.csv, domain.wkt, packing.svg.
  std::vector<std::string> outputs;
  /// "effects": what to simulate on the medium, in order (each needs the mesh).
  std::vector<std::shared_ptr<const Effect>> effects;
  bool wants(const std::string& file) const;
  bool wants_mesh() const;   ///< a mesh file, an effect or a statistics plot: the mesh stage must run
  bool wants_stats() const;  ///< a statistics plot ("stats" stands for all of them)
};

/// Every name "outputs" accepts, in writing order.
const std::vector<std::string>& output_names();
const std::vector<std::string>& mesh_output_names();
const std::vector<std::string>& stats_output_names();

/// Reads and validates `path`. Throws Input_error.
Scene load_scene(const std::string& path);
/// Same, from text (paths inside are resolved against `base_dir`).
Scene parse_scene(const std::string& text, const std::string& source, const std::string& base_dir);

/// Reads a whole file; Input_error naming it if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace afpack
