#include "footstep_plan.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace kubir::walk {

namespace {

Eigen::Vector2d Dir(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
Eigen::Vector2d Normal(double yaw) { return {-std::sin(yaw), std::cos(yaw)}; }

// the landing sole point at least this far to its own side of the stance
// foot's centre line (scenario range of gait.step_width) [m]
constexpr double kMinStepWidth = 0.12;
// the landing sole point at most this far from the stance sole point: the
// leg (0.88 m) at the walking height reaches about 0.5 m [m]
constexpr double kMaxStepReach = 0.6;

std::string Metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f m", v);
  return buf;
}

}  // namespace

FootstepPlan::FootstepPlan(const Footprint initial[2], double walk_start,
                           std::vector<PlannedStep> steps)
    : walk_start_(walk_start), steps_(std::move(steps)) {
  initial_[0] = initial[0];
  initial_[1] = initial[1];
  Retime();
}

FootstepPlan FootstepPlan::FromParams(const StepParams& p,
                                      const Footprint initial[2],
                                      double walk_start) {
  Footprint feet[2] = {initial[0], initial[1]};
  double yaw = 0.5 * (feet[0].yaw + feet[1].yaw);
  Eigen::Vector2d path = 0.5 * (feet[0].p + feet[1].p);
  std::vector<PlannedStep> steps;
  const int total = p.steps + 1;  // the last one closes the feet together
  for (int i = 1; i <= total; ++i) {
    const bool odd = (i % 2) == 1;
    const Side swing =
        (odd == p.first_swing_right) ? Side::kRight : Side::kLeft;
    const bool closing = i == total;
    const double yaw_i = closing ? yaw : yaw + p.turn;
    if (!closing) path += p.step_length * Dir(yaw_i);
    PlannedStep s;
    s.side = swing;
    s.pose.p = path + LateralSign(swing) * 0.5 * p.step_width * Normal(yaw_i);
    s.pose.yaw = yaw_i;
    s.height = p.swing_height;
    s.ss_time = p.ss_time;
    s.ds_time = p.ds_time;
    steps.push_back(s);
    // the path heading follows the pelvis: midway between the feet
    yaw = 0.5 * (feet[Index(Other(swing))].yaw + s.pose.yaw);
    feet[Index(swing)] = s.pose;
  }
  return FootstepPlan(initial, walk_start, std::move(steps));
}

bool FootstepPlan::Replan(int from, const std::vector<PlannedStep>& new_steps) {
  if (from < 0 || from > size()) return false;
  steps_.resize(from);
  steps_.insert(steps_.end(), new_steps.begin(), new_steps.end());
  Retime();
  return true;
}

bool FootstepPlan::Land(int i, const Footprint& measured) {
  if (i < 0 || i >= size()) return false;
  const Eigen::Vector2d ahead = Dir(measured.yaw);
  const Eigen::Vector2d shift =
      ahead.dot(measured.p - steps_[i].pose.p) * ahead;
  steps_[i].pose = measured;
  for (int k = i + 1; k < size(); ++k) steps_[k].pose.p += shift;
  return true;
}

Footprint FootstepPlan::FootBefore(int i, Side s) const {
  Footprint f = initial_[Index(s)];
  for (int k = 0; k < i && k < size(); ++k) {
    if (steps_[k].side == s) f = steps_[k].pose;
  }
  return f;
}

std::string FootstepPlan::Check(int* bad_step) const {
  for (int i = 0; i < size(); ++i) {
    if (bad_step) *bad_step = i;
    const PlannedStep& s = steps_[i];
    const std::string at = "footstep " + std::to_string(i) + ": ";
    if (!(s.ss_time > 0)) return at + "single_support_time must be > 0";
    if (!(s.ds_time > 0)) return at + "double_support_time must be > 0";
    if (!(s.height >= 0)) return at + "height must be >= 0";
    if (!std::isfinite(s.pose.p.x()) || !std::isfinite(s.pose.p.y()) ||
        !std::isfinite(s.pose.yaw)) {
      return at + "pose must be finite";
    }
    const Footprint stance = FootBefore(i, Other(s.side));
    const Eigen::Vector2d d = s.pose.p - stance.p;
    if (d.norm() > kMaxStepReach) {
      return at + "lands " + Metres(d.norm()) +
             " from the stance foot (at most " + Metres(kMaxStepReach) + ")";
    }
    const double lateral = LateralSign(s.side) * d.dot(Normal(stance.yaw));
    if (lateral < kMinStepWidth) {
      return at + "lands " + Metres(lateral) +
             " to its side of the stance foot (at least " +
             Metres(kMinStepWidth) + ")";
    }
  }
  if (bad_step) *bad_step = -1;
  return "";
}

void FootstepPlan::Retime() {
  t_.assign(1, walk_start_);
  for (const PlannedStep& s : steps_)
    t_.push_back(t_.back() + s.ds_time + s.ss_time);
}

}  // namespace kubir::walk
