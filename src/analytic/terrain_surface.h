// The ground as a set of boxes (stairs, slopes, tiles, platforms) on the
// floor z = 0: its height and surface normal under a point, and the highest
// ground along a foot's path. One home for the terrain's geometry: the runner
// (src/sim/terrain.h builds the boxes from the scenario) and the walk
// controller (reads the same boxes from the compiled model) both use it.
// Pure math (Eigen), no MuJoCo. Unit-tested in
// tests/analytic_terrain_surface_test.cc.
#ifndef KUBIR_ANALYTIC_TERRAIN_SURFACE_H_
#define KUBIR_ANALYTIC_TERRAIN_SURFACE_H_

#include <Eigen/Core>
#include <vector>

namespace kubir {

// a solid box: centre, orientation (columns: its axes in the world frame)
// and half sizes [m]
struct TerrainBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

// the ground under one point
struct SurfacePoint {
  double height = 0;  // highest solid surface under (x, y) [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // outward, unit
  int box = -1;  // the box it is on; -1: the floor
};

// The ground under (x, y): the highest top of the boxes whose footprint
// holds the point, or the floor (z = 0, normal +z) when none is higher. A
// vertical line through a box's side face (exactly on an edge) counts as on
// the box. Does not allocate.
SurfacePoint SurfaceAt(const std::vector<TerrainBox>& boxes, double x,
                       double y);

// The highest ground within `half_width` of the segment a -> b (x, y)
// sampled every `spacing` metres along and across it: a swing foot's sole
// must clear this to pass over every edge between its start and its end.
double MaxHeightAlong(const std::vector<TerrainBox>& boxes,
                      const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      double half_width, double spacing);

}  // namespace kubir

#endif  // KUBIR_ANALYTIC_TERRAIN_SURFACE_H_
