// §4.2 roll-joint loads: the true moment balance against the virtual-work
// derivative of the potential energy, and the printed one-lever form beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/roll_load.h"

namespace kubir::roll_load {
namespace {

// algebraic identities on O(100) N m values
constexpr double kRoundoff = 1e-10;
// central differences, h = 1e-6 rad, of V = O(1000) J: truncation ~1e-9,
// round-off ~1e-13 / 1e-6 = 1e-7
constexpr double kStep = 1e-6;
constexpr double kFiniteDiff = 1e-5;
constexpr double kDeg = M_PI / 180.0;

Eigen::Vector4d RandomAngles(std::mt19937& rng, double max) {
  std::uniform_real_distribution<double> u(-max, max);
  return {u(rng), u(rng), u(rng), u(rng)};
}

Chain WithHipWidth() {
  Chain c = DefaultChain();
  c.link[1].lateral = 0.20;
  c.link[0].lateral = -0.03;  // and an off-line ankle, to exercise `lateral`
  c.ankle_height = 0.10;
  return c;
}

TEST(AnalyticRollLoad, TrueLoadIsMinusPotentialGradient) {
  std::mt19937 rng(3);
  for (const Chain& c : {DefaultChain(), WithHipWidth()}) {
    for (int n = 0; n < 20; ++n) {
      const Eigen::Vector4d th = RandomAngles(rng, 0.5);
      const Eigen::Vector4d tau = GravityLoad(c, th);
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector4d e = Eigen::Vector4d::Unit(k);
        const double dV = (PotentialEnergy(c, th + kStep * e) -
                           PotentialEnergy(c, th - kStep * e)) /
                          (2 * kStep);
        EXPECT_NEAR(tau[k], -dV, kFiniteDiff) << "joint " << k + 1;
      }
    }
  }
}

TEST(AnalyticRollLoad, GeometryOfTheChain) {
  const Chain c = WithHipWidth();
  const Eigen::Vector4d zero = Eigen::Vector4d::Zero();
  // upright: support leg up, upper-body COM above, swing leg hanging
  EXPECT_NEAR(JointPosition(c, zero, 1).y(), c.ankle_height + 0.92, kRoundoff);
  EXPECT_NEAR(ComPosition(c, zero, 1).y(), c.ankle_height + 0.92 + 0.30,
              kRoundoff);
  EXPECT_NEAR(JointPosition(c, zero, 2).x(), -0.03 + 0.20, kRoundoff);
  EXPECT_NEAR(ComPosition(c, zero, 2).y(), c.ankle_height + 0.92 - 0.425,
              kRoundoff);
  // a right-handed roll about +x tips an upright link toward -y
  const Eigen::Vector4d tilt(0.1, 0, 0, 0);
  EXPECT_NEAR(ComPosition(DefaultChain(), tilt, 0).x(), -0.495 * std::sin(0.1),
              kRoundoff);
}

TEST(AnalyticRollLoad, PrintedAndTrueAgreeAtZeroAngle) {
  const Chain c = DefaultChain();
  const Eigen::Vector4d zero = Eigen::Vector4d::Zero();
  EXPECT_LT(GravityLoad(c, zero).cwiseAbs().maxCoeff(), kRoundoff);
  EXPECT_LT(PrintedLoad(c, zero).cwiseAbs().maxCoeff(), kRoundoff);
  // with the real hip width the upright chain already loads joint 2 and 1
  // (the swing leg's weight 0.2 m off the support line); the printed form
  // cannot show that
  const Eigen::Vector4d hip = GravityLoad(WithHipWidth(), zero);
  EXPECT_NEAR(hip[1], -9.81 * (8 + 3) * 0.20, kRoundoff);
}

TEST(AnalyticRollLoad, PrintedFormExactForOneUprightLink) {
  // the one-lever form is right when only link 1 has mass
  Chain c = DefaultChain();
  for (int i = 1; i < 4; ++i) c.link[i].mass = 0;
  const Eigen::Vector4d th(5 * kDeg, 3 * kDeg, -2 * kDeg, 4 * kDeg);
  EXPECT_NEAR(GravityLoad(c, th)[0], PrintedLoad(c, th)[0], kRoundoff);
}

TEST(AnalyticRollLoad, PrintedAndTrueDifferAwayFromZero) {
  const Chain c = DefaultChain();
  const Eigen::Vector4d th(5 * kDeg, 3 * kDeg, 7 * kDeg, 4 * kDeg);
  const Eigen::Vector4d t = GravityLoad(c, th), p = PrintedLoad(c, th);
  // the upper body's lever about the ankle includes l1 sin(theta1) (m2 = 70
  // kg, L1 = 0.92 m, 5 deg: 9.81 * 70 * 0.92 * sin(5 deg) = 55 N m)
  EXPECT_GT(std::abs(t[0] - p[0]), 40.0);
  for (int k = 0; k < 4; ++k) EXPECT_GT(std::abs(t[k] - p[k]), 0.1) << k;
  // over the thesis ranges the true ankle load is far above the printed one
  const Peaks pk = PeakLoads(c);
  EXPECT_GT(pk.true_load[0], 1.5 * pk.printed_load[0]);
  // and the true peak matches the worst grid corner evaluated directly
  const Eigen::Vector4d corner(7 * kDeg, 7 * kDeg, 9 * kDeg, 9 * kDeg);
  EXPECT_GE(pk.true_load[0], std::abs(GravityLoad(c, corner)[0]) - kRoundoff);
}

}  // namespace
}  // namespace kubir::roll_load
