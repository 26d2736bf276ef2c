// Zero-moment point of a multi-body motion (thesis eq 5.7, corrected sign of
// the T_x term; docs/ERRATA.md E1), and the centre of pressure measured
// by the feet's force/torque sensors. Pure math: no MuJoCo.
#ifndef KUBIR_ANALYTIC_ZMP_H_
#define KUBIR_ANALYTIC_ZMP_H_

#include <Eigen/Core>
#include <vector>

namespace kubir::zmp {

// one rigid body: world frame, z up
struct BodyState {
  double mass = 0;                                // m_i [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // (x_i, y_i, z_i) [m]
  Eigen::Vector3d com_acc =
      Eigen::Vector3d::Zero();  // COM acceleration [m/s^2]
  Eigen::Vector3d T =
      Eigen::Vector3d::Zero();  // I w' + w x I w about the COM [N m]
};

struct Result {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  // (x_zmp, y_zmp) [m]
  double fz = 0;                                // sum m_i (z''_i + g) [N]
};

// eq 5.7 with +sum(T_x) in y_zmp; the ground plane is z = ground_z.
//   x = (sum m(z''+g)x - sum m x'' (z - z0) - sum T_y) / sum m(z''+g)
//   y = (sum m(z''+g)y - sum m y'' (z - z0) + sum T_x) / sum m(z''+g)
Result ModelZmp(const std::vector<BodyState>& bodies, double g,
                double ground_z = 0.0);

// ---- the CoP from the feet's force/torque sensors ----------------------
// (Kajita et al., Introduction to Humanoid Robotics, 2014, section 3.2.3:
// the sole-frame formula, both feet combined)

// a wrench in a sensor's frame, about the sensor's origin
struct SensorWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // [N m]
};

// The ground's wrench on the foot, at the sensor, from the sensor's reading:
// `reading` is what the leg above the sensor exerts on the part below it
// (the foot; MuJoCo's force/torque sensors read this), `mass_below` the
// part's mass with its COM `com_below` (sensor frame), and `specific_force`
// what an accelerometer at that COM reads, in the sensor frame: a - g (at
// rest -g, the static compensation of the part's weight). Newton for the
// part: reading + ground + m g = m a, so
//   ground = m (a - g) - reading,  about the sensor: com_below x m (a - g)
//   - reading's torque
// (the part's rotational inertia, I alpha + w x I w, is left out).
SensorWrench GroundWrench(const SensorWrench& reading, double mass_below,
                          const Eigen::Vector3d& com_below,
                          const Eigen::Vector3d& specific_force);

// The centre of pressure on the sole, in the sensor frame, of the ground's
// wrench `w` (sensor frame, z along the sole's normal, the sole plane at
// z = -sole_height):
//   x = (-tau_y - f_x d) / f_z,  y = (tau_x - f_y d) / f_z,  z = -d
// Needs f_z > 0 (a loaded foot).
Eigen::Vector3d SoleCop(const SensorWrench& w, double sole_height);

// one foot's CoP and ground force in the world frame
struct FootPressure {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // CoP on the sole [m]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // ground on foot [N]
};

// Both feet's CoP on the horizontal plane z = plane_z: the point about
// which the feet's forces (each at its own CoP) have no horizontal moment,
//   x = sum (p_x f_z - (p_z - z0) f_x) / sum f_z   (y alike).
// Feet with f_z <= 0 are left out; `fallback` when none is loaded.
Eigen::Vector2d CombinedCop(const FootPressure* feet, int n, double plane_z,
                            const Eigen::Vector2d& fallback);

}  // namespace kubir::zmp

#endif  // KUBIR_ANALYTIC_ZMP_H_
