#include "afpack/io/outputs.h"

#include "afpack/core/shape.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "afpack/core/error.h"
#include "afpack/io/wkt.h"

namespace afpack {

namespace fs = std::filesystem;

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw Input_error(path + ": cannot write file");
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw Input_error(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Input_error(path + ": cannot rename temporary file into place");
  }
}

Staged_output::Staged_output(std::string dir) : m_dir(std::move(dir)) {
  while (m_dir.size() > 1 && m_dir.back() == '/') m_dir.pop_back();
  m_stage = m_dir + ".partial." + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(m_stage, ec);
  const fs::path parent = fs::path(m_dir).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (!fs::create_directory(m_stage, ec) || ec)
    throw Input_error(m_dir + ": cannot create output directory (" + ec.message() + ")");
}

Staged_output::~Staged_output() {
  if (!m_done) {
    std::error_code ec;
    fs::remove_all(m_stage, ec);
  }
}

void Staged_output::add(const std::string& name, const std::string& content) {
  write_file_atomic(m_stage + "/" + name, content);
  m_names.push_back(name);
}

void Staged_output::commit() {
  std::error_code ec;
  const std::string old = m_dir + ".old." + std::to_string(::getpid());
  const bool had = fs::exists(m_dir, ec);
  if (had && !fs::is_directory(m_dir, ec)) throw Input_error(m_dir + ": exists and is not a directory");
  if (had) fs::rename(m_dir, old, ec);
  if (ec) throw Input_error(m_dir + ": cannot replace the previous output (" + ec.message() + ")");
  fs::rename(m_stage, m_dir, ec);
  if (ec) {
    if (had) fs::rename(old, m_dir, ec);
    throw Input_error(m_dir + ": cannot move the output into place");
  }
  m_done = true;
  if (had) fs::remove_all(old, ec);
}

std::string particles_wkt(const Particle_set& ps) {
  std::string s;
  s.reserve(ps.verts.size() * 44 + ps.count() * 16);
  Ring r;
  for (std::size_t i = 0; i < ps.count(); ++i) {
    const Poly_view v = ps.poly(i);
    r.assign(v.p, v.p + v.n);
    s += to_wkt(r);
    s += '\n';
  }
  return s;
}

std::string particles_csv(const Particle_set& ps, const std::vector<std::string>& names, const std::vector<int>* coordination) {
  std::string s = "id,shape,cx,cy,size,angle,vertices,boundary_fitted,principal_angle,coordination\n";
  for (std::size_t i = 0; i < ps.count(); ++i) {
    const double pa = principal_angle_deg(ps.poly(i));
    s += std::to_string(i + 1) + ',' + names[ps.shape[i]] + ',' + format_double(ps.center[i].x) + ',' +
         format_double(ps.center[i].y) + ',' + format_double(ps.size[i]) + ',' + format_double(ps.angle_deg[i]) + ',' +
         std::to_string(ps.poly(i).n) + ',' + (ps.fitted[i] ? "1" : "0") + ',' + (pa < 0 ? std::string("-1") : format_double(pa)) +
         ',' + std::to_string(coordination && i < coordination->size() ? (*coordination)[i] : -1) + '\n';
  }
  return s;
}

std::string packing_svg(const Domain& d, const Particle_set& ps, std::size_t max_particles) {
  if (ps.count() > max_particles) return {};
  Vec2 lo, hi;
  d.bbox(lo, hi);
  const double w = hi.x - lo.x, h = hi.y - lo.y, m = 0.02 * std::max(w, h);
  const double px = 900.0 / std::max(w, h);  // ~900 px on the long side
  char buf[256];
  std::string s;
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"%.9g %.9g %.9g %.9g\">\n",
                (w + 2 * m) * px, (h + 2 * m) * px, lo.x - m, -hi.y - m, w + 2 * m, h + 2 * m);
  s += buf;
  s += "<g transform=\"scale(1,-1)\">\n<path fill=\"#f4f1ea\" stroke=\"#333\" fill-rule=\"evenodd\" stroke-width=\"";
  std::snprintf(buf, sizeof buf, "%.6g", 1.5 / px);
  s += buf;
  s += "\" d=\"";
  auto ring = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%c%.9g %.9g ", i ? 'L' : 'M', r[i].x, r[i].y);
      s += buf;
    }
    s += "Z ";
  };
  for (const Region& g : d.regions) {
    ring(g.outer);
    for (const Ring& hr : g.holes) ring(hr);
  }
  s += "\"/>\n";
  static const char* colors[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#9c755f"};
  std::snprintf(buf, sizeof buf, "<g stroke=\"#222\" stroke-width=\"%.6g\">\n", 0.5 / px);
  s += buf;
  for (std::size_t i = 0; i < ps.count(); ++i) {
    const Poly_view v = ps.poly(i);
    s += "<polygon fill=\"";
    s += ps.fitted[i] ? "#c9a227" : colors[ps.shape[i] % 8];
    s += "\" points=\"";
    for (int k = 0; k < v.n; ++k) {
      std::snprintf(buf, sizeof buf, "%.7g,%.7g ", v[k].x, v[k].y);
      s += buf;
    }
    s += "\"/>\n";
  }
  s += "</g>\n</g>\n</svg>\n";
  return s;
}

}  // namespace afpack
