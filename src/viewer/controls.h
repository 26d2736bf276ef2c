// The viewer's input, without any window: keys and mouse buttons as the
// viewer names them, and what a key does to the live session (a push on the
// trunk, a velocity command within the walk's limits, pacing, cameras).
// The window (src/viewer/window.cc) maps GLFW's codes to these; the script
// player (script.h) feeds them from a file. Unit-tested in
// tests/viewer_controls_test.cc.
#ifndef KUBIR_VIEWER_CONTROLS_H_
#define KUBIR_VIEWER_CONTROLS_H_

#include <Eigen/Core>
#include <string>

#include "controllers/params.h"

namespace kubir::viewer {

enum class Key {
  kNone,
  kEscape,
  kSpace,         // pause / run (replay: play / pause)
  kPeriod,        // one step while paused (replay: one frame)
  kComma,         // replay: one frame back
  kBackspace,     // restart the session (replay: back to the start)
  kMinus,         // slower
  kEqual,         // faster
  kZero,          // real time
  kUp,            // command: forward +
  kDown,          // command: forward -
  kLeft,          // command: yaw rate + (Shift: lateral +; replay: back)
  kRight,         // command: yaw rate - (Shift: lateral -; replay: ahead)
  kX,             // command: zero (stand)
  kI,             // push +x (forward)
  kK,             // push -x (backward)
  kJ,             // push +y (left)
  kL,             // push -y (right)
  kLeftBracket,   // push impulse smaller
  kRightBracket,  // push impulse larger
  kC,             // next camera
  kP,             // screenshot (PNG)
  kR,             // record MP4 on / off
  kO,             // overlays on / off
  kG,             // plots on / off
  kH,             // help on / off
  kHome,          // replay: first sample
  kEnd,           // replay: last sample
};

// "space", "up", "i", "[" ... (script files and messages); kNone if unknown
Key KeyFromName(const std::string& name);
const char* KeyName(Key k);

// The velocity command's limits for a walk on `gait.command`, from the
// walk's stepping limits (gait.*, scenarios/README.md; the walk's defaults
// when absent): a step (single + double support) moves the body at most
// max_step_length ahead and max_back_step back; side steps and turns are
// taken by the leading foot alone, at twice the rate, so it moves at most
// max_side_step and max_turn_deg per step. Within the parser's ranges too.
struct CommandLimits {
  double vx_max = 0, vx_min = 0;  // [m/s]
  double vy_max = 0;              // |lateral| [m/s]
  double yaw_deg_max = 0;         // |yaw rate| [deg/s]
};
CommandLimits ReadCommandLimits(const Params& p);

// a walk's velocity command as the scenario writes it (gait.command items)
struct Command {
  double vx = 0, vy = 0, yaw_deg = 0;  // [m/s], [m/s], [deg/s]
  bool operator==(const Command& o) const {
    return vx == o.vx && vy == o.vy && yaw_deg == o.yaw_deg;
  }
  bool operator!=(const Command& o) const { return !(*this == o); }
};

// key steps of the command (a joystick's notches)
inline constexpr double kVxStep = 0.05;     // [m/s]
inline constexpr double kVyStep = 0.025;    // [m/s]
inline constexpr double kYawDegStep = 5.0;  // [deg/s]
// push keys: the impulse's sizes [N s], applied over kPushDuration on the
// trunk like scenarios/push_*.yaml
inline constexpr double kPushImpulses[] = {5, 10, 15, 20, 30, 40, 60};
inline constexpr double kPushDuration = 0.1;  // [s]
inline constexpr int kDefaultPushIndex = 3;   // 20 N s

// Command steering: the arrow keys move the command by one notch, clamped
// to the limits; X zeroes it. Returns true when the command changed.
class Steering {
 public:
  explicit Steering(const CommandLimits& limits, Command start = {})
      : limits_(limits), cmd_(start) {}
  bool Key(Key k, bool shift);
  const Command& command() const { return cmd_; }
  const CommandLimits& limits() const { return limits_; }

 private:
  CommandLimits limits_;
  Command cmd_;
};

// A gamepad's sticks as a command (GLFW's axes, each in [-1, 1], up and
// left negative): the left stick forward / back and sideways, the right
// stick's x the yaw rate; a dead zone around the rest, the rest scaled to
// the limits and rounded to the keys' notches, so that a hand holding still
// does not change the command (each change re-runs the session).
inline constexpr double kStickDeadZone = 0.15;
Command CommandFromSticks(double left_x, double left_y, double right_x,
                          const CommandLimits& limits);

// The push of a push key: the impulse (N s) along +-x / +-y of the world,
// as a force over kPushDuration; false for any other key.
bool PushForKey(Key k, double impulse, Eigen::Vector3d* force);

}  // namespace kubir::viewer

#endif  // KUBIR_VIEWER_CONTROLS_H_
