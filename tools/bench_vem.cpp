// Hand-run benchmark of the diffusion effect (issue: effects a scene asks for). Torres's
// problem with k = 1 on packings of the unit square (hexagons, open form): cells,
// unknowns, assembly and solve times, the solver, the peak memory growth of the solve
// stage, and the L2 error against u = 16 x(1-x) y(1-y).
//   bench_vem [particles ...] [--direct-limit UNKNOWNS]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "afpack/effects/vem.h"
#include "afpack/core/memory.h"
#include "bench_common.h"
#include "afpack/mesh/mesh.h"
#include "afpack/packing/packing.h"

using namespace afpack;

using namespace afpack::bench;

int main(int argc, char** argv) {
  keep_freed_memory();  // as the CLI does
  std::vector<long> ns;
  long direct_limit = 3000000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--direct-limit") && i + 1 < argc) direct_limit = std::atol(argv[++i]);
    else ns.push_back(std::atol(argv[i]));
  }
  if (ns.empty()) ns = {1000, 10000, 100000};
  std::printf("| particles | cells | unknowns | non-zeros | assembly s | solve s | solver | peak MB | L2 error | H1 error |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (long n : ns) {
    // Size so that about n hexagons fill the unit square (0.2469 per unit area at size 1).
    const double size = std::sqrt(0.2469 / static_cast<double>(n)) * 1.1 / 1.2;
    Domain d;
    const Packing pk = pack_hexagons(1.0, size, 10 * n, d);
    Polygon_list pl;
    pl.verts = pk.particles.verts;
    pl.first = pk.particles.first;
    const Mesh m = build_mesh(d, pl);
    Vem_problem vp;
    vp.k.assign(m.cells(), 1.0);
    vp.f = [](double x, double y) { return 32 * y * (1 - y) + 32 * x * (1 - x); };
    vp.fixed.assign(m.points.size(), 0);
    vp.g.assign(m.points.size(), 0);
    for (std::uint32_t v : m.boundary_verts) vp.fixed[v] = 1;
    const long rss0 = status_kb("VmRSS:");
    std::ofstream("/proc/self/clear_refs") << "5";
    const Vem_solution s = solve_vem(m, vp, direct_limit);
    const long peak = status_kb("VmHWM:") - rss0;
    double l2 = 0, h1 = 0;
    vem_errors(
        m, s, [](double x, double y) { return 16 * x * (1 - x) * y * (1 - y); },
        [](double x, double y) { return Vec2{16 * (1 - 2 * x) * y * (1 - y), 16 * x * (1 - x) * (1 - 2 * y)}; }, l2, h1);
    std::printf("| %zu | %zu | %ld | %ld | %.3f | %.3f | %s | %.0f | %.3e | %.3e |\n", pl.count(), m.cells(), s.unknowns,
                s.nonzeros, s.assembly_s, s.solve_s, s.solver.c_str(), peak / 1024.0, l2, h1);
    std::fflush(stdout);
  }
  return 0;
}
