// The drive model (src/analytic/drive.h) against the closed forms of
// ../shared/spec/MOTORS.md §6 on the maxon RE 40 24 V (148867, catalogue
// data of MOTORS.md §1 A).
#include <gtest/gtest.h>

#include <cmath>

#include "analytic/drive.h"

namespace kubir {
namespace {

// the catalogue prints n0 and tau_mech to 3-4 digits, and its own values
// differ from the §6 formulas by up to 0.3 % (7576 vs 7580 rpm, 4.66 vs
// 4.67 ms); the integration below adds < 0.1 % (dt = 1 us against 4.67 ms)
constexpr double kCatalogue = 0.005;
// the rise's shape against the closed form, as a share of n0: the winding
// warms ~0.5 K during the rise at stall current (R +0.2 %) and the friction
// sign is smoothed below 1 rad/s
constexpr double kRiseShape = 0.005;
// explicit Euler at 1 ms against time constants of >= 10 s [K]
constexpr double kThermal = 0.01;
// exact arithmetic of the same expression [N m]
constexpr double kExact = 1e-12;
// round-off of a sum of products near 24 V or 100 C [V, C]
constexpr double kRoundoff = 1e-9;
// the share of the thermal rise still to come after 8 slow time constants
// (e^-8 = 3.4e-4) plus the Euler error
constexpr double kSettled = 0.01;

MotorSpec Re40() {
  MotorSpec m;
  m.name = "RE40_148867";
  m.nominal_voltage = 24;
  m.kM = 30.2e-3;
  m.kn = 317;
  m.R25 = 0.299;
  m.I0 = 0.137;
  m.J = 142e-7;
  m.Rth1 = 1.93;
  m.Rth2 = 4.65;
  m.tau_w = 42.8;
  m.tau_m = 809;
  m.T_max = 155;
  m.nominal_torque = 0.177;
  m.max_speed = 12000;
  return m;
}

DriveSpec Re40Drive(double current_limit) {
  DriveSpec s;
  s.motor = Re40();
  s.supply_voltage = 24;
  s.current_limit = current_limit;
  s.ambient = 25;
  return s;
}

TEST(AnalyticDrive, CheckRejectsBadValues) {
  EXPECT_EQ(CheckDriveSpec(Re40Drive(20)), "");
  DriveSpec s = Re40Drive(20);
  s.motor.R25 = 0;
  EXPECT_NE(CheckDriveSpec(s).find("resistance"), std::string::npos);
  s = Re40Drive(20);
  s.supply_voltage = -24;
  EXPECT_NE(CheckDriveSpec(s).find("supply_voltage"), std::string::npos);
  s = Re40Drive(20);
  s.ratio = std::nan("");
  EXPECT_NE(CheckDriveSpec(s).find("ratio NaN"), std::string::npos);
  s = Re40Drive(20);
  s.efficiency = 1.2;
  EXPECT_NE(CheckDriveSpec(s).find("efficiency"), std::string::npos);
}

// No load, full voltage from rest, a current limit above the stall current
// (80 A): the speed rises as n0 (1 - exp(-t / tau_mech)).
TEST(AnalyticDrive, NoLoadRiseToN0WithTheMechanicalTimeConstant) {
  Drive drive(Re40Drive(1000));
  const MotorSpec& m = drive.spec().motor;
  // n0 = kn U - (dn/dM) kM I0, in SI kw (U - R I0)
  const double n0_closed = m.kn * kRpmToRadS * (24 - m.R25 * m.I0);
  const double tau_closed = m.R25 * m.J / (m.kM * m.kM);
  EXPECT_NEAR(n0_closed / kRpmToRadS, 7580, 7580 * kCatalogue);
  EXPECT_NEAR(tau_closed, 4.67e-3, 4.67e-3 * kCatalogue);

  const double dt = 1e-6;
  double w = 0, t = 0, t63 = -1, worst = 0;
  while (t < 10 * tau_closed) {
    // a full-voltage command: more torque than the line gives
    drive.Step(10.0, w, dt);
    w += dt * drive.state().torque / m.J;
    t += dt;
    if (t63 < 0 && w >= (1 - std::exp(-1.0)) * n0_closed) t63 = t;
    worst = std::max(
        worst, std::fabs(w - n0_closed * (1 - std::exp(-t / tau_closed))));
    EXPECT_EQ(drive.state().limit, DriveLimit::kVoltage);
  }
  EXPECT_NEAR(w / kRpmToRadS, 7580, 7580 * kCatalogue);
  EXPECT_NEAR(t63, 4.67e-3, 4.67e-3 * kCatalogue);
  EXPECT_LT(worst, kRiseShape * n0_closed);
  // the limits query agrees with the run
  EXPECT_NEAR(drive.LimitsAt(0).no_load_speed, w, kRiseShape * n0_closed);
}

TEST(AnalyticDrive, StallTorqueIsTheCurrentLimit) {
  Drive drive(Re40Drive(20));
  EXPECT_NEAR(drive.Step(10.0, 0, 1e-3), 30.2e-3 * 20, kExact);
  EXPECT_EQ(drive.state().limit, DriveLimit::kCurrent);
  EXPECT_NEAR(drive.state().current, 20, kExact);
  // and the other way
  Drive back(Re40Drive(20));
  EXPECT_NEAR(back.Step(-10.0, 0, 1e-3), -30.2e-3 * 20, kExact);
  EXPECT_EQ(back.state().limit, DriveLimit::kCurrent);
  // without a current limit below U / R the voltage gives the catalogue's
  // stall torque M_H = kM U / R (2420 mN m)
  Drive open(Re40Drive(1000));
  open.Step(10.0, 0, 1e-3);
  EXPECT_NEAR(open.state().torque, 2.420, 2.420 * kCatalogue);
  EXPECT_EQ(open.state().limit, DriveLimit::kVoltage);
  // a command within the limits passes unchanged (at rest: no friction)
  Drive inside(Re40Drive(20));
  EXPECT_NEAR(inside.Step(0.1, 0, 1e-3), 0.1, kExact);
  EXPECT_EQ(inside.state().limit, DriveLimit::kNone);
}

// At half the no-load speed forward the motoring line allows (U - e) / R and
// the braking line (-U - e) / R: both ends of the torque range shift down;
// the braking torque is the larger. Backwards, the mirror image.
TEST(AnalyticDrive, MotoringAndBrakingLimitsAtTheRightSigns) {
  Drive drive(Re40Drive(1000));
  const MotorSpec& m = drive.spec().motor;
  const double kw = m.kn * kRpmToRadS;
  const double w = 0.5 * 24 * kw;
  const double f = m.kM * m.I0;
  const DriveLimits fwd = drive.LimitsAt(w);
  EXPECT_NEAR(fwd.torque_max, m.kM * (24 - w / kw) / m.R25 - f, kExact);
  EXPECT_NEAR(fwd.torque_min, m.kM * (-24 - w / kw) / m.R25 - f, kExact);
  EXPECT_GT(fwd.torque_max, 0);
  EXPECT_LT(fwd.torque_min, 0);
  EXPECT_GT(-fwd.torque_min, 2.9 * fwd.torque_max);  // (36 + ..)/(12 - ..)
  const DriveLimits back = drive.LimitsAt(-w);
  EXPECT_NEAR(back.torque_max, -fwd.torque_min, kExact);
  EXPECT_NEAR(back.torque_min, -fwd.torque_max, kExact);
  // beyond the no-load speed the drive can only brake
  EXPECT_LT(drive.LimitsAt(1.1 * 24 * kw).torque_max, 0);
  // a step against the motion brakes within the braking line: full current
  // limit at 20 A even where the motoring line allows less than 20 A
  Drive limited(Re40Drive(20));
  const double w_fast = 0.9 * 24 * kw;  // motoring line: 8 A
  const DriveLimits l = limited.LimitsAt(w_fast);
  EXPECT_NEAR(l.torque_max, m.kM * (24 - w_fast / kw) / m.R25 - f, kExact);
  EXPECT_NEAR(l.torque_min, -m.kM * 20 - f, kExact);
  limited.Step(10.0, w_fast, 1e-3);
  EXPECT_EQ(limited.state().limit, DriveLimit::kVoltage);
  EXPECT_NEAR(limited.state().voltage, 24, kRoundoff);
  limited.Step(-10.0, w_fast, 1e-3);
  EXPECT_EQ(limited.state().limit, DriveLimit::kCurrent);
  EXPECT_LT(limited.state().power, 0);  // regenerating
  EXPECT_GT(limited.state().voltage, -24);
}

TEST(AnalyticDrive, EfficiencyByQuadrant) {
  DriveSpec s = Re40Drive(20);
  s.efficiency = 0.75;
  s.model_efficiency = 0.9;
  Drive drive(s);
  const double w = 100;
  const double M = drive.Step(0.1, w, 1e-3) * 0.9 / 0.75;
  EXPECT_NEAR(M, drive.state().torque, kExact);
  const double B = drive.Step(-0.1, w, 1e-3) * 0.9 * 0.75;
  EXPECT_NEAR(B, drive.state().torque, kExact);
}

TEST(AnalyticDrive, ServoSpeedAndTorqueLimits) {
  DriveSpec s;
  s.motor.kind = MotorKind::kServo;
  s.motor.servo_torque = 1.274;
  s.motor.servo_speed = 5;
  EXPECT_EQ(CheckDriveSpec(s), "");
  Drive drive(s);
  EXPECT_NEAR(drive.Step(3, 0, 1e-3), 1.274, kExact);
  EXPECT_EQ(drive.state().limit, DriveLimit::kCurrent);
  EXPECT_NEAR(drive.Step(3, 2.5, 1e-3), 0.637, kExact);
  EXPECT_EQ(drive.state().limit, DriveLimit::kVoltage);
  EXPECT_NEAR(drive.Step(-3, 2.5, 1e-3), -1.274, kExact);
  EXPECT_NEAR(drive.Step(3, 6, 1e-3), 0, kExact);
}

// The two-node model (winding C_w = tau_w / Rth1, housing C_h = tau_m /
// Rth2) under a constant current, at rest, from ambient: the linear system
// with R(T) = R25 (1 + alpha (T - 25)), solved in closed form.
TEST(AnalyticDrive, ThermalStepResponse) {
  const double I = 6, Ta = 25, dt = 1e-3;
  Drive drive(Re40Drive(20));
  const MotorSpec& m = drive.spec().motor;
  const double Cw = m.tau_w / m.Rth1, Ch = m.tau_m / m.Rth2;
  const double Pa = m.R25 * (1 + kCopperAlpha * (Ta - 25)) * I * I;
  const double beta = m.R25 * kCopperAlpha * I * I;
  // x' = A x + b, x = (T_w - Ta, T_h - Ta)
  const double a11 = (beta - 1 / m.Rth1) / Cw, a12 = 1 / (m.Rth1 * Cw);
  const double a21 = 1 / (m.Rth1 * Ch), a22 = -(1 / m.Rth1 + 1 / m.Rth2) / Ch;
  const double b1 = Pa / Cw;
  const double det = a11 * a22 - a12 * a21;
  const double xs1 = -(a22 * b1) / det;
  const double tr = a11 + a22;
  const double disc = std::sqrt(tr * tr / 4 - det);
  const double l1 = tr / 2 + disc, l2 = tr / 2 - disc;  // l2 < l1 < 0
  // x1(t) = xs1 + c1 e^{l1 t} + c2 e^{l2 t}; x1(0) = 0, x1'(0) = b1
  const double c2 = (b1 + l1 * xs1) / (l2 - l1);
  const double c1 = -xs1 - c2;
  // the steady state is T_a + P (Rth1 + Rth2), P at that temperature
  const double Tss = Ta + xs1;
  EXPECT_NEAR(Tss, SteadyWindingTemperature(m, Ta, I), kRoundoff);
  EXPECT_NEAR(Tss, Ta + drive.Resistance(Tss) * I * I * (m.Rth1 + m.Rth2),
              kRoundoff);
  // the time constants: a fast one near tau_w, a slow one near tau_m
  EXPECT_GT(-1 / l2, 0.5 * m.tau_w);
  EXPECT_LT(-1 / l2, m.tau_w);
  EXPECT_GT(-1 / l1, m.tau_m);
  double worst = 0;
  const double end = 8 * (-1 / l1);
  const double torque = m.kM * I;
  double t = 0;
  for (; t < end; t += dt) {
    drive.Step(torque, 0, dt);
    const double tt = t + dt;
    const double T = Ta + xs1 + c1 * std::exp(l1 * tt) + c2 * std::exp(l2 * tt);
    worst = std::max(worst, std::fabs(drive.state().T_w - T));
  }
  EXPECT_NEAR(drive.state().current, I, kExact);
  EXPECT_LT(worst, kThermal);
  EXPECT_NEAR(drive.state().T_w, Tss, kSettled * xs1);
  EXPECT_NEAR(drive.state().T_h, Ta + drive.Resistance(Tss) * I * I * m.Rth2,
              kSettled * xs1);
}

}  // namespace
}  // namespace kubir
