// Four-bar ball-screw linkage (eq 3.8–3.13 and 3.20, docs/ERRATA.md E9, E14)
// against a direct 2-D construction of the loop, finite differences, virtual
// work and the model's four-bar geometry (model/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analytic/fourbar.h"
#include "analytic/planar_tree.h"
#include "finite_difference.h"

namespace kubir::fourbar {
namespace {

using kubir::testing::CentralDifference;
using kubir::testing::SecondDifference;

// geometric identities on O(0.1) m lengths and O(1) rad angles
constexpr double kRoundoff = 1e-12;
// first derivatives by central differences, h = 1e-6: truncation ~1e-12,
// round-off ~1e-16 / 1e-6 = 1e-10 on O(1) values
constexpr double kStep1 = 1e-6;
constexpr double kFiniteDiff1 = 1e-8;
// second derivatives by central differences, h = 1e-4: truncation ~1e-8,
// round-off ~1e-16 / 1e-8 = 1e-8 relative to O(1..100) values
constexpr double kStep2 = 1e-4;
constexpr double kFiniteDiff2 = 1e-5;
// derivatives with respect to d: the stroke scale is ~0.01–0.1 m and
// dbeta/dd reaches 1e2 /m, so steps are smaller than for beta (relative
// truncation (h / 0.01 m)^2, round-off 1e-16 / h^2)
constexpr double kStepD1 = 1e-8;
constexpr double kStepD2 = 3e-6;
// model/README.md quotes the model's stroke and arm to two digits (0.26–0.36 m,
// ≈0.02–0.07 m); the exact ends are 0.2676–0.3627 m and 0.0197–0.0673 m
constexpr double kQuotedRounding = 0.005;

constexpr double kDeg = M_PI / 180.0;

// the model's four-bar geometry (model/README.md)
Geometry ModelGeometry() { return {0.03, 0.30, 0.07, 95 * kDeg}; }

std::vector<Geometry> Geometries() {
  // the model's, a plain slider-crank (a2 = 0), and a short-lever set
  return {
      ModelGeometry(), {0.0, 0.25, 0.06, 80 * kDeg}, {0.03, 0.06, 0.04, 1.2}};
}

// betas inside 60–160 deg where every geometry above is well defined
std::vector<double> Betas() {
  std::vector<double> b;
  for (double deg = 60; deg <= 160; deg += 5) b.push_back(deg * kDeg);
  return b;
}

// angle at point p between rays to a and b
double AngleAt(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
               const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = a - p, v = b - p;
  return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
}

TEST(AnalyticFourbar, MatchesDirectLoopConstruction) {
  for (const Geometry& g : Geometries()) {
    for (double beta : Betas()) {
      // J at the origin, S on +x at a3, N at angle beta, |JN| = a4
      const Eigen::Vector2d J(0, 0), S(g.a3, 0);
      const Eigen::Vector2d N =
          g.a4 * Eigen::Vector2d(std::cos(beta), std::sin(beta));
      EXPECT_NEAR((N - S).norm(), Diagonal(g, beta), kRoundoff);
      EXPECT_NEAR(std::abs(AngleAt(J, S, N)), beta, kRoundoff);
      // the nut: circle |S nut| = d meets circle |N nut| = a2
      const double d = ScrewLength(g, beta);
      if (g.a2 == 0) {
        EXPECT_NEAR(d, (N - S).norm(), kRoundoff);  // plain slider-crank
        continue;
      }
      const double l = (N - S).norm();
      const double x = (d * d - g.a2 * g.a2 + l * l) / (2 * l);
      const double y2 = d * d - x * x;
      ASSERT_GE(y2, -kRoundoff)
          << "circles do not meet: d is not a loop closure";
      const Eigen::Vector2d e = (N - S) / l, perp(-e.y(), e.x());
      for (double side : {-1.0, 1.0}) {
        const Eigen::Vector2d nut =
            S + x * e + side * std::sqrt(std::max(0.0, y2)) * perp;
        EXPECT_NEAR((nut - S).norm(), d, 1e-9);
        EXPECT_NEAR((nut - N).norm(), g.a2, 1e-9);
        // the fixed bracket angle between the screw (back to S) and a2
        EXPECT_NEAR(std::abs(AngleAt(nut, S, N)), g.alpha, 1e-9);
      }
    }
  }
}

TEST(AnalyticFourbar, BetaFromLengthInvertsScrewLength) {
  for (const Geometry& g : Geometries()) {
    for (double beta : Betas()) {
      EXPECT_NEAR(BetaFromLength(g, ScrewLength(g, beta)), beta, 1e-10);
    }
  }
}

TEST(AnalyticFourbar, MomentArmIsDerivativeOfScrewLength) {
  for (const Geometry& g : Geometries()) {
    for (double beta : Betas()) {
      const double num = CentralDifference(
          [&](double b) { return ScrewLength(g, b); }, beta, kStep1);
      EXPECT_NEAR(MomentArm(g, beta), num, kFiniteDiff1);
    }
  }
}

TEST(AnalyticFourbar, RatesMatchFiniteDifferences) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-3, 3);
  for (const Geometry& g : Geometries()) {
    for (double beta0 : Betas()) {
      const double w = u(rng), a = u(rng);
      auto d_of_t = [&](double t) {
        return ScrewLength(g, beta0 + w * t + 0.5 * a * t * t);
      };
      const double v_num = CentralDifference(d_of_t, 0.0, kStep1);
      const double a_num = SecondDifference(d_of_t, 0.0, kStep2);
      EXPECT_NEAR(ScrewRate(g, beta0, w), v_num, kFiniteDiff1);      // eq 3.9
      EXPECT_NEAR(ScrewAccel(g, beta0, w, a), a_num, kFiniteDiff2);  // eq 3.10
    }
  }
}

