// Output files of `afpack pack`, written atomically: every file goes to a staging
// directory first; the complete directory then replaces DIR by rename. A failed run
// leaves DIR as it was.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "afpack/domain/domain.h"
#include "afpack/packing/packing.h"

namespace afpack {

/// Text produced in pieces: into a string, or into a file through a buffer (large
/// outputs are streamed, never held whole in memory).
class Text_sink {
 public:
  virtual ~Text_sink() = default;
  virtual void write(const char* p, std::size_t n) = 0;
  void write(const std::string& s) { write(s.data(), s.size()); }
};
class String_sink : public Text_sink {
 public:
  explicit String_sink(std::string& s) : m_s(s) {}
  void write(const char* p, std::size_t n) override { m_s.append(p, n); }

 private:
  std::string& m_s;
};
using Text_producer = std::function<void(Text_sink&)>;

class Staged_output {
 public:
  explicit Staged_output(std::string dir);
  ~Staged_output();  ///< removes the staging directory unless committed
  void add(const std::string& name, const std::string& content);
  void add_streamed(const std::string& name, const Text_producer& produce);
  void commit();
  const std::vector<std::string>& names() const { return m_names; }  ///< files added, in order

 private:
  std::string m_dir, m_stage;
  std::vector<std::string> m_names;
  bool m_done = false;
};

/// Writes `content` to `path` via a temporary file in the same directory and rename.
/// Errors name `shown` (default: path) and the OS error.
void write_file_atomic(const std::string& path, const std::string& content, const std::string& shown = {});
/// The same, the content written by `produce` through a buffer.
void write_file_atomic(const std::string& path, const Text_producer& produce, const std::string& shown = {});

std::string particles_wkt(const Particle_set& ps);
void write_particles_wkt(const Particle_set& ps, Text_sink& out);
/// Columns id,shape,cx,cy,size,angle,vertices,boundary_fitted,principal_angle,coordination:
/// principal_angle is the major axis of the second moment (-1: isotropic, e.g. regular);
/// coordination the contact count when the mesh stage ran (`coordination` non-null), else -1.
std::string particles_csv(const Particle_set& ps, const std::vector<std::string>& shape_names,
                          const std::vector<int>* coordination = nullptr);
void write_particles_csv(const Particle_set& ps, const std::vector<std::string>& shape_names,
                         const std::vector<int>* coordination, Text_sink& out);
/// The scene's "packing_svg": {"color": "shape" | "size" | "contacts", "max_particles": N}.
struct Packing_svg_options {
  std::string color = "shape";         ///< shape (boundary-fitted in gold), size (viridis), contacts (per count)
  std::size_t max_particles = 300000;  ///< above it: a heat map of the solid fraction instead
};
/// SVG of the domain and particles, y up. `coordination` is needed for color "contacts".
std::string packing_svg(const Domain& d, const Particle_set& ps, const Packing_svg_options& opt = {},
                        const std::vector<int>* coordination = nullptr);

}  // namespace afpack
