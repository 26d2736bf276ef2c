// Walking on a velocity command (`gait.command`, scenarios/README.md): a
// schedule of commanded body velocities (forward, lateral, yaw rate; held or
// ramped) and the footsteps that realise the command in force, like a
// joystick. The walk controller asks for the next footsteps at each lift-off,
// assuming the command then in force holds; a zero command brings the feet
// side by side and ends the plan (the robot stands). Plain Eigen, no MuJoCo:
// unit-tested in tests/walk_velocity_command_test.cc.
#ifndef KUBIR_CONTROLLERS_WALK_VELOCITY_COMMAND_H_
#define KUBIR_CONTROLLERS_WALK_VELOCITY_COMMAND_H_

#include <string>
#include <vector>

#include "footstep_plan.h"
#include "side.h"

namespace kubir {
class Params;  // params.h
}

namespace kubir::walk {

// a body velocity in the robot's heading frame
struct VelocityCommand {
  double vx = 0;  // forward [m/s]
  double vy = 0;  // to the left [m/s]
  double wz = 0;  // yaw rate, counter-clockwise [rad/s]

  bool IsZero() const { return vx == 0 && vy == 0 && wz == 0; }
};

// one item of the schedule: from time t the command moves from the one in
// force at t to `v`, linearly over `ramp` seconds (0: at once)
struct CommandPoint {
  double t = 0;
  VelocityCommand v;
  double ramp = 0;
};

// The command as a function of time: zero before the first item, the last
// item's command after it.
class CommandSchedule {
 public:
  CommandSchedule() = default;
  explicit CommandSchedule(std::vector<CommandPoint> points);

  // "" when usable, else what is wrong, naming the item (index in *bad)
  static std::string Check(const std::vector<CommandPoint>& points,
                           int* bad = nullptr);

  VelocityCommand At(double t) const;
  bool empty() const { return points_.empty(); }
  const std::vector<CommandPoint>& points() const { return points_; }

 private:
  std::vector<CommandPoint> points_;
  std::vector<VelocityCommand> from_;  // the command in force at points_[i].t
};

// How footsteps follow the command (`gait.*` of scenarios/README.md).
struct CommandStepParams {
  // lateral distance of the feet standing (the plan's) [m]
  double step_width = StepParams().step_width;
  double max_forward = 0.3;    // step ahead of the stance foot, at most [m]
  double max_backward = 0.15;  // step behind the stance foot, at most [m]
  double max_side = 0.1;       // side step beyond step_width, at most [m]
  double max_turn = 0.349;     // heading change against the stance, [rad]
  // least gap between the two soles: the swing foot lands within a few
  // millimetres of its target [m]
  double clearance = 0.01;
  double swing_height = 0.04;  // [m]
  double ss_time = 0.5;        // single support [s]
  double ds_time = 1.2;        // double support [s]
  // footsteps planned at least this far past the lift-off (the preview
  // generator's horizon; 0 for the cubic gait) [s]
  double lookahead_time = 0;
  // the sole box in the foot frame (origin at the sole point): its centre
  // ahead of the sole point, its half length and half width [m]
  double sole_centre_x = 0.04;
  double sole_half_length = 0.13;
  double sole_half_width = 0.08;
};

// gait.command: a list of maps (flattened to gait.command.<i>.<field>), the
// commanded velocities in time (scenarios/README.md); empty when not given
std::vector<CommandPoint> ReadCommandPoints(const Params& p);
// the command's stepping limits (gait.step_width, max_step_length,
// max_back_step, max_side_step, max_turn_deg, sole_clearance); lift and
// times from the walk's `st`
CommandStepParams ReadCommandStepParams(const Params& p, const StepParams& st);

class CommandStepper {
 public:
  explicit CommandStepper(const CommandStepParams& p) : p_(p) {}

  // The step that swings `swing` from feet[] (footprints, [Index(side)])
  // under command v: the body frame the stance foot stands in moves by the
  // command over one step (double + single support); the lateral and the
  // turning part are taken by the leading foot only (the left one for a
  // side step or a turn to the left), at twice the rate, and the trailing
  // foot comes back to the standing width, parallel: the inner foot of a
  // turn or a side step never crosses the other. Each part is clamped to
  // its limit, then the whole step is shortened until the soles keep
  // `clearance` apart.
  PlannedStep Next(const Footprint feet[2], Side swing,
                   const VelocityCommand& v) const;

  // the step that sets `swing` beside the stance foot at the standing width;
  // false when it is there already (within the tolerances below)
  bool Closing(const Footprint feet[2], Side swing, PlannedStep* out) const;

  // The footsteps from feet[] on, the next swing `swing`: for a non-zero
  // command enough steps to reach lookahead_time past the lift-off (at
  // least one), then the closing step; for a zero command the closing step
  // alone, or none when the feet stand side by side.
  std::vector<PlannedStep> Plan(const Footprint feet[2], Side swing,
                                const VelocityCommand& v) const;

  // which foot a walk from standing lifts first under v: the leading foot
  // of a turn, else of a side step, else `fallback`
  static Side FirstSwing(const VelocityCommand& v, Side fallback);

  // true when the two soles of these footprints keep `clearance` apart
  bool SolesClear(const Footprint& a, const Footprint& b) const;

  const CommandStepParams& params() const { return p_; }

 private:
  Footprint Nominal(const Footprint& stance, Side swing, double dx, double dy,
                    double dyaw) const;

  CommandStepParams p_;
};

// the feet count as side by side within these (no closing step): a
// landing misses its target by millimetres, a smaller step is not worth it
constexpr double kStandPosTolerance = 0.005;  // [m]
constexpr double kStandYawTolerance = 0.01;   // [rad]

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_VELOCITY_COMMAND_H_
