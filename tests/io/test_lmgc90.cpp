// LMGC90 BODIES.DAT: the columns LMGC90 reads, known answers for a square and a triangle,
// and a packing that reads back with the same count, areas (exact CGAL oracle) and vertices.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <cmath>

#include "afpack/core/error.h"
#include "afpack/io/lmgc90.h"
#include "mesh_fixtures.h"

namespace afpack {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t e = s.find('\n', i);
    v.push_back(s.substr(i, e - i));
    i = e + 1;
  }
  return v;
}

double area_of(const std::vector<Vec2>& v) {
  double a = 0;
  for (std::size_t i = 0; i < v.size(); ++i) a += v[i].x * v[(i + 1) % v.size()].y - v[(i + 1) % v.size()].x * v[i].y;
  return a / 2;
}

TEST(Lmgc90, RealFieldIsFourteenColumnsWithAPointAndReadsBackClose) {
  for (double v : {0.0, 1.0, -1.0, 0.5, 123.456789012345, -98765.4321, 1e-20, -3.3e-9, 9.87654321e14, -1e15, 1e50,
                   2.0 / 3.0, -1e-95}) {
    const std::string f = lmgc90_real(v);
    ASSERT_EQ(f.size(), 14u) << v;
    EXPECT_NE(f.find('.'), std::string::npos) << f;  // else Fortran scales by 1e-7
    std::string e = f;
    for (char& c : e)
      if (c == 'D') c = 'E';
    const double back = std::strtod(e.c_str(), nullptr);
    // Never worse than LMGC90's own D14.7 (7 digits); fixed point gives far more near 1.
    EXPECT_LE(std::fabs(back - v), 5e-8 * std::fabs(v) + 1e-99) << v << " -> " << f;
    if (std::fabs(v) >= 0.1 && std::fabs(v) < 1e5) {
      EXPECT_LE(std::fabs(back - v), 1e-8 * std::fabs(v)) << f;
    }
  }
  EXPECT_EQ(lmgc90_real(0.0), " 0.0000000D+00");
  EXPECT_EQ(lmgc90_real(1e50), " 0.1000000D+51");
  EXPECT_EQ(lmgc90_real(2.0 / 3.0), "0.666666666667");
}

TEST(Lmgc90, SquareAndTriangleKnownAnswersInLmgcColumns) {
  Polygon_list ps;
  ps.add({{9.5, 19.5}, {10.5, 19.5}, {10.5, 20.5}, {9.5, 20.5}});  // unit square about (10, 20)
  ps.add({{0, 0}, {3, 0}, {0, 3}});                                  // centroid (1, 1), area 4.5
  const std::string text = lmgc90_bodies(ps, {0, 1});
  const auto bodies = read_lmgc90_bodies(text, "BODIES.DAT");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].number, 1);
  EXPECT_EQ(bodies[0].behav, "PLEXx");
  EXPECT_EQ(bodies[0].color, "BLUEx");
  EXPECT_EQ(bodies[1].color, "REDxx");
  EXPECT_NEAR(bodies[0].node.x, 10, 1e-12);
  EXPECT_NEAR(bodies[0].node.y, 20, 1e-12);
  EXPECT_NEAR(bodies[0].avrd, std::sqrt(1 / M_PI), 1e-11);
  EXPECT_NEAR(bodies[0].gyrd, 1 / std::sqrt(6.0), 1e-11);  // polar moment a^4/6 over area a^2
  EXPECT_NEAR(bodies[0].vertices[0].x, -0.5, 1e-12);
  EXPECT_NEAR(bodies[1].node.x, 1, 1e-12);
  EXPECT_NEAR(bodies[1].node.y, 1, 1e-12);
  // Right isosceles triangle, legs L: polar moment about the centroid L^4/18, area L^2/2.
  EXPECT_NEAR(bodies[1].gyrd, std::sqrt((81.0 / 18) / 4.5), 1e-11);
  EXPECT_NEAR(area_of(bodies[1].vertices), 4.5, 1e-11);
  // The exact columns of LMGC90's reader: nb_vertex at 40-46, vertex reals at 35-48 and 56-69.
  int polyg = 0, vertex_lines = 0;
  for (const std::string& l : lines_of(text)) {
    if (l.rfind(" POLYG", 0) == 0) {
      ++polyg;
      EXPECT_EQ(l.substr(29, 10), "nb_vertex=");
      EXPECT_EQ(std::stoi(l.substr(39, 7)), polyg == 1 ? 4 : 3);
      EXPECT_EQ(l.substr(22, 5), polyg == 1 ? "BLUEx" : "REDxx");
    }
    if (l.rfind("                             coo1=", 0) == 0) {
      ++vertex_lines;
      EXPECT_EQ(l.size(), 69u);
      EXPECT_EQ(l.substr(50, 5), "coo2=");
    }
  }
  EXPECT_EQ(polyg, 2);
  EXPECT_EQ(vertex_lines, 7);
}

