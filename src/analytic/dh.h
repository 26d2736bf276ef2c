// Denavit–Hartenberg kinematics of the 6-axis leg (thesis §3.1, Table 3.1,
// A1..A6 and T_0^6; docs/ERRATA.md E13). Pure math: no MuJoCo.
#ifndef KUBIR_ANALYTIC_DH_H_
#define KUBIR_ANALYTIC_DH_H_

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace kubir::dh {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// one row of a D-H table (the joint angle theta is the variable)
struct Row {
  double a = 0;      // link length [m]
  double alpha = 0;  // link twist [rad]
  double d = 0;      // link offset [m]
};

// A_i = Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)
//     = [[c, -s ca, s sa, a c], [s, c ca, -c sa, a s], [0, sa, ca, d], [0 0 0
//     1]]
Eigen::Matrix4d Transform(const Row& row, double theta);

// T = A_1 ... A_n
Eigen::Matrix4d Forward(const std::vector<Row>& table,
                        const std::vector<double>& theta);

// the leg's link lengths of Table 3.1 (a_i of the leg, not of the four-bar).
// Defaults are ASSUMED (model/README.md; d1 is this default's own, the
// model's yaw and roll axes meet): hip-yaw-to-roll offset d1 = 0.02 m,
// roll-to-pitch a2 = 0.04 m, thigh a3 = 0.44 m, shank a4 = 0.44 m, ankle
// pitch-to-roll a5 = 0, ankle-to-sole a6 = 0.10 m.
struct LegGeometry {
  double d1 = 0.02, a2 = 0.04, a3 = 0.44, a4 = 0.44, a5 = 0.0, a6 = 0.10;
};

// Table 3.1: a = (0, a2, a3, a4, a5, a6), alpha = (90, -90, 0, 0, 90, 0) deg,
// d = (d1, 0, 0, 0, 0, 0); joints: waist yaw, waist roll, thigh (pitch),
// knee (pitch), ankle pitch, ankle roll
std::array<Row, 6> LegTable(const LegGeometry& g);

// T_0^6 built from A1..A6 (never the printed r_ij, docs/ERRATA.md E13)
Eigen::Matrix4d LegForward(const LegGeometry& g, const Vector6d& theta);

// which sign the knee angle theta4 takes (the knee-bent branch)
enum class Knee { kPositive, kNegative };

// Closed-form inverse kinematics: the six angles that put frame 6 (the sole)
// at `target` (relative to frame 0, the hip). Among the solutions with the
// requested knee sign, returns the one nearest `reference` (angle-wrapped
// distance; e.g. the current joint angles). nullopt when unreachable.
// Method: the pitch axis z2 = z3 = z4 is normal to the pitch plane, which
// holds O1 and the ankle-roll point O5 = p6 - a6 x6 and is orthogonal to the
// roll axis z5 = z6; hence z2 = +-(O5 - O1) x z6 normalised. z2 gives theta1,
// theta2 (two sign branches each), x5 = z2 x z6 gives the planar
// thigh–knee–ankle angle sum, a two-link solution gives theta3, theta4, and
// x6 in (x5, z2) gives theta6.
std::optional<Vector6d> LegInverse(
    const LegGeometry& g, const Eigen::Matrix4d& target, Knee knee,
    const Vector6d& reference = Vector6d::Zero());

// every exact solution (up to 8), unsorted
std::vector<Vector6d> LegInverseAll(const LegGeometry& g,
                                    const Eigen::Matrix4d& target);

}  // namespace kubir::dh

#endif  // KUBIR_ANALYTIC_DH_H_
