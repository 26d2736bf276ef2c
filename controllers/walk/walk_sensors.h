// What the walk reads of the robot: the feet's ground forces and CoPs from
// the ankle force/torque sensors, the pelvis's orientation from the IMU
// (StepContext::sensors, issue 27), and of its kinematics (the ideal
// estimator's: the present state in MuJoCo's data) headings and sole
// footprints (world frame).
#ifndef KUBIR_CONTROLLERS_WALK_WALK_SENSORS_H_
#define KUBIR_CONTROLLERS_WALK_WALK_SENSORS_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cmath>

#include "analytic/zmp.h"
#include "controller.h"
#include "footstep_plan.h"
#include "leg_ik.h"
#include "sim/balance.h"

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

// a foot counts as loaded (in contact) above this ground force [N]: the
// runner's own contact read-out's threshold (sim/balance.cc, 1 % of the
// robot's weight), here on the F/T sensor's weight-compensated force
constexpr double kSensedSupportForce = 9.0;

// The feet's contact summary from the ankle F/T sensors (the walk's only
// view of the contacts): per foot the ground's force (world frame; the
// foot's own weight and inertia below the sensor compensated with the foot
// accelerometer), its CoP
// (the sole-frame formula, analytic/zmp.h) and whether it is loaded; both
// feet's CoP on the plane of their CoPs' force-weighted height; the COM of
// the estimator. The polygon and the model ZMP are left empty (the walk
// uses neither).
inline void FeetFromSensors(const SensorReadings& s, double g,
                            BalanceState* out) {
  zmp::FootPressure p[2];
  double fz = 0, hz = 0;
  for (int i = 0; i < 2; ++i) {
    const ForceTorqueReading& ft = s.foot[i];
    FootContact& f = out->feet[i];
    f = FootContact();
    if (!ft.present) continue;
    // the foot's m (a - g): its accelerometer's, or its weight alone
    const Eigen::Vector3d specific =
        ft.accel_present
            ? ft.accel
            : Eigen::Vector3d(ft.rot.transpose() * Eigen::Vector3d(0, 0, g));
    const zmp::SensorWrench w = zmp::GroundWrench(
        {ft.force, ft.torque}, ft.mass_below, ft.com_below, specific);
    f.force = ft.rot * w.force;
    f.in_contact = f.force.z() > kSensedSupportForce;
    if (!(w.force.z() > 0)) continue;
    p[i].point = ft.pos + ft.rot * zmp::SoleCop(w, ft.sole_height);
    p[i].force = f.force;
    f.cop = p[i].point.head<2>();
    if (f.force.z() > 0) {
      fz += f.force.z();
      hz += f.force.z() * p[i].point.z();
    }
  }
  out->com = s.base.com;
  out->ground_z = fz > 0 ? hz / fz : 0.0;
  out->fz_contact = fz;
  out->cop = zmp::CombinedCop(p, 2, out->ground_z, out->com.head<2>());
  out->zmp = Eigen::Vector2d::Zero();
  out->fz_model = out->zmp_margin = 0;
  out->polygon_size = 0;
}

// the rotation (site to world) of a unit quaternion w x y z
inline Eigen::Matrix3d QuatRot(const Eigen::Vector4d& q) {
  mjtNum r[9];
  const mjtNum qq[4] = {q[0], q[1], q[2], q[3]};
  mju_quat2Mat(r, qq);
  Eigen::Matrix3d m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = r[i];
  return m;
}

// a rotation without its heading: Rz(-yaw) R
inline Eigen::Matrix3d Tilt(const Eigen::Matrix3d& r) {
  return RotZ(-std::atan2(r(1, 0), r(0, 0))) * r;
}

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_WALK_SENSORS_H_
