#include "afpack/scene/scene.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "afpack/core/detmath.h"
#include "afpack/core/shape.h"
#include "afpack/core/error.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/json_fields.h"

namespace afpack {

namespace {

using json = nlohmann::json;

// Runs f, prefixing an Input_error from a shape or primitive maker (which knows no
// field names) with the scene file and the field path.
template <class F>
auto in_context(const std::string& src, const std::string& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Input_error& e) {
    const std::string m = e.what();
    if (m.rfind(src, 0) == 0) throw;
    throw Input_error(src + ": " + path + ": " + m);
  }
}

// ---- distributions ----------------------------------------------------------------
Distribution parse_distribution(const Obj& parent, const std::string& key, bool angle) {
  const json& j = parent.raw(key);
  const std::string path = parent.field(key);
  if (j.is_object() && j.contains("fixed")) {
    Obj o(j, path, parent.src(), {"fixed"});
    return Distribution::fixed(o.num("fixed"));
  }
  Obj o(j, path, parent.src(), {"distribution", "min", "max", "mean", "std", "mu", "sigma"});
  const std::string kind = o.str("distribution");
  Distribution d;
  d.min = o.num("min");
  d.max = o.num("max");
  if (kind == "uniform") {
    d.kind = Distribution::Kind::uniform;
    for (const char* k : {"mean", "std", "mu", "sigma"})
      if (o.has(k)) throw Input_error(parent.src() + ": " + o.field(k) + ": not a parameter of a uniform distribution");
  } else if (kind == "normal") {
    d.kind = Distribution::Kind::normal;
    d.a = o.num("mean");
    d.b = o.num("std");
  } else if (kind == "lognormal") {
    d.kind = Distribution::Kind::lognormal;
    d.a = o.num("mu");
    d.b = o.num("sigma");
  } else {
    o.fail("distribution must be \"uniform\", \"normal\" or \"lognormal\" (or use {\"fixed\": value})");
  }
  d.validate(parent.src() + ": " + path);
  if (!angle && !(d.min > 0)) throw Input_error(parent.src() + ": " + path + ".min: sizes must be > 0");
  return d;
}

// ---- shapes -------------------------------------------------------------------------
// The "type" string of a shape or primitive object; `kinds` lists the accepted ones.
std::string type_of(const json& j, const std::string& path, const std::string& src, const char* kinds) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    throw Input_error(src + ": " + path + ": needs a \"type\" string (" + kinds + ")");
  return j["type"].get<std::string>();
}

