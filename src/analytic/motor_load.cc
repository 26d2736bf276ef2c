#include "analytic/motor_load.h"

#include <cmath>

namespace kubir::motor_load {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
}  // namespace

double MotorTorque(const ScrewDrive& s, double screw_force) {
  // eq 4.4 with A = 1/5.8 (docs/ERRATA.md E10), optional gearhead efficiency
  return screw_force * s.lead / (kTwoPi * s.efficiency) * s.reduction /
         s.gearhead_efficiency;
}

double ScrewForceAtMotorTorque(const ScrewDrive& s, double motor_torque) {
  return motor_torque / MotorTorque(s, 1.0);
}

double LoadRatio(const ScrewDrive& s, double screw_force, double rated_torque) {
  return std::abs(MotorTorque(s, screw_force)) / rated_torque;
}

}  // namespace kubir::motor_load
