// The walk's state machine: start, double support, single support, stop.
// It runs the plan's clock, but a single support ends at the swing foot's
// touchdown, detected from its normal force: early (the state turns to
// double support at once; the plan's remaining few millimetres of swing run
// on) or late (the plan's clock waits at the end of the swing, up to
// `max_late`, and every later phase moves by the wait). The plan time it
// returns is where the pattern generator is sampled. No MuJoCo.
#ifndef KUBIR_CONTROLLERS_WALK_WALK_STATE_H_
#define KUBIR_CONTROLLERS_WALK_WALK_STATE_H_

#include "footstep_plan.h"
#include "pattern_generator.h"
#include "side.h"

namespace kubir {
class Params;  // params.h
}

namespace kubir::walk {

struct TouchdownParams {
  double force = 60;       // swing foot loaded above this: touchdown [N]
  double unloaded = 20;    // swing foot below this: in the air [N]
  double min_swing = 0.5;  // touchdown counts after this share of the swing
  double max_late = 0.3;   // longest wait for a late touchdown [s]
};

// landing.touchdown_force, landing.max_late_time
TouchdownParams ReadTouchdownParams(const Params& p);

class WalkStateMachine {
 public:
  void Reset(const FootstepPlan* plan, const TouchdownParams& p);

  // one control step at time t with the feet's normal forces fz
  // ([Index(side)]); returns the plan time (t minus the waits so far)
  double Step(double t, const double fz[2]);

  PhaseKind state() const { return state_; }
  // single support: the stance foot; double support: the next stance foot
  Side stance() const { return stance_; }
  bool single_support() const { return state_ == PhaseKind::kSingle; }
  // the measured support (side.h Support answers which foot)
  Support support() const { return {single_support(), stance_}; }
  int step() const { return step_; }  // footstep index (plan size: stop)
  const char* name() const { return PhaseName(state_, stance_); }

  double delay() const { return delay_; }  // total wait for late touchdowns
  int early_touchdowns() const { return early_; }
  int late_touchdowns() const { return late_; }
  int missed_touchdowns() const { return missed_; }  // waited max_late
  // the footstep whose foot came down in the last Step() (its force passed
  // `force`), else -1; a touchdown given up after max_late does not count
  int landed_step() const { return landed_; }
  // the last touchdown's plan time minus its planned time [s]
  double last_touchdown_offset() const { return last_offset_; }

 private:
  void Touchdown(double offset, bool landed);

  const FootstepPlan* plan_ = nullptr;
  TouchdownParams p_;
  PhaseKind state_ = PhaseKind::kStart;
  Side stance_ = Side::kLeft;
  int step_ = 0;
  int landed_ = -1;
  bool armed_ = false;  // the swing foot has been in the air
  double delay_ = 0, wait_ = 0, last_offset_ = 0;
  int early_ = 0, late_ = 0, missed_ = 0;
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_WALK_STATE_H_
