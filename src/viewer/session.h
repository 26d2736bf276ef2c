// A live session: the scenario's run stepped by hand (the viewer's physics),
// with the pushes, drags and velocity commands given while it runs; and the
// session written as a scenario, so that `kubir run` of it gives the
// session's log bit for bit.
//
// How each input becomes scenario data (scenarios/README.md):
// - a push key: a `push` disturbance of the key's impulse on the trunk over
//   kPushDuration, from the next step on;
// - a drag (the mouse perturbation): the force and torque MuJoCo's
//   perturbation gives (mjv_applyPerturbForce), held for kDragSteps steps at
//   a time, each hold a `push` disturbance (force and torque at the COM);
// - a command change: an item of `controller.params.gait.command` at the
//   time of the next step (the scenario's own items from then on dropped).
//   The walk reads its command schedule once, when it is reset, so a change
//   re-creates the run from the session scenario and steps it again to the
//   present (the same steps: the walk reads the schedule only at the time
//   it has reached, so the state it comes back to is the one it left).
// Starts and ends of disturbances lie half a step before the steps they
// begin and end at (a start at the first step: 0), so their times, written
// in full, select the same steps when read back. Unit-tested in
// tests/viewer_session_test.cc.
#ifndef KUBIR_VIEWER_SESSION_H_
#define KUBIR_VIEWER_SESSION_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runner/runner.h"
#include "runner/scenario.h"
#include "viewer/controls.h"

namespace kubir::viewer {

// steps a drag's force is held for (one push entry each): 10 ms at 1 ms
inline constexpr int kDragSteps = 10;
// the session's own files in its run folder (beside kubir run's)
inline constexpr const char* kSessionScenario = "scenario.yaml";
inline constexpr const char* kLiveLog = "live_log.csv";

struct LiveCommand {
  double t = 0;  // [s]
  Command v;
};

// What was given by hand, in time order.
struct SessionRecord {
  std::vector<Push> pushes;  // push keys and drag holds
  std::vector<LiveCommand> commands;
  // a command at time t (a second one at the same time replaces it)
  void SetCommand(double t, const Command& v);
};

// The session's scenario: the base scenario file's text (YAML) with `name`
// NAME_live, the resolved model path, `duration`, the recorded pushes after
// the scenario's disturbances, gait.command as the base's items before the
// first recorded one followed by the recorded ones, and no video output.
// Numbers in their shortest round-trip form. Throws kubir::Error when the
// base does not parse.
std::string SessionScenarioYaml(const std::string& base_text,
                                const Scenario& base,
                                const SessionRecord& record, double duration);

// the base's command in force at time t (gait.command items; zero before
// the first), and whether the walk is on gait.command at all
bool HasCommandSchedule(const Scenario& s);
Command ScheduledCommand(const Scenario& s, double t);

// a session's --duration: -1 (the scenario's) or in (0, kMaxRunDuration] s;
// throws kubir::Error otherwise
void CheckSessionDuration(double duration);

struct SessionEnd {
  std::string run_dir;     // "" when nothing was run (no step)
  bool identical = false;  // live_log.csv == log.csv, byte for byte
  std::string difference;  // where they differ, when not identical
  RunSummary summary;      // of the headless run
};

class Session {
 public:
  // Loads the scenario (throws kubir::Error like kubir run); the live log
  // goes to OUT_DIR/live_log.csv (the folder is made). `observer` receives
  // every logged sample (may be null). duration: the session's longest, in
  // (0, kMaxRunDuration] s, or -1 for the scenario's.
  Session(const std::string& scenario_path, const std::string& out_dir,
          RunObserver* observer, double duration = -1);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  Runner& runner() { return *runner_; }
  const mjModel* model() const { return runner_->model(); }
  mjData* data() { return runner_->data(); }
  const Scenario& base() const { return base_; }
  const SessionRecord& record() const { return record_; }
  double time() const;  // of the next step [s]
  std::int64_t steps() const { return steps_; }
  double timestep() const;
  double duration() const { return duration_; }
  bool fallen() const { return fallen_; }
  const std::string& fall_reason() const { return fall_reason_; }
  // no more steps: the fall (when the scenario stops on one) or the end
  bool ended() const;

  // One step (the drag's force sampled first when a hold is due); false
  // when ended.
  bool Step();

  // A push of `force` [N] on `body` for `duration` [s] from the next step.
  void Push(const std::string& body, const Eigen::Vector3d& force,
            double duration);
  // The drag: while set, every kDragSteps steps `force` gives the 6 values
  // (force, torque at the COM, world frame) to hold from that step (false:
  // none, the drag has ended). Clear with an empty function.
  using DragForce =
      std::function<bool(const mjModel*, mjData*, int* body, double xfrc[6])>;
  void SetDrag(DragForce force);
  bool dragging() const { return static_cast<bool>(drag_); }

  // velocity commands (a walk on gait.command only: command_mode())
  bool command_mode() const { return command_mode_; }
  // the command in force: the last one given, else the scenario's
  Command command() const;
  // the command from the next step on; re-creates the run (see above)
  void SetCommand(const Command& v);

  // back to the start: the scenario's own run, nothing recorded
  void Restart();

  // The session's scenario now (SessionScenarioYaml for the steps so far).
  std::string ScenarioYaml() const;
  // Closes the live log, writes OUT_DIR/scenario.yaml and runs it headless
  // into OUT_DIR as kubir run does (log.csv, summary.json, model.xml), then
  // compares live_log.csv with log.csv. Throws kubir::Error when the run
  // fails.
  SessionEnd Finish();

 private:
  void StartRun(const Scenario& s);
  void AddPush(const kubir::Push& p);
  std::string Yaml(double duration) const;
  double NextStart() const;

  std::string out_dir_, base_text_;
  Scenario base_;
  RunObserver* observer_;
  double duration_;
  std::unique_ptr<Runner> runner_;
  SessionRecord record_;
  std::int64_t steps_ = 0;
  bool fallen_ = false;
  std::string fall_reason_;
  DragForce drag_;
  std::int64_t drag_next_ = 0;  // step of the next drag hold
  bool command_mode_ = false;
};

}  // namespace kubir::viewer

#endif  // KUBIR_VIEWER_SESSION_H_
