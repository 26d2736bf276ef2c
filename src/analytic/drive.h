// The drive of one actuator: DC motor (or RC servo), reduction, four-quadrant
// amplifier and the two-node winding/housing thermal model of
// ../shared/spec/MOTORS.md §6. Pure math: no MuJoCo here (src/sim/drive_model
// reads the data from the model and applies the drive to ctrl).
//
// Units: SI throughout (N m, A, V, ohm, rad/s, kg m^2, K/W, s, deg C).
// Speeds and torques are at the motor shaft. The controller commands motor
// torque, i.e. current I* = torque / kM; the drive gives the current the
// amplifier can drive at the present speed and winding temperature:
//   back-EMF  e = w / kw  (kw = kn in rad/s per V)
//   voltage   -U_s <= R(T_w) I + e <= U_s  (the inductance is neglected: L/R
//             of the RE 40 is 0.27 ms, below the 1 ms step)
//   current   |I| <= I_lim
// and the shaft torque M = kM I - kM I0 s(w) (brush and bearing friction,
// s a sign smoothed over kFrictionSpeed). The two voltage bounds are the
// motoring line (current in the direction of motion, shrinking to 0 at the
// no-load speed) and the braking line (current against the motion, growing
// with speed): they differ in sign, so a fast motor can brake harder than it
// can drive.
#ifndef KUBIR_ANALYTIC_DRIVE_H_
#define KUBIR_ANALYTIC_DRIVE_H_

#include <string>

namespace kubir {

// copper's temperature coefficient of resistance [1/K] (MOTORS.md §6)
constexpr double kCopperAlpha = 0.0039;
// the catalogue's reference temperature of R [deg C]
constexpr double kResistanceRefTemp = 25.0;
// the friction torque's sign is smoothed over this motor speed [rad/s]
// (1 rad/s = 9.5 rpm: far below any speed that matters, wide enough that
// the friction does not chatter at rest with a 1 ms step)
constexpr double kFrictionSpeed = 1.0;

// rpm <-> rad/s
constexpr double kRpmToRadS = 3.14159265358979323846 / 30.0;

enum class MotorKind { kDc = 0, kServo = 1 };

// A motor as its catalogue gives it.
struct MotorSpec {
  std::string name;
  MotorKind kind = MotorKind::kDc;
  double nominal_voltage = 0;  // [V]
  double kM = 0;               // torque constant [N m / A]
  double kn = 0;               // speed constant [rpm / V]
  double R25 = 0;              // terminal resistance at 25 C [ohm]
  double I0 = 0;               // no-load current [A]
  double J = 0;                // rotor inertia [kg m^2]
  double Rth1 = 0;             // winding-housing [K/W]
  double Rth2 = 0;             // housing-ambient [K/W]
  double tau_w = 0;            // winding thermal time constant [s]
  double tau_m = 0;            // motor (housing) thermal time constant [s]
  double T_max = 0;            // max winding temperature [C]
  double nominal_torque = 0;   // max continuous torque [N m]
  double max_speed = 0;        // mechanical limit [rpm] (reported, no clamp)
  // RC servo (kind kServo): its torque at rest and its no-load speed; the
  // available torque falls linearly with speed in the motoring quadrants
  double servo_torque = 0;  // [N m]
  double servo_speed = 0;   // [rad/s]
};

// A drive: motor, amplifier, reduction, ambient.
struct DriveSpec {
  MotorSpec motor;
  double supply_voltage = 0;  // [V]
  double current_limit = 0;   // amplifier's peak current [A]
  double ambient = 25;        // [C]
  // motor rad per output unit (rad of the joint, or m of a screw)
  double ratio = 1;
  // reduction efficiency (gearhead x screw or reducer), and the efficiency
  // the model's gear already holds (the thesis's eq 4.4 puts 0.9 into the
  // screw gear); the output ctrl is the shaft torque times eta / eta_model
  // when the motor drives the load and 1 / (eta eta_model) when the load
  // drives the motor
  double efficiency = 1;
  double model_efficiency = 1;
};

// "" when `s` is usable, else what is wrong (a zero or negative resistance,
// voltage, constant, ratio; NaN anywhere; an efficiency outside (0, 1]).
std::string CheckDriveSpec(const DriveSpec& s);

enum class DriveLimit { kNone = 0, kCurrent = 1, kVoltage = 2 };

// What the drive can give at one motor speed, at the shaft [N m].
struct DriveLimits {
  double torque_max = 0;  // the largest shaft torque now (>= torque_min)
  double torque_min = 0;  // the most negative
  // the commanded torque range the drive passes (kM x the current range;
  // a command beyond it is cut) [N m]
  double command_max = 0, command_min = 0;
  double no_load_speed = 0;         // at the supply voltage [rad/s], > 0
  double current_limit_torque = 0;  // kM I_lim (servo: its torque) [N m]
};

// The state after one step.
struct DriveState {
  double speed = 0;    // motor speed [rad/s]
  double current = 0;  // [A]
  double voltage = 0;  // terminal voltage [V]
  double torque = 0;   // shaft torque [N m]
  double output = 0;   // in ctrl units (shaft torque x efficiency factor)
  double power = 0;    // electrical power U I [W] (< 0: regenerating)
  double T_w = 25, T_h = 25;  // winding, housing [C]
  DriveLimit limit = DriveLimit::kNone;
};

class Drive {
 public:
  Drive() = default;
  // spec must pass CheckDriveSpec; the thermal state starts at ambient
  explicit Drive(const DriveSpec& spec);

  // One step of dt [s]: the commanded shaft torque [N m] (what the
  // controller wrote into ctrl) at motor speed w [rad/s]. Returns the output
  // in ctrl units; the state holds the rest. Then integrates the winding and
  // housing temperature over dt with this step's Joule heat. No allocation.
  double Step(double torque_cmd, double w, double dt);

  // limits at motor speed w [rad/s] with the present winding temperature
  DriveLimits LimitsAt(double w) const;

  // terminal resistance at winding temperature T [C]
  double Resistance(double T) const;

  const DriveSpec& spec() const { return spec_; }
  const DriveState& state() const { return state_; }
  // the thermal state (a test starts it where it needs it)
  void SetTemperatures(double T_w, double T_h);

 private:
  // the current range [lo, hi] the voltage and current limits allow at w
  void CurrentRange(double w, double* lo, double* hi, double* v_lo,
                    double* v_hi) const;

  DriveSpec spec_;
  DriveState state_;
  double kw_ = 1;        // speed constant [rad/s per V]
  double C_w_ = 1;       // winding heat capacity [J/K]
  double C_h_ = 1;       // housing heat capacity [J/K]
  double friction_ = 0;  // kM I0 [N m]
};

// the no-load speed [rpm] of motor m at voltage U [V], R at 25 C: kn (U -
// R I0) (MOTORS.md §6: n0 = kn U - (dn/dM) kM I0, with kn kM = 30000 / pi)
double NoLoadSpeedRpm(const MotorSpec& m, double U);

// steady-state winding temperature under a constant current I [A] with R
// rising with temperature (MOTORS.md §6): T_a + P (R_th1 + R_th2), P at that
// temperature; +inf when no steady state exists (thermal runaway)
double SteadyWindingTemperature(const MotorSpec& m, double ambient, double I);

}  // namespace kubir

#endif  // KUBIR_ANALYTIC_DRIVE_H_
