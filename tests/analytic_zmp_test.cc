// ZMP of eq 5.7 (corrected +T_x, docs/ERRATA.md E1) against an independent
// moment balance about the ZMP, simple cases, and the two-link roll model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "analytic/roll2link.h"
#include "analytic/zmp.h"

namespace kubir::zmp {
namespace {

// algebraic identities on O(1) m, O(100) N quantities
constexpr double kRoundoff = 1e-12;
constexpr double kG = 9.81;

BodyState Body(double m, Eigen::Vector3d c, Eigen::Vector3d a = {0, 0, 0},
               Eigen::Vector3d T = {0, 0, 0}) {
  BodyState b;
  b.mass = m;
  b.com = c;
  b.com_acc = a;
  b.T = T;
  return b;
}

TEST(AnalyticZmp, StaticBodiesGiveTheComGroundProjection) {
  const std::vector<BodyState> bodies = {Body(3, {0.1, -0.2, 0.5}),
                                         Body(5, {-0.3, 0.4, 1.2})};
  const Result r = ModelZmp(bodies, kG);
  EXPECT_NEAR(r.p.x(), (3 * 0.1 + 5 * -0.3) / 8, kRoundoff);
  EXPECT_NEAR(r.p.y(), (3 * -0.2 + 5 * 0.4) / 8, kRoundoff);
  EXPECT_NEAR(r.fz, 8 * kG, kRoundoff);
}

TEST(AnalyticZmp, HorizontalAccelerationShiftsTheZmp) {
  const double z = 0.9, xdd = 1.5, ydd = -0.7, zdd = 2.0;
  const Result r = ModelZmp({Body(60, {0.05, 0.02, z}, {xdd, ydd, zdd})}, kG);
  // shift -x'' z / (z'' + g), and likewise in y
  EXPECT_NEAR(r.p.x(), 0.05 - xdd * z / (zdd + kG), kRoundoff);
  EXPECT_NEAR(r.p.y(), 0.02 - ydd * z / (zdd + kG), kRoundoff);
  EXPECT_NEAR(r.fz, 60 * (zdd + kG), kRoundoff);
  // a raised ground plane measures heights from it
  const Result up =
      ModelZmp({Body(60, {0.05, 0.02, z}, {xdd, 0, zdd})}, kG, 0.1);
  EXPECT_NEAR(up.p.x(), 0.05 - xdd * (z - 0.1) / (zdd + kG), kRoundoff);
}

TEST(AnalyticZmp, RotationalTermSigns) {
  const double m = 10;
  // +T_x moves the ZMP toward +y, +T_y toward -x (so -T_y toward +x)
  const Result rx = ModelZmp({Body(m, {0, 0, 1}, {0, 0, 0}, {2.0, 0, 0})}, kG);
  EXPECT_NEAR(rx.p.y(), 2.0 / (m * kG), kRoundoff);
  EXPECT_NEAR(rx.p.x(), 0, kRoundoff);
  const Result ry = ModelZmp({Body(m, {0, 0, 1}, {0, 0, 0}, {0, -2.0, 0})}, kG);
  EXPECT_NEAR(ry.p.x(), 2.0 / (m * kG), kRoundoff);
  EXPECT_NEAR(ry.p.y(), 0, kRoundoff);
}

TEST(AnalyticZmp, GroundReactionHasNoHorizontalMomentAboutTheZmp) {
  // independent check of eq 5.7: the ground must supply F = sum m (a + g z)
  // and the moment sum (c x m(a + g z) + T) about the origin; about the ZMP
  // its horizontal part vanishes.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 20; ++k) {
    std::vector<BodyState> bodies;
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) {
      const BodyState b = Body(
          1 + 5 * std::abs(u(rng)), {u(rng), u(rng), 0.5 + std::abs(u(rng))},
          {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)});
      bodies.push_back(b);
      const Eigen::Vector3d f =
          b.mass * (b.com_acc + Eigen::Vector3d(0, 0, kG));
      F += f;
      M += b.com.cross(f) + b.T;
    }
    const Result r = ModelZmp(bodies, kG);
    const Eigen::Vector3d p(r.p.x(), r.p.y(), 0);
    const Eigen::Vector3d Mp = M - p.cross(F);
    EXPECT_NEAR(Mp.x(), 0, 1e-10);
    EXPECT_NEAR(Mp.y(), 0, 1e-10);
    EXPECT_NEAR(r.fz, F.z(), kRoundoff);
  }
}

TEST(AnalyticZmp, AgreesWithRollTwoLinkAnkleTorque) {
  // bodies built here from roll2link's COM kinematics; y_zmp F_z = tau1
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  const roll2link::Params p;
  for (auto conv : {roll2link::Convention::kH, roll2link::Convention::kV}) {
    for (int k = 0; k < 10; ++k) {
      roll2link::State s;
      s.q = {u(rng), u(rng)};
      s.qd = {2 * u(rng), 2 * u(rng)};
      s.qdd = {4 * u(rng), 4 * u(rng)};
      const roll2link::ComKinematics c = roll2link::Com(p, conv, s);
      const Result r = ModelZmp(
          {Body(p.m1, {0, c.pos[0].x(), c.pos[0].y()},
                {0, c.acc[0].x(), c.acc[0].y()}, {p.I1com() * s.qdd[0], 0, 0}),
           Body(p.m2, {0, c.pos[1].x(), c.pos[1].y()},
                {0, c.acc[1].x(), c.acc[1].y()},
                {p.I2com() * (s.qdd[0] + s.qdd[1]), 0, 0})},
          p.g);
      const double tau1 = roll2link::InverseDynamics(p, conv, s)[0];
      EXPECT_NEAR(r.p.y() * r.fz, tau1, 1e-11);
    }
  }
}

