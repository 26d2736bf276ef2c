#include "viewer/session.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "log/log_writer.h"
#include "runner/run_folder.h"
#include "runner/yaml_document.h"
#include "sim/error.h"

namespace kubir::viewer {

namespace {

// a number as YAML text, read back to the same double
YAML::Node Num(double v) { return YAML::Node(FormatDouble(v)); }

YAML::Node Vec3(const Eigen::Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) n.push_back(Num(v[i]));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node PushNode(const Push& p) {
  YAML::Node n(YAML::NodeType::Map);
  n["type"] = "push";
  n["body"] = p.body;
  n["force"] = Vec3(p.force);
  if (!p.torque.isZero(0)) n["torque"] = Vec3(p.torque);
  if (!p.point.isZero(0)) n["point"] = Vec3(p.point);
  n["start"] = Num(p.start);
  n["duration"] = Num(p.duration);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node CommandNode(const LiveCommand& c) {
  YAML::Node n(YAML::NodeType::Map);
  n["t"] = Num(c.t);
  n["vx"] = Num(c.v.vx);
  n["vy"] = Num(c.v.vy);
  n["yaw_rate_deg"] = Num(c.v.yaw_deg);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// the base's gait.command items (t and the targets; ramps are kept in the
// YAML, this is for the display and the merge)
struct ScheduleItem {
  double t;
  Command v;
};
std::vector<ScheduleItem> Schedule(const Params& p) {
  std::vector<ScheduleItem> out;
  for (int i = 0;; ++i) {
    const std::string pre = "gait.command." + std::to_string(i) + ".";
    if (!p.Has(pre + "t")) break;
    out.push_back({p.Double(pre + "t"),
                   {p.Double(pre + "vx", 0), p.Double(pre + "vy", 0),
                    p.Double(pre + "yaw_rate_deg", 0)}});
  }
  return out;
}

bool SameFiles(const std::string& a, const std::string& b,
               std::string* difference) {
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  if (!fa || !fb) {
    *difference = "cannot read " + std::string(!fa ? a : b);
    return false;
  }
  std::ostringstream sa, sb;
  sa << fa.rdbuf();
  sb << fb.rdbuf();
  const std::string x = sa.str(), y = sb.str();
  if (x == y) return true;
  size_t i = 0;
  while (i < x.size() && i < y.size() && x[i] == y[i]) ++i;
  size_t line = 1;
  for (size_t j = 0; j < i; ++j) line += x[j] == '\n' ? 1 : 0;
  *difference = a + " and " + b + " differ from byte " + std::to_string(i) +
                " (line " + std::to_string(line) + ")";
  return false;
}

}  // namespace

void SessionRecord::SetCommand(double t, const Command& v) {
  if (!commands.empty() && commands.back().t >= t) {
    commands.back().v = v;  // a change while paused: the latest counts
    return;
  }
  commands.push_back({t, v});
}

void CheckSessionDuration(double duration) {
  if (duration != -1 && !(duration > 0 && duration <= kMaxRunDuration)) {
    throw Error("kubir view: --duration " + FormatDouble(duration) +
                " s: expected a number in (0, " +
                FormatDouble(kMaxRunDuration) + "] s");
  }
}

bool HasCommandSchedule(const Scenario& s) {
  return s.params.Has("gait.command.0.t");
}

Command ScheduledCommand(const Scenario& s, double t) {
  Command v;
  for (const ScheduleItem& it : Schedule(s.params)) {
    if (it.t <= t) v = it.v;
  }
  return v;
}

std::string SessionScenarioYaml(const std::string& base_text,
                                const Scenario& base,
                                const SessionRecord& record, double duration) {
  YAML::Node root = LoadYamlDocument(base_text, base.path, "a scenario file");
  if (!root.IsMap()) throw Error(base.path + ": expected a map of keys");
  root["name"] = base.name + "_live";
  root["description"] = "live session of " + base.name + " (kubir view)";
  root["model"] = base.model;
  root["duration"] = Num(duration);
  if (root["outputs"] && root["outputs"]["video"])
    root["outputs"].remove("video");

  if (!record.pushes.empty()) {
    YAML::Node dist = root["disturbances"];
    if (!dist || !dist.IsSequence())
      dist = YAML::Node(YAML::NodeType::Sequence);
    for (const Push& p : record.pushes) dist.push_back(PushNode(p));
    root["disturbances"] = dist;
  }

  if (!record.commands.empty()) {
    const double first = record.commands.front().t;
    YAML::Node items(YAML::NodeType::Sequence);
    const YAML::Node old = root["controller"]["params"]["gait"]["command"];
    if (old && old.IsSequence()) {
      for (const YAML::Node& it : old) {
        if (it["t"] && it["t"].as<double>() < first) items.push_back(it);
      }
    }
    for (const LiveCommand& c : record.commands)
      items.push_back(CommandNode(c));
    root["controller"]["params"]["gait"]["command"] = items;
  }

  YAML::Emitter out;
  out << YAML::Comment("written by kubir view: the session of " + base.path +
                       "; kubir run of this file gives the session's log")
      << YAML::Newline << root;
  return std::string(out.c_str()) + "\n";
}

// ------------------------------- session ---------------------------------

Session::Session(const std::string& scenario_path, const std::string& out_dir,
                 RunObserver* observer, double duration)
    : out_dir_(out_dir), observer_(observer) {
  const std::string path = ResolveScenarioPath(scenario_path);
  base_ = LoadScenario(path);
  std::ifstream f(path, std::ios::binary);
  std::ostringstream text;
  text << f.rdbuf();
  base_text_ = text.str();
  CheckSessionDuration(duration);
  duration_ = duration > 0 ? duration : base_.duration;
  command_mode_ = HasCommandSchedule(base_);
  MakeDirs(out_dir_);
  StartRun(base_);
}

Session::~Session() = default;

void Session::StartRun(const Scenario& s) {
  RunOptions o;
  o.duration = duration_;
  runner_.reset();  // its log closed before the next one opens the file
  runner_ = std::make_unique<Runner>(s, o);
  runner_->LogSteps(out_dir_ + "/" + kLiveLog, observer_);
}

double Session::time() const { return runner_->data()->time; }

// half a step before the next step (0 for the first: a scenario's times
// start at 0)
double Session::NextStart() const {
  return std::max(0.0, time() - 0.5 * timestep());
}
double Session::timestep() const { return runner_->model()->opt.timestep; }

bool Session::ended() const {
  const std::int64_t last = std::llround(duration_ / timestep());
  return steps_ >= last || (fallen_ && base_.stop_on_fall);
}

bool Session::Step() {
  if (ended()) return false;
  if (drag_ && steps_ >= drag_next_) {
    int body = -1;
    double f[6];
    if (drag_(model(), data(), &body, f) && body > 0) {
      kubir::Push p;
      p.body = mj_id2name(model(), mjOBJ_BODY, body);
      // within what a scenario accepts (a wild mouse pulls harder)
      for (int k = 0; k < 3; ++k) {
        p.force[k] = std::clamp(f[k], -kMaxPushForce, kMaxPushForce);
        p.torque[k] = std::clamp(f[3 + k], -kMaxPushTorque, kMaxPushTorque);
      }
      p.start = NextStart();
      p.duration = kDragSteps * timestep();
      AddPush(p);
    }
    drag_next_ = steps_ + kDragSteps;
  }
  std::string reason;
  const bool fell = runner_->StepOnce({}, &reason);
  ++steps_;
  if (fell && !fallen_) {
    fallen_ = true;
    fall_reason_ = reason;
  }
  return true;
}

void Session::AddPush(const kubir::Push& p) {
  runner_->AddPush(p);
  record_.pushes.push_back(p);
}

void Session::Push(const std::string& body, const Eigen::Vector3d& force,
                   double duration) {
  kubir::Push p;
  p.body = body;
  p.force = force;
  p.start = NextStart();
  p.duration = duration;
  AddPush(p);
}

void Session::SetDrag(DragForce force) {
  // a new drag holds its first force from the next step
  if (force && !drag_) drag_next_ = steps_;
  drag_ = std::move(force);
}

void Session::SetCommand(const Command& v) {
  if (!command_mode_) {
    throw Error("scenario '" + base_.name +
                "': the walk is not on velocity commands (gait.command)");
  }
  record_.SetCommand(time(), v);
  // the run again from the session scenario, to the present
  const std::string yaml = Yaml(duration_);
  const Scenario s =
      ParseScenario(yaml, base_.path + " (session)", base_.Dir());
  const std::int64_t n = steps_;
  StartRun(s);
  for (std::int64_t i = 0; i < n; ++i) runner_->StepOnce();
}

void Session::Restart() {
  record_ = SessionRecord();
  steps_ = 0;
  fallen_ = false;
  fall_reason_.clear();
  drag_ = {};
  StartRun(base_);
}

Command Session::command() const {
  if (!record_.commands.empty()) return record_.commands.back().v;
  return ScheduledCommand(base_, time());
}

std::string Session::Yaml(double duration) const {
  return SessionScenarioYaml(base_text_, base_, record_, duration);
}

std::string Session::ScenarioYaml() const { return Yaml(steps_ * timestep()); }

SessionEnd Session::Finish() {
  runner_->CloseStepLog();
  SessionEnd end;
  if (steps_ == 0) return end;
  const std::string path = out_dir_ + "/" + kSessionScenario;
  const std::string yaml = ScenarioYaml();
  WriteFile(path, yaml);
  const Scenario s = ParseScenario(yaml, path, base_.Dir());
  RunOptions o;
  o.out_dir = out_dir_;
  Runner headless(s, o);
  end.summary = headless.Run();
  end.run_dir = out_dir_;
  end.identical = SameFiles(out_dir_ + "/" + kLiveLog, out_dir_ + "/" + kLog,
                            &end.difference);
  return end;
}

}  // namespace kubir::viewer
