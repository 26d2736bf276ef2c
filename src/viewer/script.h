// `kubir view --script FILE`: timed input events for a live session, one a
// line, at a simulation time (so a script does the same whatever the frame
// rate):
//   # a comment
//   0.5 key l            a key (controls.h names); `key left shift` with Shift
//   0.8 drag trunk 0 0.3 0
//                        grab body `trunk` at its COM and hold the mouse's
//                        reference point (dx, dy, dz) [m] away, world frame:
//                        the perturbation's spring pulls (as a Ctrl+right drag)
//   0.8 twist trunk 0 0 0.5
//                        the same with a rotation (rad about x y z): a torque
//   1.0 release          the drag ends
//   1.2 screenshot a.png a PNG of the frame (relative: in the run folder)
//   3.0 quit             the session ends (else: at the scenario's end)
// Times in seconds, non-decreasing. Errors name file:line. Unit-tested in
// tests/viewer_script_test.cc.
#ifndef KUBIR_VIEWER_SCRIPT_H_
#define KUBIR_VIEWER_SCRIPT_H_

#include <string>
#include <vector>

#include "viewer/controls.h"

namespace kubir::viewer {

struct ScriptEvent {
  enum class Kind { kKey, kDrag, kTwist, kRelease, kScreenshot, kQuit };
  double t = 0;
  Kind kind = Kind::kKey;
  Key key = Key::kNone;
  bool shift = false;
  std::string body;              // drag / twist
  double offset[3] = {0, 0, 0};  // drag [m] / twist [rad]
  std::string file;              // screenshot
  int line = 0;
};

// Throws kubir::Error naming origin:line and the bad word.
std::vector<ScriptEvent> ParseScript(const std::string& text,
                                     const std::string& origin);
std::vector<ScriptEvent> LoadScript(const std::string& path);

// Hands out the events in time order.
class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::vector<ScriptEvent> events)
      : events_(std::move(events)) {}
  // the next event due at sim time t (its time <= t), or null
  const ScriptEvent* Next(double t);
  bool done() const { return next_ >= events_.size(); }

 private:
  std::vector<ScriptEvent> events_;
  size_t next_ = 0;
};

}  // namespace kubir::viewer

#endif  // KUBIR_VIEWER_SCRIPT_H_
