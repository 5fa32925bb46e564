// Bad scenes and bad WKT: each must give an Input_error naming the field (or the
// ring/vertex, or line:column) and saying what is wrong. Never a crash or a default.
#include <gtest/gtest.h>

#include "afpack/core/error.h"
#include "afpack/io/wkt.h"
#include "afpack/scene/scene.h"

using namespace afpack;

namespace {

const char* good_particles =
    R"j("particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"distribution": "uniform", "min": 1, "max": 1.2}})j";

std::string scene_with(const std::string& domain, const std::string& rest = "") {
  return "{\"domain\": " + domain + ", " + good_particles + rest + "}";
}

struct Bad {
  std::string name, text, must_contain;
};

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "s.json", "");
  } catch (const Input_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneErrors, EachBadSceneNamesItsProblem) {
  const std::string rect = R"j({"type": "rectangle", "width": 10, "height": 10})j";
  const std::vector<Bad> cases = {
      {"invalid json", "{\"domain\": ", "s.json:1:"},
      {"number beyond a double", scene_with(rect, R"j(, "seed": 888888E888888888)j"), "s.json: invalid JSON: number overflow"},
      {"unknown top field", scene_with(rect, R"j(, "sede": 3)j"), "sede: unknown field"},
      {"unknown nested field", scene_with(rect, "").replace(scene_with(rect, "").find("\"min\""), 5, "\"mni\""), "particles.size.mni: unknown field"},
      {"wrong type", scene_with(rect, R"j(, "seed": "one")j"), "seed: must be an integer"},
      {"missing particles", "{\"domain\": " + rect + "}", "particles: missing required field"},
      {"min > max", "{\"domain\": " + rect + R"j(, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"distribution": "uniform", "min": 2, "max": 1}}})j", "min must not exceed max"},
      {"non-positive size", "{\"domain\": " + rect + R"j(, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"distribution": "uniform", "min": 0, "max": 1}}})j", "sizes must be > 0"},
      {"normal tail without mass", "{\"domain\": " + rect + R"j(, "particles": {"shapes": [{"type": "regular", "vertices": 6}], "size": {"distribution": "normal", "mean": 1, "std": 0.01, "min": 5, "max": 6}}})j", "mass"},
      {"unknown shape", "{\"domain\": " + rect + R"j(, "particles": {"shapes": [{"type": "blob"}], "size": {"fixed": 1}}})j", "particles.shapes[0].type: unknown shape"},
      {"two-gon", "{\"domain\": " + rect + R"j(, "particles": {"shapes": [{"type": "regular", "vertices": 2}], "size": {"fixed": 1}}})j", "particles.shapes[0].vertices: must be in [3"},
      {"degenerate user polygon", "{\"domain\": " + rect + R"j(, "particles": {"shapes": [{"type": "polygon", "points": [[0,0],[1,1],[2,2]]}], "size": {"fixed": 1}}})j", "degenerate"},
      {"unknown kernel", scene_with(rect, R"j(, "kernel": "approx")j"), "unknown kernel 'approx'"},
      {"simplify too coarse", scene_with(rect, R"j(, "boundary": {"simplify": 0.5})j"), "boundary: simplify: must be in [0, 0.01]"},
      {"simplify negative", scene_with(rect, R"j(, "boundary": {"simplify": -1e-3})j"), "not -0.001"},
      {"unknown method", scene_with(rect, R"j(, "method": "sideways")j"), "method: must be"},
      {"missing wkt file", scene_with(R"j({"wkt_file": "/nonexistent/d.wkt"})j"), "/nonexistent/d.wkt: cannot open file"},
      {"wkt unclosed ring", scene_with(R"j({"wkt": "POLYGON((0 0, 10 0, 10 10, 0 10))"})j"), "ring 1 is not closed"},
      {"wkt bad token", scene_with(R"j({"wkt": "POLYGON((0 0, 10 0, 10 x, 0 0))"})j"), "domain.wkt:1:24: expected a number"},
      {"wkt 3d", scene_with(R"j({"wkt": "POLYGON Z((0 0 0, 1 0 0, 1 1 0, 0 0 0))"})j"), "only 2D"},
      {"wkt geometry type", scene_with(R"j({"wkt": "LINESTRING(0 0, 1 1)"})j"), "unsupported geometry 'LINESTRING'"},
      {"self-intersecting", scene_with(R"j({"wkt": "POLYGON((0 0, 10 10, 10 0, 0 10, 0 0))"})j"), "outer ring is self-intersecting"},
      {"hole outside", scene_with(R"j({"wkt": "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (20 20, 21 20, 21 21, 20 20))"})j"), "hole 1 vertex 1 lies outside"},
      {"hole crosses outer", scene_with(R"j({"wkt": "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (5 5, 15 5, 15 6, 5 5))"})j"), "hole 1 crosses polygon 1 outer ring"},
      {"polygons share an edge", scene_with(R"j({"wkt": "MULTIPOLYGON(((0 0, 10 0, 10 10, 0 10, 0 0)), ((10 2, 15 2, 15 8, 10 8, 10 2)))"})j"), "polygon 2 outer ring shares a piece of an edge with polygon 1 outer ring (edge from vertex 4 runs along edge from vertex 2); rings may touch at points only"},
      {"holes cross", scene_with(R"j({"wkt": "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 5 2, 5 5, 2 5, 2 2), (4 4, 7 4, 7 7, 4 7, 4 4))"})j"), "hole 2 crosses polygon 1 hole 1"},
      {"zero area", scene_with(R"j({"wkt": "POLYGON((0 0, 1 1, 2 2, 0 0))"})j"), "zero area"},
      {"nan coordinate", scene_with(R"j({"wkt": "POLYGON((0 0, nan 0, 1 1, 0 0))"})j"), "not a finite number"},
      {"negative width", scene_with(R"j({"type": "rectangle", "width": -1, "height": 1})j"), "domain.width: must be > 0"},
      {"hole index", scene_with(rect, R"j(, "initial_front": {"type": "hole", "hole": 3})j"), "initial_front.hole: polygon 0 has no hole 3"},
      {"holes with wkt", scene_with(R"j({"wkt": "POLYGON((0 0, 1 0, 1 1, 0 0))"})j", R"j(, "holes": ["(0 0, 1 0, 1 1, 0 0)"])j"), "holes: only allowed with a primitive domain"},
      {"layers without gravity", "{\"domain\": " + rect + R"j(, "method": "open", "layers": [{"height": 5, "shapes": [{"type": "regular", "vertices": 5}], "size": {"fixed": 1}}]})j", "layers: only with method \"gravity\" or \"density\""},
      {"layers and particles", scene_with(rect, R"j(, "method": "gravity", "layers": [{"height": 5, "shapes": [{"type": "regular", "vertices": 5}], "size": {"fixed": 1}}])j"), "particles: not with layers"},
      {"layer without height", "{\"domain\": " + rect + R"j(, "method": "gravity", "layers": [{"shapes": [{"type": "regular", "vertices": 5}], "size": {"fixed": 1}}]})j", "layers[0].height: missing required field"},
      {"layer unknown field", "{\"domain\": " + rect + R"j(, "method": "gravity", "layers": [{"height": 5, "hieght": 2, "shapes": [{"type": "regular", "vertices": 5}], "size": {"fixed": 1}}]})j", "layers[0].hieght: unknown field"},
      {"layer bad shape", "{\"domain\": " + rect + R"j(, "method": "gravity", "layers": [{"height": 5, "shapes": [{"type": "blob"}], "size": {"fixed": 1}}]})j", "layers[0].shapes[0].type: unknown shape"},
      {"confine without layers", scene_with(rect, R"j(, "method": "gravity", "confine": true)j"), "confine: only with layers"},
      {"list_area with a front", scene_with(rect, R"j(, "list_area": 50)j"), "list_area: only with method \"gravity\" or \"density\""},
      {"superellipse concave", "{\"domain\": " + rect + R"j(, "particles": {"shapes": [{"type": "superellipse", "m": 0.5}], "size": {"fixed": 1}}})j", "exponent m must be >= 1"},
  };
  std::set<std::string> distinct;
  for (const Bad& b : cases) {
    const std::string err = error_of(b.text);
    EXPECT_NE(err, "") << b.name << ": accepted";
    EXPECT_NE(err.find(b.must_contain), std::string::npos) << b.name << ": got '" << err << "'";
    EXPECT_EQ(err.find('\n'), std::string::npos) << b.name << ": message must be one line";
    distinct.insert(err);
  }
  EXPECT_GE(distinct.size(), 15u);
}

