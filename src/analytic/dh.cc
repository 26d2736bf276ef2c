#include "analytic/dh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kubir::dh {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = kPi / 2;
// below this |(O5 - O1) x z6| the pitch plane is not fixed by the target
// (the ankle-roll axis passes through O1); the reference's plane is used
constexpr double kDegeneratePlane = 1e-12;
// a candidate must reproduce the target to this (rotation and metres)
constexpr double kAcceptResidual = 1e-8;

double Wrap(double a) { return std::remainder(a, 2 * kPi); }

// z axis of frame 2 (the pitch axis) from theta1, theta2 (A1 A2, Table 3.1)
Eigen::Vector3d PitchAxis(double t1, double t2) {
  return {-std::sin(t2) * std::cos(t1), -std::sin(t2) * std::sin(t1),
          std::cos(t2)};
}

double Residual(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

Eigen::Matrix4d Transform(const Row& row, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double ca = std::cos(row.alpha), sa = std::sin(row.alpha);
  Eigen::Matrix4d A;
  A << c, -s * ca, s * sa, row.a * c,  //
      s, c * ca, -c * sa, row.a * s,   //
      0, sa, ca, row.d,                //
      0, 0, 0, 1;
  return A;
}

Eigen::Matrix4d Forward(const std::vector<Row>& table,
                        const std::vector<double>& theta) {
  if (table.size() != theta.size()) {
    throw std::invalid_argument("dh::Forward: one angle per table row");
  }
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < table.size(); ++i)
    T = T * Transform(table[i], theta[i]);
  return T;
}

std::array<Row, 6> LegTable(const LegGeometry& g) {
  // Table 3.1
  return {{{0.0, kHalfPi, g.d1},
           {g.a2, -kHalfPi, 0.0},
           {g.a3, 0.0, 0.0},
           {g.a4, 0.0, 0.0},
           {g.a5, kHalfPi, 0.0},
           {g.a6, 0.0, 0.0}}};
}

Eigen::Matrix4d LegForward(const LegGeometry& g, const Vector6d& theta) {
  const std::array<Row, 6> t = LegTable(g);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) T = T * Transform(t[i], theta[i]);
  return T;
}

namespace {

// all solutions; `ref_axis` fixes the pitch plane when the target does not
std::vector<Vector6d> Solve(const LegGeometry& g, const Eigen::Matrix4d& target,
                            const Eigen::Vector3d& ref_axis,
                            double ref_theta1) {
  const Eigen::Matrix3d R = target.topLeftCorner<3, 3>();
  const Eigen::Vector3d p6 = target.topRightCorner<3, 1>();
  const Eigen::Vector3d x6 = R.col(0), z6 = R.col(2);
  const Eigen::Vector3d o1(0, 0, g.d1);
  // ankle-roll point O5 = O6 - a6 x6 (A6: Trans_x(a6))
  const Eigen::Vector3d o5 = p6 - g.a6 * x6;
  // pitch-plane normal: orthogonal to z6 (z5 = z6 is normal to z4) and to
  // O5 - O1 (both points lie in the plane)
  Eigen::Vector3d u = (o5 - o1).cross(z6);
  if (u.norm() < kDegeneratePlane) {
    u = ref_axis - ref_axis.dot(z6) * z6;
    if (u.norm() < kDegeneratePlane) u = z6.unitOrthogonal();
  }
  u.normalize();

  std::vector<Vector6d> out;
  for (double nsign : {1.0, -1.0}) {
    const Eigen::Vector3d n = nsign * u;
    // n = z2 = (-s2 c1, -s2 s1, c2)
    const double s2abs = std::hypot(n.x(), n.y());
    for (double s2sign : {1.0, -1.0}) {
      double t1, t2;
      if (s2abs < kDegeneratePlane) {
        if (s2sign < 0) continue;  // theta2 = 0 or pi: theta1 is free
        t1 = ref_theta1;
        t2 = std::atan2(0.0, n.z());
      } else {
        const double s2 = s2sign * s2abs;
        t2 = std::atan2(s2, n.z());
        t1 = std::atan2(-n.y() / s2, -n.x() / s2);
      }
      const double c1 = std::cos(t1), s1 = std::sin(t1);
      const double c2 = std::cos(t2), s2 = std::sin(t2);
      // frame 2 axes (A1 A2): x2 = (c2 c1, c2 s1, s2), y2 = (-s1, c1, 0)
      const Eigen::Vector3d x2(c2 * c1, c2 * s1, s2), y2(-s1, c1, 0);
      const Eigen::Vector3d z2 = PitchAxis(t1, t2);
      const Eigen::Vector3d o2 = o1 + g.a2 * x2;
      // x5 = z4 x z5 (A5: Rot_x(90 deg)); the pitch angle sum theta345
      const Eigen::Vector3d x5 = z2.cross(z6);
      const double t345 = std::atan2(x5.dot(y2), x5.dot(x2));
      // knee point O4 = O5 - a5 x5; planar two-link thigh + shank
      const Eigen::Vector3d v = o5 - g.a5 * x5 - o2;
      const double X = v.dot(x2), Y = v.dot(y2);
      const double c4 =
          (X * X + Y * Y - g.a3 * g.a3 - g.a4 * g.a4) / (2 * g.a3 * g.a4);
      if (std::abs(c4) > 1.0 + 1e-12) continue;  // out of reach
      const double c4c = std::max(-1.0, std::min(1.0, c4));
      for (double ksign : {1.0, -1.0}) {
        const double s4 = ksign * std::sqrt(1.0 - c4c * c4c);
        const double t4 = std::atan2(s4, c4c);
        const double t3 =
            std::atan2(Y, X) - std::atan2(g.a4 * s4, g.a3 + g.a4 * c4c);
        const double t5 = t345 - t3 - t4;
        // x6 = c6 x5 + s6 y5 with y5 = z4 = z2
        const double t6 = std::atan2(x6.dot(z2), x6.dot(x5));
        Vector6d th;
        th << Wrap(t1), Wrap(t2), Wrap(t3), Wrap(t4), Wrap(t5), Wrap(t6);
        if (Residual(LegForward(g, th), target) < kAcceptResidual) {
          out.push_back(th);
        }
      }
    }
  }
  return out;
}

double WrappedDistance(const Vector6d& a, const Vector6d& b) {
  double s = 0;
  for (int i = 0; i < 6; ++i) s += std::pow(Wrap(a[i] - b[i]), 2);
  return s;
}

}  // namespace

std::vector<Vector6d> LegInverseAll(const LegGeometry& g,
                                    const Eigen::Matrix4d& target) {
  return Solve(g, target, Eigen::Vector3d::UnitZ(), 0.0);
}

std::optional<Vector6d> LegInverse(const LegGeometry& g,
                                   const Eigen::Matrix4d& target, Knee knee,
                                   const Vector6d& reference) {
  const std::vector<Vector6d> all =
      Solve(g, target, PitchAxis(reference[0], reference[1]), reference[0]);
  std::optional<Vector6d> best;
  double best_dist = std::numeric_limits<double>::infinity();
  for (const Vector6d& th : all) {
    // the knee-bent branch: theta4 of the requested sign (0 fits both)
    if (knee == Knee::kPositive ? th[3] < 0 : th[3] > 0) continue;
    const double dist = WrappedDistance(th, reference);
    if (dist < best_dist) {
      best_dist = dist;
      best = th;
    }
  }
  return best;
}

}  // namespace kubir::dh
