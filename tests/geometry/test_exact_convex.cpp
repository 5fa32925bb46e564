// The test oracles' exact predicates (tests/support/exact_convex.h) on known answers:
// an oracle that is wrong would pass wrong code.
#include <gtest/gtest.h>

#include "exact_convex.h"

using namespace afpack;
using namespace afpack::oracle;

namespace {

EPoly box(double x0, double y0, double x1, double y1, bool ccw = true) {
  EPoly p;
  p.push_back(EPoint(x0, y0));
  p.push_back(EPoint(x1, y0));
  p.push_back(EPoint(x1, y1));
  p.push_back(EPoint(x0, y1));
  if (!ccw) p.reverse_orientation();
  return p;
}

}  // namespace

TEST(ExactConvex, MinkowskiDifferenceOfTwoSquaresIsTheDoubledSquare) {
  const std::vector<EPoint> a{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Vec2> b{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::vector<EPoint> h = minkowski_difference_hull(a, b);
  ASSERT_EQ(h.size(), 4u);  // extreme points only: no midpoints of the collinear sums
  EPoly p(h.begin(), h.end());
  EXPECT_TRUE(p.is_counterclockwise_oriented());
  EXPECT_EQ(p.area(), 16);
  EXPECT_EQ(p.bounded_side(EPoint(-1, -1)), CGAL::ON_BOUNDARY);
  EXPECT_EQ(p.bounded_side(EPoint(3, 3)), CGAL::ON_BOUNDARY);
  // A segment's locus: the hull of two translated copies of -B.
  const std::vector<EPoint> seg{{0, 0}, {4, 0}};
  const std::vector<EPoint> hs = minkowski_difference_hull(seg, b);
  EXPECT_EQ(hs.size(), 4u);
  EXPECT_EQ(EPoly(hs.begin(), hs.end()).area(), 12);
}

TEST(ExactConvex, TouchingIsNotOverlapping) {
  const EPoly a = box(0, 0, 1, 1);
  EXPECT_FALSE(interiors_overlap(a, box(1, 0, 2, 1)));        // a shared edge
  EXPECT_FALSE(interiors_overlap(a, box(1, 1, 2, 2)));        // a shared vertex
  EXPECT_FALSE(interiors_overlap(a, box(1, 0.5, 2, 3, false)));  // part of an edge, clockwise
  EXPECT_FALSE(interiors_overlap(a, box(3, 3, 4, 4)));
  EXPECT_TRUE(interiors_overlap(a, box(0.999, 0, 2, 1)));
  EXPECT_TRUE(interiors_overlap(a, box(0.25, 0.25, 0.5, 0.5)));  // containment either way
  EXPECT_TRUE(interiors_overlap(box(0.25, 0.25, 0.5, 0.5, false), a));
  // A diamond whose vertex pokes into the square by 2^-40.
  EPoly d;
  const double e = std::ldexp(1.0, -40);
  for (EPoint q : {EPoint(1 - e, 0.5), EPoint(2, -0.5), EPoint(3, 0.5), EPoint(2, 1.5)}) d.push_back(q);
  EXPECT_TRUE(interiors_overlap(a, d));
  d.clear();
  for (EPoint q : {EPoint(1, 0.5), EPoint(2, -0.5), EPoint(3, 0.5), EPoint(2, 1.5)}) d.push_back(q);
  EXPECT_FALSE(interiors_overlap(a, d));
}

TEST(ExactConvex, InsideTheClosedRegionWithItsHoles) {
  const EPoly outer = box(0, 0, 10, 10);
  const std::vector<EPoly> holes{box(4, 4, 6, 6, false)};
  EXPECT_TRUE(inside_closed_region(box(1, 1, 2, 2), outer, holes));
  EXPECT_TRUE(inside_closed_region(box(0, 0, 2, 2), outer, holes));   // touching two walls
  EXPECT_TRUE(inside_closed_region(box(6, 4, 7, 6), outer, holes));   // touching the hole
  EXPECT_FALSE(inside_closed_region(box(-1, 1, 2, 2), outer, holes));  // across the outer wall
  EXPECT_FALSE(inside_closed_region(box(11, 1, 12, 2), outer, holes));  // wholly outside
  EXPECT_FALSE(inside_closed_region(box(5, 5, 7, 7), outer, holes));  // across the hole
  EXPECT_FALSE(inside_closed_region(box(4.5, 4.5, 5.5, 5.5), outer, holes));  // in the hole
  EXPECT_FALSE(inside_closed_region(box(3, 3, 7, 7), outer, holes));  // the whole hole inside it
  EXPECT_FALSE(inside_closed_region(box(3, 3, 9.5, 9.5), outer, holes));  // so, its centre beside it
  EXPECT_FALSE(inside_closed_region(box(0, 0, 10, 10), outer, holes));
  EXPECT_TRUE(inside_closed_region(box(0, 0, 10, 10), outer, {}));
}