Shape_spec parse_shape(const json& j, const std::string& path, const std::string& src) {
  const std::string type = type_of(j, path, src, "regular, rectangle, polygon, random_convex, ellipse, superellipse");
  Shape_spec s;
  auto fraction = [&](const Obj& o) {
    s.fraction = o.positive("fraction", 1.0);
    if (o.has("size")) {  // a per-shape size distribution (bimodal mixes)
      s.size = parse_distribution(o, "size", false);
      s.has_size = true;
    }
  };
  in_context(src, path, [&] {
    if (type == "regular") {
      Obj o(j, path, src, {"type", "vertices", "fraction", "size", "jitter"});
      const long n = o.integer("vertices", 3, 1000);
      s.ref = make_regular(static_cast<int>(n));
      s.name = "regular" + std::to_string(n);
      if (o.has("jitter")) {
        // Torres's "regular with jitter": a new polygon per particle (translation only
        // if the rotation is fixed: the orientation is theta0's).
        s.jitter = o.num("jitter");
        if (!(s.jitter >= 0) || !(s.jitter < 180.0 / static_cast<double>(n)))
          throw Input_error(src + ": " + o.field("jitter") + ": must be >= 0 and < 180 / vertices degrees");
      }
      fraction(o);
    } else if (type == "rectangle") {
      Obj o(j, path, src, {"type", "aspect", "fraction", "size"});
      s.ref = make_rectangle(o.positive("aspect", 1.0));
      s.name = "rectangle";
      fraction(o);
    } else if (type == "polygon") {
      Obj o(j, path, src, {"type", "points", "fraction", "size"});
      const json& pts = o.raw("points");
      if (!pts.is_array()) throw Input_error(src + ": " + o.field("points") + ": must be a list of [x, y]");
      std::vector<Vec2> v;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const json& q = pts[i];
        if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number())
          throw Input_error(src + ": " + o.field("points") + "[" + std::to_string(i) + "]: must be [x, y]");
        v.push_back({q[0].get<double>(), q[1].get<double>()});
      }
      s.ref = make_from_points(v, src + ": " + o.field("points"));
      s.name = "polygon";
      fraction(o);
    } else if (type == "random_convex") {
      Obj o(j, path, src, {"type", "min_vertices", "max_vertices", "fraction", "size"});
      s.random_min = static_cast<int>(o.integer("min_vertices", 3, 256));
      s.random_max = static_cast<int>(o.integer("max_vertices", 3, 256));
      if (s.random_max < s.random_min) o.fail("max_vertices must be >= min_vertices");
      s.name = "random_convex";
      fraction(o);
    } else if (type == "ellipse" || type == "superellipse") {
      const bool se = type == "superellipse";
      Obj o(j, path, src, se ? std::set<std::string>{"type", "aspect", "m", "vertices", "tolerance", "fraction", "size"}
                             : std::set<std::string>{"type", "aspect", "vertices", "tolerance", "fraction", "size"});
      const double aspect = o.positive("aspect", 1.0);
      const double m = se ? o.num("m") : 2.0;
      if (o.has("vertices") && o.has("tolerance")) o.fail("give either vertices or tolerance, not both");
      const int nv = static_cast<int>(o.integer("vertices", 3, 4096, 0));
      const double tolv = o.positive("tolerance", 2e-3);
      s.ref = make_superellipse(aspect, 1.0, m, tolv, nv);
      s.name = type;
      fraction(o);
    } else {
      throw Input_error(src + ": " + path + ".type: unknown shape '" + type +
                        "' (regular, rectangle, polygon, random_convex, ellipse, superellipse)");
    }
  });
  return s;
}

// ---- domain -------------------------------------------------------------------------
Ring parse_primitive(const json& j, const std::string& path, const std::string& src) {
  const std::string type = type_of(j, path, src, "rectangle, regular, circle, ellipse, superellipse");
  Ring r;
  in_context(src, path, [&] {
    if (type == "rectangle") {
      Obj o(j, path, src, {"type", "width", "height", "origin"});
      const double w = o.positive("width"), h = o.positive("height");
      const Vec2 p = o.point("origin", {0, 0});
      r = {p, {p.x + w, p.y}, {p.x + w, p.y + h}, {p.x, p.y + h}};
    } else if (type == "regular") {
      Obj o(j, path, src, {"type", "vertices", "radius", "center", "rotation"});
      const Shape s = make_regular(static_cast<int>(o.integer("vertices", 3, 100000)));
      const double rad = o.positive("radius");
      const Vec2 c = o.point("center", {0, 0});
      std::vector<Vec2> v;
      transform_shape(s, o.num("rotation", 0.0) * detmath::pi / 180, rad, rad, v);
      for (Vec2 q : v) r.push_back(c + q);
    } else if (type == "circle" || type == "ellipse" || type == "superellipse") {
      const bool circle = type == "circle", se = type == "superellipse";
      std::set<std::string> keys{"type", "center", "vertices", "tolerance", "rotation"};
      if (circle) keys.insert("radius");
      else {
        keys.insert("a");
        keys.insert("b");
      }
      if (se) keys.insert("m");
      Obj o(j, path, src, keys);
      const double a = circle ? o.positive("radius") : o.positive("a");
      const double b = circle ? a : o.positive("b");
      const double m = se ? o.num("m") : 2.0;
      if (o.has("vertices") && o.has("tolerance")) o.fail("give either vertices or tolerance, not both");
      const int nv = static_cast<int>(o.integer("vertices", 3, 100000, 0));
      // Tolerance is a chord height in domain units; make_superellipse takes it relative.
      const double tolv = o.positive("tolerance", 1e-3 * std::max(a, b));
      const Shape s = make_superellipse(a, b, m, tolv / std::max(a, b), nv);
      // Undo the unit-circumradius normalisation: the shape's extreme x is a (by symmetry).
      double xmax = 0;
      for (Vec2 q : s.v) xmax = std::max(xmax, q.x);
      const double k = a / xmax;
      const Vec2 c = o.point("center", {0, 0});
      std::vector<Vec2> v;
      transform_shape(s, o.num("rotation", 0.0) * detmath::pi / 180, k, k, v);
      for (Vec2 q : v) r.push_back(c + q);
    } else {
      throw Input_error(src + ": " + path + ".type: unknown primitive '" + type +
                        "' (rectangle, regular, circle, ellipse, superellipse)");
    }
  });
  return r;
}

