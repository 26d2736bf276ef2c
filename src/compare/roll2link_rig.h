// The two-link roll benchmark's rig, model/bench/roll2link.xml (thesis §5.2,
// Table 5.1), as compare_roll2link_test and `kubir thesis` (Fig 5.6–5.8)
// use it: its constants, the analytic motion, and the ZMP read from the
// reaction at the ankle.
#ifndef KUBIR_COMPARE_ROLL2LINK_RIG_H_
#define KUBIR_COMPARE_ROLL2LINK_RIG_H_

#include <mujoco/mujoco.h>

#include <string>

#include "analytic/roll2link.h"

namespace kubir::roll2link_rig {

inline constexpr double kAnkleHeight = 0.10;  // O1 above the ground [m]
inline constexpr double kSample = 0.005;      // thesis sample step [s]
inline constexpr double kDuration = 1.0;      // [s]
// PD around the analytic feed-forward of a forward run [N m/rad, N m s/rad]
inline constexpr double kKp = 400, kKd = 40;

std::string ModelPath();  // <source>/model/bench/roll2link.xml

// model theta1 (the rig is built in convention V) minus the analytic one
double ModelOffset(roll2link::Convention c);

// Table 5.1 with the rig's ankle height
roll2link::Params RigParams();

// the analytic state at t: theta1 0 -> 10 deg, theta2 0 -> theta2_final by
// eq 5.19 over kDuration
roll2link::State Trajectory(double theta2_final, double t);

// ZMP on the ground from the world's wrench on link 1 (call
// mj_rnePostConstraint first): y = (M_A,x - h_a F_y) / F_z at the ankle A
void BaseZmp(const mjModel* m, const mjData* d, double* y, double* fz);

}  // namespace kubir::roll2link_rig

#endif  // KUBIR_COMPARE_ROLL2LINK_RIG_H_
