// Eq 4.4 motor load against hand-computed figures (docs/ERRATA.md E10
// lists them) from l_b = 2 mm, eta = 0.9, A = 1/5.8.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic/motor_load.h"

namespace kubir::motor_load {
namespace {

// the figures are given to 6 significant digits
constexpr double kPrinted6 = 5e-7;       // on values ~0.06 N m
constexpr double kPrintedForce = 0.005;  // on values ~1000–3000 N (2 decimals)

TEST(AnalyticMotorLoad, TorquePerKiloNewton) {
  const ScrewDrive s;
  EXPECT_NEAR(MotorTorque(s, 1000.0), 0.0609789, kPrinted6);
  // screw-side torque before the gearhead: F l_b / (2 pi eta)
  ScrewDrive direct = s;
  direct.reduction = 1.0;
  EXPECT_NEAR(MotorTorque(direct, 1000.0), 0.353678, kPrinted6);
  // the A = 5.8 mistake the erratum warns about
  direct.reduction = 5.8;
  EXPECT_NEAR(MotorTorque(direct, 1000.0), 2.05133, 5e-6);
}

TEST(AnalyticMotorLoad, GearheadEfficiency) {
  ScrewDrive s;
  s.gearhead_efficiency = 0.9;
  EXPECT_NEAR(MotorTorque(s, 1000.0), 0.0677543, kPrinted6);
  s.gearhead_efficiency = 0.8;
  EXPECT_NEAR(MotorTorque(s, 1000.0), 0.0762236, kPrinted6);
}

TEST(AnalyticMotorLoad, SaturatingScrewForces) {
  const ScrewDrive s;
  EXPECT_NEAR(ScrewForceAtMotorTorque(s, kRatedKneeAnkle), 2968.24,
              kPrintedForce);
  EXPECT_NEAR(ScrewForceAtMotorTorque(s, kRatedThigh), 1262.73, kPrintedForce);
  EXPECT_NEAR(LoadRatio(s, 2968.24, kRatedKneeAnkle), 1.0, 1e-5);
  EXPECT_NEAR(LoadRatio(s, -1262.73, kRatedThigh), 1.0, 1e-5);
  // the §4.1 support-knee load of 86 kgf alone keeps the knee motor in rating
  EXPECT_LT(LoadRatio(s, 86 * 9.81, kRatedKneeAnkle), 0.3);
}

}  // namespace
}  // namespace kubir::motor_load
