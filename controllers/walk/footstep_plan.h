// The walk's footstep plan as data: where each foot lands, how high it
// swings and how long each support phase lasts. Made from the scenario's
// step parameters (a straight or turning walk) or given as an explicit list
// (`gait.footsteps`, scenarios/README.md); replanned from a footstep on while
// walking. The pattern generators (pattern_generator.h) turn it into motion.
// Plain Eigen, no MuJoCo: unit-tested in tests/walk_footstep_plan_test.cc.
#ifndef KUBIR_CONTROLLERS_WALK_FOOTSTEP_PLAN_H_
#define KUBIR_CONTROLLERS_WALK_FOOTSTEP_PLAN_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "side.h"

namespace kubir {
class Params;  // params.h
}

namespace kubir::walk {

// a flat foot on the ground: sole point (x, y) and heading
struct Footprint {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double yaw = 0;
};

// One step: a double support (the COM moves over the foot that stays), then
// a single support in which `side` swings to `pose`.
struct PlannedStep {
  Side side = Side::kRight;  // the swing foot
  Footprint pose;            // where its sole point lands (world frame)
  double height = 0.04;      // sole lift at mid-swing [m]
  double ss_time = 0.5;      // single support (the swing) [s]
  double ds_time = 1.2;      // double support before the swing [s]
};

// the regular walk of the scenario's step parameters
struct StepParams {
  int steps = 10;              // swing phases before the closing step
  double step_length = 0.2;    // footprint spacing along the path [m]
  double step_width = 0.20;    // lateral distance between the footprints [m]
  double swing_height = 0.04;  // sole lift at mid-swing [m]
  double ss_time = 0.5;        // single support [s]
  double ds_time = 1.2;        // double support (COM transfer) [s]
  double turn = 0;             // heading change per step [rad]
  bool first_swing_right = true;
};

// gait.swing_height, gait.single_support_time, gait.double_support_time
void ReadStepTiming(const Params& p, StepParams* st);
// the regular walk: gait.steps, step_length, step_width, turn_deg,
// first_swing
void ReadRegularWalk(const Params& p, StepParams* st);
// gait.first_swing: the foot that swings first ("right" by default)
Side ReadFirstSwing(const Params& p);
// gait.footsteps: a list of maps (flattened to gait.footsteps.<i>.<field>),
// poses in the start frame, lift and times by default st's;
// scenarios/README.md has the schema. Empty when not given.
std::vector<PlannedStep> ReadFootsteps(const Params& p, const StepParams& st);

class FootstepPlan {
 public:
  FootstepPlan() = default;
  // initial footprints, the time the first double support begins, the steps
  FootstepPlan(const Footprint initial[2], double walk_start,
               std::vector<PlannedStep> steps);

  // `p.steps` steps along a path that advances `step_length` along the
  // heading and turns `turn` per step, footprints +-step_width/2 off it,
  // then one closing step that brings the feet side by side
  static FootstepPlan FromParams(const StepParams& p,
                                 const Footprint initial[2], double walk_start);

  // keeps steps [0, from) and their times; the steps from `from` on become
  // `new_steps`. Returns false (and changes nothing) when from is outside
  // [0, size()].
  bool Replan(int from, const std::vector<PlannedStep>& new_steps);

  // Step i's foot came down at `measured`: that becomes its pose, and every
  // later step moves by the landing error's component along the landed
  // foot's heading (the step lengths are kept; the lateral places stay, so
  // a sideways landing error does not carry on). Times are kept. Returns
  // false (and changes nothing) when i is outside [0, size()).
  bool Land(int i, const Footprint& measured);

  int size() const { return static_cast<int>(steps_.size()); }
  const std::vector<PlannedStep>& steps() const { return steps_; }
  const PlannedStep& step(int i) const { return steps_[i]; }
  const Footprint& initial(Side s) const { return initial_[Index(s)]; }

  // where foot s stands before step i (i = size(): after the last step)
  Footprint FootBefore(int i, Side s) const;

  // planned times: step i's double support starts at DoubleStart(i), its
  // single support at SingleStart(i) and ends at SingleEnd(i);
  // DoubleStart(size()) is the end of the last step
  double walk_start() const { return walk_start_; }
  double DoubleStart(int i) const { return t_[i]; }
  double SingleStart(int i) const { return t_[i] + steps_[i].ds_time; }
  double SingleEnd(int i) const { return t_[i + 1]; }
  double end_time() const { return t_.back(); }

  // "" when every step is usable, else what is wrong, naming the step
  // (its index also in *bad_step)
  std::string Check(int* bad_step = nullptr) const;

 private:
  void Retime();

  Footprint initial_[2];
  double walk_start_ = 0;
  std::vector<PlannedStep> steps_;
  std::vector<double> t_{0.0};  // DoubleStart(i), i = 0..size()
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_FOOTSTEP_PLAN_H_
