// Step adjustment (docs/WALKING.md, "Push recovery"): when the measured
// capture point leaves a region around the reference's, the landing of the
// step being swung (or about to be) moves by the capture-point error
// carried to its touchdown, e exp(w T), so the capture point ends where the
// plan had it relative to the new support foot (the pendulum's capture
// point diverges from the ZMP as exp(w t)). The landing is kept inside what the
// legs reach without crossing or touching each other: along the stance foot's
// heading within [-max_backward, max_forward], to the swing side at least
// min_width (the feet are 0.16 m wide) and at most max_width, and within
// max_reach. A push towards the stance side cannot be caught by the swing
// foot (no cross-over): its landing stops at min_width beside the stance
// foot, a short step, and the next step of the other leg, adjusted in its
// turn, goes wide. Later steps move by the move's part along the heading
// (the step lengths kept, as FootstepPlan::Land does for landing errors)
// and keep their lateral places (the path); the plan's last step (the
// closing one) keeps its place beside the step before it.
// Plain Eigen, no MuJoCo: tests/walk_step_adjust_test.cc.
#ifndef KUBIR_CONTROLLERS_WALK_STEP_ADJUST_H_
#define KUBIR_CONTROLLERS_WALK_STEP_ADJUST_H_

#include <Eigen/Core>

#include "footstep_plan.h"
#include "side.h"

namespace kubir {
class Params;  // params.h
}

namespace kubir::walk {

struct StepAdjustParams {
  bool enabled = false;
  // capture-point error (measured - reference) below this: no change [m];
  // an unpushed walk_preview stays below 0.02 in single and 0.04 in
  // double support (the landings)
  double threshold = 0.05;
  // the landing sole point from the stance sole point, stance frame [m]:
  // footstep_plan.cc allows 0.6 m of reach; 0.55 keeps 5 cm of it
  double max_forward = 0.45;
  double max_backward = 0.45;
  // lateral, to the swing side: the soles are 0.16 m wide, 2 cm apart
  double min_width = 0.18;
  double max_width = 0.45;
  double max_reach = 0.55;
  // no change after this share of the swing (the foot is near the floor)
  double latest_swing = 0.7;
  // the move is gain times the carried error (1: the pendulum's prediction
  // with the ZMP held where the plan has it)
  double gain = 1.0;
  // true: moves only in single support, not in the double support before
  // it, where the error is carried a whole step (tried on push_walk: no
  // better, docs/WALKING.md)
  bool single_only = false;
  // true: at the touchdown of a moved step the reference (the generator's
  // COM and the stabilizer's pendulum) restarts from the measured COM
  // state, so the next step is measured against where the robot is, not
  // against a reference that moved with the new footsteps
  bool rebase = true;
  // the drives' bound on a landing's move from its plan (drive_plan.h: a
  // longer swing than this the motors cannot make in its time) [m]; < 0:
  // none. Set by the walk on modeled drives, not a scenario parameter.
  double max_move = -1;
};

// step_adjust.enabled ... step_adjust.rebase: off by default (the walks
// log as before)
StepAdjustParams ReadStepAdjustParams(const Params& p);

// the swing foot's landing moved by the capture-point error `xi_error`
// carried `t_remaining` to the touchdown, inside the reach of a foot of
// `swing` from `stance`; *clamped is set when a limit cut the move
Footprint AdjustLanding(const StepAdjustParams& p, Side swing,
                        const Footprint& stance, const Footprint& planned,
                        const Eigen::Vector2d& xi_error, double omega,
                        double t_remaining, bool* clamped = nullptr);

// `landing` inside the reach of a foot of `swing` from `stance` (the limits
// above); *clamped when it had to move
Footprint ClampLanding(const StepAdjustParams& p, Side swing,
                       const Footprint& stance, const Footprint& landing,
                       bool* clamped = nullptr);

// How far a landing of `swing` reaches from `stance` along the unit
// direction `dir` (the limits above: ClampLanding of a far target that
// way), measured along `dir` [m]
double ReachAlong(const StepAdjustParams& p, Side swing,
                  const Footprint& stance, const Eigen::Vector2d& dir);

// Step timing (docs/WALKING.md, "Step timing"): the double and single
// support of a recovery step. The capture point, `d0` beyond the stance
// foot along the way it runs, moves away from the ZMP under that foot as
// d0 exp(w t) (the pendulum), over the lead-in `lead` (from the trigger),
// the double support and the swing. The step keeps its nominal times when
// the capture point is then still within `reach` of the stance foot, where
// the moved landing can take it (or when it runs back: d0 <= 0); otherwise
// the double support is shortened towards its shortest (it moves no
// foot), then the swing towards its, until it is, or both are at their
// shortest.
struct StepTiming {
  double ds_time = 0;  // [s]
  double ss_time = 0;  // [s]
};
StepTiming RecoveryTiming(double d0, double reach, double omega, double lead,
                          const StepTiming& nominal,
                          const StepTiming& shortest);

// Keeps the plan's step `step` (the one being swung or about to be) where
// the capture point says, once per control step; remembers each step's
// planned landing, so the move is always from the plan, not from the last
// move.
class StepAdjuster {
 public:
  void Reset(const StepAdjustParams& p) {
    p_ = p;
    step_ = -1;
    moved_ = cut_ = false;
    adjusted_ = 0;
    clamped_ = 0;
    limited_ = 0;
    limited_now_ = false;
  }
  const StepAdjustParams& params() const { return p_; }

  // At plan time t, with the current footstep `step` of `plan`, the capture
  // point error and w: changes the plan (FootstepPlan::Replan, from `step`
  // on: step `step` moved, the later ones along with it (heading part
  // only), the last
  // beside the one before it, each kept within reach of the foot it steps
  // from) and returns `step`, or returns
  // -1 when nothing changed.
  int Update(double t, int step, const Eigen::Vector2d& xi_error, double omega,
             FootstepPlan* plan);

  // the capture-point error of the last Update [m]
  const Eigen::Vector2d& error() const { return error_; }
  // the last step's move from its planned landing [m] (0: none)
  const Eigen::Vector2d& offset() const { return offset_; }
  // step `step` is the one in hand and it was moved
  bool Moved(int step) const { return step == step_ && moved_; }
  int adjusted_steps() const { return adjusted_; }  // steps moved so far
  int clamped_steps() const { return clamped_; }    // of them, cut by a limit
  // of them, cut to the drives' max_move
  int drive_limited_steps() const { return limited_; }
  const double* drive_limited_ptr() const { return &limited_sig_; }

 private:
  // moves `step` to `target` (cut: a limit cut it), the later steps with it
  int Move(int step, const Footprint& target, bool cut, FootstepPlan* plan);
  // false when `step` cannot move at t (off, outside the plan, too late)
  bool Open(double t, int step, const FootstepPlan& plan);

  StepAdjustParams p_;
  int step_ = -1;       // the step whose planned landing is in planned_
  Footprint planned_;   // its landing before any move
  bool moved_ = false;  // step_ has been moved
  bool cut_ = false;    // and a limit cut the move
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d error_ = Eigen::Vector2d::Zero();
  int adjusted_ = 0, clamped_ = 0;
  int limited_ = 0;           // steps cut to max_move
  bool limited_now_ = false;  // step_ has been cut to it
  double limited_sig_ = 0;    // limited_ as a signal
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_STEP_ADJUST_H_
