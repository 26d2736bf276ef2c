// Two-link roll model (eq 5.14–5.17, docs/ERRATA.md E1–E6) against an
// independent Newton–Euler moment balance, the generic planar tree, finite
// differences, and the corrected closed forms of E2–E5 (COM
// accelerations, gravity) and E1, E4 (y_zmp = tau1 / F_z).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/planar_tree.h"
#include "analytic/roll2link.h"
#include "finite_difference.h"

namespace kubir::roll2link {
namespace {

using kubir::testing::CentralDifference;

// algebraic identities on O(10) N m values in double
constexpr double kRoundoff = 1e-11;
// central differences, h = 1e-6 s, on O(1) m/s quantities
constexpr double kFiniteDiff = 1e-7;
constexpr double kStep = 1e-6;

State RandomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  State s;
  s.q = {3 * u(rng), 3 * u(rng)};
  s.qd = {2 * u(rng), 2 * u(rng)};
  s.qdd = {5 * u(rng), 5 * u(rng)};
  return s;
}

const Convention kBoth[] = {Convention::kH, Convention::kV};

TEST(AnalyticRoll2Link, ComAccelerationsMatchErrataClosedForms) {
  std::mt19937 rng(1);
  const Params p;
  for (int k = 0; k < 20; ++k) {
    const State s = RandomState(rng);
    const double s1 = std::sin(s.q[0]), c1 = std::cos(s.q[0]);
    const double s12 = std::sin(s.q[0] + s.q[1]),
                 c12 = std::cos(s.q[0] + s.q[1]);
    const double w1 = s.qd[0], w12 = s.qd[0] + s.qd[1];
    const double a1 = s.qdd[0], a2 = s.qdd[1];
    const double l1 = p.l1, lc1 = p.lc1, lc2 = p.lc2;
    // E2, E3, convention H
    ComKinematics h = Com(p, Convention::kH, s);
    EXPECT_NEAR(h.acc[0].x(), -lc1 * s1 * a1 - lc1 * c1 * w1 * w1, kRoundoff);
    EXPECT_NEAR(h.acc[0].y(), lc1 * c1 * a1 - lc1 * s1 * w1 * w1, kRoundoff);
    EXPECT_NEAR(h.acc[1].x(),
                -(l1 * s1 + lc2 * s12) * a1 - lc2 * s12 * a2 -
                    l1 * c1 * w1 * w1 - lc2 * c12 * w12 * w12,
                kRoundoff);
    EXPECT_NEAR(h.acc[1].y(),
                (l1 * c1 + lc2 * c12) * a1 + lc2 * c12 * a2 -
                    l1 * s1 * w1 * w1 - lc2 * s12 * w12 * w12,
                kRoundoff);
    // E5, convention V
    ComKinematics v = Com(p, Convention::kV, s);
    EXPECT_NEAR(v.pos[0].x(), -lc1 * s1, kRoundoff);
    EXPECT_NEAR(v.pos[1].y(), l1 * c1 + lc2 * c12, kRoundoff);
    EXPECT_NEAR(v.acc[0].x(), -lc1 * c1 * a1 + lc1 * s1 * w1 * w1, kRoundoff);
    EXPECT_NEAR(v.acc[0].y(), -lc1 * s1 * a1 - lc1 * c1 * w1 * w1, kRoundoff);
    EXPECT_NEAR(v.acc[1].x(),
                -(l1 * c1 + lc2 * c12) * a1 - lc2 * c12 * a2 +
                    l1 * s1 * w1 * w1 + lc2 * s12 * w12 * w12,
                kRoundoff);
    EXPECT_NEAR(v.acc[1].y(),
                -(l1 * s1 + lc2 * s12) * a1 - lc2 * s12 * a2 -
                    l1 * c1 * w1 * w1 - lc2 * c12 * w12 * w12,
                kRoundoff);
  }
}

TEST(AnalyticRoll2Link, ComVelocityAndAccelerationAreDerivatives) {
  std::mt19937 rng(2);
  const Params p;
  for (Convention c : kBoth) {
    const State s = RandomState(rng);
    // advance the state along a constant-acceleration path
    auto at = [&](double t) {
      State r;
      r.q = s.q + s.qd * t + 0.5 * s.qdd * t * t;
      r.qd = s.qd + s.qdd * t;
      r.qdd = s.qdd;
      return Com(p, c, r);
    };
    const ComKinematics k0 = at(0);
    for (int i = 0; i < 2; ++i) {
      const auto pos = [&](double t) -> Eigen::Vector2d {
        return at(t).pos[i];
      };
      const auto vel = [&](double t) -> Eigen::Vector2d {
        return at(t).vel[i];
      };
      EXPECT_LT((CentralDifference(pos, 0.0, kStep) - k0.vel[i]).norm(),
                kFiniteDiff);
      EXPECT_LT((CentralDifference(vel, 0.0, kStep) - k0.acc[i]).norm(),
                kFiniteDiff);
    }
  }
}

TEST(AnalyticRoll2Link, TorquesMatchNewtonEulerMomentBalance) {
  std::mt19937 rng(3);
  Params p;
  p.I1 = 0.11;  // distinct inertias so every term is exercised
  p.I2 = 0.37;
  for (Convention c : kBoth) {
    for (int k = 0; k < 20; ++k) {
      const State s = RandomState(rng);
      const ComKinematics com = Com(p, c, s);
      const double m[2] = {p.m1, p.m2};
      // moment about O1 (origin) of m (a + g z) for both links + I theta''
      double tau1 = p.I1 * s.qdd[0] + p.I2 * (s.qdd[0] + s.qdd[1]);
      for (int i = 0; i < 2; ++i) {
        tau1 += m[i] * (com.pos[i].x() * (com.acc[i].y() + p.g) -
                        com.pos[i].y() * com.acc[i].x());
      }
      // moment about O2 (tip of link 1) for link 2
      const double th1 = c == Convention::kH ? s.q[0] : s.q[0] + M_PI / 2;
      const Eigen::Vector2d o2 =
          p.l1 * Eigen::Vector2d(std::cos(th1), std::sin(th1));
      const Eigen::Vector2d r = com.pos[1] - o2;
      const double tau2 =
          p.I2 * (s.qdd[0] + s.qdd[1]) +
          p.m2 * (r.x() * (com.acc[1].y() + p.g) - r.y() * com.acc[1].x());
      const Eigen::Vector2d tau = InverseDynamics(p, c, s);
      EXPECT_NEAR(tau[0], tau1, kRoundoff);
      EXPECT_NEAR(tau[1], tau2, kRoundoff);
    }
  }
}

TEST(AnalyticRoll2Link, MatchesGenericPlanarTreeInConventionH) {
  std::mt19937 rng(4);
  const Params p;
  // the (y, z) plane as the tree's (X, Y) plane: angles from +y, as in H
  std::vector<planar::Link> links;
  links.push_back(planar::AtTip(links, -1, p.l1, p.lc1, p.m1, p.I1com()));
  links.push_back(planar::AtTip(links, 0, p.l2, p.lc2, p.m2, p.I2com()));
  const planar::Tree tree(links, p.g);
  for (int k = 0; k < 20; ++k) {
    const State s = RandomState(rng);
    const Eigen::VectorXd tau = tree.InverseDynamics(s.q, s.qd, s.qdd);
    const Eigen::Vector2d mine = InverseDynamics(p, Convention::kH, s);
    EXPECT_NEAR(mine[0], tau[0], kRoundoff);
    EXPECT_NEAR(mine[1], tau[1], kRoundoff);
    EXPECT_LT((InertiaMatrix(p, s.q[1]) - tree.MassMatrix(s.q)).norm(),
              kRoundoff);
  }
}

TEST(AnalyticRoll2Link, GravityTermsOfConventionV) {
  const Params p;
  const Eigen::Vector2d q(0.13, -0.41);
  const Eigen::Vector2d phi = Gravity(p, Convention::kV, q);
  // E5, V: phi1 = -(m1 lc1 + m2 l1) g s1 - m2 lc2 g s12
  const double s12 = std::sin(q[0] + q[1]);
  EXPECT_NEAR(phi[1], -p.m2 * p.lc2 * p.g * s12, kRoundoff);
  EXPECT_NEAR(phi[0],
              -(p.m1 * p.lc1 + p.m2 * p.l1) * p.g * std::sin(q[0]) + phi[1],
              kRoundoff);
  // upright at rest: no torque, ZMP under the ankle, full weight
  const State rest;
  EXPECT_NEAR(InverseDynamics(p, Convention::kV, rest).norm(), 0, kRoundoff);
  const zmp::Result z = Zmp(p, Convention::kV, rest);
  EXPECT_NEAR(z.p.y(), 0, kRoundoff);
  EXPECT_NEAR(z.fz, (p.m1 + p.m2) * p.g, kRoundoff);
}

TEST(AnalyticRoll2Link, ZmpEqualsAnkleTorqueOverNormalForce) {
  std::mt19937 rng(5);
  Params p;
  for (Convention c : kBoth) {
    for (double h_a : {0.0, 0.1}) {
      p.h_a = h_a;
      for (int k = 0; k < 20; ++k) {
        const State s = RandomState(rng);
        const Eigen::Vector2d tau = InverseDynamics(p, c, s);
        const ComKinematics com = Com(p, c, s);
        const zmp::Result z = Zmp(p, c, s);
        // F_z = sum m (z'' + g) (E1, E4; expanded form for H / V)
        const double t1 = s.q[0], t12 = s.q[0] + s.q[1];
        const double w1 = s.qd[0], w12 = s.qd[0] + s.qd[1];
        const double a1 = s.qdd[0], a12 = s.qdd[0] + s.qdd[1];
        const double k1 = p.m1 * p.lc1 + p.m2 * p.l1, k2 = p.m2 * p.lc2;
        const double fz =
            c == Convention::kH
                ? (p.m1 + p.m2) * p.g +
                      k1 * (std::cos(t1) * a1 - std::sin(t1) * w1 * w1) +
                      k2 * (std::cos(t12) * a12 - std::sin(t12) * w12 * w12)
                : (p.m1 + p.m2) * p.g -
                      k1 * (std::sin(t1) * a1 + std::cos(t1) * w1 * w1) -
                      k2 * (std::sin(t12) * a12 + std::cos(t12) * w12 * w12);
        EXPECT_NEAR(z.fz, fz, kRoundoff);
        // y_zmp = (tau1 - h_a sum m y'') / F_z
        const double sum_my = p.m1 * com.acc[0].x() + p.m2 * com.acc[1].x();
        EXPECT_NEAR(z.p.y() * z.fz, tau[0] - h_a * sum_my, kRoundoff);
      }
    }
  }
}

TEST(AnalyticRoll2Link, BenchmarkTable) {
  const Params p;
  for (Convention c : kBoth) {
    const auto rows = Benchmark(p, c);
    ASSERT_EQ(rows.size(), 201u);
    EXPECT_EQ(rows.front().t, 0.0);
    EXPECT_NEAR(rows.back().t, 1.0, kRoundoff);
    EXPECT_NEAR(rows.back().theta1, 10 * kDeg, kRoundoff);
    EXPECT_NEAR(rows.back().theta2, -10 * kDeg, kRoundoff);
    EXPECT_NEAR(rows[100].theta1, 5 * kDeg, kRoundoff);  // eq 5.19 mid-point
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_NEAR(rows[k].t, 0.005 * k, kRoundoff);
      EXPECT_NEAR(rows[k].y_zmp * rows[k].fz, rows[k].tau1, kRoundoff);
      EXPECT_NEAR(rows[k].theta1 + rows[k].theta2, 0, kRoundoff);
    }
  }
  // H at t = 0: both links horizontal and at rest, theta1'' = -theta2'' =
  // 6 * 10 deg/s^2 (eq 5.19): static moments plus the eq 5.14 inertia terms
  const auto h = Benchmark(p, Convention::kH);
  const double a = 6 * 10 * kDeg;
  EXPECT_NEAR(h[0].tau2, p.m2 * p.lc2 * p.g + p.m2 * p.l1 * p.lc2 * a,
              kRoundoff);
  EXPECT_NEAR(
      h[0].tau1,
      (p.m1 * p.lc1 + p.m2 * (p.l1 + p.lc2)) * p.g +
          (p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.l1 * p.lc2) + p.I1) *
              a,
      kRoundoff);
}