TEST(Lmgc90, PackingReadsBackWithTheSameCountAreasAndVertices) {
  const Scene sc = load_scene(std::string(AFPACK_SOURCE_DIR) + "/data/paper/eb_circle.json");
  const Polygon_list ps = test::packed(sc);
  ASSERT_GT(ps.count(), 100u);
  const auto bodies = read_lmgc90_bodies(lmgc90_bodies(ps, {}), "BODIES.DAT");
  ASSERT_EQ(bodies.size(), ps.count());
  double worst_vertex = 0, worst_area = 0;
  for (std::size_t k = 0; k < ps.count(); ++k) {
    const Poly_view q = ps.poly(k);
    const auto& b = bodies[k];
    ASSERT_EQ(b.number, static_cast<int>(k + 1));
    ASSERT_EQ(static_cast<int>(b.vertices.size()), q.n);
    CGAL::Polygon_2<EK> exact;
    for (int i = 0; i < q.n; ++i) exact.push_back(EK::Point_2(q.p[i].x, q.p[i].y));
    const double a = CGAL::to_double(exact.area());
    ASSERT_GT(a, 0);
    worst_area = std::max(worst_area, std::fabs(area_of(b.vertices) - a) / a);
    EXPECT_NEAR(b.avrd, std::sqrt(a / M_PI), 1e-9 * b.avrd);
    // The vertices' own centroid is the node (LMGC90 warns above 1e-3 and shifts the body).
    double cx = 0, cy = 0, a2 = 0;
    for (std::size_t i = 0; i < b.vertices.size(); ++i) {
      const Vec2 u = b.vertices[i], w = b.vertices[(i + 1) % b.vertices.size()];
      const double c = u.x * w.y - w.x * u.y;
      a2 += c, cx += (u.x + w.x) * c, cy += (u.y + w.y) * c;
    }
    EXPECT_LT(std::hypot(cx / (3 * a2), cy / (3 * a2)), 1e-9);
    for (int i = 0; i < q.n; ++i)
      worst_vertex = std::max(worst_vertex, std::hypot(b.node.x + b.vertices[i].x - q.p[i].x,
                                                       b.node.y + b.vertices[i].y - q.p[i].y));
  }
  EXPECT_LT(worst_area, 1e-9);
  EXPECT_LT(worst_vertex, 1e-9);  // D14.7 alone would move them by up to ~3e-6 here
}

TEST(Lmgc90, MalformedFilesNameTheLine) {
  const std::string good = lmgc90_bodies(test::square_lattice(1), {});
  std::string bad = good;
  const auto at = bad.find("nb_vertex=");
  bad.replace(at + 10, 7, "      2");
  try {
    read_lmgc90_bodies(bad, "x/BODIES.DAT");
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("x/BODIES.DAT:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nb_vertex"), std::string::npos) << e.what();
  }
  bad = good;
  bad.replace(bad.find("coo1=", bad.find(" POLYG")) + 5, 14, "             1");  // no decimal point
  EXPECT_THROW(read_lmgc90_bodies(bad, "BODIES.DAT"), Input_error);
  bad = good.substr(0, good.find("$$$$$$"));
  EXPECT_THROW(read_lmgc90_bodies(bad, "BODIES.DAT"), Input_error);
}

}  // namespace
}  // namespace afpack