// A foot at rest, tilted, loaded by ground forces at known sole points: the
// reading a sensor above it gives (the leg's wrench on the foot) back to the
// ground's CoP through GroundWrench and SoleCop
TEST(AnalyticFtCop, SoleFormulaRecoversTheGroundCop) {
  const double d = 0.1, mass = 3.0;  // sensor height above the sole, foot
  const Eigen::Vector3d com(0.04, 0.0, -0.07);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, 1, 0.1).normalized())
          .toRotationMatrix();  // sensor frame in the world
  const Eigen::Vector3d g = r.transpose() * Eigen::Vector3d(0, 0, -kG);
  // three ground forces (sensor frame) at sole points z = -d
  const Eigen::Vector3d pts[3] = {
      {0.15, 0.06, -d}, {-0.08, -0.05, -d}, {0.02, 0.07, -d}};
  const Eigen::Vector3d fs[3] = {{10, -4, 200}, {-6, 3, 120}, {2, 1, 80}};
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), t = Eigen::Vector3d::Zero();
  Eigen::Vector3d cop = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    f += fs[i];
    t += pts[i].cross(fs[i]);
  }
  // on the sole plane the CoP has no moment about x and y: solve for it
  cop.x() = (-t.y() - f.x() * d) / f.z();
  cop.y() = (t.x() - f.y() * d) / f.z();
  // the reading balances ground and weight (the foot at rest)
  SensorWrench reading;
  reading.force = -f - mass * g;
  reading.torque = -t - com.cross(mass * g);
  const SensorWrench ground = GroundWrench(reading, mass, com, -g);
  EXPECT_NEAR((ground.force - f).norm(), 0, kRoundoff);
  EXPECT_NEAR((ground.torque - t).norm(), 0, kRoundoff);
  const Eigen::Vector3d p = SoleCop(ground, d);
  EXPECT_NEAR(p.x(), cop.x(), kRoundoff);
  EXPECT_NEAR(p.y(), cop.y(), kRoundoff);
  EXPECT_EQ(p.z(), -d);
  // and the CoP is where the moment of the ground's force has no x, y part
  const Eigen::Vector3d about_cop = t - p.cross(f);
  EXPECT_NEAR(about_cop.x(), 0, kRoundoff * f.norm());
  EXPECT_NEAR(about_cop.y(), 0, kRoundoff * f.norm());
}

// a foot accelerating (a touchdown's deceleration, tilted): its m (a - g)
// from the accelerometer at its COM compensated, the ground's wrench back
TEST(AnalyticFtCop, AcceleratingFootIsCompensated) {
  const double mass = 3.0;
  const Eigen::Vector3d com(0.04, 0.0, -0.07);
  const Eigen::Vector3d g(0.5, -0.3, -kG);               // sensor frame, tilted
  const Eigen::Vector3d a(2.0, -1.0, 25.0);              // the COM's [m/s^2]
  const Eigen::Vector3d f(12, -5, 400), t(8, -15, 0.4);  // the ground's
  // Newton, linear part at the COM: reading + ground + m g = m a
  SensorWrench reading;
  reading.force = mass * (a - g) - f;
  reading.torque = com.cross(mass * (a - g)) - t;
  const SensorWrench ground = GroundWrench(reading, mass, com, a - g);
  EXPECT_NEAR((ground.force - f).norm(), 0, kRoundoff * 1e3);
  EXPECT_NEAR((ground.torque - t).norm(), 0, kRoundoff * 1e3);
  // the static compensation alone misses the foot's 3 kg x 25 m/s^2
  const SensorWrench stat = GroundWrench(reading, mass, com, -g);
  EXPECT_NEAR(stat.force.z() - f.z(), -mass * a.z(), kRoundoff * 1e3);
}

// both feet: the combined CoP is the point of no horizontal moment of the
// two feet's forces on the plane, and the force-weighted mean on flat feet
TEST(AnalyticFtCop, CombinedCopBalancesBothFeet) {
  FootPressure feet[2];
  feet[0].point = {0.1, 0.12, 0.02};
  feet[0].force = {5, -2, 300};
  feet[1].point = {0.35, -0.1, 0.05};
  feet[1].force = {-3, 4, 150};
  const double z0 = 0.03;
  const Eigen::Vector2d c = CombinedCop(feet, 2, z0, {9, 9});
  const Eigen::Vector3d p(c.x(), c.y(), z0);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const FootPressure& f : feet) moment += (f.point - p).cross(f.force);
  EXPECT_NEAR(moment.x(), 0, kRoundoff * 1e3);
  EXPECT_NEAR(moment.y(), 0, kRoundoff * 1e3);
  // flat: the weighted mean
  feet[0].point.z() = feet[1].point.z() = z0;
  const Eigen::Vector2d flat = CombinedCop(feet, 2, z0, {9, 9});
  EXPECT_NEAR(flat.x(), (0.1 * 300 + 0.35 * 150) / 450, kRoundoff);
  EXPECT_NEAR(flat.y(), (0.12 * 300 - 0.1 * 150) / 450, kRoundoff);
  // a foot in the air (no load) is left out; none loaded: the fallback
  feet[1].force = {0, 0, -1};
  EXPECT_NEAR(CombinedCop(feet, 2, z0, {9, 9}).x(), 0.1, kRoundoff);
  feet[0].force = {0, 0, 0};
  EXPECT_EQ(CombinedCop(feet, 2, z0, {9, 8}), Eigen::Vector2d(9, 8));
}

}  // namespace
}  // namespace kubir::zmp
