// Motor load of a ball-screw joint (thesis §4.1, eq 4.4, Table 2.1;
// docs/ERRATA.md E10). Pure math: no MuJoCo.
#ifndef KUBIR_ANALYTIC_MOTOR_LOAD_H_
#define KUBIR_ANALYTIC_MOTOR_LOAD_H_

namespace kubir::motor_load {

// Rated motor torques of Table 2.1 [N m]
inline constexpr double kRatedThigh = 0.077;      // 15 V, 90 W
inline constexpr double kRatedKneeAnkle = 0.181;  // 24 V, 150 W

struct ScrewDrive {
  double lead = 0.002;      // l_b: ball-screw lead [m/rev]
  double efficiency = 0.9;  // eta: ball-screw efficiency
  // A: motor -> screw reduction; the 5.8:1 gearhead means A = 1/5.8
  // (E10: A = 5.8 would be 34x too large)
  double reduction = 1.0 / 5.8;
  // gearhead efficiency: not in the thesis (E10), default 1
  double gearhead_efficiency = 1.0;
};

// eq 4.4: tau_motor = F l_b / (2 pi eta) * A  (divided by the gearhead
// efficiency); 1000 N -> 0.0609789 N m with the defaults
double MotorTorque(const ScrewDrive& s, double screw_force);

// inverse of eq 4.4: the screw force a motor torque holds
double ScrewForceAtMotorTorque(const ScrewDrive& s, double motor_torque);

// |tau_motor(F)| / rated: > 1 means the motor is over its rating
double LoadRatio(const ScrewDrive& s, double screw_force, double rated_torque);

}  // namespace kubir::motor_load

#endif  // KUBIR_ANALYTIC_MOTOR_LOAD_H_
