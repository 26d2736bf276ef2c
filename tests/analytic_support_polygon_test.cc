// Support-polygon geometry: convex hull and signed ZMP margin.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "analytic/support_polygon.h"

namespace kubir::support {
namespace {

using Eigen::Vector2d;

// distances of the test points are a few float operations on exact inputs
constexpr double kTol = 1e-12;  // [m]

// twice the signed area (> 0: counter-clockwise)
double TwiceArea(const Vector2d* p, int n) {
  double a = 0;
  for (int i = 0; i < n; ++i) {
    const Vector2d& u = p[i];
    const Vector2d& v = p[(i + 1) % n];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return a;
}

TEST(SupportPolygon, HullDropsInnerCollinearAndRepeatedPoints) {
  Vector2d pts[] = {{1, 1},   {0, 0},    {0.5, 0.5}, {1, 0}, {0, 1},
                    {0.5, 0}, {1, 0.25}, {0, 0},     {1, 1}, {0.25, 0.75}};
  Vector2d hull[10];
  const int n = ConvexHull(pts, 10, hull);
  ASSERT_EQ(n, 4);
  // counter-clockwise from the lowest (x, y) point
  EXPECT_EQ(hull[0], Vector2d(0, 0));
  EXPECT_EQ(hull[1], Vector2d(1, 0));
  EXPECT_EQ(hull[2], Vector2d(1, 1));
  EXPECT_EQ(hull[3], Vector2d(0, 1));
  EXPECT_GT(TwiceArea(hull, n), 0);
}

TEST(SupportPolygon, DegenerateHulls) {
  Vector2d hull[4];
  EXPECT_EQ(ConvexHull(nullptr, 0, hull), 0);
  Vector2d same[] = {{0.3, -0.2}, {0.3, -0.2}, {0.3, -0.2}};
  ASSERT_EQ(ConvexHull(same, 3, hull), 1);
  EXPECT_EQ(hull[0], Vector2d(0.3, -0.2));
  Vector2d line[] = {{2, 2}, {0, 0}, {1, 1}, {3, 3}};
  ASSERT_EQ(ConvexHull(line, 4, hull), 2);
  EXPECT_EQ(hull[0], Vector2d(0, 0));
  EXPECT_EQ(hull[1], Vector2d(3, 3));
  Vector2d many[kMaxHullPoints + 1];
  Vector2d out[kMaxHullPoints + 1];
  EXPECT_THROW(ConvexHull(many, kMaxHullPoints + 1, out),
               std::invalid_argument);
}

TEST(SupportPolygon, MarginIsPositiveInsideNegativeOutsideZeroOnEdge) {
  const Vector2d sq[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(SignedMargin({0.5, 0.5}, sq, 4), 0.5, kTol);
  EXPECT_NEAR(SignedMargin({0.9, 0.5}, sq, 4), 0.1, kTol);
  // outside: minus the distance to the nearest edge / corner
  EXPECT_NEAR(SignedMargin({2, 0.5}, sq, 4), -1.0, kTol);
  EXPECT_NEAR(SignedMargin({0.5, -0.25}, sq, 4), -0.25, kTol);
  EXPECT_NEAR(SignedMargin({2, 2}, sq, 4), -std::sqrt(2.0), kTol);
  // on an edge and on a corner
  EXPECT_EQ(SignedMargin({1, 0.5}, sq, 4), 0.0);
  EXPECT_EQ(SignedMargin({0.5, 0}, sq, 4), 0.0);
  EXPECT_EQ(SignedMargin({0, 0}, sq, 4), 0.0);
}

TEST(SupportPolygon, MarginOfDegeneratePolygons) {
  EXPECT_EQ(SignedMargin({0, 0}, nullptr, 0),
            -std::numeric_limits<double>::infinity());
  const Vector2d seg[] = {{0, 0}, {1, 0}};  // no inside
  EXPECT_NEAR(SignedMargin({0.5, 0.5}, seg, 2), -0.5, kTol);
  EXPECT_NEAR(SignedMargin({0.5, -0.5}, seg, 2), -0.5, kTol);
  const Vector2d pt[] = {{1, 1}};
  EXPECT_NEAR(SignedMargin({1, 0}, pt, 1), -1.0, kTol);
}

// two sole rectangles 0.25 x 0.125 m, feet 0.25 m apart (centres y = +-0.125)
void Sole(double cx, double cy, Vector2d* out) {
  const double hx = 0.125, hy = 0.0625;
  out[0] = {cx + hx, cy + hy};
  out[1] = {cx + hx, cy - hy};
  out[2] = {cx - hx, cy - hy};
  out[3] = {cx - hx, cy + hy};
}

TEST(SupportPolygon, TwoSoles) {
  Vector2d pts[8];
  Sole(0, 0.125, pts);
  Sole(0, -0.125, pts + 4);
  Vector2d hull[8];
  // side by side: the inner corners drop out, one rectangle over both feet
  ASSERT_EQ(ConvexHull(pts, 8, hull), 4);
  EXPECT_NEAR(TwiceArea(hull, 4), 2 * 0.25 * 0.375, kTol);
  // a point between the feet is inside double support ...
  EXPECT_NEAR(SignedMargin({0, 0}, hull, 4), 0.125, kTol);
  // ... and outside the left sole alone
  Vector2d left[4], left_hull[4];
  Sole(0, 0.125, left);
  ASSERT_EQ(ConvexHull(left, 4, left_hull), 4);
  EXPECT_NEAR(SignedMargin({0, 0}, left_hull, 4), -0.0625, kTol);

  // one foot half a sole ahead: a hexagon, the step's diagonal edges kept
  Sole(0.125, 0.125, pts);
  Sole(0, -0.125, pts + 4);
  const int n = ConvexHull(pts, 8, hull);
  ASSERT_EQ(n, 6);
  EXPECT_GT(TwiceArea(hull, n), 0);
  // every corner is inside or on the hull
  Sole(0.125, 0.125, pts);
  Sole(0, -0.125, pts + 4);
  for (const Vector2d& p : pts) EXPECT_GE(SignedMargin(p, hull, n), -kTol);
  // in front of the rear foot, beside the front one: outside
  EXPECT_LT(SignedMargin({0.2, -0.125}, hull, n), 0);
}

}  // namespace
}  // namespace kubir::support
