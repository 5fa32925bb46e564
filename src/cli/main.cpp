// afpack command-line entry point: `pack` and `verify`. Exit codes: 0 success (and,
// for verify, certified), 1 violations found, 2 bad input.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "afpack/core/error.h"
#include "afpack/core/memory.h"
#include "afpack/core/shape.h"
#include "afpack/io/lmgc90.h"
#include "afpack/io/mesh_exports.h"
#include "afpack/io/outputs.h"
#include "afpack/effects/effect.h"
#include "afpack/mesh/arrangement.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"
#include "afpack/stats/boundary_gap.h"
#include "afpack/verify/verify.h"
#include "afpack/stats/empty_disc.h"
#include "afpack/stats/packing_stats.h"

using namespace afpack;

namespace {

const char* usage =
    "afpack - dense, certified packings of convex polygons (Xia et al. 2023 advancing front)\n"
    "\n"
    "usage:\n"
    "  afpack pack SCENE.json --out DIR [--seed N] [--kernel fast|filtered|exact] [--max-particles N]\n"
    "              [--method open|closed|gravity|density] [--time-limit S] [--json] [--quiet]\n"
    "      Packs the scene and writes DIR/report.json and the scene's \"outputs\" (default particles.wkt,\n"
    "      particles.csv, domain.wkt, packing.svg; \"mesh\" adds the particle + void mesh files, \"BODIES.DAT\"\n"
    "      the LMGC90 bodies)\n"
    "      atomically; prints a summary (--json: the full report); on a terminal a progress line on\n"
    "      stderr (--quiet: none). --time-limit S stops the packing after S seconds with a certified\n"
    "      partial packing, marked \"complete\": false in the report. Exit 0, or 1 if the exact verifier finds a\n"
    "      violation in the written packing, 2 on bad input. Example:\n"
    "        afpack pack data/default.json --out out/default\n"
    "  afpack mesh --domain D.wkt --particles P.wkt --out DIR [--weld-tolerance T]\n"
    "              [--boundary-gap G] [--kernel filtered|exact]\n"
    "      Verifies the packing file (exit 1 if it is not certified), then meshes particles and voids\n"
    "      (contacts within T times the smaller particle's circumradius welded; default 1e-9; a particle\n"
    "      and the boundary also within G, in domain units: give it the pack report's\n"
    "      stats.boundary_max_deviation for a fine boundary) and writes\n"
    "      DIR/arrangement.txt, mesh.vtu, mesh.off, mesh_veamy.txt, mesh_torres.txt, contacts.csv,\n"
    "      mesh.svg and report.json atomically. Example:\n"
    "        afpack mesh --domain out/domain.wkt --particles out/particles.wkt --out out/mesh\n"
    "  afpack stats --domain D.wkt --particles P.wkt [--out DIR]\n"
    "      The statistics of any packing file (verified first): sizes (D10, D50, D90), orientations and\n"
    "      the contact fabric, coordination, porosity profiles, void sizes. Prints JSON; with --out writes\n"
    "      psd.svg, rose.svg, coordination.svg, porosity.svg, voids.svg and stats.json atomically. Example:\n"
    "        afpack stats --domain out/domain.wkt --particles out/particles.wkt --out out/stats\n"
    "  afpack verify --domain D.wkt --particles P.wkt\n"
    "      Exact check of a packing file as written: all particles convex, inside the closed domain,\n"
    "      no overlapping interiors. Prints JSON; exit 0 if certified, 1 on violations, 2 on bad input. Example:\n"
    "        afpack verify --domain out/default/domain.wkt --particles out/default/particles.wkt\n"
    "  afpack bench-accuracy SCENE.json [--max-particles N] [--method open|closed]\n"
    "      Runs the scene with each kernel (fast, filtered, exact) and prints one table row per\n"
    "      kernel: time, ratio to fast, particles, density, the exact verifier's counts, max\n"
    "      penetration, min gap, zero-gap contacts, exact hand-offs. A benchmark: run by hand.\n"
    "  afpack --help | --version\n";

struct Args {
  std::vector<std::string> pos;
  std::vector<std::pair<std::string, std::string>> opt;
  const std::string* get(const std::string& k) const {
    for (const auto& o : opt)
      if (o.first == k) return &o.second;
    return nullptr;
  }
};

Args parse_args(int argc, char** argv, int from, const std::vector<std::string>& known) {
  Args a;
  for (int i = from; i < argc; ++i) {
    std::string s = argv[i];
    if (s.rfind("--", 0) == 0) {
      bool ok = false;
      for (const auto& k : known) ok = ok || k == s;
      if (!ok) throw Input_error("unknown option '" + s + "' (see afpack --help)");
      if (i + 1 >= argc) throw Input_error("option " + s + " needs a value");
      a.opt.push_back({s, argv[++i]});
    } else {
      a.pos.push_back(s);
    }
  }
  return a;
}

long parse_long(const std::string& s, const std::string& what, long lo, long hi) {
  char* e = nullptr;
  const long v = std::strtol(s.c_str(), &e, 10);
  if (s.empty() || *e || v < lo || v > hi)
    throw Input_error(what + ": '" + s + "' is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

// A flag's number: finite, accepted by `ok`, else "FLAG: 'text' is not <expected>".
template <class Ok>
double parse_number(const std::string& s, const std::string& what, Ok ok, const std::string& expected) {
  char* e = nullptr;
  const double v = std::strtod(s.c_str(), &e);
  if (s.empty() || *e || !std::isfinite(v) || !ok(v)) throw Input_error(what + ": '" + s + "' is not " + expected);
  return v;
}

// Packs, writes particles.wkt and runs the exact verifier. The WKT holds the shortest
// decimal that reads back to each double (format_double), so the in-memory doubles are
// exactly the file's values (tests/packing/test_verify.cpp checks that on a large
// packing): the verifier checks those, on a second thread while the file is streamed,
// and the figures still describe what was written.
struct Run {
  Packing packing;
  std::string domain_wkt;
  Verify_report verify;
};
// `while_verifying` writes the outputs that need only the packing, on this thread while
// the verifier runs on the second core.
Run pack_and_certify(const Scene& sc, const std::function<void(const Packing&)>& while_verifying = {}) {
  Run r;
  r.packing = pack(sc.domain, sc.params);
  const Particle_set& ps = r.packing.particles;
  std::exception_ptr failed;
  std::thread verifier([&] {
    try {
      r.verify = verify_packing(sc.domain, ps.verts, ps.first);
    } catch (...) {
      failed = std::current_exception();
    }
  });
  try {
    if (while_verifying && ps.count() > 0) while_verifying(r.packing);
    r.domain_wkt = to_wkt(sc.domain) + "\n";
  } catch (...) {
    verifier.join();
    throw;
  }
  verifier.join();
  if (failed) std::rethrow_exception(failed);
  return r;
}

double density(const Scene& sc, const Particle_set& ps) {
  double a = 0;
  for (std::size_t i = 0; i < ps.count(); ++i) a += polygon_area(ps.poly(i));
  return a / sc.domain.area();
}

// "What accuracy costs": the scene in each kernel mode, one row per mode.
int cmd_bench_accuracy(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {"--max-particles", "--method"});
  if (a.pos.size() != 1) throw Input_error("bench-accuracy: expected one scene file");
  Scene sc = load_scene(a.pos[0]);
  if (const auto* m = a.get("--max-particles")) sc.params.max_particles = parse_long(*m, "--max-particles", 1, 100000000L);
  if (const auto* m = a.get("--method")) {
    if (*m != "open" && *m != "closed") throw Input_error("--method: must be open or closed");
    sc.params.method = *m;
  }
  std::printf("%s (%s form)\n\n", sc.path.c_str(), sc.params.method.c_str());
  std::printf("| kernel | time (s) | x fast | particles | density | overlapping pairs | outside | max penetration | min gap | zero-gap contacts | exact hand-offs | repairs |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  double t_fast = 0;
  for (Kernel_mode k : {Kernel_mode::fast, Kernel_mode::filtered, Kernel_mode::exact}) {
    sc.params.kernel = k;
    const Run r = pack_and_certify(sc);
    const double t = r.packing.stats.time_s;
    if (k == Kernel_mode::fast) t_fast = t;
    std::printf("| %s | %.3f | %.2f | %zu | %.4f | %ld | %ld | %.3g | %.3g | %ld | %ld | %ld |\n", to_string(k), t,
                t_fast > 0 ? t / t_fast : 0.0, r.packing.particles.count(), density(sc, r.packing.particles),
                r.verify.overlapping_pairs, r.verify.outside, r.verify.max_penetration, r.verify.min_gap,
                r.verify.touching_pairs, r.packing.stats.exact_handoffs, r.packing.stats.rounding_repairs);
    std::fflush(stdout);
  }
  return 0;
}

// The mesh stage and the effects that run on it: builds the mesh, runs each effect,
// adds the requested files to the stage (mesh.vtu with the effects' fields) and returns
// the report's "mesh" object; "effects" and "stages" entries go into `report`.
struct Medium_request {
  const Domain* domain = nullptr;
  const Polygon_list* particles = nullptr;
  Mesh_params mesh;
  std::function<bool(const std::string&)> wants;
  std::vector<std::shared_ptr<const Effect>> effects;
  const std::vector<int>* shape = nullptr;
  const std::vector<std::string>* shape_names = nullptr;
  const Particle_params* requested = nullptr;  ///< statistics: the requested distributions
  const std::vector<double>* sizes = nullptr;   ///< statistics: the packer's sizes
  Vec2 gravity{0, -1};
  bool stats = false;
  std::vector<int>* coordination_out = nullptr;  ///< filled with contacts per particle
};

nlohmann::ordered_json mesh_stage(const Medium_request& q, Staged_output& stage, nlohmann::ordered_json& report) {
  const Domain& domain = *q.domain;
  const auto& wants = q.wants;
  const auto& effects = q.effects;
  const std::vector<int>* shape = q.shape;
  const std::vector<std::string>* shape_names = q.shape_names;
  const Mesh m = build_mesh(domain, *q.particles, q.mesh);
  report["stages"].push_back({{"name", "mesh"}, {"time_s", m.times.total_s}});
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(mesh_report_json(m, domain));
  if (q.coordination_out) *q.coordination_out = coordination(m);
  if (q.stats) {
    const auto ts = std::chrono::steady_clock::now();
    const Packing_stats ps = packing_stats(domain, *q.particles, m, q.requested, shape, q.gravity, q.sizes);
    report["statistics"] = nlohmann::ordered_json::parse(ps.to_json());
    if (wants("psd.svg")) stage.add("psd.svg", psd_svg(ps));
    if (wants("rose.svg")) stage.add("rose.svg", rose_plot_svg(ps));
    if (wants("coordination.svg")) stage.add("coordination.svg", coordination_svg(ps));
    if (wants("porosity.svg")) stage.add("porosity.svg", porosity_svg(ps));
    if (wants("voids.svg")) stage.add("voids.svg", voids_svg(ps));
    if (wants("particles.vtu"))
      stage.add("particles.vtu", particles_vtu(*q.particles, shape ? *shape : std::vector<int>(), ps.size_of, ps.angle_deg,
                                               ps.coordination));
    report["stages"].push_back(
        {{"name", "stats"}, {"time_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count()}});
  }
  Mesh_fields fields;
  for (std::size_t i = 0; i < effects.size(); ++i) {
    const Effect_context ctx{domain, m, shape, shape_names};
    Effect_result er = effects[i]->run(ctx, wants);
    nlohmann::ordered_json ej = nlohmann::ordered_json::parse(er.report_json);
    report["stages"].push_back({{"name", std::string("effects.") + effects[i]->type()}, {"time_s", ej["time_s"]}});
    const std::string key = effects[i]->type();
    if (report["effects"].contains(key)) report["effects"][key + "#" + std::to_string(i)] = ej;
    else report["effects"][key] = ej;
    for (auto& f : er.files) stage.add(f.first, f.second);
    for (auto& f : er.fields.point_scalars) fields.point_scalars.push_back(std::move(f));
    for (auto& f : er.fields.cell_vectors) fields.cell_vectors.push_back(std::move(f));
  }
  if (wants("arrangement.txt")) {
    std::string text;
    const Arrangement_summary a = mesh_arrangement(m, false, &text);
    j["arrangement"] = {{"vertices", a.vertices}, {"edges", a.edges}, {"faces", a.faces},
                        {"particle_faces", a.particle_faces}, {"void_faces", a.void_faces},
                        {"outside_faces", a.outside_faces}, {"build_s", a.build_s}, {"tag_s", a.tag_s}};
    stage.add("arrangement.txt", text);
  }
  if (wants("mesh.vtu")) stage.add("mesh.vtu", mesh_vtu(m, &fields));
  if (wants("mesh.off")) stage.add("mesh.off", mesh_off(m));
  if (wants("mesh_veamy.txt")) {
    long close = 0;
    stage.add("mesh_veamy.txt", mesh_veamy(m, &close));
    j["veamy_close_points"] = close;
    if (close > 0)
      std::cerr << "afpack: warning: mesh_veamy.txt: " << close
                << " point pairs are closer than 1e-5, which Veamy merges silently (its mesh would be misread)\n";
  }
  if (wants("mesh_torres.txt")) stage.add("mesh_torres.txt", mesh_torres(m));
  if (wants("contacts.csv")) stage.add("contacts.csv", contacts_csv(m));
  if (wants("mesh.svg")) {
    const std::string svg = mesh_svg(m);
    if (!svg.empty()) stage.add("mesh.svg", svg);
  }
  if (m.open_contacts > 0)
    std::cerr << "afpack: warning: mesh: " << m.open_contacts << " contacts could not be welded and stay open\n";
  return j;
}

// The few lines a user reads after `pack`: what was packed, whether it is certified, how
// good it is, what the later stages found, and where every file went.
std::string human_summary(const nlohmann::ordered_json& r, const std::string& dir, const std::vector<std::string>& files,
                          bool room_left) {
  char b[512];
  std::string s;
  const std::string method = r["method"].get<std::string>();
  std::snprintf(b, sizeof b, "afpack: %ld particles, density %.4f, in %.2f s (%s %s, %s kernel, seed %llu)\n",
                r["particles"].get<long>(), r["density"].get<double>(), r["time_s"].get<double>(), method.c_str(),
                heuristic_method(method) ? "heuristic" : "form", r["kernel"].get<std::string>().c_str(),
                static_cast<unsigned long long>(r["seed"].get<std::uint64_t>()));
  s += b;
  std::snprintf(b, sizeof b, "  certified: %s (exact check of the written files: %ld overlapping pairs, %ld outside, %.2f s)\n",
                r["certified"].get<bool>() ? "yes" : "NO", r["overlapping_pairs"].get<long>(), r["outside"].get<long>(),
                r["verify_time_s"].get<double>());
  s += b;
  const auto& led = r["largest_empty_disc"];
  std::snprintf(b, sizeof b, "  largest empty disc: radius %.4g = %.2f mean circumradii%s\n", led["radius"].get<double>(),
                led["relative"].get<double>(), room_left ? " (ROOM LEFT: see the warning)" : "; no room left for a particle");
  s += b;
  if (r.contains("mesh")) {
    const auto& m = r["mesh"];
    std::snprintf(b, sizeof b, "  mesh: %ld cells, %ld voids, %ld contacts (%ld open), coordination %.2f, porosity %.4f\n",
                  m["cells"].get<long>(), m["voids"].get<long>(), m["contacts"]["total"].get<long>(),
                  m["contacts"]["open"].get<long>(), m["coordination"]["mean"].get<double>(), m["porosity"].get<double>());
    s += b;
  }
  if (r.contains("statistics")) {
    const auto& st = r["statistics"];
    std::snprintf(b, sizeof b, "  sizes: D10 %.4g, D50 %.4g, D90 %.4g%s; fabric anisotropy %.3f\n", st["size"]["d10"].get<double>(),
                  st["size"]["d50"].get<double>(), st["size"]["d90"].get<double>(),
                  st["size"]["ks_number"].is_null() ? ""
                                                    : (", KS distance to the requested " +
                                                       std::to_string(st["size"]["ks_number"].get<double>()).substr(0, 6)).c_str(),
                  st["orientation"]["fabric_anisotropy"].get<double>());
    s += b;
  }
  if (r.contains("effects"))
    for (auto it = r["effects"].begin(); it != r["effects"].end(); ++it) {
      const auto& e = it.value();
      if (e.contains("k_eff") && e["hashin_shtrikman"].is_object())
        std::snprintf(b, sizeof b, "  %s: k_eff %.4g along %s (Hashin-Shtrikman [%.4g, %.4g]%s; refine %d)\n",
                      it.key().c_str(), e["k_eff"].get<double>(), e["direction"].get<std::string>().c_str(),
                      e["hashin_shtrikman"]["lower"].get<double>(), e["hashin_shtrikman"]["upper"].get<double>(),
                      e["within_hashin_shtrikman"].get<bool>() ? "" : ", OUTSIDE: refine more", e["refine"].get<int>());
      else if (e.contains("k_eff"))
        std::snprintf(b, sizeof b, "  %s: k_eff %.4g along %s (refine %d)\n", it.key().c_str(), e["k_eff"].get<double>(),
                      e["direction"].get<std::string>().c_str(), e["refine"].get<int>());
      else
        std::snprintf(b, sizeof b, "  %s: u in [%.4g, %.4g], mean %.4g (%ld unknowns, %s)\n", it.key().c_str(),
                      e["u_min"].get<double>(), e["u_max"].get<double>(), e["u_mean"].get<double>(),
                      e["unknowns"].get<long>(), e["solver"].get<std::string>().c_str());
      s += b;
    }
  s += "  files in " + dir + "/:";
  for (const auto& f : files) s += " " + f;
  s += "\n  (--json prints the full report)\n";
  return s;
}

int cmd_pack(int argc, char** argv) {
  // --json and --quiet take no value: strip them before the option parser.
  bool json_out = false, quiet = false;
  std::vector<char*> av(argv, argv + argc);
  av.erase(std::remove_if(av.begin() + 2, av.end(),
                          [&](char* x) {
                            if (!std::strcmp(x, "--json")) return json_out = true;
                            if (!std::strcmp(x, "--quiet")) return quiet = true;
                            return false;
                          }),
           av.end());
  argc = static_cast<int>(av.size());
  argv = av.data();
  const Args a = parse_args(argc, argv, 2, {"--out", "--seed", "--kernel", "--max-particles", "--method", "--time-limit"});
  if (a.pos.size() != 1) throw Input_error("pack: expected one scene file (see afpack --help)");
  const std::string* out = a.get("--out");
  if (!out) throw Input_error("pack: --out DIR is required");
  Scene sc = load_scene(a.pos[0]);
  if (const auto* s = a.get("--seed")) sc.params.seed = static_cast<std::uint64_t>(parse_long(*s, "--seed", 0, 9007199254740991L));
  if (const auto* k = a.get("--kernel")) sc.params.kernel = sc.mesh.kernel = parse_kernel_mode(*k, "--kernel");
  if (const auto* m = a.get("--max-particles")) sc.params.max_particles = parse_long(*m, "--max-particles", 1, 100000000L);
  if (const auto* m = a.get("--method")) {
    if (!known_method(*m)) throw Input_error("--method: must be open, closed, gravity or density");
    if (!heuristic_method(*m) && !sc.params.layers.empty())
      throw Input_error("--method: " + *m + ": the scene has layers, which only the gravity and density heuristics pack");
    sc.params.method = *m;
  }

  if (const auto* t = a.get("--time-limit"))
    sc.params.time_limit_s = parse_number(*t, "--time-limit", [](double v) { return v > 0; }, "a number of seconds > 0");
  Staged_output stage(*out);  // fails early if DIR cannot be created
  // Progress on stderr only when it is a terminal (never in pipes or CI logs).
  const bool progress = !quiet && ::isatty(2);
  const auto started = std::chrono::steady_clock::now();
  if (progress)
    sc.params.progress = [&, target = sc.params.max_particles](long placed, double fraction) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      // Done-ness: the larger of the count against max_particles and the covered area
      // against a typical final density (0.75).
      const double f = std::min(0.999, std::max(static_cast<double>(placed) / static_cast<double>(target), fraction / 0.75));
      std::fprintf(stderr, "\rafpack: %ld particles placed, %.0f/s, about %.1f s left   ", placed, placed / std::max(t, 1e-9),
                   t * (1 - f) / std::max(f, 1e-9));
      std::fflush(stderr);
    };
  std::vector<std::string> names;
  for (const auto& s : sc.params.particles.shapes) names.push_back(s.name);
  // Outputs that need neither the verifier's report nor the mesh are written while the
  // verifier runs; the rest (colours or columns from contacts) after the mesh stage.
  const bool svg_needs_mesh = sc.packing_svg.color == "contacts", csv_needs_mesh = sc.wants_mesh();
  const auto while_verifying = [&](const Packing& pk) {
    if (sc.wants("particles.wkt"))
      stage.add_streamed("particles.wkt", [&](Text_sink& s) { write_particles_wkt(pk.particles, s); });
    if (sc.wants("particles.csv") && !csv_needs_mesh)
      stage.add_streamed("particles.csv", [&](Text_sink& s) { write_particles_csv(pk.particles, names, nullptr, s); });
    if (sc.wants("BODIES.DAT"))
      stage.add_streamed("BODIES.DAT", [&](Text_sink& s) {
        write_lmgc90_bodies(pk.particles.verts, pk.particles.first, pk.particles.shape, s);
      });
    if (sc.wants("packing.svg") && !svg_needs_mesh) stage.add("packing.svg", packing_svg(sc.domain, pk.particles, sc.packing_svg));
  };
  const Run run = pack_and_certify(sc, while_verifying);
  if (progress) std::fprintf(stderr, "\r\033[K");
  const Packing& pk = run.packing;
  const Verify_report& vr = run.verify;
  if (pk.particles.count() == 0 && pk.stats.time_limited)
    throw Input_error(sc.path + ": --time-limit reached after " + std::to_string(pk.stats.time_s) +
                      " s, before the first particle was placed (allow more time)");
  if (pk.particles.count() == 0) {
    // With no particles the largest empty disc is the domain's inradius. The smallest
    // inradius is known only for fixed shapes (random and jittered ones are drawn anew).
    const double rin = smallest_inradius(sc.params.particles), rout = smallest_circumradius(sc.params.particles);
    char sizes[160];
    if (std::isfinite(rin))
      std::snprintf(sizes, sizeof sizes, "the smallest particle's inradius is %.6g and its circumradius %.6g", rin, rout);
    else
      std::snprintf(sizes, sizeof sizes, "the smallest particle's circumradius is %.6g", rout);
    std::string msg = sc.path + ": ";
    char part[512];
    if (sc.params.method == "gravity" || sc.params.method == "density") {
      // The front forms are complete (a particle that fits anywhere is placed); Torres's
      // heuristics try each polygon of their list once, so a list whose few polygons are
      // all too large for the domain (or for their layers) places none.
      std::string heights;
      for (const auto& L : sc.params.layers) heights += (heights.empty() ? "" : ", ") + message_number(L.height);
      std::snprintf(part, sizeof part,
                    "the %s heuristic placed none of the %ld polygon%s of its list (each is tried once, and none fits%s): "
                    "the domain's inradius is %.6g, %s (smaller particles, a larger domain%s or list_area)",
                    sc.params.method.c_str(), pk.stats.list_polygons, pk.stats.list_polygons == 1 ? "" : "s",
                    heights.empty() ? "" : (" within its layer; the layers' heights are " + heights).c_str(),
                    vr.led_radius, sizes, heights.empty() ? "" : ", taller layers");
    } else {
      std::snprintf(part, sizeof part, "no particle fits in the domain: its inradius is %.6g, %s (particles.size or the domain must change)",
                    vr.led_radius, sizes);
    }
    throw Input_error(msg + part);
  }
  const std::string& dom_wkt = run.domain_wkt;
  const Boundary_gap bg = boundary_gap(sc.domain, pk.particles);

  const double parea = density(sc, pk.particles) * sc.domain.area();

  nlohmann::ordered_json r;
  r["scene"] = sc.path;
  r["particles"] = pk.particles.count();
  r["density"] = parea / sc.domain.area();
  r["domain_area"] = sc.domain.area();
  r["particle_area"] = parea;
  r["method"] = sc.params.method;
  r["kernel"] = to_string(sc.params.kernel);
  r["seed"] = sc.params.seed;
  r["overlapping_pairs"] = vr.overlapping_pairs;
  r["outside"] = vr.outside;
  r["nonconvex"] = vr.nonconvex;
  r["certified"] = vr.certified();
  r["touching_pairs"] = vr.touching_pairs;
  r["max_penetration"] = vr.max_penetration;
  r["min_gap"] = vr.min_gap;
  r["boundary_gap"] = {{"mean", bg.mean}, {"max", bg.max}, {"samples", bg.samples},
                       {"fitted_touching_fraction", bg.touching_fraction},
                       {"unit", "mean particle size (circumscribed radius)"}};
  const Pack_stats& st = pk.stats;
  r["stats"] = {{"attempts", st.attempts},           {"no_placement", st.no_placement},
                {"boundary_fits", st.boundary_fits}, {"fit_placements", st.fit_placements}, {"grows_excluded", st.grows_excluded}, {"boundary_rejects", st.boundary_rejects},
                {"wall_placements", st.wall_placements},
                {"front_updates", st.front_updates}, {"dead_segments", st.dead_segments},
                {"rounding_repairs", st.rounding_repairs}, {"exact_handoffs", st.exact_handoffs},
                {"interval_placements", st.interval_placements}, {"interval_fallbacks", st.interval_fallbacks},
                {"loci_built", st.loci_built}, {"loci_reused", st.loci_reused},
                {"resampled", st.resampled},         {"iteration_cap", st.iteration_cap},
                {"reseeds", st.reseeds},             {"room_sweeps", st.room_sweeps},
                {"room_evaluations", st.room_evaluations}, {"room_time_s", st.room_time_s},
                {"room_background_rounds", st.room_background_rounds},
                {"room_background_evaluations", st.room_background_evaluations},
                {"boundary_vertices_dropped", st.boundary_vertices_dropped},
                {"boundary_max_deviation", st.boundary_max_deviation}};
  if (heuristic_method(sc.params.method)) {
    // Torres's efficiency: packed area over the container's (the domain's, or below the
    // last layer's top).
    double container = sc.domain.area();
    if (!sc.params.layers.empty()) {
      double h0 = HUGE_VAL, top = 0;
      for (const auto& b : sc.domain.segments()) h0 = std::min({h0, -dot(b.a, sc.params.gravity), -dot(b.b, sc.params.gravity)});
      for (const auto& L : sc.params.layers) top += L.height;
      container = band_area(sc.domain, sc.params.gravity, h0, h0 + top);
    }
    r["heuristic"] = {{"list_polygons", st.list_polygons}, {"placed", pk.particles.count()},
                      {"discarded", st.discarded}, {"efficiency", parea / container},
                      {"container_area", container}, {"candidates_validated", st.attempts},
                      {"sources_visited", st.sources_visited}, {"pairs_evaluated", st.pairs_evaluated},
                      {"pairs_without_room", st.pairs_without_room}, {"pair_room_tests", st.pair_room_tests},
                      {"pairs_too_tight", st.pairs_too_tight}, {"pair_clearance_tests", st.pair_clearance_tests},
                      {"sources_retired", st.deactivated},
                      {"room_tests", st.room_sweeps}, {"room_reused", st.room_reuses},
                      {"key_tiers", st.key_tiers}};
  }
  r["largest_empty_disc"] = nlohmann::ordered_json::parse(vr.led_json());
  // Room left: an empty disc at least the smallest circumradius (a particle of the
  // smallest size fits there in any orientation), to find_room's resolution.
  const double rmin = smallest_circumradius(sc.params.particles);
  const bool limit = static_cast<long>(pk.particles.count()) >= sc.params.max_particles;
  const bool room_left = vr.led_radius >= rmin * (1 + room_resolution);
  r["room_left"] = room_left;
  // Incomplete: stopped by --time-limit (the partial packing is certified like any other).
  r["complete"] = !st.time_limited;
  if (st.time_limited)
    std::cerr << "afpack: warning: --time-limit reached: the packing stopped after " << st.time_s << " s with "
              << pk.particles.count() << " particles (report.json: \"complete\": false)\n";
  r["smallest_circumradius"] = rmin;
  if (room_left)
    std::cerr << "afpack: warning: room is left: an empty disc of radius " << vr.led_radius << " at ("
              << vr.led_centre.x << ", " << vr.led_centre.y << ") holds a particle of the smallest size ("
              << rmin << ")"
              << (limit ? "; the packing stopped at max_particles"
                  : heuristic_method(sc.params.method)
                      ? "; the heuristic's list is used up (each polygon is tried once, as in Torres)"
                      : "")
              << "\n";
  r["front_length"] = pk.front_length;  // [particles placed, front nodes] samples
  r["time_s"] = st.time_s;
  r["verify_time_s"] = vr.time_s;
  r["peak_rss_bytes"] = peak_rss_bytes();  // so far: packing and verification (outputs are streamed)
  // The pipeline: pack -> verify -> (mesh) -> (effects); only what the scene asks runs.
  r["stages"] = nlohmann::ordered_json::array();
  r["stages"].push_back({{"name", "pack"}, {"time_s", st.time_s}});
  r["stages"].push_back({{"name", "verify"}, {"time_s", vr.time_s}});

  if (sc.wants("domain.wkt")) stage.add("domain.wkt", dom_wkt);
  std::vector<int> coordination;
  if (sc.wants_mesh()) {
    if (!vr.certified())
      throw Input_error(sc.path + ": the packing is not certified (" + std::to_string(vr.overlapping_pairs) +
                        " overlapping pairs, " + std::to_string(vr.outside) + " outside), so it is not meshed" +
                        (sc.params.kernel == Kernel_mode::fast
                             ? "; the fast kernel does not certify its placements: use \"kernel\": \"filtered\" (the "
                               "default) or \"exact\" with the mesh and effects"
                             : ""));
    Polygon_list pl;
    pl.verts = pk.particles.verts;
    pl.first = pk.particles.first;
    std::vector<int> shape(pk.particles.shape.begin(), pk.particles.shape.end());
    if (!sc.effects.empty()) r["effects"] = nlohmann::ordered_json::object();
    Medium_request q;
    q.domain = &sc.domain, q.particles = &pl, q.mesh = sc.mesh, q.effects = sc.effects;
    // Particles against a chord of the packing domain are in contact with the stretch of
    // boundary it replaced (domain/simplify.h).
    q.mesh.boundary_gap = pk.stats.boundary_max_deviation * (1 + 1e-6);
    q.wants = [&](const std::string& f) { return sc.wants(f); };
    q.shape = &shape, q.shape_names = &names, q.requested = &sc.params.particles, q.gravity = sc.params.gravity;
    q.stats = sc.wants_stats();
    q.coordination_out = &coordination;
    q.sizes = &pk.particles.size;
    r["mesh"] = mesh_stage(q, stage, r);
  }
  if (sc.wants("packing.svg") && svg_needs_mesh)
    stage.add("packing.svg", packing_svg(sc.domain, pk.particles, sc.packing_svg, &coordination));
  if (sc.wants("particles.csv") && csv_needs_mesh)
    stage.add_streamed("particles.csv", [&](Text_sink& s) { write_particles_csv(pk.particles, names, &coordination, s); });
  const std::string report = r.dump(2) + "\n";
  stage.add("report.json", report);
  stage.commit();
  if (json_out) {
    nlohmann::ordered_json shown = r;  // the front-length series stays in the file only
    shown.erase("front_length");
    std::cout << shown.dump(2) << "\n";
  } else {
    std::cout << human_summary(r, *out, stage.names(), room_left);
  }
  return vr.certified() ? 0 : 1;
}

// A packing file for `mesh` and `stats`: the domain and particles read, validated and
// verified exactly; an uncertified packing prints the verifier's report and is refused.
struct Packing_file {
  Domain domain;
  std::vector<Ring> rings;
  Verify_report verify;
  Polygon_list particles;
  nlohmann::ordered_json report;  ///< domain, particles_file, particles, stages
};
bool load_certified(const std::string& d, const std::string& p, const char* refused, Packing_file& f) {
  f.domain = parse_wkt_domain(read_file(d), d);
  f.domain.validate(d);
  f.rings = parse_wkt_particles(read_file(p), p);
  f.verify = verify_packing(f.domain, f.rings);
  if (!f.verify.certified()) {
    std::cout << f.verify.to_json() << "\n";
    std::cerr << "afpack: error: " << p << ": the packing is not certified (see the violations above)" << refused << "\n";
    return false;
  }
  for (const Ring& r : f.rings) f.particles.add(r);
  f.report["domain"] = d;
  f.report["particles_file"] = p;
  f.report["particles"] = f.rings.size();
  f.report["stages"] = nlohmann::ordered_json::array();
  return true;
}

int cmd_mesh(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {"--domain", "--particles", "--out", "--weld-tolerance", "--boundary-gap", "--kernel"});
  const std::string *d = a.get("--domain"), *p = a.get("--particles"), *out = a.get("--out");
  if (!d || !p || !out || !a.pos.empty())
    throw Input_error("mesh: expected --domain D.wkt --particles P.wkt --out DIR (see afpack --help)");
  Mesh_params mp;
  if (const auto* t = a.get("--weld-tolerance"))
    mp.weld_tolerance =
        parse_number(*t, "--weld-tolerance", [](double v) { return v >= 0 && v <= 1e-2; }, "a number in [0, 0.01]");
  if (const auto* g = a.get("--boundary-gap"))
    mp.boundary_gap =
        parse_number(*g, "--boundary-gap", [](double v) { return v >= 0; }, "a finite number >= 0 (domain units)");
  if (const auto* k = a.get("--kernel")) mp.kernel = parse_kernel_mode(*k, "--kernel");
  Staged_output stage(*out);
  Packing_file f;
  if (!load_certified(*d, *p, "; not meshed", f)) return 1;
  nlohmann::ordered_json& r = f.report;
  r["verify"] = nlohmann::ordered_json::parse(f.verify.to_json());
  r["stages"].push_back({{"name", "verify"}, {"time_s", f.verify.time_s}});
  Medium_request q;
  q.domain = &f.domain, q.particles = &f.particles, q.mesh = mp;
  q.wants = [](const std::string& f) {
    return std::find(mesh_output_names().begin(), mesh_output_names().end(), f) != mesh_output_names().end();
  };
  r["mesh"] = mesh_stage(q, stage, r);
  stage.add("report.json", r.dump(2) + "\n");
  stage.commit();
  std::cout << r["mesh"].dump(2) << "\n";
  return 0;
}

int cmd_stats(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {"--domain", "--particles", "--out"});
  const std::string *d = a.get("--domain"), *p = a.get("--particles"), *out = a.get("--out");
  if (!d || !p || !a.pos.empty())
    throw Input_error("stats: expected --domain D.wkt --particles P.wkt [--out DIR] (see afpack --help)");
  Packing_file f;
  if (!load_certified(*d, *p, "", f)) return 1;
  nlohmann::ordered_json& r = f.report;
  // Without --out the files are staged in a scratch directory that is never committed.
  Staged_output scratch_or_out(out ? *out : std::string("/tmp/afpack-stats.") + std::to_string(::getpid()));
  Medium_request q;
  q.domain = &f.domain, q.particles = &f.particles, q.stats = true;
  q.wants = [&](const std::string& f) {
    return out && std::find(stats_output_names().begin(), stats_output_names().end(), f) != stats_output_names().end();
  };
  r["mesh"] = mesh_stage(q, scratch_or_out, r);
  if (out) {
    scratch_or_out.add("stats.json", r.dump(2) + "\n");
    scratch_or_out.commit();
  }
  std::cout << r["statistics"].dump(2) << "\n";
  return 0;
}

int cmd_verify(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {"--domain", "--particles"});
  const std::string *d = a.get("--domain"), *p = a.get("--particles");
  if (!d || !p || !a.pos.empty()) throw Input_error("verify: expected --domain D.wkt --particles P.wkt");
  Domain dom = parse_wkt_domain(read_file(*d), *d);
  dom.validate(*d);
  const Verify_report r = verify_packing(dom, parse_wkt_particles(read_file(*p), *p));
  std::cout << r.to_json() << "\n";
  return r.certified() ? 0 : 1;
}

}  // namespace

// `afpack CMD --help`: that command's part of the usage.
std::string command_help(const std::string& cmd) {
  const std::string text = usage, key = "  afpack " + cmd + " ";
  const auto a = text.find(key);
  if (a == std::string::npos) return text;
  auto b = text.find("\n  afpack ", a + 1);
  return text.substr(a, b == std::string::npos ? std::string::npos : b + 1 - a);
}

int main(int argc, char** argv) {
  keep_freed_memory();
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::cout << "usage:\n" << command_help(argv[1]);
      return 0;
    }
  try {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
      std::cout << usage;
      return 0;
    }
    if (!std::strcmp(argv[1], "--version")) {
      std::cout << "afpack 0.1.0\n";
      return 0;
    }
    if (!std::strcmp(argv[1], "pack")) return cmd_pack(argc, argv);
    if (!std::strcmp(argv[1], "verify")) return cmd_verify(argc, argv);
    if (!std::strcmp(argv[1], "mesh")) return cmd_mesh(argc, argv);
    if (!std::strcmp(argv[1], "stats")) return cmd_stats(argc, argv);
    if (!std::strcmp(argv[1], "bench-accuracy")) return cmd_bench_accuracy(argc, argv);
    throw Input_error(std::string("unknown command '") + argv[1] + "' (see afpack --help)");
  } catch (const Input_error& e) {
    std::cerr << "afpack: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "afpack: internal error: " << e.what() << "\n";
    return 3;
  }
}
