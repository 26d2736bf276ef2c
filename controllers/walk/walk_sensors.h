// What the walk reads of the robot's pose from MuJoCo's data: headings,
// sole footprints and the pelvis tilt (world frame).
#ifndef KUBIR_CONTROLLERS_WALK_WALK_SENSORS_H_
#define KUBIR_CONTROLLERS_WALK_WALK_SENSORS_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cmath>

#include "footstep_plan.h"
#include "leg_ik.h"

namespace kubir::walk {

// a site's heading (its x axis about world z)
inline double SiteYaw(const mjData* d, int site) {
  const mjtNum* r = d->site_xmat + 9 * site;
  return std::atan2(r[3], r[0]);
}

// a sole site's footprint: its ground position and heading
inline Footprint SoleAt(const mjData* d, int site) {
  Footprint f;
  f.p = Eigen::Vector2d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1]);
  f.yaw = SiteYaw(d, site);
  return f;
}

// a body's heading (its x axis about world z)
inline double BodyYaw(const mjData* d, int body) {
  const mjtNum* r = d->xmat + 9 * body;
  return std::atan2(r[3], r[0]);
}

// a body's rotation without its heading: Rz(-yaw) R
inline Eigen::Matrix3d BodyTilt(const mjData* d, int body) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = d->xmat[9 * body + i];
  return RotZ(-BodyYaw(d, body)) * r;
}

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_WALK_SENSORS_H_