std::string join_path(const std::string& base, const std::string& rel) {
  if (rel.empty() || rel[0] == '/' || base.empty()) return rel;
  return base + "/" + rel;
}

Domain parse_domain(const Obj& scene, const std::string& base) {
  const json& j = scene.raw("domain");
  const std::string src = scene.src();
  if (!j.is_object()) throw Input_error(src + ": domain: must be an object");
  Domain d;
  std::string where = src + ": domain";
  if (j.contains("wkt") || j.contains("wkt_file")) {
    Obj o(j, "domain", src, {"wkt", "wkt_file"});
    if (o.has("wkt") && o.has("wkt_file")) o.fail("give either wkt or wkt_file, not both");
    if (o.has("wkt")) {
      d = parse_wkt_domain(o.str("wkt"), src + ": domain.wkt");
      where = src + ": domain.wkt";
    } else {
      const std::string file = join_path(base, o.str("wkt_file"));
      d = parse_wkt_domain(read_file(file), file);
      where = file;
    }
  } else {
    Region g;
    g.outer = parse_primitive(j, "domain", src);
    d.regions.push_back(g);
  }
  d.validate(where);
  return d;
}

}  // namespace

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Input_error(path + ": cannot open file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// ---- limits: checked before any work, each naming the field to change --------------
// Coordinates: the double filters' error bounds (Higham's gamma_n, Shewchuk's static
// bounds) need products of coordinates far from overflow, and a tolerance of 16 ulps of
// the coordinates must stay small against the particles.
constexpr double min_size_over_coordinates = 1e-10;  // ulp(x) is 2.2e-16 |x|: 1e6 ulps per size
constexpr std::size_t max_ring_vertices = 10000000, max_particle_vertices = 1000;
constexpr double bytes_per_particle = 800, bytes_per_particle_mesh = 1700;  // measured peaks (README)

void check_limits(const Scene& sc, bool max_given) {
  const std::string& src = sc.path;
  double cmax = 0;
  std::size_t total = 0;
  for (std::size_t g = 0; g < sc.domain.regions.size(); ++g) {
    const Region& reg = sc.domain.regions[g];
    for (std::size_t k = 0; k <= reg.holes.size(); ++k) {
      const Ring& r = k == 0 ? reg.outer : reg.holes[k - 1];
      total += r.size();
      if (r.size() > max_ring_vertices)
        throw Input_error(src + ": domain: polygon " + std::to_string(g) + (k ? " hole " + std::to_string(k - 1) : " outer ring") +
                          " has " + std::to_string(r.size()) + " vertices, more than the limit of " +
                          std::to_string(max_ring_vertices));
      // (Coordinates beyond tol::max_coordinate are refused by Domain::validate.)
      for (std::size_t v = 0; v < r.size(); ++v) cmax = std::max({cmax, std::abs(r[v].x), std::abs(r[v].y)});
    }
  }
  if (total > max_ring_vertices)
    throw Input_error(src + ": domain: " + std::to_string(total) + " boundary vertices, more than the limit of " +
                      std::to_string(max_ring_vertices));
  const Particle_params& pp = sc.params.particles;
  // (A size range larger than the domain is not refused here: smaller draws may fit, and
  // a scene where none fits ends with the error naming both inradii.)
  double smin = HUGE_VAL, amin = HUGE_VAL;
  for (std::size_t i = 0; i < pp.shapes.size(); ++i) {
    const Shape_spec& sh = pp.shapes[i];
    const std::string f = src + ": particles.shapes[" + std::to_string(i) + "]";
    if (sh.ref.v.size() > max_particle_vertices || sh.random_max > static_cast<int>(max_particle_vertices))
      throw Input_error(f + ": more than " + std::to_string(max_particle_vertices) + " vertices per particle");
    const Distribution& d = sh.has_size ? sh.size : pp.size;
    smin = std::min(smin, d.min);
    const double unit_area = sh.random_max > 0 || sh.ref.v.size() < 3 ? 0.05 * detmath::pi : polygon_area(sh.ref.view());  // random: its 5% floor
    amin = std::min(amin, unit_area * d.min * d.min);
  }
  if (smin < min_size_over_coordinates * cmax)
    throw Input_error(src + ": particles.size: the smallest size " + message_number(smin) + " is below 1e-10 of the largest coordinate (" +
                      message_number(cmax) + "): the coordinates cannot resolve such particles (shift the domain towards the origin or use larger sizes)");
  // Memory: the particles the run can place (the limit, or what the area holds at most),
  // times the measured peak per particle, against the machine's memory.
  const double fit = std::min(static_cast<double>(sc.params.max_particles), sc.domain.area() / std::max(amin, 1e-300));
  const bool mesh = sc.wants_mesh();
  const double need = fit * (bytes_per_particle + (mesh ? bytes_per_particle_mesh : 0)) + 64e6;
  const double have = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  if (have > 0 && need > have) {
    char b[400];
    std::snprintf(b, sizeof b,
                  "%s: max_particles: the run may place %.3g particles and needs about %.1f GB (%.0f B per particle%s), "
                  "more than this machine's %.1f GB; lower max_particles%s",
                  src.c_str(), fit, need / 1e9, bytes_per_particle + (mesh ? bytes_per_particle_mesh : 0),
                  mesh ? " with the mesh" : "", have / 1e9, max_given ? "" : " (default 1000000)");
    throw Input_error(b);
  }
}

Scene parse_scene(const std::string& text, const std::string& source, const std::string& base_dir) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // Convert the byte offset into line:column.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else ++col;
    }
    std::string msg = e.what();
    const auto p = msg.find("syntax error");
    throw Input_error(source + ":" + std::to_string(line) + ":" + std::to_string(col) + ": invalid JSON: " +
                      (p == std::string::npos ? msg : msg.substr(p)));
  } catch (const json::exception& e) {
    // Not a syntax error but a value JSON cannot hold, e.g. a number beyond a double
    // (out_of_range 406, found by fuzz_scene); nlohmann gives no position for it.
    std::string msg = e.what();
    const auto p = msg.find("] ");
    throw Input_error(source + ": invalid JSON: " + (p == std::string::npos ? msg : msg.substr(p + 2)));
  }
  Scene sc;
  sc.path = source;
  Obj o(j, "", source, {"domain", "holes", "particles", "method", "kernel", "seed", "max_particles", "initial_front", "boundary",
                             "gravity", "lifting_fix", "open_order", "note", "outputs", "mesh", "effects", "packing_svg",
                             "layers", "confine", "list_area"});
  // Holes beside a primitive domain: WKT rings or primitives.
  sc.domain = [&] {
    const json& dj = o.raw("domain");
    if (dj.is_object() && !dj.contains("wkt") && !dj.contains("wkt_file") && o.has("holes")) {
      Domain d;
      Region g;
      g.outer = parse_primitive(dj, "domain", source);
      const json& hs = o.raw("holes");
      if (!hs.is_array()) o.fail("holes must be a list");
      for (std::size_t i = 0; i < hs.size(); ++i) {
        const std::string path = "holes[" + std::to_string(i) + "]";
        if (hs[i].is_string()) {
          Domain hd = parse_wkt_domain("POLYGON(" + hs[i].get<std::string>() + ")", source + ": " + path);
          if (hd.regions.size() != 1 || !hd.regions[0].holes.empty())
            throw Input_error(source + ": " + path + ": must be one WKT ring");
          g.holes.push_back(hd.regions[0].outer);
        } else {
          g.holes.push_back(parse_primitive(hs[i], path, source));
        }
      }
      d.regions.push_back(g);
      d.validate(source + ": domain");
      return d;
    }
    if (o.has("holes")) o.fail("holes: only allowed with a primitive domain (put WKT holes in the WKT)");
    return parse_domain(o, base_dir);
  }();

  Pack_params& p = sc.params;
  // The particles of one list: "particles", or a layer (which adds its "height").
  auto parse_particles = [&](const Obj& po, const std::string& path) {
    Particle_params pp;
    const json& shapes = po.raw("shapes");
    if (!shapes.is_array() || shapes.empty()) po.fail("shapes must be a non-empty list");
    for (std::size_t i = 0; i < shapes.size(); ++i)
      pp.shapes.push_back(parse_shape(shapes[i], path + ".shapes[" + std::to_string(i) + "]", source));
    // "size" may be left out when every shape has its own.
    const bool all_own = std::all_of(pp.shapes.begin(), pp.shapes.end(), [](const Shape_spec& sh) { return sh.has_size; });
    pp.size = all_own && !po.has("size") ? pp.shapes[0].size : parse_distribution(po, "size", false);
    pp.rotation = po.has("rotation") ? parse_distribution(po, "rotation", true) : Distribution::uniform(0, 360);
    return pp;
  };
  p.method = o.str("method", "closed");
  if (!known_method(p.method))
    throw Input_error(source + ": method: must be \"closed\", \"open\", \"gravity\" or \"density\"");
  const bool heuristic = heuristic_method(p.method);
  if (o.has("layers")) {
    if (!heuristic) throw Input_error(source + ": layers: only with method \"gravity\" or \"density\"");
    if (o.has("particles")) throw Input_error(source + ": particles: not with layers (each layer has its own shapes and size)");
    const json& ls = o.raw("layers");
    if (!ls.is_array() || ls.empty()) o.fail("layers must be a non-empty list");
    for (std::size_t k = 0; k < ls.size(); ++k) {
      const std::string path = "layers[" + std::to_string(k) + "]";
      Obj lo(ls[k], path, source, {"shapes", "size", "rotation", "height"});
      Layer_params L;
      L.particles = parse_particles(lo, path);
      L.height = lo.positive("height");
      L.shape_offset = static_cast<int>(p.particles.shapes.size());
      // All layers' shapes, each with its layer's size, name the particles' shapes.
      for (Shape_spec sh : L.particles.shapes) {
        if (!sh.has_size) sh.size = L.particles.size, sh.has_size = true;
        p.particles.shapes.push_back(sh);
      }
      if (k == 0) p.particles.size = L.particles.size, p.particles.rotation = L.particles.rotation;
      p.layers.push_back(std::move(L));
    }
  } else {
    p.particles = parse_particles(o.sub("particles", {"shapes", "size", "rotation"}), "particles");
  }
  if (o.has("confine") && p.layers.empty()) throw Input_error(source + ": confine: only with layers");
  p.confine = o.boolean("confine", false);
  if (o.has("list_area") && !heuristic)
    throw Input_error(source + ": list_area: only with method \"gravity\" or \"density\"");
  p.list_area = o.positive("list_area", 0);
  p.kernel = parse_kernel_mode(o.str("kernel", "filtered"), source + ": kernel");
  p.seed = static_cast<std::uint64_t>(o.integer("seed", 0, 9007199254740991L, 1));
  p.max_particles = o.integer("max_particles", 1, 100000000L, 1000000);
  // The front grows around a hole ("auto" with holes, or "hole"): by default the first
  // hole of the first polygon that has holes (a MULTIPOLYGON's first may have none).
  int first_holed = 0;
  for (int r = (int)sc.domain.regions.size() - 1; r >= 0; --r)
    if (!sc.domain.regions[r].holes.empty()) first_holed = r;
  p.ib_region = first_holed;
  if (o.has("initial_front")) {
    Obj f = o.sub("initial_front", {"type", "point", "polygon", "hole"});
    p.initial_front = f.str("type", "auto");
    if (p.initial_front != "auto" && p.initial_front != "center" && p.initial_front != "seed" && p.initial_front != "hole")
      throw Input_error(source + ": initial_front.type: must be auto, center, seed or hole");
    if (p.initial_front == "seed") p.seed_point = f.point("point");
    else if (f.has("point")) throw Input_error(source + ": initial_front.point: only with type \"seed\"");
    p.ib_region = static_cast<int>(f.integer("polygon", 0, 1000000, first_holed));
    p.ib_hole = static_cast<int>(f.integer("hole", 0, 1000000, 0));
    if (p.initial_front == "hole" || p.initial_front == "auto") {
      // Checked here so that a bad index is a scene error, not a packing error.
      bool any_holes = false;
      for (const Region& g : sc.domain.regions) any_holes = any_holes || !g.holes.empty();
      if ((p.initial_front == "hole" || (any_holes && (f.has("hole") || f.has("polygon")))) &&
          (p.ib_region >= (int)sc.domain.regions.size() || p.ib_hole >= (int)sc.domain.regions[p.ib_region].holes.size()))
        throw Input_error(source + ": initial_front.hole: polygon " + std::to_string(p.ib_region) + " has no hole " +
                          std::to_string(p.ib_hole));
    }
  }
  if (o.has("gravity")) {
    const Vec2 g = o.point("gravity");
    const double l = std::sqrt(g.x * g.x + g.y * g.y);
    if (!(l > 0)) throw Input_error(source + ": gravity: must be a non-zero vector [gx, gy]");
    p.gravity = {g.x / l, g.y / l};
  }
  p.lifting_fix = o.boolean("lifting_fix", true);
  p.open_order = o.str("open_order", "layers");
  if (p.open_order != "layers" && p.open_order != "lowest")
    throw Input_error(source + ": open_order: must be \"layers\" or \"lowest\"");
  if (o.has("boundary")) {
    Obj b = o.sub("boundary", {"lambda_l", "lambda_u", "grow_to_touch", "simplify"});
    p.lambda_l = b.has("lambda_l") ? b.positive("lambda_l") : 0;
    p.boundary_simplify = b.num("simplify", p.boundary_simplify);
    if (!(p.boundary_simplify >= 0 && p.boundary_simplify <= 0.01))
      b.fail("simplify: must be in [0, 0.01] (the chords' largest departure from the boundary, in smallest circumradii; 0: off), not " +
             message_number(p.boundary_simplify));
    p.lambda_u = b.has("lambda_u") ? b.positive("lambda_u") : 0;
    p.grow_to_boundary = b.boolean("grow_to_touch", true);
    const double lo = p.lambda_l > 0 ? p.lambda_l : p.particles.size.min;
    const double hi = p.lambda_u > 0 ? p.lambda_u : p.particles.size.max;
    if (lo > hi) throw Input_error(source + ": boundary: lambda_l must not exceed lambda_u");
  }
  sc.outputs = {"particles.wkt", "particles.csv", "domain.wkt", "packing.svg"};
  if (o.has("outputs")) {
    const json& js = o.raw("outputs");
    if (!js.is_array()) o.fail("outputs: must be a list of file names");
    sc.outputs.clear();
    for (std::size_t i = 0; i < js.size(); ++i) {
      const std::string f = "outputs[" + std::to_string(i) + "]";
      if (!js[i].is_string()) throw Input_error(source + ": " + f + ": must be a string");
      const std::string name = js[i].get<std::string>();
      if (name == "report.json") continue;  // always written
      if (std::find(output_names().begin(), output_names().end(), name) == output_names().end()) {
        std::string all;
        for (const auto& n : output_names()) all += (all.empty() ? "" : ", ") + n;
        throw Input_error(source + ": " + f + ": unknown output '" + name + "' (one of: " + all + ", report.json)");
      }
      sc.outputs.push_back(name);
    }
  }
  if (o.has("effects")) {
    const json& es = o.raw("effects");
    if (!es.is_array()) o.fail("effects: must be a list of {\"type\": ...} objects");
    std::vector<std::string> shape_names;
    for (const auto& sh : p.particles.shapes) shape_names.push_back(sh.name);
    for (std::size_t i = 0; i < es.size(); ++i)
      sc.effects.push_back(parse_effect(es[i], "effects[" + std::to_string(i) + "]", source, shape_names));
    for (const auto& e : sc.effects) e->check_domain(sc.domain);
  }
  if (o.has("packing_svg")) {
    Obj so = o.sub("packing_svg", {"color", "max_particles"});
    sc.packing_svg.color = so.str("color", "shape");
    if (sc.packing_svg.color != "shape" && sc.packing_svg.color != "size" && sc.packing_svg.color != "contacts")
      throw Input_error(source + ": packing_svg.color: must be \"shape\", \"size\" or \"contacts\"");
    sc.packing_svg.max_particles = static_cast<std::size_t>(so.integer("max_particles", 0, 100000000L, 300000));
  }
  check_limits(sc, o.has("max_particles"));
  sc.mesh.kernel = p.kernel;
  if (o.has("mesh")) {
    Obj mo = o.sub("mesh", {"weld_tolerance"});
    sc.mesh.weld_tolerance = mo.num("weld_tolerance", sc.mesh.weld_tolerance);
    if (!(sc.mesh.weld_tolerance >= 0) || sc.mesh.weld_tolerance > 1e-2)
      throw Input_error(source + ": mesh.weld_tolerance: must be in [0, 0.01] (relative to the particle size)");
  }
  return sc;
}