TEST(AnalyticRoll2Link, I2MattersOnlyWhenLinkTwoTurns) {
  Params a, b;
  b.I2 = a.I2 + 1.0;
  for (Convention c : kBoth) {
    // theta1 + theta2 == 0: link 2 keeps its orientation, I2 plays no part
    const auto ra = Benchmark(a, c), rb = Benchmark(b, c);
    double diff_same = 0, diff_turn = 0;
    for (std::size_t k = 0; k < ra.size(); ++k) {
      diff_same = std::max(diff_same, std::abs(ra[k].tau1 - rb[k].tau1));
    }
    const auto ta = Benchmark(a, c, 10 * kDeg), tb = Benchmark(b, c, 10 * kDeg);
    for (std::size_t k = 0; k < ta.size(); ++k) {
      diff_turn = std::max(diff_turn, std::abs(ta[k].tau1 - tb[k].tau1));
    }
    EXPECT_LT(diff_same, kRoundoff);
    // 1 kg m^2 times theta12'' (peak 6 * 20 deg/s^2 = 2.09 rad/s^2)
    EXPECT_GT(diff_turn, 1.0);
  }
}

TEST(AnalyticRoll2Link, InertiaReadingAboutJointIsPointMasses) {
  Params com, joint;
  joint.reading = InertiaReading::kAboutJoint;
  EXPECT_EQ(com.I1com(), com.I1);
  // Table 5.1 values equal m lc^2 (E6): nothing is left about the COM
  EXPECT_NEAR(joint.I1com(), 0.0, 1e-4);  // 0.2793 vs 0.279312: print rounding
  EXPECT_NEAR(joint.I2com(), 0.0, 1e-4);  // 0.0587 vs 0.058752
  const double c2 = std::cos(0.3);
  EXPECT_NEAR(InertiaMatrix(joint, 0.3)(0, 0),
              joint.m1 * joint.lc1 * joint.lc1 +
                  joint.m2 * (joint.l1 * joint.l1 + joint.lc2 * joint.lc2 +
                              2 * joint.l1 * joint.lc2 * c2) +
                  joint.I1com() + joint.I2com(),
              kRoundoff);
  EXPECT_GT(InertiaMatrix(com, 0.3)(0, 0) - InertiaMatrix(joint, 0.3)(0, 0),
            0.33);  // I1 + I2 = 0.338 counted once more
}

}  // namespace
}  // namespace kubir::roll2link
