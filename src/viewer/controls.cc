#include "viewer/controls.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>

namespace kubir::viewer {

namespace {

struct KeyEntry {
  Key key;
  const char* name;
};
constexpr KeyEntry kKeys[] = {
    {Key::kEscape, "escape"},
    {Key::kSpace, "space"},
    {Key::kPeriod, "."},
    {Key::kComma, ","},
    {Key::kBackspace, "backspace"},
    {Key::kMinus, "-"},
    {Key::kEqual, "="},
    {Key::kZero, "0"},
    {Key::kUp, "up"},
    {Key::kDown, "down"},
    {Key::kLeft, "left"},
    {Key::kRight, "right"},
    {Key::kX, "x"},
    {Key::kI, "i"},
    {Key::kK, "k"},
    {Key::kJ, "j"},
    {Key::kL, "l"},
    {Key::kLeftBracket, "["},
    {Key::kRightBracket, "]"},
    {Key::kC, "c"},
    {Key::kP, "p"},
    {Key::kR, "r"},
    {Key::kO, "o"},
    {Key::kG, "g"},
    {Key::kH, "h"},
    {Key::kHome, "home"},
    {Key::kEnd, "end"},
};

// the walk's defaults (controllers/walk: footstep_plan.cc, velocity_command.h)
constexpr double kDefaultSsTime = 0.5;        // gait.single_support_time [s]
constexpr double kDefaultDsTime = 1.2;        // gait.double_support_time [s]
constexpr double kDefaultMaxForward = 0.3;    // gait.max_step_length [m]
constexpr double kDefaultMaxBackward = 0.15;  // gait.max_back_step [m]
constexpr double kDefaultMaxSide = 0.1;       // gait.max_side_step [m]
constexpr double kDefaultMaxTurnDeg = 20;     // gait.max_turn_deg [deg]
// the ranges gait.command's items are read with (velocity_command.cc)
constexpr double kParserVx = 1;       // |vx| [m/s]
constexpr double kParserVy = 0.5;     // |vy| [m/s]
constexpr double kParserYawDeg = 90;  // |yaw_rate_deg| [deg/s]

// v + step, clamped to [lo, hi]; a value within a rounding of zero is zero
// (notches of 0.05 summed up and down again)
double Notch(double v, double step, double lo, double hi) {
  constexpr double kZeroSnap = 1e-9;  // far below any notch
  double r = std::clamp(v + step, lo, hi);
  if (std::fabs(r) < kZeroSnap) r = 0;
  return r;
}

}  // namespace

Key KeyFromName(const std::string& name) {
  for (const KeyEntry& e : kKeys) {
    if (name == e.name) return e.key;
  }
  return Key::kNone;
}

const char* KeyName(Key k) {
  for (const KeyEntry& e : kKeys) {
    if (k == e.key) return e.name;
  }
  return "none";
}

CommandLimits ReadCommandLimits(const Params& p) {
  const double step = p.Double("gait.single_support_time", kDefaultSsTime) +
                      p.Double("gait.double_support_time", kDefaultDsTime);
  CommandLimits l;
  l.vx_max = std::min(
      kParserVx, p.Double("gait.max_step_length", kDefaultMaxForward) / step);
  l.vx_min = -std::min(
      kParserVx, p.Double("gait.max_back_step", kDefaultMaxBackward) / step);
  l.vy_max = std::min(
      kParserVy, p.Double("gait.max_side_step", kDefaultMaxSide) / (2 * step));
  l.yaw_deg_max =
      std::min(kParserYawDeg,
               p.Double("gait.max_turn_deg", kDefaultMaxTurnDeg) / (2 * step));
  return l;
}

bool Steering::Key(viewer::Key k, bool shift) {
  const Command before = cmd_;
  const CommandLimits& l = limits_;
  switch (k) {
    case Key::kUp:
      cmd_.vx = Notch(cmd_.vx, kVxStep, l.vx_min, l.vx_max);
      break;
    case Key::kDown:
      cmd_.vx = Notch(cmd_.vx, -kVxStep, l.vx_min, l.vx_max);
      break;
    case Key::kLeft:
    case Key::kRight: {
      const double sign = k == Key::kLeft ? 1 : -1;
      if (shift) {
        cmd_.vy = Notch(cmd_.vy, sign * kVyStep, -l.vy_max, l.vy_max);
      } else {
        cmd_.yaw_deg = Notch(cmd_.yaw_deg, sign * kYawDegStep, -l.yaw_deg_max,
                             l.yaw_deg_max);
      }
      break;
    }
    case Key::kX:
      cmd_ = Command();
      break;
    default:
      return false;
  }
  return cmd_ != before;
}

namespace {

// one stick axis: pushed beyond the dead zone, towards lo or hi, on the
// notch grid (rounded towards zero, so the limit itself may not be reached
// unless it is a whole number of notches)
double Stick(double axis, double lo, double hi, double notch) {
  const double a = std::clamp(axis, -1.0, 1.0);
  if (std::fabs(a) < kStickDeadZone) return 0;
  const double v = a > 0 ? a * hi : -a * lo;
  return std::trunc(v / notch) * notch;
}

}  // namespace

Command CommandFromSticks(double left_x, double left_y, double right_x,
                          const CommandLimits& l) {
  Command c;
  c.vx = Stick(-left_y, l.vx_min, l.vx_max, kVxStep);
  c.vy = Stick(-left_x, -l.vy_max, l.vy_max, kVyStep);
  c.yaw_deg = Stick(-right_x, -l.yaw_deg_max, l.yaw_deg_max, kYawDegStep);
  return c;
}

bool PushForKey(Key k, double impulse, Eigen::Vector3d* force) {
  const double f = impulse / kPushDuration;
  switch (k) {
    case Key::kI:
      *force = {f, 0, 0};
      return true;
    case Key::kK:
      *force = {-f, 0, 0};
      return true;
    case Key::kJ:
      *force = {0, f, 0};
      return true;
    case Key::kL:
      *force = {0, -f, 0};
      return true;
    default:
      return false;
  }
}

}  // namespace kubir::viewer