TEST(AnalyticFourbar, CorrectedR1R2R3MatchDerivativesOfBeta) {
  for (const Geometry& g : Geometries()) {
    for (double beta : Betas()) {
      const double d = ScrewLength(g, beta);
      auto b = [&](double dd) { return BetaFromLength(g, dd); };
      // beta' = R1 d' and beta'' = R1 d'' + R2 d'^2: R1 = beta_d, R2 = beta_dd
      const double r1 = CentralDifference(b, d, kStepD1);
      const double r2 = SecondDifference(b, d, kStepD2);
      EXPECT_NEAR(R1(g, beta), r1, kFiniteDiff1 * std::abs(r1));
      EXPECT_NEAR(R2(g, beta), r2, kFiniteDiff2 * std::max(1.0, std::abs(r2)));
      EXPECT_EQ(R3(g, beta), R1(g, beta));
      EXPECT_NEAR(R1(g, beta) * MomentArm(g, beta), 1.0, kRoundoff);
      // R2 = R1 dR1/dbeta (docs/ERRATA.md E9)
      const double dR1 =
          CentralDifference([&](double x) { return R1(g, x); }, beta, kStep1);
      EXPECT_NEAR(R2(g, beta), R1(g, beta) * dR1,
                  kFiniteDiff2 * std::max(1.0, std::abs(r2)));
    }
  }
}

TEST(AnalyticFourbar, TorqueForceRoundTripAndVirtualWork) {
  for (const Geometry& g : Geometries()) {
    for (double beta : Betas()) {
      const double F = 1234.5;
      const double tau = JointTorque(g, beta, F);
      EXPECT_NEAR(ScrewForce(g, beta, tau), F, 1e-9 * F);
      // virtual work: F delta_d = tau delta_beta
      const double dd =
          ScrewLength(g, beta + kStep1) - ScrewLength(g, beta - kStep1);
      EXPECT_NEAR(F * dd, tau * 2 * kStep1, F * kFiniteDiff1 * 2 * kStep1);
    }
  }
}

