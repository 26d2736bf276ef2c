// Support-polygon geometry in the ground plane: the convex hull of contact
// points and the signed distance of a point (ZMP) from the hull's boundary.
// Pure geometry: no MuJoCo.
#ifndef KUBIR_ANALYTIC_SUPPORT_POLYGON_H_
#define KUBIR_ANALYTIC_SUPPORT_POLYGON_H_

#include <Eigen/Core>

namespace kubir::support {

// most points ConvexHull takes (two soles of four corners need 8)
constexpr int kMaxHullPoints = 16;

// Convex hull of pts[0..n) (Andrew's monotone chain), counter-clockwise from
// the lowest (x, then y) point; collinear and repeated points are dropped.
// Sorts pts in place; hull needs room for n points. Returns the vertex
// count: 0 for n = 0, 1 when all points coincide, 2 when all are collinear.
// Throws std::invalid_argument for n outside 0..kMaxHullPoints.
int ConvexHull(Eigen::Vector2d* pts, int n, Eigen::Vector2d* hull);

// Signed distance of p from the boundary of the counter-clockwise convex
// polygon poly[0..n): > 0 inside, < 0 outside, 0 on an edge. A polygon of
// 1 or 2 vertices has no inside (the margin is minus the distance to it);
// an empty one gives -infinity.
double SignedMargin(const Eigen::Vector2d& p, const Eigen::Vector2d* poly,
                    int n);

}  // namespace kubir::support

#endif  // KUBIR_ANALYTIC_SUPPORT_POLYGON_H_
