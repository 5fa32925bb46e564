// Million-particle benchmark (issue 4), run by hand, never by ctest:
//   build/tools/bench_pack [--repeat R] [N=1000000] [kernel=fast]   the shape table, both forms
//   build/tools/bench_pack --scaling [kernel=fast] [N1,N2,..]  hexagons, open form, at
//                                                        1e4,1e5,1e6 (or the given N)
//   build/tools/bench_pack [--repeat R] --targets   issue 12's table: 1 M hexagons and
//                                                        octagons (open, fast), and filtered
//                                                        and exact against fast at 1e5
//                                                        hexagons, beside the figures when
//                                                        the issue was filed (the CLI's wall
//                                                        time and RSS: tools/bench_cli)
//   --form closed: the scaling run in the closed form; --room-at-end: the completeness
//   pass's first room search all at the end instead of behind the front (the A/B of
//   Pack_params::room_behind; the packings are the same). "room (s)": that search's time
//   on the packer's thread (part of the packing time).
// The paper's setting: size uniform in [1.0, 1.2], rotation uniform in [0, 360), a square
// box sized for about N particles. Each case runs in a child process so that its peak
// RSS (VmHWM after packing) is its own. Verification: the packing is written as WKT,
// read back and certified exactly, as `afpack verify` does; its time is printed.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "afpack/core/shape.h"
#include "afpack/io/outputs.h"
#include "afpack/io/wkt.h"
#include "afpack/packing/packing.h"
#include "afpack/verify/verify.h"

using namespace afpack;

namespace {

struct Case {
  std::string name;
  std::vector<Shape_spec> shapes;
};

long vm_hwm_bytes() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6) * 1024;
  return 0;
}

struct Result {
  long n = 0, overlapping = 0, outside = 0;
  double time = 0, density = 0, verify_time = 0, rss = 0, side = 0, room = 0;
};
bool g_room_behind = true;

Result run_case(const Case& c, const std::string& form, long target, Kernel_mode k) {
  Pack_params p;
  p.particles.shapes = c.shapes;
  p.particles.size = Distribution::uniform(1.0, 1.2);
  p.particles.rotation = Distribution::uniform(0, 360);
  p.kernel = k;
  p.method = form;
  p.seed = 1;
  p.max_particles = 100000000;
  p.room_behind = g_room_behind;
  double mean_area = 0, wsum = 0;
  for (const auto& s : c.shapes) {
    mean_area += s.fraction * polygon_area(s.ref.view());
    wsum += s.fraction;
  }
  mean_area = mean_area / wsum * (1.2 * 1.2 * 1.2 - 1.0) / (3 * 0.2);  // E[size^2]
  const double side = std::sqrt(target * mean_area / 0.76);
  Domain d;
  d.regions.push_back({{{0, 0}, {side, 0}, {side, side}, {0, side}}, {}});
  d.validate("bench");
  Result r;
  r.side = side;
  const Packing pk = pack(d, p);
  r.rss = static_cast<double>(vm_hwm_bytes());
  r.n = static_cast<long>(pk.particles.count());
  r.time = pk.stats.time_s;
  r.room = pk.stats.room_time_s;
  double area = 0;
  for (std::size_t i = 0; i < pk.particles.count(); ++i) area += polygon_area(pk.particles.poly(i));
  r.density = area / d.area();
  const std::string wkt = particles_wkt(pk.particles);
  const auto t0 = std::chrono::steady_clock::now();
  const Verify_report v = verify_packing(d, parse_wkt_particles(wkt, "bench"));
  r.verify_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.overlapping = v.overlapping_pairs;
  r.outside = v.outside;
  return r;
}

// Runs the case in a child so that VmHWM is the case's own; with repeat > 1 the case is
// packed that many times and the fastest packing time is kept (this VM's timings vary
// by +-25% between runs; the packings themselves are identical).
Result isolated_once(const Case& c, const std::string& form, long target, Kernel_mode k);
int g_repeat = 1;
Result isolated(const Case& c, const std::string& form, long target, Kernel_mode k) {
  Result best = isolated_once(c, form, target, k);
  for (int i = 1; i < g_repeat; ++i) {
    const Result r = isolated_once(c, form, target, k);
    if (r.time < best.time) best.room = r.room;
    best.time = std::min(best.time, r.time);
    best.verify_time = std::min(best.verify_time, r.verify_time);
  }
  return best;
}
Result isolated_once(const Case& c, const std::string& form, long target, Kernel_mode k) {
  int fd[2];
  if (pipe(fd) != 0) std::exit(1);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const Result r = run_case(c, form, target, k);
    if (write(fd[1], &r, sizeof r) != sizeof r) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  Result r;
  if (read(fd[0], &r, sizeof r) != sizeof r) std::fprintf(stderr, "case %s failed\n", c.name.c_str());
  close(fd[0]);
  int st = 0;
  waitpid(pid, &st, 0);
  return r;
}

Shape_spec spec(const std::string& name, Shape s, double f = 1.0) {
  Shape_spec x;
  x.name = name;
  x.ref = std::move(s);
  x.fraction = f;
  return x;
}