TEST(AnalyticFourbar, ModelGeometryStrokeAndArm) {
  const Geometry g = ModelGeometry();
  double dmin = 1e9, dmax = -1e9, lmin = 1e9, lmax = -1e9;
  for (double deg = 60; deg <= 160; deg += 0.5) {
    const double d = ScrewLength(g, deg * kDeg), L = MomentArm(g, deg * kDeg);
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
    lmin = std::min(lmin, L);
    lmax = std::max(lmax, L);
  }
  EXPECT_GT(dmin, 0.26 - kQuotedRounding);
  EXPECT_LT(dmax, 0.36 + kQuotedRounding);
  EXPECT_GT(lmin, 0.02 - kQuotedRounding);
  EXPECT_LT(lmax, 0.07 + kQuotedRounding);
  // and the range is really used: stroke ~0.095 m
  EXPECT_GT(dmax - dmin, 0.09);
}

TEST(AnalyticFourbar, SlidingJointSpaceReproducesJointTorques) {
  // the 7-link tree with q4..q6 (swing thigh, knee, ankle) on linkages
  const planar::Tree tree = planar::SagittalSevenLink();
  const Geometry g = ModelGeometry();
  const double beta0[3] = {110 * kDeg, 100 * kDeg, 105 * kDeg};
  const double sign[3] = {1, -1, 1};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  // the coordinates s: d_i for linkage joints, q_i for the others
  Eigen::VectorXd s0(7), sd(7), sdd(7);
  for (int i = 0; i < 7; ++i) {
    s0[i] = 0.3 * u(rng);
    sd[i] = u(rng);
    sdd[i] = 3 * u(rng);
  }
  for (int k = 0; k < 3; ++k) {
    s0[3 + k] = ScrewLength(g, beta0[k] + sign[k] * 0.2 * u(rng));
    sd[3 + k] *= 0.05;  // screw speeds O(0.05 m/s)
    sdd[3 + k] *= 0.05;
  }
  auto q_of_t = [&](double t) {
    Eigen::VectorXd s = s0 + sd * t + 0.5 * sdd * t * t, q = s;
    for (int k = 0; k < 3; ++k) {
      q[3 + k] = (BetaFromLength(g, s[3 + k]) - beta0[k]) / sign[k];
    }
    return q;
  };
  const Eigen::VectorXd q = q_of_t(0);
  const Eigen::VectorXd qd = CentralDifference(q_of_t, 0.0, kStep2);
  const Eigen::VectorXd qdd = SecondDifference(q_of_t, 0.0, kStep2);
  const Eigen::VectorXd tau = tree.InverseDynamics(q, qd, qdd);

  std::vector<Transmission> tr(7);
  for (int k = 0; k < 3; ++k) {
    tr[3 + k] = JointTransmission(g, beta0[k] + sign[k] * q[3 + k], sign[k]);
  }
  const SlidingDynamics sl = SlidingJointSpace(
      tree.MassMatrix(q), tree.Coriolis(q, qd), tree.Gravity(q), tr, sd);
  const Eigen::VectorXd lhs = sl.H * sdd + sl.Q * sd + sl.h_f;
  // O(100) N m torques from second differences (kFiniteDiff2 relative)
  constexpr double kTorqueTol = 1e-2;
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(lhs[i], tau[i], kTorqueTol) << i;
  // right-hand side L F: screw forces for the linkage joints
  for (int k = 0; k < 3; ++k) {
    const double F = tau[3 + k] / sl.L[3 + k];
    const double beta = beta0[k] + sign[k] * q[3 + k];
    EXPECT_NEAR(sign[k] * JointTorque(g, beta, F), tau[3 + k], kRoundoff * 1e3);
  }
  EXPECT_THROW(SlidingJointSpace(tree.MassMatrix(q), tree.Coriolis(q, qd),
                                 tree.Gravity(q), {}, sd),
               std::invalid_argument);
}

}  // namespace
}  // namespace kubir::fourbar
