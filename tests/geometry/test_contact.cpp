// Contact states (Eq. 5-10) on constructed cases whose answer is known by hand, and
// exactness under filtered/exact where plain double may err.
#include <gtest/gtest.h>

#include <cmath>

#include "afpack/geometry/contact.h"
#include "afpack/geometry/kernels.h"

using namespace afpack;

namespace {
std::vector<Vec2> box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
Poly_view pv(const std::vector<Vec2>& v) { return {v.data(), static_cast<int>(v.size())}; }

template <class K>
void polygon_cases() {
  const auto a = box(0, 0, 1, 1);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(2, 0, 3, 1))), Contact_state::separation);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(1, 0, 2, 1))), Contact_state::touch);      // shared edge
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(1, 1, 2, 2))), Contact_state::touch);      // shared corner
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(1, 0.25, 2, 0.5))), Contact_state::touch); // partial edge
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(0.5, 0.5, 2, 2))), Contact_state::overlap);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv(box(0.25, 0.25, 0.5, 0.5))), Contact_state::overlap);  // contained
  // Diagonal separation that no axis-aligned test would see: triangles across a slanted gap.
  const std::vector<Vec2> t1{{0, 0}, {1, 0}, {0, 1}}, t2{{1, 0.5}, {1, 1}, {0.5, 1}};
  EXPECT_EQ(polygon_contact<K>(pv(t1), pv(t2)), Contact_state::separation);
  const std::vector<Vec2> t3{{1, 0}, {1, 1}, {0, 1}};  // shares the hypotenuse
  EXPECT_EQ(polygon_contact<K>(pv(t1), pv(t3)), Contact_state::touch);
  // Segments (2-gons): along an edge, crossing, apart, through a vertex.
  EXPECT_EQ(polygon_contact<K>(pv(a), pv({{1, -1}, {1, 2}})), Contact_state::touch);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv({{0.5, -1}, {0.5, 2}})), Contact_state::overlap);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv({{1.5, -1}, {1.5, 2}})), Contact_state::separation);
  EXPECT_EQ(polygon_contact<K>(pv(a), pv({{0, 2}, {2, 0}})), Contact_state::touch);
}

template <class K>
void wall_cases() {
  const Vec2 s{0, 0}, e{10, 0};
  EXPECT_EQ(wall_contact<K>(pv(box(2, 0, 3, 1)), s, e), Wall_state::touch);
  EXPECT_EQ(wall_contact<K>(pv(box(2, 0.5, 3, 1.5)), s, e), Wall_state::separation);
  EXPECT_EQ(wall_contact<K>(pv(box(2, -0.5, 3, 0.5)), s, e), Wall_state::overlap);
  EXPECT_EQ(wall_contact<K>(pv(box(11, -0.5, 12, 0.5)), s, e), Wall_state::inactive);  // Eq. 10 fails
  EXPECT_EQ(wall_contact<K>(pv(box(-2, -0.5, -1, 0.5)), s, e), Wall_state::inactive);
  EXPECT_EQ(wall_contact<K>(pv(box(9.5, 0, 10.5, 1)), s, e), Wall_state::touch);        // straddles the end
  EXPECT_EQ(wall_contact<K>(pv(box(9.5, -1, 10.5, 0)), s, e), Wall_state::overlap);     // outside, on the line
  EXPECT_EQ(wall_contact<K>(pv(box(9.5, -1, 10.5, -0.5)), s, e), Wall_state::overlap);  // wholly outside
  EXPECT_EQ(wall_contact<K>(pv(box(10, 1, 11, 2)), s, e), Wall_state::separation);       // end point in range
}
}  // namespace

TEST(Contact, PolygonStatesAllKernels) {
  polygon_cases<Fast_kernel>();
  polygon_cases<Filtered_kernel>();
  polygon_cases<Exact_kernel>();
}

TEST(Contact, WallStatesWithActiveAreaAllKernels) {
  wall_cases<Fast_kernel>();
  wall_cases<Filtered_kernel>();
  wall_cases<Exact_kernel>();
}

TEST(Contact, ExactKernelsDecideOneUlpFarFromTheOrigin) {
  // A slanted wall at x = 1e7 and a vertex exactly on it, then one ulp below it.
  const double x0 = 1e7;
  const Vec2 s{x0, 0}, e{x0 + 3, 1};
  const std::vector<Vec2> on{{x0 + 0.375, 0.125}, {x0 + 1, 1}, {x0, 1}};
  std::vector<Vec2> below = on;
  below[0].y = std::nextafter(0.125, 0.0);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(k ? wall_contact<Exact_kernel>(pv(on), s, e) : wall_contact<Filtered_kernel>(pv(on), s, e), Wall_state::touch);
    EXPECT_EQ(k ? wall_contact<Exact_kernel>(pv(below), s, e) : wall_contact<Filtered_kernel>(pv(below), s, e),
              Wall_state::overlap);
  }
  // Same for two polygons: a triangle whose vertex sits exactly on the other's slanted edge.
  const std::vector<Vec2> base{{x0, 0}, {x0 + 3, 1}, {x0, 1}};
  const std::vector<Vec2> tip{{x0 + 0.375, 0.125}, {x0 + 2, -1}, {x0 + 3, -1}};
  std::vector<Vec2> tip_in = tip;
  tip_in[0].y = std::nextafter(0.125, 1.0);
  EXPECT_EQ(polygon_contact<Filtered_kernel>(pv(base), pv(tip)), Contact_state::touch);
  EXPECT_EQ(polygon_contact<Exact_kernel>(pv(base), pv(tip)), Contact_state::touch);
  EXPECT_EQ(polygon_contact<Filtered_kernel>(pv(base), pv(tip_in)), Contact_state::overlap);
  EXPECT_EQ(polygon_contact<Exact_kernel>(pv(base), pv(tip_in)), Contact_state::overlap);
}