const std::vector<std::string>& output_names() {
  static const std::vector<std::string> v = {"particles.wkt", "particles.csv", "domain.wkt",   "packing.svg",
                                             "mesh",          "arrangement.txt", "mesh.vtu",   "mesh.off",
                                             "mesh_veamy.txt", "mesh_torres.txt", "contacts.csv", "mesh.svg",
                                             "field.svg", "flux.svg", "stats", "psd.svg", "rose.svg",
                                             "coordination.svg", "porosity.svg", "voids.svg",
                                             "particles.vtu", "BODIES.DAT"};
  return v;
}
const std::vector<std::string>& stats_output_names() {
  static const std::vector<std::string> v = {"psd.svg", "rose.svg", "coordination.svg", "porosity.svg", "voids.svg",
                                             "particles.vtu"};
  return v;
}
const std::vector<std::string>& mesh_output_names() {
  static const std::vector<std::string> v = {"arrangement.txt", "mesh.vtu",     "mesh.off", "mesh_veamy.txt",
                                             "mesh_torres.txt", "contacts.csv", "mesh.svg"};
  return v;
}
bool Scene::wants(const std::string& file) const {
  for (const auto& o : outputs)
    if (o == file) return true;
  if (file != "mesh" && std::find(mesh_output_names().begin(), mesh_output_names().end(), file) != mesh_output_names().end())
    return wants("mesh");
  if (file != "stats" && std::find(stats_output_names().begin(), stats_output_names().end(), file) != stats_output_names().end())
    return wants("stats");
  return false;
}
bool Scene::wants_stats() const {
  for (const auto& f : stats_output_names())
    if (wants(f)) return true;
  return false;
}
bool Scene::wants_mesh() const {
  // Effects, statistics and colouring by contacts run on the mesh.
  if (!effects.empty() || wants_stats() || (wants("packing.svg") && packing_svg.color == "contacts")) return true;
  for (const auto& f : mesh_output_names())
    if (wants(f)) return true;
  return false;
}

Scene load_scene(const std::string& path) {
  const std::string text = read_file(path);
  const auto slash = path.find_last_of('/');
  return parse_scene(text, path, slash == std::string::npos ? std::string() : path.substr(0, slash));
}

}  // namespace afpack
