// Closed-form inverse kinematics of KUBIR's 6-axis leg (thesis §3.1; the chain
// of Table 3.1 in the model's own joint convention, docs/CONVENTIONS.md):
//   pelvis -> hip (0, +-w/2, 0) -> waist yaw (z) -> waist roll (x)
//   -> down `stack` -> thigh pitch (y) -> down `thigh` -> knee pitch (y)
//   -> down `shank` -> ankle pitch (y) -> ankle roll (x) -> sole point
//   `ankle_to_sole` below the ankle axes (site S_sole).
// The target is the sole point in the pelvis frame and the foot's yaw relative
// to the pelvis, with the sole parallel to the pelvis x-y plane (flat foot
// under an upright pelvis). Header-only: pure math (Eigen), no MuJoCo.
#ifndef KUBIR_CONTROLLERS_WALK_LEG_IK_H_
#define KUBIR_CONTROLLERS_WALK_LEG_IK_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "side.h"

namespace kubir::walk {

// leg dimensions [m] (scripts/gen_model.py: HIP_HALF_WIDTH, HIP_STACK,
// THIGH, SHANK, ANKLE_TO_SOLE)
struct LegDims {
  double hip_half_width = 0.10;
  double stack = 0.04;
  double thigh = 0.44;
  double shank = 0.44;
  double ankle_to_sole = 0.10;
};

// joint angles of one leg [rad], model convention (knee > 0 flexes)
struct LegAngles {
  double yaw = 0, roll = 0, thigh = 0, knee = 0, ankle_pitch = 0,
         ankle_roll = 0;
};

inline Eigen::Matrix3d RotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
inline Eigen::Matrix3d RotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
inline Eigen::Matrix3d RotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Forward map (the same chain): sole point and foot orientation in the
// pelvis frame.
inline void LegForward(const LegDims& g, Side side, const LegAngles& q,
                       Eigen::Vector3d* sole, Eigen::Matrix3d* foot_rot) {
  const Eigen::Vector3d down(0, 0, -1);
  Eigen::Matrix3d r = RotZ(q.yaw) * RotX(q.roll);
  Eigen::Vector3d p(0, LateralSign(side) * g.hip_half_width, 0);
  p += r * (g.stack * down);
  r = r * RotY(q.thigh);
  p += r * (g.thigh * down);
  r = r * RotY(q.knee);
  p += r * (g.shank * down);
  r = r * RotY(q.ankle_pitch) * RotX(q.ankle_roll);
  p += r * (g.ankle_to_sole * down);
  *sole = p;
  *foot_rot = r;
}

// Inverse map for a flat foot: sole point `sole` in the pelvis frame, foot
// yaw `yaw` relative to the pelvis. Returns false (and the nearest pose,
// knee clamped at `knee_min`) when the point is out of reach. The knee-bent
// branch (knee > 0) is taken; a straight knee is the singular pose (the
// two-link solution's Jacobian loses rank), so the caller keeps it bent.
inline bool LegInverse(const LegDims& g, Side side, const Eigen::Vector3d& sole,
                       double yaw, LegAngles* q, double knee_min = 0.0) {
  // ankle point (flat foot: straight above the sole point)
  const Eigen::Vector3d ankle = sole + Eigen::Vector3d(0, 0, g.ankle_to_sole);
  const Eigen::Vector3d hip(0, LateralSign(side) * g.hip_half_width, 0);
  // into the yawed hip frame
  const Eigen::Vector3d v = RotZ(-yaw) * (ankle - hip);
  // waist roll puts the ankle into the pitch plane (normal Rx(roll) y)
  const double roll = std::atan2(v.y(), -v.z());
  const Eigen::Vector3d w = RotX(-roll) * v;  // w.y() == 0
  // planar two-link problem from the thigh pitch axis
  const double px = w.x(), pz = w.z() + g.stack;
  const double l1 = g.thigh, l2 = g.shank;
  const double dist2 = px * px + pz * pz;
  double c = (dist2 - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  bool ok = true;
  const double c_max = std::cos(knee_min);
  if (c > c_max) {
    c = c_max;
    ok = false;
  }
  if (c < -1) {
    c = -1;
    ok = false;
  }
  const double knee = std::acos(c);
  const double phi = std::atan2(-px, -pz);  // direction of the hip->ankle line
  const double thigh =
      phi - std::atan2(l2 * std::sin(knee), l1 + l2 * std::cos(knee));
  q->yaw = yaw;
  q->roll = roll;
  q->thigh = thigh;
  q->knee = knee;
  q->ankle_pitch = -(thigh + knee);  // sole parallel to the pelvis
  q->ankle_roll = -roll;
  return ok;
}

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_LEG_IK_H_