void header() {
  std::printf("| case | form | N | time (s) | us/particle | density | peak RSS B/particle | overlapping pairs | outside | verify (s) | room (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
}
void row(const std::string& name, const std::string& form, const Result& r) {
  std::printf("| %s | %s | %ld | %.3f | %.2f | %.4f | %.0f | %ld | %ld | %.2f | %.3f |\n", name.c_str(), form.c_str(), r.n,
              r.time, 1e6 * r.time / std::max(1L, r.n), r.density, r.rss / std::max(1L, r.n), r.overlapping, r.outside,
              r.verify_time, r.room);
  std::fflush(stdout);
}

// Issue 12's targets, measured in one run beside the figures it was filed with.
int targets(const std::string& form) {
  const Case hex{"hexagon", {spec("hexagon", make_regular(6))}};
  const Case oct{"octagon", {spec("octagon", make_regular(8))}};
  header();
  const Result h = isolated(hex, form, 1000000, Kernel_mode::fast);
  row("hexagon", form, h);
  const Result o = isolated(oct, form, 1000000, Kernel_mode::fast);
  row("octagon", form, o);
  Result k[3];
  const Kernel_mode modes[3] = {Kernel_mode::fast, Kernel_mode::filtered, Kernel_mode::exact};
  for (int i = 0; i < 3; ++i) {
    k[i] = isolated(hex, form, 100000, modes[i]);
    row(std::string("hexagon, ") + to_string(modes[i]), form, k[i]);
  }
  auto verdict = [](double v, double target) {
    static char buf[64];
    if (v <= target) return "met";
    std::snprintf(buf, sizeof buf, "short: %.2fx the target", v / target);
    return static_cast<const char*>(buf);
  };
  std::printf("\n| measure (%s form) | target | when filed | now | |\n|---|---|---|---|---|\n", form.c_str());
  std::printf("| 1 M hexagons, packing only, fast | <= 1.5 s | 2.2-2.5 s | %.2f s | %s |\n", h.time, verdict(h.time, 1.5));
  std::printf("| 1 M octagons, packing only, fast | <= 2 s | 2.7 s | %.2f s | %s |\n", o.time, verdict(o.time, 2.0));
  const double rf = k[1].time / k[0].time, rx = k[2].time / k[0].time;
  std::printf("| filtered / fast, 1e5 hexagons | <= 1.6x | 2.4-3.1x | %.2fx | %s |\n", rf, verdict(rf, 1.6));
  std::printf("| exact / fast, 1e5 hexagons | <= 5x | 11-15x | %.2fx | %s |\n", rx, verdict(rx, 5.0));
  std::printf("| peak RSS, 1 M hexagons (packing, this process) | <= 400 B/particle | 790 (afpack pack) | %.0f | %s |\n",
              h.rss / std::max(1L, h.n), verdict(h.rss / std::max(1L, h.n), 400));
  std::printf("\n`afpack pack` on 1 M hexagons, wall time and peak RSS: build/tools/bench_cli\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool scaling = false, want_targets = false;
  std::string form = "open";
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--scaling")) scaling = true;
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) g_repeat = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--form") && i + 1 < argc) form = argv[++i];
    else if (!std::strcmp(argv[i], "--room-at-end")) g_room_behind = false;
    else if (!std::strcmp(argv[i], "--targets")) want_targets = true;
    else if (argv[i][0] == '-' || (!scaling && args.empty() && std::atol(argv[i]) <= 0)) {
      std::fprintf(stderr, "usage: bench_pack [--repeat R] [--form open|closed] [--room-at-end] [N [kernel]]\n"
                           "       bench_pack [--repeat R] [--form ...] --scaling [kernel [N1,N2,...]]\n"
                           "       bench_pack [--repeat R] [--form ...] --targets\n");
      return 2;
    } else
      args.push_back(argv[i]);
  }
  if (want_targets) return targets(form);
  const long n = !scaling && !args.empty() ? std::atol(args[0].c_str()) : 1000000;
  const std::string km = args.size() > (scaling ? 0u : 1u) ? args[scaling ? 0 : 1] : "fast";
  const Kernel_mode k = parse_kernel_mode(km, "kernel");
  std::printf("kernel %s, size U[1.0, 1.2], rotation U[0, 360), square box, best of %d, room search %s\n\n",
              km.c_str(), g_repeat, g_room_behind ? "behind the front" : "at the end");
  header();
  if (scaling) {
    const Case hex{"hexagon", {spec("hexagon", make_regular(6))}};
    std::vector<long> ns{10000, 100000, 1000000};
    if (args.size() > 1) {
      ns.clear();
      for (std::size_t p = 0; p < args[1].size();) {
        ns.push_back(std::atol(args[1].c_str() + p));
        p = args[1].find(',', p);
        if (p == std::string::npos) break;
        ++p;
      }
    }
    std::vector<Result> rs;
    for (long t : ns) {
      rs.push_back(isolated(hex, form, t, k));
      row("hexagon", form, rs.back());
    }
    for (std::size_t i = 1; i < rs.size(); ++i)
      std::printf("%stime(N=%ld)/time(N=%ld) = %.2f (N ratio %.2f)", i == 1 ? "\n" : ", ", rs[i].n, rs[i - 1].n,
                  rs[i].time / rs[i - 1].time, double(rs[i].n) / rs[i - 1].n);
    std::printf("\n");
    return 0;
  }
  std::vector<Case> cases{
      {"rectangle", {spec("rectangle", make_rectangle(1.0))}},
      {"pentagon", {spec("pentagon", make_regular(5))}},
      {"hexagon", {spec("hexagon", make_regular(6))}},
      {"heptagon", {spec("heptagon", make_regular(7))}},
      {"octagon", {spec("octagon", make_regular(8))}},
      {"mixed", {spec("rectangle", make_rectangle(1.0), 0.2), spec("pentagon", make_regular(5), 0.2),
                 spec("hexagon", make_regular(6), 0.2), spec("heptagon", make_regular(7), 0.2),
                 spec("octagon", make_regular(8), 0.2)}},
  };
  for (const std::string f : {"open", "closed"})
    for (const Case& c : cases) row(c.name, f, isolated(c, f, n, k));
  return 0;
}
