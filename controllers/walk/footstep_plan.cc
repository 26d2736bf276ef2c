#include "footstep_plan.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "params.h"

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

namespace {
constexpr double kDegToRad = M_PI / 180.0;
// the most steps of a regular walk: a parameter's range, not a robot limit
// (1000 steps of 2 s: a 33-minute walk; a 10-minute walk at the slowed
// preview gait's 2.06 s a step takes ~300, docs/CAPABILITIES.md)
constexpr int kMaxSteps = 1000;
}  // namespace

void ReadStepTiming(const Params& p, StepParams* st) {
  st->swing_height = p.Double("gait.swing_height", st->swing_height, 0.0, 0.15);
  st->ss_time = p.Double("gait.single_support_time", st->ss_time, 0.1, 10);
  st->ds_time = p.Double("gait.double_support_time", st->ds_time, 0.05, 10);
}

void ReadRegularWalk(const Params& p, StepParams* st) {
  st->steps = p.Int("gait.steps", st->steps);
  if (st->steps < 0 || st->steps > kMaxSteps) {
    p.Fail("gait.steps", "expected 0.." + std::to_string(kMaxSteps));
  }
  st->step_length = p.Double("gait.step_length", st->step_length, -0.3, 0.3);
  st->step_width = p.Double("gait.step_width", st->step_width, 0.12, 0.4);
  st->turn = kDegToRad * p.Double("gait.turn_deg", 0, -30, 30);
  st->first_swing_right = ReadFirstSwing(p) == Side::kRight;
}

Side ReadFirstSwing(const Params& p) {
  const std::string first = p.String("gait.first_swing", "right");
  if (first != "right" && first != "left") {
    p.Fail("gait.first_swing",
           "expected 'left' or 'right', got '" + first + "'");
  }
  return first == "right" ? Side::kRight : Side::kLeft;
}

std::vector<PlannedStep> ReadFootsteps(const Params& p, const StepParams& st) {
  std::vector<PlannedStep> steps;
  if (p.Has("gait.footsteps")) {
    p.Fail("gait.footsteps", "expected a list of maps (side, x, y, ...)");
  }
  for (int i = 0;; ++i) {
    const std::string pre = "gait.footsteps." + std::to_string(i) + ".";
    bool any = false;
    for (const auto& kv : p.values()) any |= kv.first.rfind(pre, 0) == 0;
    if (!any) break;
    if (i == 0) {
      // the regular walk's parameters have no meaning beside a list
      for (const char* k :
           {"steps", "step_length", "step_width", "turn_deg", "first_swing"}) {
        const std::string key = std::string("gait.") + k;
        if (p.Has(key)) p.Fail(key, "not used with gait.footsteps");
      }
    }
    PlannedStep f;
    const std::string side = p.String(pre + "side", "");
    if (side != "left" && side != "right") {
      p.Fail(pre + "side", "expected 'left' or 'right', got '" + side + "'");
    }
    f.side = side == "left" ? Side::kLeft : Side::kRight;
    f.pose.p.x() = p.Double(pre + "x", 0, -100, 100);
    f.pose.p.y() = p.Double(pre + "y", 0, -100, 100);
    f.pose.yaw = kDegToRad * p.Double(pre + "yaw_deg", 0, -180, 180);
    f.height = p.Double(pre + "height", st.swing_height, 0.0, 0.15);
    f.ss_time = p.Double(pre + "single_support_time", st.ss_time, 0.1, 10);
    f.ds_time = p.Double(pre + "double_support_time", st.ds_time, 0.05, 10);
    steps.push_back(f);
  }
  return steps;
}

}  // namespace kubir::walk
