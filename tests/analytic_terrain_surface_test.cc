// The terrain's height and normal under a point (analytic/terrain_surface.h):
// an upright box, a pitched ramp, the floor between them, overlaps, and the
// highest ground along a swing foot's path.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic/terrain_surface.h"

namespace kubir {
namespace {

// the slab method's arithmetic on metre-sized boxes
constexpr double kGeomTol = 1e-12;

TerrainBox Upright(double x0, double x1, double top) {
  TerrainBox b;
  b.center = Eigen::Vector3d(0.5 * (x0 + x1), 0, 0.5 * (top - 0.05));
  b.half = Eigen::Vector3d(0.5 * (x1 - x0), 0.5, 0.5 * (top + 0.05));
  return b;
}

TEST(TerrainSurface, FloorWithoutBoxes) {
  const SurfacePoint s = SurfaceAt({}, 1.3, -0.2);
  EXPECT_EQ(s.height, 0);
  EXPECT_EQ(s.box, -1);
  EXPECT_EQ(s.normal, Eigen::Vector3d::UnitZ());
}

TEST(TerrainSurface, UprightBoxTopInsideFloorOutside) {
  const std::vector<TerrainBox> boxes = {Upright(1.0, 1.3, 0.15)};
  const SurfacePoint in = SurfaceAt(boxes, 1.1, 0.2);
  EXPECT_NEAR(in.height, 0.15, kGeomTol);
  EXPECT_EQ(in.box, 0);
  EXPECT_NEAR((in.normal - Eigen::Vector3d::UnitZ()).norm(), 0, kGeomTol);
  // outside in x, outside in y: the floor
  EXPECT_EQ(SurfaceAt(boxes, 0.99, 0).box, -1);
  EXPECT_EQ(SurfaceAt(boxes, 1.1, 0.51).box, -1);
  EXPECT_EQ(SurfaceAt(boxes, 1.31, 0).height, 0);
}

TEST(TerrainSurface, HighestOfOverlappingBoxes) {
  const std::vector<TerrainBox> boxes = {Upright(0, 2, 0.1),
                                         Upright(0.5, 1.0, 0.3)};
  EXPECT_NEAR(SurfaceAt(boxes, 0.7, 0).height, 0.3, kGeomTol);
  EXPECT_EQ(SurfaceAt(boxes, 0.7, 0).box, 1);
  EXPECT_NEAR(SurfaceAt(boxes, 1.5, 0).height, 0.1, kGeomTol);
}

TEST(TerrainSurface, PitchedRampHeightAndNormal) {
  // a ramp rising at 15 degrees along +x, top face through the origin
  const double th = 15 * M_PI / 180, c = std::cos(th), s = std::sin(th);
  TerrainBox r;
  r.rot << c, 0, -s, 0, 1, 0, s, 0, c;
  r.half = Eigen::Vector3d(1.0, 0.5, 0.1);
  // the top face's centre at (c, 0, s) (1 m up the face)
  r.center = Eigen::Vector3d(c, 0, s) - 0.1 * r.rot.col(2);
  const std::vector<TerrainBox> boxes = {r};
  for (double x : {0.2, 0.9, 1.6}) {
    const SurfacePoint p = SurfaceAt(boxes, x, 0.1);
    EXPECT_NEAR(p.height, x * std::tan(th), kGeomTol) << x;
    EXPECT_NEAR(p.normal.x(), -s, kGeomTol);
    EXPECT_NEAR(p.normal.z(), c, kGeomTol);
    EXPECT_NEAR(p.normal.norm(), 1, kGeomTol);
  }
  // before the ramp's start the box lies below the floor
  EXPECT_EQ(SurfaceAt(boxes, -0.01, 0).box, -1);
}

TEST(TerrainSurface, MaxHeightAlongFindsTheEdgeBetween) {
  // a 0.2 m bar between two floor points: the path from 0 to 2 m crosses it
  const std::vector<TerrainBox> boxes = {Upright(0.95, 1.05, 0.2)};
  const double spacing = 0.01;
  EXPECT_NEAR(MaxHeightAlong(boxes, {0, 0}, {2, 0}, 0.05, spacing), 0.2,
              kGeomTol);
  // a path beside it, more than the half width off, misses it
  EXPECT_EQ(MaxHeightAlong(boxes, {0, 0.6}, {2, 0.6}, 0.05, spacing), 0);
  // a path ending short of it misses it
  EXPECT_EQ(MaxHeightAlong(boxes, {0, 0}, {0.9, 0}, 0.04, spacing), 0);
}

}  // namespace
}  // namespace kubir
