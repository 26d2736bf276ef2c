// Zero-moment point of a multi-body motion (thesis eq 5.7, corrected sign of
// the T_x term; spec §5.1, ERRATA 5-1). Pure math: no MuJoCo.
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

}  // namespace kubir::zmp

#endif  // KUBIR_ANALYTIC_ZMP_H_
