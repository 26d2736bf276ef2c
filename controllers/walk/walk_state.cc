#include "walk_state.h"

#include "params.h"

namespace kubir::walk {

void WalkStateMachine::Reset(const FootstepPlan* plan,
                             const TouchdownParams& p) {
  plan_ = plan;
  p_ = p;
  state_ = PhaseKind::kStart;
  stance_ = plan->size() > 0 ? Other(plan->step(0).side) : Side::kLeft;
  step_ = 0;
  landed_ = -1;
  armed_ = false;
  delay_ = wait_ = last_offset_ = 0;
  early_ = late_ = missed_ = 0;
}

double WalkStateMachine::Step(double t, const double fz[2]) {
  double tau = t - delay_;
  landed_ = -1;
  const FootstepPlan& plan = *plan_;
  if (state_ == PhaseKind::kStart && tau >= plan.walk_start()) {
    state_ = plan.size() > 0 ? PhaseKind::kDouble : PhaseKind::kStop;
    step_ = 0;
  }
  if (state_ == PhaseKind::kDouble && tau >= plan.SingleStart(step_)) {
    // lift-off is commanded by the plan
    state_ = PhaseKind::kSingle;
    stance_ = Other(plan.step(step_).side);
    armed_ = false;
    wait_ = 0;
  }
  if (state_ == PhaseKind::kSingle) {
    const double f = fz[Index(plan.step(step_).side)];
    const double end = plan.SingleEnd(step_);
    const double share =
        (tau - plan.SingleStart(step_)) / plan.step(step_).ss_time;
    if (f < p_.unloaded) armed_ = true;
    // a foot that never left the floor counts from the planned end
    const bool can_land = (armed_ && share >= p_.min_swing) || tau >= end;
    if (can_land && f > p_.force) {
      Touchdown(tau < end ? tau - end : wait_, true);
    } else if (tau >= end) {
      // late: hold the plan at the end of the swing, for at most max_late
      const double over = tau - end;
      if (wait_ + over >= p_.max_late) {
        ++missed_;
        Touchdown(wait_, false);
      } else {
        wait_ += over;
        delay_ += over;
        tau = end;
      }
    }
  }
  return tau;
}

void WalkStateMachine::Touchdown(double offset, bool landed) {
  last_offset_ = offset;
  if (landed) landed_ = step_;
  if (offset < 0) ++early_;
  if (offset > 0) ++late_;
  ++step_;
  state_ = step_ < plan_->size() ? PhaseKind::kDouble : PhaseKind::kStop;
  if (state_ == PhaseKind::kDouble) stance_ = Other(plan_->step(step_).side);
}

TouchdownParams ReadTouchdownParams(const Params& p) {
  TouchdownParams t;
  t.force = p.Double("landing.touchdown_force", t.force, 1, 2000);
  t.max_late = p.Double("landing.max_late_time", t.max_late, 0, 2);
  return t;
}

}  // namespace kubir::walk
