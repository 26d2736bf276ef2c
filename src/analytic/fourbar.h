// Four-bar ball-screw linkage of the leg pitch joints (thesis §3.4,
// Fig 3.4–3.6; docs/ERRATA.md E8, E9, E14). Pure math: no MuJoCo.
//
//  S ── a3 ── J     S: screw pivot on the proximal link, J: joint axis,
//   \        /      N: pin on the distal link's lever, |JN| = a4,
//    d      a4      nut at distance d from S along the screw, joined to N by a
//     \    /        bracket a2 at the fixed angle alpha to the screw axis
//    nut-a2-N       (pointing back to S); beta = angle S-J-N.
#ifndef KUBIR_ANALYTIC_FOURBAR_H_
#define KUBIR_ANALYTIC_FOURBAR_H_

#include <Eigen/Core>
#include <vector>

namespace kubir::fourbar {

struct Geometry {
  double a2 = 0;     // nut-to-pin bracket length [m]
  double a3 = 0;     // joint-to-screw-pivot distance |JS| [m]
  double a4 = 0;     // joint-to-pin lever |JN| [m]
  double alpha = 0;  // fixed bracket angle at the nut [rad]
};

// eq 3.8's constants of one linkage, computed once for the per-step
// evaluations below: A = a3^2 + a4^2 - a2^2, B = -2 a3 a4, C = 2 a2
// cos(alpha), and a2 cos(alpha), a3 a4 of the moment arm. The functions of a
// Linkage give the same doubles as those of its Geometry.
struct Linkage {
  double A = 0, B = 0, C = 0;
  double a2_cos_alpha = 0;  // a2 cos(alpha)
  double a3_a4 = 0;         // a3 a4
};
Linkage Prepare(const Geometry& g);

// screw length d(beta), eq 3.8 (correct as printed; + root)
double ScrewLength(const Geometry& g, double beta);
double ScrewLength(const Linkage& k, double beta);

// moment arm dd/dbeta = a3 a4 sin(beta) / (d - a2 cos(alpha)); replaces the
// printed eq 3.18–3.19 (L = a4 cos psi, wrong; E8)
double MomentArm(const Geometry& g, double beta);
double MomentArm(const Linkage& k, double beta);
// both at one beta, the screw length computed once
void LengthAndArm(const Linkage& k, double beta, double* length, double* arm);

// joint angle from the screw length, eq 3.11: beta = acos((d^2 - A - C d)/B)
double BetaFromLength(const Geometry& g, double d);

// diagonal |SN| from the cosine law (the thesis prints l where l^2 is meant)
double Diagonal(const Geometry& g, double beta);

// screw speed d' = -S^(-1/2) B sin(beta) beta', eq 3.9 (correct as printed)
double ScrewRate(const Geometry& g, double beta, double beta_dot);

// screw acceleration, eq 3.10 (correct as printed):
// d'' = -2 S^(-3/2) B^2 sin^2(beta) beta'^2
//       - S^(-1/2) (B cos(beta) beta'^2 + B sin(beta) beta'')
double ScrewAccel(const Geometry& g, double beta, double beta_dot,
                  double beta_ddot);

// eq 3.12–3.13, corrected (E9): beta' = R1 d', beta'' = R1 d'' + R2 d'^2
//   R1 = 1/(dd/dbeta) = -S^(+1/2)/(B sin beta)   (printed exponent and sign
//   wrong) R2 = R1 dR1/dbeta = -2/(B sin beta) - cot(beta) R1^2   (printed sign
//   wrong) R3 = R1                                       (printed exponent
//   wrong)
double R1(const Geometry& g, double beta);
double R2(const Geometry& g, double beta);
double R3(const Geometry& g, double beta);

// virtual work (replaces eq 3.18–3.19): joint torque about J from the screw's
// axial force, tau = F dd/dbeta, and its inverse F = tau / (dd/dbeta)
double JointTorque(const Geometry& g, double beta, double force);
double ScrewForce(const Geometry& g, double beta, double torque);

// Transmission of one joint q of the dynamics to its sliding coordinate d
// (E14, eq 3.20): q' = R1 d', q'' = R1 d'' + R2 d'^2, tau = L F.
// A direct joint (the balance joint q7) is R1 = 1, R2 = 0, L = 1.
struct Transmission {
  double R1 = 1, R2 = 0, L = 1;
};
// for a linkage joint with beta = beta0 + sign * q (sign = +-1): R1, R2 and
// L multiply by sign (beta0 does not enter)
Transmission JointTransmission(const Geometry& g, double beta, double sign);

// Eq 3.20 corrected (E14): D q'' + C q' + Phi = tau becomes
//   H d'' + Q d' + h_f = L F,  H_ij = D_ij R1_j,
//   Q_ij = C_ij R1_j + D_ij R2_j d'_j,  h_f = Phi,  L = diag(dd_i/dq_i)
// (printed: H_ij = D_ij R3_i, Q = C + H R1 d', both wrong). The force vector
// F is the screw force of each linkage joint (the torque of a direct joint).
struct SlidingDynamics {
  Eigen::MatrixXd H, Q;
  Eigen::VectorXd h_f, L;
};
SlidingDynamics SlidingJointSpace(const Eigen::MatrixXd& D,
                                  const Eigen::MatrixXd& C,
                                  const Eigen::VectorXd& Phi,
                                  const std::vector<Transmission>& tr,
                                  const Eigen::VectorXd& d_dot);

}  // namespace kubir::fourbar

#endif  // KUBIR_ANALYTIC_FOURBAR_H_
