// Torres et al.'s experiments (seed 001, §5) with afpack's gravity and density heuristics
// and, for comparison, afpack's open form: efficiency (packed area / container area) over
// seeds, time, discarded polygons. Run by hand:
//   bench_torres [--seeds N] [--sizes 100,150,200,300] [--experiments 5vs,5-7v,...]
//                [--methods gravity,density,open]
//   bench_torres [--method gravity|density] --scaling 1000 10000 100000   (5vs pentagons R = 10)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "afpack/scene/scene.h"

using namespace afpack;

namespace {

std::string shape(int n, double r, double frac) {
  char b[160];
  std::snprintf(b, sizeof b, R"({"type": "regular", "vertices": %d, "jitter": 5, "fraction": %g, "size": {"fixed": %g}})", n, frac, r);
  return b;
}

struct Experiment {
  std::string name;
  std::string shapes;       // the particles' shapes (one list)
  std::string layer1, layer2;  // multi-layer: each layer's shapes (two layers of H/2)
};

std::vector<Experiment> experiments() {
  return {
      {"5vs", shape(5, 10, 1), "", ""},
      {"5-7v", shape(5, 10, 0.5) + ", " + shape(7, 10, 0.5), "", ""},
      {"5vds", shape(5, 10, 0.5) + ", " + shape(5, 20, 0.5), "", ""},
      {"20v", shape(20, 10, 1), "", ""},
      {"20vds", shape(20, 10, 0.5) + ", " + shape(20, 20, 0.5), "", ""},
      // Torres's multi-layer cases: 5-7v pentagons then heptagons; 5vds R = 20 then 10.
      {"5-7v layers", "", shape(5, 10, 1), shape(7, 10, 1)},
      {"5vds layers", "", shape(5, 20, 1), shape(5, 10, 1)},
  };
}

std::string scene_text(const Experiment& e, double w, const std::string& method, int seed) {
  std::ostringstream s;
  s << R"({"domain": {"type": "rectangle", "width": )" << w << R"(, "height": )" << w << "}, ";
  if (e.shapes.empty()) {
    if (method == "open") {  // the open form packs both layers' shapes as one mix
      s << R"("particles": {"shapes": [)" << e.layer1 << ", " << e.layer2 << "]}, ";
    } else {
      s << R"("layers": [{"height": )" << w / 2 << R"(, "shapes": [)" << e.layer1 << R"(]}, {"height": )" << w / 2
        << R"(, "shapes": [)" << e.layer2 << "]}], ";
    }
  } else {
    s << R"("particles": {"shapes": [)" << e.shapes << "]}, ";
  }
  s << R"("method": ")" << method << R"(", "seed": )" << seed << "}";
  return s.str();
}

struct Run {
  double efficiency, time_s;
  long discarded, list, placed;
};

Run run(const std::string& text) {
  const Scene sc = parse_scene(text, "bench", "");
  const Packing pk = pack(sc.domain, sc.params);
  double area = 0;
  for (std::size_t i = 0; i < pk.particles.count(); ++i) area += polygon_area(pk.particles.poly(i));
  return {area / sc.domain.area(), pk.stats.time_s, pk.stats.discarded, pk.stats.list_polygons,
          static_cast<long>(pk.particles.count())};
}

std::vector<std::string> split(const char* s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string t;
  while (std::getline(ss, t, ',')) out.push_back(t);
  return out;
}

int scaling(int argc, char** argv, int first, const std::string& method) {
  std::printf("%s heuristic\n", method.c_str());
  std::printf("| polygons placed | container side | time (s) | us / polygon | efficiency | discarded | time / previous |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  double prev = 0;
  for (int i = first; i < argc; ++i) {
    const double n = std::atof(argv[i]);
    // Pentagons R = 10 (area 237.8) at about 0.8: the side that holds n of them.
    const double w = std::sqrt(n * 237.76 / 0.8);
    const Run r = run(scene_text(experiments()[0], std::round(w), method, 1));
    std::printf("| %ld | %.0f | %.2f | %.1f | %.4f | %ld | %s |\n", r.placed, std::round(w), r.time_s,
                1e6 * r.time_s / std::max<long>(1, r.list), r.efficiency, r.discarded,
                prev > 0 ? (std::to_string(r.time_s / prev).substr(0, 5) + "x").c_str() : "");
    std::fflush(stdout);
    prev = r.time_s;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  std::vector<std::string> sizes = {"100", "150", "200", "300"}, names, methods = {"gravity", "density", "open"};
  std::string scaling_method = "gravity";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--scaling")) return scaling(argc, argv, i + 1, scaling_method);
    if (!std::strcmp(argv[i], "--method") && i + 1 < argc) scaling_method = argv[++i];
    else if (!std::strcmp(argv[i], "--methods") && i + 1 < argc) methods = split(argv[++i]);
    else if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc) seeds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc) sizes = split(argv[++i]);
    else if (!std::strcmp(argv[i], "--experiments") && i + 1 < argc) names = split(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: bench_torres [--seeds N] [--sizes 100,150] [--experiments 5vs,5-7v] [--methods gravity,density,open]\n"
                   "       bench_torres [--method gravity|density] --scaling N...\n");
      return 2;
    }
  }
  std::printf("| experiment | W = H | method | efficiency mean | min | max | time mean (ms) | discarded mean | list |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Experiment& e : experiments()) {
    if (!names.empty() && std::find(names.begin(), names.end(), e.name) == names.end()) continue;
    for (const std::string& ws : sizes)
      for (const std::string& method : methods) {
        double sum = 0, lo = HUGE_VAL, hi = 0, t = 0, disc = 0, list = 0;
        for (int s = 1; s <= seeds; ++s) {
          const Run r = run(scene_text(e, std::atof(ws.c_str()), method, s));
          sum += r.efficiency, lo = std::min(lo, r.efficiency), hi = std::max(hi, r.efficiency);
          t += r.time_s, disc += static_cast<double>(r.discarded), list += static_cast<double>(r.list);
        }
        const bool heur = method != "open";
        std::printf("| %s | %s | %s | %.3f | %.3f | %.3f | %.1f | %s | %s |\n", e.name.c_str(), ws.c_str(),
                    method.c_str(), sum / seeds, lo, hi, 1e3 * t / seeds,
                    heur ? std::to_string(std::lround(disc / seeds)).c_str() : "-",
                    heur ? std::to_string(std::lround(list / seeds)).c_str() : "-");
        std::fflush(stdout);
      }
  }
  return 0;
}
