#include "analytic/drive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kubir {

namespace {

// the friction's sign, smoothed over kFrictionSpeed
double FrictionSign(double w) {
  return std::clamp(w / kFrictionSpeed, -1.0, 1.0);
}

bool Positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

std::string CheckDriveSpec(const DriveSpec& s) {
  const MotorSpec& m = s.motor;
  auto positive = [](const char* what, double v) -> std::string {
    if (Positive(v)) return "";
    return std::string(what) + " " +
           (std::isnan(v) ? std::string("NaN") : std::to_string(v)) +
           ": must be a positive number";
  };
  std::string e;
  auto check = [&](const char* what, double v) {
    if (e.empty()) e = positive(what, v);
  };
  if (m.kind == MotorKind::kServo) {
    check("servo_torque", m.servo_torque);
    check("servo_speed", m.servo_speed);
  } else {
    check("kM", m.kM);
    check("kn", m.kn);
    check("resistance", m.R25);
    check("rotor inertia", m.J);
    check("Rth1", m.Rth1);
    check("Rth2", m.Rth2);
    check("tau_w", m.tau_w);
    check("tau_m", m.tau_m);
    check("T_max", m.T_max);
    check("supply_voltage", s.supply_voltage);
    check("current_limit", s.current_limit);
    if (e.empty() && !(std::isfinite(m.I0) && m.I0 >= 0))
      e = "I0 " + std::to_string(m.I0) + ": must be a number >= 0";
    if (e.empty() && !std::isfinite(s.ambient)) e = "ambient: must be a number";
  }
  check("ratio", s.ratio);
  if (e.empty() && !(Positive(s.efficiency) && s.efficiency <= 1))
    e = "efficiency " + std::to_string(s.efficiency) + ": must be in (0, 1]";
  if (e.empty() && !(Positive(s.model_efficiency) && s.model_efficiency <= 1))
    e = "model_efficiency " + std::to_string(s.model_efficiency) +
        ": must be in (0, 1]";
  return e;
}

Drive::Drive(const DriveSpec& spec) : spec_(spec) {
  const MotorSpec& m = spec_.motor;
  if (m.kind == MotorKind::kDc) {
    kw_ = m.kn * kRpmToRadS;
    C_w_ = m.tau_w / m.Rth1;
    C_h_ = m.tau_m / m.Rth2;
    friction_ = m.kM * m.I0;
  }
  state_.T_w = state_.T_h = spec_.ambient;
}

double Drive::Resistance(double T) const {
  return spec_.motor.R25 * (1 + kCopperAlpha * (T - kResistanceRefTemp));
}

void Drive::SetTemperatures(double T_w, double T_h) {
  state_.T_w = T_w;
  state_.T_h = T_h;
}

void Drive::CurrentRange(double w, double* lo, double* hi, double* v_lo,
                         double* v_hi) const {
  const double R = Resistance(state_.T_w);
  const double e = w / kw_;
  *v_hi = (spec_.supply_voltage - e) / R;  // the motoring line (w > 0)
  *v_lo = (-spec_.supply_voltage - e) / R;
  *hi = std::min(spec_.current_limit, *v_hi);
  *lo = std::max(-spec_.current_limit, *v_lo);
}

DriveLimits Drive::LimitsAt(double w) const {
  const MotorSpec& m = spec_.motor;
  DriveLimits l;
  if (m.kind == MotorKind::kServo) {
    const double fall = std::max(0.0, 1 - std::fabs(w) / m.servo_speed);
    l.torque_max = w > 0 ? m.servo_torque * fall : m.servo_torque;
    l.torque_min = w < 0 ? -m.servo_torque * fall : -m.servo_torque;
    l.command_max = l.torque_max;
    l.command_min = l.torque_min;
    l.no_load_speed = m.servo_speed;
    l.current_limit_torque = m.servo_torque;
    return l;
  }
  double lo, hi, v_lo, v_hi;
  CurrentRange(w, &lo, &hi, &v_lo, &v_hi);
  if (lo > hi) lo = hi;  // beyond the braking line: the bridge at full
  const double f = friction_ * FrictionSign(w);
  l.torque_max = m.kM * hi - f;
  l.torque_min = m.kM * lo - f;
  l.command_max = m.kM * hi;
  l.command_min = m.kM * lo;
  // n0: the speed at which the motoring line's current is I0 (the shaft
  // torque kM I - kM I0 is zero), at the present resistance
  l.no_load_speed =
      kw_ * (spec_.supply_voltage - Resistance(state_.T_w) * m.I0);
  l.current_limit_torque = m.kM * spec_.current_limit;
  return l;
}

double Drive::Step(double torque_cmd, double w, double dt) {
  const MotorSpec& m = spec_.motor;
  DriveState& s = state_;
  s.speed = w;
  double M;
  if (m.kind == MotorKind::kServo) {
    const DriveLimits l = LimitsAt(w);
    M = std::clamp(torque_cmd, l.torque_min, l.torque_max);
    s.limit = M == torque_cmd ? DriveLimit::kNone
              : (M == m.servo_torque || M == -m.servo_torque)
                  ? DriveLimit::kCurrent
                  : DriveLimit::kVoltage;
    s.current = s.voltage = s.power = 0;
  } else {
    const double R = Resistance(s.T_w);
    double lo, hi, v_lo, v_hi;
    CurrentRange(w, &lo, &hi, &v_lo, &v_hi);
    const double want = torque_cmd / m.kM;
    double I = want;
    s.limit = DriveLimit::kNone;
    if (lo > hi) {
      // driven beyond the braking line: full reverse voltage, and the
      // current still exceeds the limit
      I = hi;
      s.limit = DriveLimit::kVoltage;
    } else if (want > hi) {
      I = hi;
      s.limit = hi == v_hi ? DriveLimit::kVoltage : DriveLimit::kCurrent;
    } else if (want < lo) {
      I = lo;
      s.limit = lo == v_lo ? DriveLimit::kVoltage : DriveLimit::kCurrent;
    }
    s.current = I;
    s.voltage = R * I + w / kw_;
    s.power = s.voltage * I;
    M = m.kM * I - friction_ * FrictionSign(w);
    // the winding and the housing over dt (explicit Euler: dt is 1e-3 of
    // the fastest thermal time constant)
    const double P = R * I * I;
    const double q_wh = (s.T_w - s.T_h) / m.Rth1;
    const double q_ha = (s.T_h - spec_.ambient) / m.Rth2;
    s.T_w += dt * (P - q_wh) / C_w_;
    s.T_h += dt * (q_wh - q_ha) / C_h_;
  }
  s.torque = M;
  const double eta = spec_.efficiency;
  s.output = M * w >= 0 ? M * eta / spec_.model_efficiency
                        : M / (eta * spec_.model_efficiency);
  return s.output;
}

double NoLoadSpeedRpm(const MotorSpec& m, double U) {
  return m.kn * (U - m.R25 * m.I0);
}

double SteadyWindingTemperature(const MotorSpec& m, double ambient, double I) {
  const double k = (m.Rth1 + m.Rth2) * m.R25 * I * I;
  const double den = 1 - k * kCopperAlpha;
  if (den <= 0) return std::numeric_limits<double>::infinity();
  return (ambient + k * (1 - kCopperAlpha * kResistanceRefTemp)) / den;
}

}  // namespace kubir
