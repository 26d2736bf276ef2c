#include "analytic/zmp.h"

#include <Eigen/Geometry>

namespace kubir::zmp {

Result ModelZmp(const std::vector<BodyState>& bodies, double g,
                double ground_z) {
  double num_x = 0, num_y = 0, den = 0;
  for (const BodyState& b : bodies) {
    const double w = b.mass * (b.com_acc.z() + g);
    const double h = b.com.z() - ground_z;
    // eq 5.7 (x printed right; y with +T_x, docs/ERRATA.md E1)
    num_x += w * b.com.x() - b.mass * b.com_acc.x() * h - b.T.y();
    num_y += w * b.com.y() - b.mass * b.com_acc.y() * h + b.T.x();
    den += w;
  }
  Result r;
  r.fz = den;
  r.p = Eigen::Vector2d(num_x / den, num_y / den);
  return r;
}

SensorWrench GroundWrench(const SensorWrench& reading, double mass_below,
                          const Eigen::Vector3d& com_below,
                          const Eigen::Vector3d& specific_force) {
  // the part's m (a - g) at its COM, less what the leg gives
  const Eigen::Vector3d inertial = mass_below * specific_force;
  SensorWrench g;
  g.force = inertial - reading.force;
  g.torque = com_below.cross(inertial) - reading.torque;
  return g;
}

Eigen::Vector3d SoleCop(const SensorWrench& w, double sole_height) {
  const double d = sole_height;
  const Eigen::Vector3d& f = w.force;
  const Eigen::Vector3d& t = w.torque;
  return Eigen::Vector3d((-t.y() - f.x() * d) / f.z(),
                         (t.x() - f.y() * d) / f.z(), -d);
}

Eigen::Vector2d CombinedCop(const FootPressure* feet, int n, double plane_z,
                            const Eigen::Vector2d& fallback) {
  double mx = 0, my = 0, fz = 0;
  for (int i = 0; i < n; ++i) {
    const FootPressure& p = feet[i];
    if (!(p.force.z() > 0)) continue;
    const double h = p.point.z() - plane_z;
    mx += p.point.x() * p.force.z() - h * p.force.x();
    my += p.point.y() * p.force.z() - h * p.force.y();
    fz += p.force.z();
  }
  return fz > 0 ? Eigen::Vector2d(mx / fz, my / fz) : fallback;
}

}  // namespace kubir::zmp
