// The robot's drives on a compiled model (issue 25): reads each actuator's
// drive data (numeric drive/<actuator>, text drive_motor/<actuator>, the
// catalogue numerics motor/<name>, all written by scripts/gen_model.py),
// applies the scenario's drive overrides and the catalogue rotor inertia to
// the model, and passes the controller's motor torque through the drive
// every physics step (the only writer of ctrl after the controller).
// The math is src/analytic/drive.h; this file only maps it onto mjModel /
// mjData.
#ifndef KUBIR_SIM_DRIVE_MODEL_H_
#define KUBIR_SIM_DRIVE_MODEL_H_

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "analytic/drive.h"
#include "sim/model_overrides.h"

namespace kubir {

enum class DriveMode { kIdeal, kDcMotor };

// `drive_overrides.<group>.motor_constants`: the motor's figures changed one
// by one (units of MotorSpec, SI; NaN: the catalogue motor's). For the
// windings MOTORS.md leaves unknown (the RE 35 15 V, the 12 V arm motor).
// The speed is given as kn or as the no-load speed n0 [rpm] at the motor's
// nominal voltage (kn = n0 / (U - R I0)); both only when they agree.
struct MotorConstants {
  double kM = NAN, kn = NAN, n0 = NAN, R25 = NAN, I0 = NAN, J = NAN;
  double Rth1 = NAN, Rth2 = NAN, tau_w = NAN, tau_m = NAN, T_max = NAN;
  double nominal_torque = NAN;

  // true when any constant is given
  bool Any() const {
    for (double v : {kM, kn, n0, R25, I0, J, Rth1, Rth2, tau_w, tau_m, T_max,
                     nominal_torque})
      if (!std::isnan(v)) return true;
    return false;
  }
};

// n0 and kn, both given, agree within this share of n0: catalogues print
// both to 3-4 digits and n0 differs from kn (U - R I0) by up to 0.3 %
// (RE 40 148867: 7580 printed, 7595 computed)
constexpr double kNoLoadSpeedAgreement = 0.01;

// one entry of the scenario's `drive_overrides`: a motor group (the groups
// of model_overrides: "knee", "leg", "screw", an actuator's name, ...) and
// what changes on each of its drives; 0 / "": the model's
struct DriveOverride {
  std::string group;
  std::string motor;          // a catalogue motor (model/motors.csv) by name
  double supply_voltage = 0;  // [V]
  double current_limit = 0;   // [A]
  double gearhead = 0;        // gearhead ratio
  double screw_lead = 0;      // [m]
  MotorConstants constants;
  // the whole reduction's efficiency (gearhead x reducer, or gearhead x
  // screw), in (0, 1]
  double efficiency = 0;
  // the RV / Harmonic Drive reducer's input-speed limit [rpm] (its input:
  // the motor speed / the gearhead ratio), in place of the model's; counted
  // as an overload
  double reducer_max_input_speed = 0;
  int line = 0;
  // the line of each key (0: not given), for messages
  int motor_line = 0, gearhead_line = 0, screw_lead_line = 0;
  int constants_line = 0, reducer_line = 0, no_load_speed_line = 0;
};

struct DriveConfig {
  // `drives`: the key's value; `given` false: the scenario has no key (the
  // default: dc_motor on a model with drive data, ideal on one without)
  DriveMode mode = DriveMode::kDcMotor;
  bool given = false;
  int line = 0;
  std::vector<DriveOverride> overrides;
};

// one actuator's drive, its data and what a run counts on it
struct ActuatorDrive {
  std::string name;   // the actuator's
  std::string motor;  // catalogue name
  int actuator = -1;
  int dof = -1;      // the transmission joint's dof (hinge or screw slide)
  double ratio = 1;  // motor rad per dof unit (gear / model_efficiency)
  double gear = 1;   // actuator_gear after the overrides
  double gearhead = 0, screw_lead = 0;
  double rated_torque = 0;  // the catalogue motor's continuous torque [N m]
  double stage_torque_factor = 0, stage_torque_rating = 0;     // gearhead
  double feed_force_intermittent = 0, axial_load_dynamic = 0;  // screw [N]
  double max_input_speed = 0;  // [rad/s], 0: none
  // the RV / Harmonic Drive reducer's input-speed limit [rad/s] (the model's,
  // or drive_overrides'), 0: no such reducer
  double reducer_max_input_speed = 0;
  double no_load_speed = 0;  // at the supply, R at 25 C [rad/s]
  Drive drive;

  // over the steps of a run
  std::int64_t steps = 0, at_voltage = 0, at_current = 0;
  std::int64_t over_feed = 0, over_axial = 0, over_stage = 0, over_input = 0;
  std::int64_t over_reducer_input = 0;
  double peak_speed = 0;        // |motor speed| [rad/s]
  double sum_torque2 = 0;       // of the shaft torque [N^2 m^2]
  double peak_temperature = 0;  // winding [C]
  double energy = 0;            // drawn from the supply, U I > 0 [J]
  double net_energy = 0;        // drawn minus regenerated [J]
  double first_voltage = -1, first_current = -1;  // time [s], < 0 never
  // |speed| / no-load speed in kSpeedBin bins up to kSpeedBins (p95)
  std::vector<std::uint32_t> speed_bins;
};

constexpr double kSpeedBin = 1e-3;
constexpr int kSpeedBins = 4000;

// the drive data's field counts (scripts/gen_model.py MOTOR_FIELDS,
// DRIVE_FIELDS)
constexpr int kMotorFields = 16;
constexpr int kDriveFields = 14;

// true when the model carries drive data (numeric drive/<name> for an
// actuator)
bool HasDriveData(const mjModel* m);

// true when `c` runs the model's drives: `drives: dc_motor`, or no `drives`
// key on a model with drive data
bool DrivesModeled(const mjModel* m, const DriveConfig& c);

// per actuator, 1 where `o` (model_overrides) sets the screw lead: the
// `screw_lead_set` of SetUpDrives
std::vector<char> ScrewLeadsSet(const mjModel* m, const ModelOverrides& o);

// The motors of the model's catalogue, "A, B, ..." (for messages).
std::string KnownMotors(const mjModel* m);

// The catalogue motor `name` of the model; false when it has none.
bool FindMotor(const mjModel* m, const std::string& name, MotorSpec* out);

// Sets up a drive for every actuator (dc_motor): applies `c`'s overrides
// (gearhead and lead rescale gear and armature), puts the catalogue rotor
// inertia into the armature (J N^2 in place of the generator's assumed
// rotor), widens the ctrlrange to what the drive can give, then
// mj_setConst. Throws kubir::Error "origin:line: 'drive_overrides.<group>
// .<key>': ..." for an unknown group or motor, a key the actuator cannot
// take (a lead on a direct drive), an actuator in two entries, a bad value,
// or a model without drive data. `screw_lead_set` marks actuators whose lead
// model_overrides already changed (a second lead is an error).
std::vector<ActuatorDrive> SetUpDrives(mjModel* m, const DriveConfig& c,
                                       const std::string& origin,
                                       const std::vector<char>& screw_lead_set);

// One physics step: every drive turns the controller's ctrl (motor torque)
// into what it gives at the present speed, written back into ctrl; the run's
// counts. No allocation.
void StepDrives(mjData* d, std::vector<ActuatorDrive>* drives, double dt);

// the nearest-rank 95th percentile of |speed| / no-load speed (bin edge)
double SpeedP95(const ActuatorDrive& a);

}  // namespace kubir

#endif  // KUBIR_SIM_DRIVE_MODEL_H_
