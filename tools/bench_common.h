// Shared by the hand-run benchmarks: peak-memory probes and the hexagon packing they run on.
#pragma once
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "afpack/packing/packing.h"

namespace afpack::bench {

/// A field of /proc/self/status in kB ("VmRSS:", "VmHWM:"), or -1.
inline long status_kb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::strlen(key));
  return -1;
}
/// Resets VmHWM to the current RSS (Linux clear_refs 5).
inline void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

/// Open-form hexagons, size U[s, 1.2 s], random rotation, in the square [0, side]^2.
inline Packing pack_hexagons(double side, double s, long max_particles, Domain& d) {
  d = Domain();
  d.regions.push_back({{{0, 0}, {side, 0}, {side, side}, {0, side}}, {}});
  d.validate("bench");
  Pack_params p;
  Shape_spec hex;
  hex.name = "regular6";
  hex.ref = make_regular(6);
  p.particles.shapes.push_back(hex);
  p.particles.size = Distribution::uniform(s, 1.2 * s);
  p.particles.rotation = Distribution::uniform(0, 360);
  p.method = "open";
  p.max_particles = max_particles;
  return pack(d, p);
}

}  // namespace afpack::bench
