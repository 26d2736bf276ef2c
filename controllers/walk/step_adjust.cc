#include "step_adjust.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "params.h"

namespace kubir::walk {

namespace {

// a landing moved by less than this is left as it is (the generators replan
// from scratch on a change) [m]
constexpr double kMinMove = 1e-3;
// a landing within this of a limit is inside it (the frame change rounds)
// [m]
constexpr double kLimitRoundOff = 1e-9;

Eigen::Vector2d Dir(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
Eigen::Vector2d Normal(double yaw) { return {-std::sin(yaw), std::cos(yaw)}; }

}  // namespace

Footprint ClampLanding(const StepAdjustParams& p, Side swing,
                       const Footprint& stance, const Footprint& landing,
                       bool* clamped) {
  const Eigen::Vector2d ahead = Dir(stance.yaw);
  const Eigen::Vector2d side = LateralSign(swing) * Normal(stance.yaw);
  const Eigen::Vector2d d = landing.p - stance.p;
  double along = d.dot(ahead);
  double lateral = d.dot(side);
  const double along0 = along, lateral0 = lateral;
  along = std::clamp(along, -p.max_backward, p.max_forward);
  lateral = std::clamp(lateral, p.min_width, p.max_width);
  // the reach: the lateral place is kept (it keeps the feet apart), the
  // along part shortened
  if (std::hypot(along, lateral) > p.max_reach) {
    const double room =
        std::sqrt(std::max(0.0, p.max_reach * p.max_reach - lateral * lateral));
    along = std::clamp(along, -room, room);
  }
  if (clamped) {
    *clamped = std::abs(along - along0) > kLimitRoundOff ||
               std::abs(lateral - lateral0) > kLimitRoundOff;
  }
  Footprint out = landing;
  out.p = stance.p + along * ahead + lateral * side;
  return out;
}

Footprint AdjustLanding(const StepAdjustParams& p, Side swing,
                        const Footprint& stance, const Footprint& planned,
                        const Eigen::Vector2d& xi_error, double omega,
                        double t_remaining, bool* clamped) {
  Footprint target = planned;
  target.p += p.gain * std::exp(omega * std::max(0.0, t_remaining)) * xi_error;
  return ClampLanding(p, swing, stance, target, clamped);
}

double ReachAlong(const StepAdjustParams& p, Side swing,
                  const Footprint& stance, const Eigen::Vector2d& dir) {
  Footprint far = stance;
  far.p = stance.p + 2 * p.max_reach * dir;  // beyond every limit
  return (ClampLanding(p, swing, stance, far).p - stance.p).dot(dir);
}

StepTiming RecoveryTiming(double d0, double reach, double omega, double lead,
                          const StepTiming& nominal,
                          const StepTiming& shortest) {
  if (!(d0 > 0)) return nominal;  // the capture point runs back
  // the time from the double support's start to the touchdown that lands
  // the capture point at the reach (none: it is there already)
  const double total = reach > d0 ? std::log(reach / d0) / omega - lead : 0;
  StepTiming t = nominal;
  if (total >= t.ds_time + t.ss_time) return t;
  t.ds_time = std::max(shortest.ds_time, total - t.ss_time);
  t.ss_time = std::max(shortest.ss_time, total - t.ds_time);
  return t;
}

bool StepAdjuster::Open(double t, int step, const FootstepPlan& plan) {
  if (!p_.enabled || step < 0 || step >= plan.size()) return false;
  if (step != step_) {
    step_ = step;
    planned_ = plan.step(step).pose;
    moved_ = cut_ = false;
    limited_now_ = false;
  }
  if (p_.single_only && t < plan.SingleStart(step)) return false;
  return t <=
         plan.SingleStart(step) + p_.latest_swing * plan.step(step).ss_time;
}

int StepAdjuster::Update(double t, int step, const Eigen::Vector2d& xi_error,
                         double omega, FootstepPlan* plan) {
  error_ = xi_error;
  if (!Open(t, step, *plan)) return -1;
  // once moved, the landing follows the error (no jump back at the
  // threshold)
  if (!moved_ && !(xi_error.norm() > p_.threshold)) return -1;
  const PlannedStep& s = plan->step(step);
  bool cut = false;
  const Footprint stance = plan->FootBefore(step, Other(s.side));
  Footprint target = AdjustLanding(p_, s.side, stance, planned_, xi_error,
                                   omega, plan->SingleEnd(step) - t, &cut);
  const Eigen::Vector2d move = target.p - planned_.p;
  if (p_.max_move >= 0 && move.norm() > p_.max_move) {
    // a swing the drives cannot make in its time is not planned
    target.p = planned_.p + p_.max_move * move.normalized();
    target = ClampLanding(p_, s.side, stance, target);
    if (!limited_now_) limited_sig_ = ++limited_;
    limited_now_ = true;
  }
  return Move(step, target, cut, plan);
}

int StepAdjuster::Move(int step, const Footprint& target, bool cut,
                       FootstepPlan* plan) {
  const PlannedStep& s = plan->step(step);
  if ((target.p - s.pose.p).norm() < kMinMove) return -1;
  // the new steps: this one moved, the later ones where they were planned
  // moved by the move's part along the heading (the step lengths kept, as
  // FootstepPlan::Land does; the lateral places are the path's), each
  // within reach of the foot it steps from
  std::vector<PlannedStep> steps(plan->steps().begin() + step,
                                 plan->steps().end());
  const Eigen::Vector2d ahead = Dir(planned_.yaw);
  const Eigen::Vector2d along =
      ahead.dot(target.p - s.pose.p) * ahead;  // from the last move
  steps[0].pose = target;
  for (size_t j = 1; j < steps.size(); ++j) steps[j].pose.p += along;
  Footprint feet[2] = {plan->FootBefore(step, Side::kLeft),
                       plan->FootBefore(step, Side::kRight)};
  feet[Index(s.side)] = target;
  const int last = plan->size() - 1 - step;
  for (int j = 1; j < static_cast<int>(steps.size()); ++j) {
    PlannedStep& n = steps[j];
    if (j == last) {
      // the closing step stays beside the step before it
      const int i = step + j;
      n.pose.p = steps[j - 1].pose.p +
                 (plan->step(i).pose.p - plan->step(i - 1).pose.p);
    }
    n.pose = ClampLanding(p_, n.side, feet[Index(Other(n.side))], n.pose);
    feet[Index(n.side)] = n.pose;
  }
  plan->Replan(step, steps);
  if (!moved_) ++adjusted_;
  if (cut && !cut_) ++clamped_;
  moved_ = true;
  cut_ = cut_ || cut;
  offset_ = target.p - planned_.p;
  return step;
}

StepAdjustParams ReadStepAdjustParams(const Params& p) {
  StepAdjustParams a;
  a.enabled = p.Bool("step_adjust.enabled", a.enabled);
  a.threshold = p.Double("step_adjust.threshold", a.threshold, 0, 0.5);
  a.max_forward = p.Double("step_adjust.max_forward", a.max_forward, 0, 0.6);
  a.max_backward = p.Double("step_adjust.max_backward", a.max_backward, 0, 0.6);
  // 0.18 m: the soles (0.16 m wide) 2 cm apart; less lets them touch
  a.min_width = p.Double("step_adjust.min_width", a.min_width, 0.18, 0.6);
  a.max_width = p.Double("step_adjust.max_width", a.max_width, 0.18, 0.6);
  if (a.max_width < a.min_width)
    p.Fail("step_adjust.max_width", "must be >= step_adjust.min_width");
  a.max_reach = p.Double("step_adjust.max_reach", a.max_reach, 0.18, 0.6);
  if (a.max_reach < a.min_width)
    p.Fail("step_adjust.max_reach", "must be >= step_adjust.min_width");
  a.latest_swing = p.Double("step_adjust.latest_swing", a.latest_swing, 0, 1);
  a.gain = p.Double("step_adjust.gain", a.gain, 0, 2);
  a.single_only = p.Bool("step_adjust.single_support_only", a.single_only);
  a.rebase = p.Bool("step_adjust.rebase", a.rebase);
  return a;
}

}  // namespace kubir::walk
