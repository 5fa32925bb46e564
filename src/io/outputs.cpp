#include "afpack/io/outputs.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "afpack/core/error.h"
#include "afpack/core/shape.h"
#include "afpack/io/svg_plot.h"
#include "afpack/io/wkt.h"

namespace afpack {

namespace {

// On SIGINT or SIGTERM the staging directory is removed (unlink and rmdir are
// async-signal-safe; the paths are kept in fixed buffers), then the signal's default
// action runs. The commit's renames run with both signals blocked, so the previous
// output is either still in place or fully replaced.
constexpr int max_staged = 256, max_path = 4096;
char g_stage[max_path];
char g_files[max_staged][max_path];
volatile std::sig_atomic_t g_nfiles = 0, g_armed = 0;

void copy_path(char* dst, const std::string& src) {
  const std::size_t n = std::min<std::size_t>(src.size(), max_path - 1);
  std::memcpy(dst, src.data(), n);
  dst[n] = 0;
}

extern "C" void on_signal(int sig) {
  if (g_armed) {
    for (int i = 0; i < g_nfiles; ++i) ::unlink(g_files[i]);
    ::rmdir(g_stage);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void arm(const std::string& stage) {
  g_armed = 0;
  copy_path(g_stage, stage);
  g_nfiles = 0;
  g_armed = 1;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

// Registers both the file and its temporary name before either exists.
void register_staged(const std::string& path, const std::string& tmp) {
  if (g_nfiles + 2 > max_staged) return;
  copy_path(g_files[g_nfiles], tmp);
  copy_path(g_files[g_nfiles + 1], path);
  g_nfiles = g_nfiles + 2;
}

struct Block_signals {
  sigset_t old;
  Block_signals() {
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    sigprocmask(SIG_BLOCK, &s, &old);
  }
  ~Block_signals() { sigprocmask(SIG_SETMASK, &old, nullptr); }
};

}  // namespace

namespace fs = std::filesystem;

namespace {

// Writes through a buffer to an open descriptor; a failed write runs `fail`.
class Fd_sink : public Text_sink {
 public:
  Fd_sink(int fd, const std::function<void(int)>& fail) : m_fd(fd), m_fail(fail) { m_buf.reserve(k_size); }
  void write(const char* p, std::size_t n) override {
    if (m_buf.size() + n > k_size) flush();
    if (n > k_size) return put(p, n);
    m_buf.append(p, n);
  }
  void flush() {
    put(m_buf.data(), m_buf.size());
    m_buf.clear();
  }

 private:
  static constexpr std::size_t k_size = 1 << 22;
  void put(const char* p, std::size_t left) {
    while (left > 0) {
      const ssize_t w = ::write(m_fd, p, left);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) m_fail(w < 0 ? errno : EIO);
      p += w, left -= static_cast<std::size_t>(w);
    }
  }
  int m_fd;
  const std::function<void(int)>& m_fail;
  std::string m_buf;
};

}  // namespace

void write_file_atomic(const std::string& path, const Text_producer& produce, const std::string& shown) {
  // POSIX calls so that a failure names the OS error (a file size limit, a full disk, a
  // read-only target); the temporary file is removed and the target left as it was.
  const std::string& name = shown.empty() ? path : shown;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  if (!shown.empty()) register_staged(path, tmp);
  int fd = -1;
  auto fail = [&](const char* what, int err) {
    if (fd >= 0) ::close(fd);
    fd = -1;
    ::unlink(tmp.c_str());
    throw Input_error(name + ": " + what + " (" + std::strerror(err) + ")");
  };
  fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot write file", errno);
  const std::function<void(int)> write_failed = [&](int err) { fail("write failed", err); };
  try {
    Fd_sink sink(fd, write_failed);
    produce(sink);
    sink.flush();
  } catch (...) {  // a write or the producer failed: no half-written file stays behind
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  const int c = ::close(fd);
  fd = -1;
  if (c != 0) fail("write failed", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename the temporary file into place", errno);
}

void write_file_atomic(const std::string& path, const std::string& content, const std::string& shown) {
  write_file_atomic(path, [&](Text_sink& s) { s.write(content); }, shown);
}

Staged_output::Staged_output(std::string dir) : m_dir(std::move(dir)) {
  while (m_dir.size() > 1 && m_dir.back() == '/') m_dir.pop_back();
  m_stage = m_dir + ".partial." + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(m_stage, ec);
  const fs::path parent = fs::path(m_dir).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  arm(m_stage);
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
  add_streamed(name, [&](Text_sink& s) { s.write(content); });
}

void Staged_output::add_streamed(const std::string& name, const Text_producer& produce) {
  write_file_atomic(m_stage + "/" + name, produce, m_dir + "/" + name);
  m_names.push_back(name);
}

void Staged_output::commit() {
  const Block_signals blocked;  // the renames complete, or do not start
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
  g_armed = 0;  // the stage is the output now
  if (had) fs::remove_all(old, ec);
}

void write_particles_wkt(const Particle_set& ps, Text_sink& out) {
  Ring r;
  std::string line;
  for (std::size_t i = 0; i < ps.count(); ++i) {
    const Poly_view v = ps.poly(i);
    r.assign(v.p, v.p + v.n);
    line = to_wkt(r);
    line += '\n';
    out.write(line);
  }
}

std::string particles_wkt(const Particle_set& ps) {
  std::string s;
  s.reserve(ps.verts.size() * 44 + ps.count() * 16);
  String_sink sink(s);
  write_particles_wkt(ps, sink);
  return s;
}

void write_particles_csv(const Particle_set& ps, const std::vector<std::string>& names, const std::vector<int>* coordination,
                         Text_sink& out) {
  out.write("id,shape,cx,cy,size,angle,vertices,boundary_fitted,principal_angle,coordination\n");
  std::string s;
  for (std::size_t i = 0; i < ps.count(); ++i) {
    const double pa = principal_angle_deg(ps.poly(i));
    s = std::to_string(i + 1) + ',' + names[ps.shape[i]] + ',' + format_double(ps.center[i].x) + ',' +
        format_double(ps.center[i].y) + ',' + format_double(ps.size[i]) + ',' + format_double(ps.angle_deg[i]) + ',' +
        std::to_string(ps.poly(i).n) + ',' + (ps.fitted[i] ? "1" : "0") + ',' + (pa < 0 ? std::string("-1") : format_double(pa)) +
        ',' + std::to_string(coordination && i < coordination->size() ? (*coordination)[i] : -1) + '\n';
    out.write(s);
  }
}

std::string particles_csv(const Particle_set& ps, const std::vector<std::string>& names, const std::vector<int>* coordination) {
  std::string s;
  String_sink sink(s);
  write_particles_csv(ps, names, coordination, sink);
  return s;
}

std::string packing_svg(const Domain& d, const Particle_set& ps, const Packing_svg_options& opt,
                        const std::vector<int>* coordination) {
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
  auto ramp = [](double t) { return viridis(t); };  // sizes and heat maps
  if (ps.count() > opt.max_particles) {
    // Too many to draw: a heat map of the solid fraction, particle areas binned by
    // centroid into square cells of at least 4 mean sizes (about 200 cells across).
    double mean = 0;
    for (std::size_t i = 0; i < ps.count(); ++i) mean += ps.radius[i];
    mean /= static_cast<double>(std::max<std::size_t>(1, ps.count()));
    const double cell = std::max(std::max(w, h) / 200, 4 * mean);
    const int nx = std::max(1, static_cast<int>(std::ceil(w / cell))), ny = std::max(1, static_cast<int>(std::ceil(h / cell)));
    std::vector<double> a(static_cast<std::size_t>(nx) * ny, 0);
    for (std::size_t i = 0; i < ps.count(); ++i) {
      const int ix = std::min(nx - 1, static_cast<int>((ps.center[i].x - lo.x) / cell));
      const int iy = std::min(ny - 1, static_cast<int>((ps.center[i].y - lo.y) / cell));
      a[static_cast<std::size_t>(iy) * nx + ix] += polygon_area(ps.poly(i));
    }
    s += "<g class=\"heatmap\">\n";
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) {
        const double f = a[static_cast<std::size_t>(iy) * nx + ix] / (cell * cell);
        if (f <= 0) continue;
        std::snprintf(buf, sizeof buf, "<rect x=\"%.9g\" y=\"%.9g\" width=\"%.9g\" height=\"%.9g\" fill=\"%s\"/>\n",
                      lo.x + ix * cell, lo.y + iy * cell, cell, cell, ramp(f).c_str());
        s += buf;
      }
    s += "</g>\n</g>\n</svg>\n";
    return s;
  }
  static const char* colors[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#9c755f"};
  double smin = 1e300, smax = -1e300;
  for (double v : ps.size) smin = std::min(smin, v), smax = std::max(smax, v);
  std::snprintf(buf, sizeof buf, "<g stroke=\"#222\" stroke-width=\"%.6g\">\n", 0.5 / px);
  s += buf;
  for (std::size_t i = 0; i < ps.count(); ++i) {
    const Poly_view v = ps.poly(i);
    s += "<polygon fill=\"";
    if (opt.color == "size") s += ramp(smax > smin ? (ps.size[i] - smin) / (smax - smin) : 0.5);
    else if (opt.color == "contacts" && coordination) s += colors[std::min<std::size_t>(7, static_cast<std::size_t>((*coordination)[i]))];
    else s += ps.fitted[i] ? "#c9a227" : colors[ps.shape[i] % 8];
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
