// The mesh against CGAL's arrangement (the oracle: its sweep finds every face and any
// crossing we missed) and every export read back: counts and areas survive.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "afpack/io/mesh_exports.h"
#include "afpack/mesh/arrangement.h"
#include "afpack/mesh/mesh.h"
#include "mesh_fixtures.h"

using namespace afpack;
using namespace afpack::test;

namespace {

double ring_area(const std::vector<Vec2>& pts, const std::vector<long>& ids) {
  double s = 0;
  for (std::size_t i = 1; i + 1 < ids.size(); ++i) s += cross(pts[ids[i]] - pts[ids[0]], pts[ids[i + 1]] - pts[ids[0]]);
  return 0.5 * s;
}

Mesh sample_mesh(const std::string& file, const std::string& method, long n, Domain* d) {
  Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/" + file);
  sc.params.method = method;
  sc.params.max_particles = n;
  *d = sc.domain;
  return build_mesh(sc.domain, packed(sc));
}

struct Io_case {
  std::string file, method;
};
class MeshIo : public ::testing::TestWithParam<Io_case> {};

TEST_P(MeshIo, ArrangementIsTheOracle) {
  Domain d;
  const Mesh m = sample_mesh(GetParam().file, GetParam().method, 2000, &d);
  std::string text;
  const Arrangement_summary a = mesh_arrangement(m, false, &text);
  const Arrangement_summary s = mesh_arrangement(m, true);  // the general sweep (Epeck)
  EXPECT_EQ(a.particle_faces, m.particles);
  EXPECT_EQ(a.void_faces, m.voids);
  EXPECT_EQ(a.faces_with_holes, 0u);
  EXPECT_EQ(a.vertices, m.points.size());
  // The sweep finds intersections: had two edges crossed, it would add vertices.
  EXPECT_EQ(s.vertices, a.vertices);
  EXPECT_EQ(s.edges, a.edges);
  EXPECT_EQ(s.faces, a.faces);
  std::size_t holes = 0;
  for (const Region& g : d.regions) holes += g.holes.size();
  EXPECT_EQ(a.outside_faces, 1 + holes);
  for (std::size_t c = 0; c < m.cells(); ++c) {
    ASSERT_GE(a.cell_area[c], 0) << "no face for cell " << c;
    EXPECT_NEAR(a.cell_area[c], m.area[c], 1e-12 * std::max(1.0, m.area[c])) << "cell " << c;
  }
  // Round trip: CGAL reads its own text back to the same vertices, faces and areas.
  const Arrangement_summary b = read_arrangement(text, "arrangement.txt", m.cells());
  EXPECT_EQ(b.vertex_xy, a.vertex_xy);
  EXPECT_EQ(b.edges, a.edges);
  EXPECT_EQ(b.particle_faces, a.particle_faces);
  EXPECT_EQ(b.void_faces, a.void_faces);
  EXPECT_EQ(b.cell_area, a.cell_area);
}

TEST_P(MeshIo, ExportsReadBack) {
  Domain d;
  const Mesh m = sample_mesh(GetParam().file, GetParam().method, 2000, &d);
  // OFF
  {
    std::istringstream is(mesh_off(m));
    std::string magic;
    std::size_t nv = 0, nf = 0, ne = 0;
    is >> magic >> nv >> nf >> ne;
    ASSERT_EQ(magic, "OFF");
    ASSERT_EQ(nv, m.points.size());
    ASSERT_EQ(nf, m.cells());
    std::vector<Vec2> pts(nv);
    double z;
    for (auto& p : pts) is >> p.x >> p.y >> z;
    for (std::size_t c = 0; c < nf; ++c) {
      std::size_t k;
      is >> k;
      std::vector<long> ids(k);
      for (auto& i : ids) is >> i;
      EXPECT_NEAR(ring_area(pts, ids), m.area[c], 1e-12 * std::max(1.0, m.area[c]));
    }
    ASSERT_TRUE(static_cast<bool>(is));
  }
  // Veamy: 1-based, counter-clockwise (positive areas).
  {
    long close = -1;
    std::istringstream is(mesh_veamy(m, &close));
    EXPECT_GE(close, 0);
    std::size_t nv, nc;
    is >> nv;
    std::vector<Vec2> pts(nv);
    for (auto& p : pts) is >> p.x >> p.y;
    is >> nc;
    ASSERT_EQ(nc, m.cells());
    for (std::size_t c = 0; c < nc; ++c) {
      std::size_t k;
      is >> k;
      std::vector<long> ids(k);
      for (auto& i : ids) is >> i, --i;
      const double a = ring_area(pts, ids);
      EXPECT_GT(a, 0);
      EXPECT_NEAR(a, m.area[c], 1e-12 * std::max(1.0, m.area[c]));
    }
    ASSERT_TRUE(static_cast<bool>(is));
  }
  // Torres: header, points, edges, props, polygons, spaces (with areas), border.
  {
    std::istringstream is(mesh_torres(m));
    std::size_t np, ne, nprop, npoly, nsp, nbp, nbs;
    is >> np >> ne >> nprop >> npoly >> nsp >> nbp >> nbs;
    ASSERT_EQ(np, m.points.size());
    ASSERT_EQ(npoly, m.particles);
    ASSERT_EQ(nsp, m.voids);
    ASSERT_EQ(nbp, m.boundary_verts.size());
    std::vector<Vec2> pts(np);
    for (auto& p : pts) is >> p.x >> p.y;
    for (std::size_t e = 0; e < ne; ++e) {
      long a, b;
      is >> a >> b;
      ASSERT_LT(a, b);
    }
    std::string prop;
    for (std::size_t k = 0; k < nprop; ++k) is >> prop;
    EXPECT_EQ(prop, "area");
    for (std::size_t c = 0; c < npoly + nsp; ++c) {
      std::size_t k;
      is >> k;
      std::vector<long> ids(k);
      for (auto& i : ids) is >> i;
      double area;
      is >> area;
      EXPECT_EQ(area, m.area[c]);
      EXPECT_NEAR(ring_area(pts, ids), area, 1e-12 * std::max(1.0, area));
    }
    long x;
    for (std::size_t k = 0; k < nbp + 2 * nbs; ++k) is >> x;
    ASSERT_TRUE(static_cast<bool>(is));
    is >> x;
    EXPECT_TRUE(is.eof());
  }
  // VTU: points, connectivity, offsets, kind and area arrays.
  {
    const std::string v = mesh_vtu(m);
    auto array = [&](const std::string& name) {
      EXPECT_NE(v.find("Name=\"" + name + "\""), std::string::npos) << name;
      return vtu_array(v, "Name=\"" + name + "\"");
    };
    const auto pb = v.find("NumberOfComponents=\"3\"");
    const auto b = v.find('>', pb) + 1, e = v.find("</DataArray>", b);
    std::istringstream is(v.substr(b, e - b));
    std::vector<Vec2> pts;
    double x, y, z;
    while (is >> x >> y >> z) pts.push_back({x, y});
    ASSERT_EQ(pts.size(), m.points.size());
    const auto conn = array("connectivity"), off = array("offsets"), kind = array("kind"), area = array("area");
    ASSERT_EQ(off.size(), m.cells());
    ASSERT_EQ(kind.size(), m.cells());
    for (std::size_t c = 0, at = 0; c < m.cells(); ++c) {
      std::vector<long> ids;
      for (; at < static_cast<std::size_t>(off[c]); ++at) ids.push_back(static_cast<long>(conn[at]));
      EXPECT_EQ(kind[c], c < m.particles ? 0 : 1);
      EXPECT_EQ(area[c], m.area[c]);
      EXPECT_NEAR(ring_area(pts, ids), m.area[c], 1e-12 * std::max(1.0, m.area[c]));
    }
  }
  // contacts.csv: a header and one line per contact.
  {
    std::istringstream is(contacts_csv(m));
    std::string line;
    std::getline(is, line);
    EXPECT_EQ(line, "i,j,type,ax,ay,bx,by,nx,ny,gap,welded");
    std::size_t n = 0;
    while (std::getline(is, line)) {
      int i, j;
      ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,", &i, &j), 2);
      EXPECT_EQ(i, m.contacts[n].i);
      EXPECT_EQ(j, m.contacts[n].j);
      ++n;
    }
    EXPECT_EQ(n, m.contacts.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, MeshIo,
                         ::testing::Values(Io_case{"paper/ib_horseshoe.json", "open"},
                                           Io_case{"hard/holes_touching.json", "closed"},
                                           Io_case{"hard/l_shape.json", "open"}),
                         [](const ::testing::TestParamInfo<Io_case>& i) {
                           std::string s = i.param.file.substr(i.param.file.find('/') + 1);
                           return s.substr(0, s.find('.')) + "_" + i.param.method;
                         });

// A floating square (a hole in the void face) gives an arrangement whose voids are
// simple faces, with the two bridges as edges.
TEST(MeshIoKnown, BridgedVoidsAreArrangementFaces) {
  const Domain d = box_domain(0, 0, 3, 3);
  Polygon_list ps;
  ps.add(box(1, 1, 2, 2));
  const Mesh m = build_mesh(d, ps);
  EXPECT_EQ(m.voids, 2u);
  EXPECT_EQ(m.bridges, 2);
  const Arrangement_summary a = mesh_arrangement(m, false);
  EXPECT_EQ(a.void_faces, 2u);
  EXPECT_EQ(a.faces_with_holes, 0u);
  EXPECT_EQ(a.edges, 4u + 4u + 2u);
  EXPECT_NEAR(a.cell_area[1] + a.cell_area[2], 8.0, 1e-12);
}

}  // namespace
