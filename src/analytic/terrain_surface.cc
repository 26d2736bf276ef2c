#include "analytic/terrain_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kubir {

namespace {

// The vertical line through (x, y) against one box (slab method): the
// highest z where it enters the box and the entry face's normal; false when
// the line misses the box.
bool TopOfBox(const TerrainBox& b, double x, double y, double* z,
              Eigen::Vector3d* normal) {
  // the line p(t) = (x, y, 0) + t (0, 0, -1) in the box frame
  const Eigen::Vector3d o =
      b.rot.transpose() * (Eigen::Vector3d(x, y, 0) - b.center);
  const Eigen::Vector3d dir = b.rot.transpose() * Eigen::Vector3d(0, 0, -1);
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  int face_axis = -1;
  double face_sign = 1;
  for (int k = 0; k < 3; ++k) {
    // a face parallel to the line: inside its slab or not at all (a point
    // exactly on the face counts as inside)
    if (std::fabs(dir[k]) < 1e-12) {
      if (std::fabs(o[k]) > b.half[k]) return false;
      continue;
    }
    double t0 = (-b.half[k] - o[k]) / dir[k];
    double t1 = (b.half[k] - o[k]) / dir[k];
    // entering through the face whose outward normal faces the line's origin
    double sign = -1;
    if (t0 > t1) {
      std::swap(t0, t1);
      sign = 1;
    }
    if (t0 > t_in) {
      t_in = t0;
      face_axis = k;
      face_sign = sign;
    }
    t_out = std::min(t_out, t1);
  }
  if (face_axis < 0 || t_in > t_out) return false;
  *z = -t_in;
  *normal = face_sign * b.rot.col(face_axis);
  return true;
}

}  // namespace

SurfacePoint SurfaceAt(const std::vector<TerrainBox>& boxes, double x,
                       double y) {
  SurfacePoint s;
  for (int i = 0; i < static_cast<int>(boxes.size()); ++i) {
    double z = 0;
    Eigen::Vector3d n;
    if (TopOfBox(boxes[i], x, y, &z, &n) && z > s.height) {
      s.height = z;
      s.normal = n;
      s.box = i;
    }
  }
  return s;
}

double MaxHeightAlong(const std::vector<TerrainBox>& boxes,
                      const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      double half_width, double spacing) {
  const Eigen::Vector2d ab = b - a;
  const double len = ab.norm();
  const Eigen::Vector2d along =
      len > 0 ? Eigen::Vector2d(ab / len) : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d across(-along.y(), along.x());
  const int n_along = std::max(1, static_cast<int>(std::ceil(len / spacing)));
  const int n_across =
      std::max(1, static_cast<int>(std::ceil(2 * half_width / spacing)));
  double top = 0;
  for (int i = 0; i <= n_along; ++i) {
    const Eigen::Vector2d p = a + ab * (static_cast<double>(i) / n_along);
    for (int j = 0; j <= n_across; ++j) {
      const double w = -half_width + 2 * half_width * j / n_across;
      const Eigen::Vector2d q = p + w * across;
      top = std::max(top, SurfaceAt(boxes, q.x(), q.y()).height);
    }
  }
  return top;
}

}  // namespace kubir
