// Two-link roll dynamics of the support leg (thesis §5, Fig 5.2, eq 5.11–5.20,
// Table 5.1; docs/ERRATA.md E1–E6). Pure math: no MuJoCo.
//
// Link 1 (support leg) turns about the support ankle roll axis O1 (theta1),
// link 2 (upper body) about the support waist roll axis O2 (theta2) at the tip
// of link 1. Both rotate about +x; the model lives in the (y, z) plane.
#ifndef KUBIR_ANALYTIC_ROLL2LINK_H_
#define KUBIR_ANALYTIC_ROLL2LINK_H_

#include <Eigen/Core>
#include <vector>

#include "analytic/zmp.h"

namespace kubir::roll2link {

// E5: H = theta from the horizontal +y toward +z (the thesis's
// literal convention, Spong two-link arm); V = theta from the vertical +z,
// right-handed about +x (the upright robot). V is H with theta1 + 90 deg.
enum class Convention { kH, kV };

// How to read Table 5.1's I1, I2 (E6): the text says "about the
// COM", but the values equal m lc^2, i.e. the point mass about the joint.
enum class InertiaReading { kAboutCom, kAboutJoint };
// The one place the reading is chosen: about the COM, as the text says.
inline constexpr InertiaReading kTable51Reading = InertiaReading::kAboutCom;

// Table 5.1 (lc2 = 0.12 and g in m/s^2 per E6)
struct Params {
  double m1 = 1.32, l1 = 0.92, lc1 = 0.46, I1 = 0.2793;
  double m2 = 4.08, l2 = 0.68, lc2 = 0.12, I2 = 0.0587;
  double g = 9.81;
  InertiaReading reading = kTable51Reading;
  double h_a = 0.0;  // height of the ankle axis O1 above the sole [m]

  // inertia of each link about its own COM under `reading` (about-joint
  // values lose m lc^2, floored at 0: Table 5.1 is then two point masses)
  double I1com() const;
  double I2com() const;
};

// Joint-space state: theta, theta', theta'' [rad, rad/s, rad/s^2]
struct State {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();
  Eigen::Vector2d qd = Eigen::Vector2d::Zero();
  Eigen::Vector2d qdd = Eigen::Vector2d::Zero();
};

// eq 5.14: d11, d12 = d21, d22 (same in both conventions)
Eigen::Matrix2d InertiaMatrix(const Params& p, double theta2);
// eq 5.16: h = -m2 l1 lc2 sin(theta2)
double CoriolisH(const Params& p, double theta2);
// eq 5.15–5.16: phi1, phi2 (H: cos terms; V: -sin terms, E5)
Eigen::Vector2d Gravity(const Params& p, Convention c,
                        const Eigen::Vector2d& q);
// eq 5.17: tau = D theta'' + [2h q1' q2' + h q2'^2, -h q1'^2] + phi
Eigen::Vector2d InverseDynamics(const Params& p, Convention c, const State& s);

// COM positions (y, z) relative to O1, velocities and accelerations
// (eq 5.8–5.9 corrected, E2, E3)
struct ComKinematics {
  Eigen::Vector2d pos[2], vel[2], acc[2];
};
ComKinematics Com(const Params& p, Convention c, const State& s);

// eq 5.7 (corrected sign, both links, both rotational terms; E1, E4)
// via zmp::ModelZmp; the sole is at z = 0 and O1 at z = h_a.
// y_zmp = (tau1 - h_a sum m y'') / F_z.
zmp::Result Zmp(const Params& p, Convention c, const State& s);

// one row of the thesis benchmark (SI units, radians)
struct BenchmarkRow {
  double t, theta1, theta2, tau1, tau2, fz, y_zmp;
};
inline constexpr double kDeg = 3.14159265358979323846 / 180.0;
// Thesis benchmark (§5.2): eq 5.19 cubics theta1: 0 -> theta1_final,
// theta2: 0 -> theta2_final over 1 s, t = 0, 0.005, ..., 1 (201 rows).
std::vector<BenchmarkRow> Benchmark(const Params& p, Convention c,
                                    double theta2_final = -10 * kDeg,
                                    double theta1_final = 10 * kDeg);

}  // namespace kubir::roll2link

#endif  // KUBIR_ANALYTIC_ROLL2LINK_H_