TEST(SceneErrors, TheIssueExampleSceneIsAccepted) {
  const std::string text = R"j({
    "domain": {"wkt": "POLYGON((0 0,100 0,100 100,0 100,0 0),(40 40,60 40,60 60,40 60,40 40))"},
    "particles": {
      "shapes": [{"type": "regular", "vertices": 6, "fraction": 1.0}],
      "size": {"distribution": "uniform", "min": 1.0, "max": 1.2},
      "rotation": {"distribution": "uniform", "min": 0, "max": 360}
    },
    "method": "closed", "kernel": "filtered", "seed": 1, "max_particles": 1000000
  })j";
  const Scene s = parse_scene(text, "x.json", "");
  ASSERT_EQ(s.domain.regions.size(), 1u);
  EXPECT_EQ(s.domain.regions[0].holes.size(), 1u);
  EXPECT_NEAR(s.domain.area(), 10000 - 400, 1e-9);
  EXPECT_EQ(s.params.kernel, Kernel_mode::filtered);
  EXPECT_EQ(s.params.max_particles, 1000000);
}

// effective_conductivity needs a straight side at each end of its axis; a domain without
// one is refused when the scene is read (parse_scene packs nothing), naming the field,
// and one with them is accepted. Domains: a box (both axes), a hexagon with flat top and
// bottom (y only), a box turned 30 degrees and a 48-gon circle (neither), an L (both).
TEST(SceneErrors, EffectiveConductivityNeedsStraightSidesBeforePacking) {
  auto scene = [](const std::string& domain, const char* dir) {
    return scene_with(domain, std::string(R"j(, "effects": [{"type": "diffusion", "boundary": {"dirichlet": 0}},
        {"type": "effective_conductivity", "direction": ")j") + dir + "\"}]");
  };
  const std::string box = R"j({"type": "rectangle", "width": 10, "height": 6})j";
  const std::string hexagon = R"j({"wkt": "POLYGON((2 0, 6 0, 8 3.4641016151377544, 6 6.928203230275509, 2 6.928203230275509, 0 3.4641016151377544, 2 0))"})j";
  const std::string turned = R"j({"wkt": "POLYGON((0 0, 8.660254037844387 5, 5.660254037844387 10.196152422706632, -3 5.196152422706632, 0 0))"})j";
  const std::string circle = R"j({"type": "circle", "radius": 10, "vertices": 48})j";
  const std::string ell = R"j({"wkt": "POLYGON((0 0, 10 0, 10 4, 4 4, 4 10, 0 10, 0 0))"})j";
  struct Case {
    const std::string& domain;
    const char* dir;
    bool ok;
  };
  const std::vector<Case> cases = {{box, "x", true},     {box, "y", true},     {hexagon, "y", true},
                                   {hexagon, "x", false}, {turned, "x", false}, {turned, "y", false},
                                   {circle, "x", false},  {circle, "y", false}, {ell, "x", true},
                                   {ell, "y", true}};
  for (const Case& c : cases) {
    const std::string e = error_of(scene(c.domain, c.dir));
    if (c.ok) {
      EXPECT_EQ(e, "") << c.domain << " " << c.dir;
    } else {
      EXPECT_NE(e.find("s.json: effects[1].direction: the domain has no straight sides normal to " + std::string(c.dir)),
                std::string::npos)
          << c.domain << " " << c.dir << ": " << e;
    }
  }
  // A MULTIPOLYGON: each polygon must span the axis. Two boxes side by side (the second
  // shorter) have the domain's two ends along x in different polygons, and along y the
  // second lacks the top: no flux would cross either, and k_eff came out 0 (x) or below
  // Wiener's lower bound (y).
  const std::string two = R"j({"wkt": "MULTIPOLYGON(((0 0,10 0,10 6,0 6,0 0)),((12 0,20 0,20 5,12 5,12 0)))"})j";
  EXPECT_NE(error_of(scene(two, "x")).find("effects[1].direction: polygon 1 of the domain has no straight side on the upper end, x = 20"),
            std::string::npos)
      << error_of(scene(two, "x"));
  EXPECT_NE(error_of(scene(two, "y")).find("effects[1].direction: polygon 2 of the domain has no straight side on the upper end, y = 6"),
            std::string::npos)
      << error_of(scene(two, "y"));
  const std::string level = R"j({"wkt": "MULTIPOLYGON(((0 0,10 0,10 6,0 6,0 0)),((12 0,20 0,20 6,12 6,12 0)))"})j";
  EXPECT_EQ(error_of(scene(level, "y")), "");
}
