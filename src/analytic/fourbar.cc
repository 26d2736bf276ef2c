#include "analytic/fourbar.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kubir::fourbar {

namespace {

// eq 3.8 coefficients: A = a3^2 + a4^2 - a2^2, B = -2 a3 a4, C = 2 a2
// cos(alpha)
struct Coefficients {
  double A, B, C;
};

Coefficients Coeffs(const Geometry& g) {
  return {g.a3 * g.a3 + g.a4 * g.a4 - g.a2 * g.a2, -2.0 * g.a3 * g.a4,
          2.0 * g.a2 * std::cos(g.alpha)};
}

// S = C^2 + 4 (A + B cos beta) = (2d - C)^2, the discriminant of eq 3.8
double Discriminant(const Coefficients& k, double beta) {
  return k.C * k.C + 4.0 * (k.A + k.B * std::cos(beta));
}

}  // namespace

double Diagonal(const Geometry& g, double beta) {
  return std::sqrt(g.a3 * g.a3 + g.a4 * g.a4 -
                   2.0 * g.a3 * g.a4 * std::cos(beta));
}

Linkage Prepare(const Geometry& g) {
  const Coefficients k = Coeffs(g);
  Linkage l;
  l.A = k.A;
  l.B = k.B;
  l.C = k.C;
  l.a2_cos_alpha = g.a2 * std::cos(g.alpha);
  l.a3_a4 = g.a3 * g.a4;
  return l;
}

double ScrewLength(const Linkage& k, double beta) {
  // eq 3.8: d = (C + sqrt(C^2 + 4(A + B cos beta))) / 2
  return 0.5 *
         (k.C + std::sqrt(k.C * k.C + 4.0 * (k.A + k.B * std::cos(beta))));
}

double ScrewLength(const Geometry& g, double beta) {
  return ScrewLength(Prepare(g), beta);
}

double MomentArm(const Linkage& k, double beta) {
  double d, arm;
  LengthAndArm(k, beta, &d, &arm);
  return arm;
}

void LengthAndArm(const Linkage& k, double beta, double* length, double* arm) {
  // virtual work: tau = F dd/dbeta (docs/ERRATA.md E8)
  const double d = ScrewLength(k, beta);
  *length = d;
  *arm = k.a3_a4 * std::sin(beta) / (d - k.a2_cos_alpha);
}

double MomentArm(const Geometry& g, double beta) {
  return MomentArm(Prepare(g), beta);
}

double BetaFromLength(const Geometry& g, double d) {
  // eq 3.11
  const Coefficients k = Coeffs(g);
  return std::acos((d * d - k.A - k.C * d) / k.B);
}

double ScrewRate(const Geometry& g, double beta, double beta_dot) {
  // eq 3.9
  const Coefficients k = Coeffs(g);
  return -k.B * std::sin(beta) * beta_dot / std::sqrt(Discriminant(k, beta));
}

double ScrewAccel(const Geometry& g, double beta, double beta_dot,
                  double beta_ddot) {
  // eq 3.10
  const Coefficients k = Coeffs(g);
  const double S = Discriminant(k, beta);
  const double sb = std::sin(beta), cb = std::cos(beta);
  const double w2 = beta_dot * beta_dot;
  return -2.0 * std::pow(S, -1.5) * k.B * k.B * sb * sb * w2 -
         (k.B * cb * w2 + k.B * sb * beta_ddot) / std::sqrt(S);
}

double R1(const Geometry& g, double beta) {
  // eq 3.12, corrected: R1 = -S^(1/2) / (B sin beta)
  const Coefficients k = Coeffs(g);
  return -std::sqrt(Discriminant(k, beta)) / (k.B * std::sin(beta));
}

double R2(const Geometry& g, double beta) {
  // eq 3.13, corrected: R2 = R1 dR1/dbeta = -2/(B sin beta) - cot(beta) R1^2
  const Coefficients k = Coeffs(g);
  const double r1 = R1(g, beta);
  return -2.0 / (k.B * std::sin(beta)) - r1 * r1 / std::tan(beta);
}

double R3(const Geometry& g, double beta) {
  // eq 3.13, corrected: R3 = R1
  return R1(g, beta);
}

double JointTorque(const Geometry& g, double beta, double force) {
  return force * MomentArm(g, beta);
}

double ScrewForce(const Geometry& g, double beta, double torque) {
  return torque / MomentArm(g, beta);
}

Transmission JointTransmission(const Geometry& g, double beta, double sign) {
  // q = (beta - beta0)/sign: dq/dd = sign R1, d2q/dd2 = sign R2, dd/dq = sign L
  return {sign * R1(g, beta), sign * R2(g, beta), sign * MomentArm(g, beta)};
}

SlidingDynamics SlidingJointSpace(const Eigen::MatrixXd& D,
                                  const Eigen::MatrixXd& C,
                                  const Eigen::VectorXd& Phi,
                                  const std::vector<Transmission>& tr,
                                  const Eigen::VectorXd& d_dot) {
  const Eigen::Index n = D.rows();
  if (D.cols() != n || C.rows() != n || C.cols() != n || Phi.size() != n ||
      static_cast<Eigen::Index>(tr.size()) != n || d_dot.size() != n) {
    throw std::invalid_argument(
        "fourbar::SlidingJointSpace: D, C must be n x n and Phi, tr, d_dot "
        "of size n = " +
        std::to_string(n));
  }
  SlidingDynamics s;
  s.H.resize(n, n);
  s.Q.resize(n, n);
  s.L.resize(n);
  // eq 3.20, corrected (docs/ERRATA.md E14)
  for (Eigen::Index j = 0; j < n; ++j) {
    s.H.col(j) = D.col(j) * tr[j].R1;
    s.Q.col(j) = C.col(j) * tr[j].R1 + D.col(j) * (tr[j].R2 * d_dot[j]);
    s.L[j] = tr[j].L;
  }
  s.h_f = Phi;
  return s;
}

}  // namespace kubir::fourbar
