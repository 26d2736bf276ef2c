// Cubic trajectories (eq 5.19, docs/ERRATA.md E7) against the printed t_f = 1 s
// form, finite differences and the boundary conditions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analytic/cubic.h"
#include "finite_difference.h"

namespace kubir::cubic {
namespace {

using kubir::testing::CentralDifference;

// a handful of flops of round-off on O(1) values
constexpr double kRoundoff = 1e-12;
// central differences with h = 1e-5: truncation ~h^2 * |theta'''| and
// round-off ~1e-16/h on O(1) values
constexpr double kFiniteDiff = 1e-7;
constexpr double kStep = 1e-5;

TEST(AnalyticCubic, MatchesPrintedEq519ForUnitDuration) {
  // eq 5.19 as printed (t_f = 1 s): theta0 + 3 D t^2 - 2 D t^3
  const double th0 = 0.3, thf = -0.2, D = thf - th0;
  const Cubic c(0.0, 1.0, th0, thf);
  for (double t = 0; t <= 1.0; t += 0.005) {
    EXPECT_NEAR(c.Position(t), th0 + 3 * D * t * t - 2 * D * t * t * t,
                kRoundoff);
  }
}

TEST(AnalyticCubic, GeneralIntervalBoundaryConditions) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 50; ++k) {
    const double t0 = u(rng), tf = t0 + 0.1 + std::abs(u(rng));
    const double a = u(rng), b = u(rng), v0 = u(rng), vf = u(rng);
    const Cubic z(t0, tf, a, b);
    EXPECT_NEAR(z.Position(t0), a, kRoundoff);
    EXPECT_NEAR(z.Position(tf), b, kRoundoff);
    EXPECT_NEAR(z.Velocity(t0), 0, kRoundoff);
    EXPECT_NEAR(z.Velocity(tf), 0, kRoundoff);
    // eq 5.19 in s = (t - t0)/(tf - t0): half-way point is the mean, and the
    // acceleration is antisymmetric about it
    EXPECT_NEAR(z.Position(0.5 * (t0 + tf)), 0.5 * (a + b), kRoundoff);
    EXPECT_NEAR(z.Acceleration(t0), -z.Acceleration(tf), kRoundoff);
    const Cubic h = Cubic::Hermite(t0, tf, a, b, v0, vf);
    EXPECT_NEAR(h.Position(t0), a, kRoundoff);
    EXPECT_NEAR(h.Position(tf), b, kRoundoff);
    EXPECT_NEAR(h.Velocity(t0), v0, kRoundoff);
    EXPECT_NEAR(h.Velocity(tf), vf, kRoundoff);
  }
}

TEST(AnalyticCubic, DerivativesMatchFiniteDifferences) {
  const Cubic h = Cubic::Hermite(0.4, 1.7, 0.2, 1.1, -0.5, 0.8);
  for (double t = 0.45; t < 1.65; t += 0.1) {
    const double dp =
        CentralDifference([&](double s) { return h.Position(s); }, t, kStep);
    const double dv =
        CentralDifference([&](double s) { return h.Velocity(s); }, t, kStep);
    EXPECT_NEAR(h.Velocity(t), dp, kFiniteDiff);
    EXPECT_NEAR(h.Acceleration(t), dv, kFiniteDiff);
  }
}

TEST(AnalyticCubic, ClampedOutsideInterval) {
  const Cubic c(1.0, 2.0, 0.5, -0.5);
  for (double t : {-3.0, 0.999}) {
    const Sample s = c.At(t);
    EXPECT_EQ(s.pos, 0.5);
    EXPECT_EQ(s.vel, 0.0);
    EXPECT_EQ(s.acc, 0.0);
  }
  const Sample s = Cubic::Hermite(1.0, 2.0, 0.5, -0.5, 1, 1).At(2.5);
  EXPECT_NEAR(s.pos, -0.5, kRoundoff);
  EXPECT_EQ(s.vel, 0.0);
  EXPECT_EQ(s.acc, 0.0);
}

TEST(AnalyticCubic, RejectsEmptyInterval) {
  EXPECT_THROW(Cubic(1.0, 1.0, 0, 1), std::invalid_argument);
  EXPECT_THROW(CubicSequence({0.0, 1.0, 0.5}, {0, 1, 2}),
               std::invalid_argument);
  EXPECT_THROW(CubicSequence({0.0, 1.0}, {0, 1, 2}), std::invalid_argument);
}

TEST(AnalyticCubic, SequenceStopsAtWaypoints) {
  const std::vector<double> t = {0.0, 0.5, 1.2, 2.0};
  const std::vector<double> p = {0.0, 0.3, -0.1, 0.2};
  const CubicSequence seq(t, p);
  ASSERT_EQ(seq.segments(), 3);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(seq.At(t[k]).pos, p[k], kRoundoff);
    EXPECT_NEAR(seq.At(t[k]).vel, 0.0, kRoundoff);
  }
  // each segment is eq 5.19 between its own way-points
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double tm = 0.5 * (t[k] + t[k + 1]);
    EXPECT_NEAR(seq.At(tm).pos, 0.5 * (p[k] + p[k + 1]), kRoundoff);
  }
}

TEST(AnalyticCubic, HermiteSequenceIsC1) {
  const std::vector<double> t = {0.0, 0.4, 1.0, 1.3, 2.0};
  const std::vector<double> p = {0.0, 0.3, 0.1, 0.5, 0.2};
  const std::vector<double> v = ChordVelocities(t, p);
  EXPECT_EQ(v.front(), 0.0);
  EXPECT_EQ(v.back(), 0.0);
  EXPECT_NEAR(v[1], (p[2] - p[0]) / (t[2] - t[0]), kRoundoff);
  const CubicSequence seq(t, p, v);
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    // position and velocity continuous across the way-point
    const Sample left = seq.At(t[k] - kStep), right = seq.At(t[k] + kStep);
    EXPECT_NEAR(left.pos, right.pos, 10 * kStep);
    EXPECT_NEAR(left.vel, right.vel, 1e3 * kStep);  // |theta''| < 50 here
    EXPECT_NEAR(seq.At(t[k]).vel, v[k], kRoundoff);
    EXPECT_NEAR(seq.At(t[k]).pos, p[k], kRoundoff);
  }
}

}  // namespace
}  // namespace kubir::cubic
