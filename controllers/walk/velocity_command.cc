#include "velocity_command.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "params.h"

namespace kubir::walk {

namespace {

Eigen::Vector2d Dir(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
Eigen::Vector2d Normal(double yaw) { return {-std::sin(yaw), std::cos(yaw)}; }

double Clamp(double v, double lo, double hi) {
  return std::max(lo, std::min(hi, v));
}

// halvings of the step when the soles would come too close: 2^-30 of a step
// is far below a millimetre
constexpr int kClearanceBisections = 30;

double WrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

CommandSchedule::CommandSchedule(std::vector<CommandPoint> points)
    : points_(std::move(points)) {
  // the command in force as each item begins: where its ramp starts
  VelocityCommand now;
  for (size_t i = 0; i < points_.size(); ++i) {
    if (i > 0) now = At(points_[i].t);
    from_.push_back(now);
  }
}

std::string CommandSchedule::Check(const std::vector<CommandPoint>& points,
                                   int* bad) {
  for (size_t i = 0; i < points.size(); ++i) {
    if (bad) *bad = static_cast<int>(i);
    const CommandPoint& c = points[i];
    const std::string at = "command " + std::to_string(i) + ": ";
    if (!(std::isfinite(c.t) && c.t >= 0)) return at + "t must be >= 0";
    if (i > 0 && !(c.t > points[i - 1].t)) {
      return at + "t must be later than the previous item's";
    }
    if (!(std::isfinite(c.ramp) && c.ramp >= 0)) {
      return at + "ramp must be >= 0";
    }
    if (!std::isfinite(c.v.vx) || !std::isfinite(c.v.vy) ||
        !std::isfinite(c.v.wz)) {
      return at + "velocities must be finite";
    }
  }
  if (bad) *bad = -1;
  return "";
}

VelocityCommand CommandSchedule::At(double t) const {
  // the last item that has begun by t (while the constructor fills from_,
  // only the items before the one being filled count)
  int i = -1;
  while (i + 1 < static_cast<int>(points_.size()) && points_[i + 1].t <= t &&
         i + 1 < static_cast<int>(from_.size())) {
    ++i;
  }
  if (i < 0) return VelocityCommand();
  const CommandPoint& c = points_[i];
  const double s = c.ramp > 0 ? (t - c.t) / c.ramp : 1.0;
  if (s >= 1) return c.v;
  const VelocityCommand& a = from_[i];
  VelocityCommand v;
  v.vx = a.vx + s * (c.v.vx - a.vx);
  v.vy = a.vy + s * (c.v.vy - a.vy);
  v.wz = a.wz + s * (c.v.wz - a.wz);
  return v;
}

Footprint CommandStepper::Nominal(const Footprint& stance, Side swing,
                                  double dx, double dy, double dyaw) const {
  const double half = 0.5 * p_.step_width;
  // the body frame the stance foot stands in, moved by (dx, dy) along the
  // mean heading of the move and turned by dyaw
  const Eigen::Vector2d body =
      stance.p + LateralSign(swing) * half * Normal(stance.yaw);
  const double yaw = stance.yaw + dyaw;
  const double mid = stance.yaw + 0.5 * dyaw;
  const Eigen::Vector2d moved = body + dx * Dir(mid) + dy * Normal(mid);
  Footprint f;
  f.p = moved + LateralSign(swing) * half * Normal(yaw);
  f.yaw = yaw;
  return f;
}

PlannedStep CommandStepper::Next(const Footprint feet[2], Side swing,
                                 const VelocityCommand& v) const {
  const Footprint& stance = feet[Index(Other(swing))];
  const double period = p_.ss_time + p_.ds_time;
  const double lead = LateralSign(swing);
  const double dx = Clamp(v.vx * period, -p_.max_backward, p_.max_forward);
  // the leading foot takes the lateral and the turning part at twice the
  // rate; the trailing foot comes back beside it
  const double dy = v.vy * lead > 0
                        ? Clamp(2 * v.vy * period, -p_.max_side, p_.max_side)
                        : 0.0;
  const double dyaw = v.wz * lead > 0
                          ? Clamp(2 * v.wz * period, -p_.max_turn, p_.max_turn)
                          : 0.0;
  PlannedStep s;
  s.side = swing;
  s.height = p_.swing_height;
  s.ss_time = p_.ss_time;
  s.ds_time = p_.ds_time;
  s.pose = Nominal(stance, swing, dx, dy, dyaw);
  if (!SolesClear(s.pose, stance)) {
    // the largest share of the step that keeps the soles apart (the step
    // in place, share 0, keeps them step_width - 2 half widths apart)
    double lo = 0, hi = 1;
    for (int k = 0; k < kClearanceBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (SolesClear(Nominal(stance, swing, mid * dx, mid * dy, mid * dyaw),
                     stance)) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    s.pose = Nominal(stance, swing, lo * dx, lo * dy, lo * dyaw);
  }
  return s;
}

bool CommandStepper::Closing(const Footprint feet[2], Side swing,
                             PlannedStep* out) const {
  const Footprint& stance = feet[Index(Other(swing))];
  const Footprint& now = feet[Index(swing)];
  const Footprint to = Nominal(stance, swing, 0, 0, 0);
  if ((to.p - now.p).norm() < kStandPosTolerance &&
      std::abs(WrapAngle(to.yaw - now.yaw)) < kStandYawTolerance) {
    return false;
  }
  out->side = swing;
  out->pose = to;
  out->height = p_.swing_height;
  out->ss_time = p_.ss_time;
  out->ds_time = p_.ds_time;
  return true;
}

std::vector<PlannedStep> CommandStepper::Plan(const Footprint feet[2],
                                              Side swing,
                                              const VelocityCommand& v) const {
  std::vector<PlannedStep> out;
  Footprint f[2] = {feet[0], feet[1]};
  Side s = swing;
  if (!v.IsZero()) {
    const double period = p_.ss_time + p_.ds_time;
    const int n = 1 + static_cast<int>(std::ceil(p_.lookahead_time / period));
    for (int i = 0; i < n; ++i) {
      out.push_back(Next(f, s, v));
      f[Index(s)] = out.back().pose;
      s = Other(s);
    }
  }
  PlannedStep closing;
  if (Closing(f, s, &closing)) out.push_back(closing);
  return out;
}

Side CommandStepper::FirstSwing(const VelocityCommand& v, Side fallback) {
  if (v.wz != 0) return v.wz > 0 ? Side::kLeft : Side::kRight;
  if (v.vy != 0) return v.vy > 0 ? Side::kLeft : Side::kRight;
  return fallback;
}

bool CommandStepper::SolesClear(const Footprint& a, const Footprint& b) const {
  // separating axes of two rectangles, each grown by half the clearance
  const double hx = p_.sole_half_length + 0.5 * p_.clearance;
  const double hy = p_.sole_half_width + 0.5 * p_.clearance;
  const Eigen::Vector2d ca = a.p + p_.sole_centre_x * Dir(a.yaw);
  const Eigen::Vector2d cb = b.p + p_.sole_centre_x * Dir(b.yaw);
  const Eigen::Vector2d axes[4] = {Dir(a.yaw), Normal(a.yaw), Dir(b.yaw),
                                   Normal(b.yaw)};
  const Eigen::Vector2d d = cb - ca;
  for (const Eigen::Vector2d& n : axes) {
    const double ra =
        hx * std::abs(n.dot(Dir(a.yaw))) + hy * std::abs(n.dot(Normal(a.yaw)));
    const double rb =
        hx * std::abs(n.dot(Dir(b.yaw))) + hy * std::abs(n.dot(Normal(b.yaw)));
    if (std::abs(n.dot(d)) > ra + rb) return true;
  }
  return false;
}

namespace {
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

std::vector<CommandPoint> ReadCommandPoints(const Params& p) {
  if (p.Has("gait.command")) {
    p.Fail("gait.command", "expected a list of maps (t, vx, vy, ...)");
  }
  std::vector<CommandPoint> points;
  for (int i = 0;; ++i) {
    const std::string pre = "gait.command." + std::to_string(i) + ".";
    std::string any;  // one of the item's keys, for its line
    for (const auto& kv : p.values()) {
      if (any.empty() && kv.first.rfind(pre, 0) == 0) any = kv.first;
    }
    if (any.empty()) break;
    CommandPoint c;
    if (!p.Has(pre + "t")) {
      p.Fail(any, "this item has no 't' (its start time, required)");
    }
    c.t = p.Double(pre + "t", 0, 0, 3600);
    if (i > 0 && !(c.t > points.back().t)) {
      p.Fail(pre + "t",
             "must be later than gait.command." + std::to_string(i - 1) + ".t");
    }
    c.v.vx = p.Double(pre + "vx", 0, -1, 1);
    c.v.vy = p.Double(pre + "vy", 0, -0.5, 0.5);
    c.v.wz = kDegToRad * p.Double(pre + "yaw_rate_deg", 0, -90, 90);
    c.ramp = p.Double(pre + "ramp", 0, 0, 3600);
    points.push_back(c);
  }
  return points;
}

CommandStepParams ReadCommandStepParams(const Params& p, const StepParams& st) {
  CommandStepParams c;
  // gait.step_width as the regular walk reads it (its default the plan's)
  c.step_width = p.Double("gait.step_width", st.step_width, 0.12, 0.4);
  c.max_forward = p.Double("gait.max_step_length", c.max_forward, 0, 0.3);
  c.max_backward = p.Double("gait.max_back_step", c.max_backward, 0, 0.3);
  c.max_side = p.Double("gait.max_side_step", c.max_side, 0, 0.2);
  // in degrees: 20 (the struct's 0.349 rad, rounded)
  c.max_turn = kDegToRad * p.Double("gait.max_turn_deg", 20, 0, 45);
  c.clearance = p.Double("gait.sole_clearance", c.clearance, 0, 0.1);
  c.swing_height = st.swing_height;
  c.ss_time = st.ss_time;
  c.ds_time = st.ds_time;
  return c;
}

}  // namespace kubir::walk
