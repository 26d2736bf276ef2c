// The walk's pattern-generator interface: from the footstep plan (and the
// measured state, when it replans) the reference motion at a time t: COM
// ground point with its rate and acceleration, the reference ZMP, pelvis
// height and heading, both sole poses and the planned phase. The controller
// takes every derivative from here (no finite differences of the plan).
// The generators themselves sit above this interface; generators.h makes
// one by name (cubic: gait.h, preview: preview_gait.h). Plain Eigen, no
// MuJoCo.
#ifndef KUBIR_CONTROLLERS_WALK_PATTERN_GENERATOR_H_
#define KUBIR_CONTROLLERS_WALK_PATTERN_GENERATOR_H_

#include <Eigen/Core>
#include <memory>
#include <string>

#include "footstep_plan.h"
#include "side.h"

namespace kubir {
class Params;  // params.h
}

namespace kubir::walk {

constexpr double kGravity = 9.81;

enum class PhaseKind { kStart, kDouble, kSingle, kStop };

// the log's phase names: start, double, single_left / single_right (the
// stance foot), stop
const char* PhaseName(PhaseKind kind, Side stance);

// timing and shape of the motion around the footsteps (`gait.*`)
struct GeneratorParams {
  double start_hold = 0.3;      // hold the initial pose [s]
  double start_time = 1.0;      // lower the pelvis to walking height [s]
  double stop_time = 0.8;       // final COM transfer to the midpoint [s]
  double pelvis_drop = 0.03;    // pelvis lowered from the initial pose [m]
  double com_shift = 1.0;       // 1: COM over the support foot centre
  double foot_centre_x = 0.04;  // foot centre ahead of the sole point [m]
  // swing timing: horizontal motion within [lift, 1 - lift] of the swing
  double swing_lift_frac = 0.05;
  // sagittal COM overshoot of the support-foot centre (0 = static gait):
  // fraction of the step the COM runs ahead in single support
  double ss_com_advance = 0.0;
  // double-support COM transfer: two Hermite segments of constant
  // acceleration (true) or one eq 5.19 segment (false)
  bool ds_hermite2 = true;
  // preview generator (preview_control.h): horizon, ZMP error and jerk
  // increment weights (hrpsys-base: 1.6 s, 1, 1e-6)
  double preview_time = 1.6;
  double preview_q = 1.0;
  double preview_r = 1e-6;

  // the first double support begins after the start phase
  double walk_start() const { return start_hold + start_time; }
};

// gait.start_hold ... gait.com_profile, and the preview generator's
// gait.preview_* when `generator` is "preview"
GeneratorParams ReadGeneratorParams(const Params& p,
                                    const std::string& generator);

// the robot as the walk begins (world frame)
struct GeneratorStart {
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  // COM ground point
  double com_height = 1.0;  // COM above the soles: the pendulum length [m]
  double pelvis_z = 0;      // pelvis height
  double sole_z = 0;        // sole points' height (the floor)
  double dt = 0.001;        // control step (the preview servo's sample) [s]
};

// the robot's measured state, for generators that replan from it
struct MeasuredState {
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_vel = Eigen::Vector2d::Zero();
  // true: the generator restarts from this state where it can (the
  // preview generator; the cubic gait ignores it): its COM from com,
  // com_vel, its ZMP (reference and cart) from zmp, the measured one, at the
  // touchdown of step `from` (step adjustment's re-base, step_adjust.h)
  bool rebase = false;
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
};

// the reference motion at one instant (world frame)
struct Reference {
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  // COM ground point
  Eigen::Vector2d com_vel = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_acc = Eigen::Vector2d::Zero();
  // the ZMP of the reference COM motion (cart-table / pendulum relation
  // p = c - c'' z_c / g)
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  double pelvis_z = 0;      // pelvis height
  double yaw = 0;           // pelvis heading
  Eigen::Vector3d foot[2];  // sole points, [Index(side)]
  // the ground's normal under each sole (+z on the flat floor; set by the
  // terrain wrapper, terrain_steps.h): the sole is turned onto it
  Eigen::Vector3d foot_normal[2] = {Eigen::Vector3d::UnitZ(),
                                    Eigen::Vector3d::UnitZ()};
  double foot_yaw[2] = {0, 0};
  PhaseKind kind = PhaseKind::kStart;
  // single support: the stance foot; double support: the foot the COM moves
  // over (the next stance)
  Side stance = Side::kLeft;
  int step = -1;       // footstep index (-1 start, plan size in the stop)
  double swing_s = 0;  // single support progress 0..1

  bool single_support() const { return kind == PhaseKind::kSingle; }
  // the plan's support (side.h Support answers which foot)
  Support support() const { return {single_support(), stance}; }
};

class PatternGenerator {
 public:
  virtual ~PatternGenerator() = default;
  virtual const char* name() const = 0;
  // plans the whole walk: start, the plan's steps, stop
  virtual void Plan(const FootstepPlan& plan, const GeneratorStart& start) = 0;
  // the plan changed from step `from` on (FootstepPlan::Replan) while the
  // robot is at `now`; the motion before step `from` stays as it was
  virtual void Replan(const FootstepPlan& plan, int from,
                      const MeasuredState& now) = 0;
  // the reference at plan time t; t does not decrease between calls
  virtual void Sample(double t, Reference* out) = 0;
  // the end of the stop phase
  virtual double end_time() const = 0;
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_PATTERN_GENERATOR_H_
