// Hand-run benchmark of the mesh stage (issue: the arrangement of particles and voids).
// For N hexagons (size U[1, 1.2], random rotation, open form, filtered) in a square
// box: the packing time, then the mesh stage by step (contacts, weld + exact check,
// voids and cuts, cells + contacts + spaces graph), its peak memory per particle, and
// the same welded edges given to CGAL: insert_non_intersecting_curves (Epick, tagged:
// the arrangement.txt export) and CGAL::insert (the general sweep, Epeck: the baseline).
//   bench_mesh [N ...] [--no-sweep-above N]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "afpack/mesh/arrangement.h"
#include "afpack/core/memory.h"
#include "bench_common.h"
#include "afpack/mesh/mesh.h"
#include "afpack/packing/packing.h"

using namespace afpack;

using namespace afpack::bench;

int main(int argc, char** argv) {
  keep_freed_memory();  // as the CLI does
  std::vector<long> ns;
  long no_sweep_above = 2000000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--no-sweep-above") && i + 1 < argc) no_sweep_above = std::atol(argv[++i]);
    else ns.push_back(std::atol(argv[i]));
  }
  if (ns.empty()) ns = {10000, 100000, 1000000};
  std::printf("| N | pack s | contacts s | weld s | half-edges + exact check s | voids + cuts s | cells, contacts, graph s | mesh s | mesh/pack | mesh peak B/particle | "
              "voids | contacts | CGAL non-intersecting (Epick) s | CGAL::insert (Epeck) s | insert / mesh |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (long n : ns) {
    const double side = std::sqrt(static_cast<double>(n) / 0.2469);  // hexagons per area, measured
    Domain d;
    const Packing pk = pack_hexagons(side, 1.0, n, d);
    Polygon_list pl;
    pl.verts = pk.particles.verts;
    pl.first = pk.particles.first;
    const long rss0 = status_kb("VmRSS:");
    reset_peak();
    const Mesh m = build_mesh(d, pl);
    const long peak = status_kb("VmHWM:") - rss0;
    const double per = 1024.0 * static_cast<double>(peak) / static_cast<double>(pl.count());
    const Arrangement_summary a = mesh_arrangement(m, false);
    double sweep = -1;
    if (n <= no_sweep_above) sweep = mesh_arrangement(m, true).build_s;
    const Mesh_times& t = m.times;
    std::printf("| %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f | %.0f | %zu | %zu | %.3f | %s | %s |\n", pl.count(),
                pk.stats.time_s, t.contacts_s, t.weld_s, t.topology_s + t.check_s, t.voids_s,
                t.cells_s + t.graph_s + t.contact_list_s, t.total_s,
                t.total_s / pk.stats.time_s, per, m.voids, m.contacts.size(), a.build_s + a.tag_s,
                sweep < 0 ? "skipped" : std::to_string(sweep).c_str(),
                sweep < 0 ? "-" : std::to_string(sweep / t.total_s).c_str());
    std::fflush(stdout);
  }
  return 0;
}
