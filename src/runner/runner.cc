#include "runner/runner.h"

#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>

#include "controllers/controller.h"
#include "log/log_writer.h"
#include "log/progress.h"
#include "runner/cruise_observer.h"
#include "runner/plugin.h"
#include "runner/run_folder.h"
#include "runner/sensor_readout.h"
#include "runner/terrain_monitor.h"
#include "sim/drive_model.h"
#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/model_overrides.h"
#include "sim/model_stats.h"
#include "sim/model_xml.h"
#include "sim/process.h"
#include "sim/terrain.h"
#include "sim/terrain_geoms.h"

namespace kubir {

namespace {

// a log period must be a whole number of steps, up to rounding of decimals
constexpr double kPeriodRounding = 1e-9;
// the ZMP counts as inside when at least this far inside the polygon [m]
// (the 1 cm margin)
constexpr double kZmpMargin = 0.01;
// a sample counts as single support when exactly one foot is in contact
constexpr int kFeet = 2;
// [m] above its start height plus the highest terrain: no step lifts the
// pelvis so far, only a throw (the robot's legs are 0.9 m long)
constexpr double kThrownHeight = 1.0;

VideoObserverFactory& VideoFactory() {
  static VideoObserverFactory f;
  return f;
}

// SIGINT / SIGTERM / SIGHUP set a flag the stepping loop reads once per step;
// the previous handlers come back when the run ends. The first signal puts the
// default action back, so a second one ends a run stuck in a controller.
volatile std::sig_atomic_t g_signal = 0;

void OnSignal(int sig) {
  g_signal = sig;
  struct sigaction dfl;
  std::memset(&dfl, 0, sizeof(dfl));
  dfl.sa_handler = SIG_DFL;
  sigaction(sig, &dfl, nullptr);  // async-signal-safe
}

class SignalCatcher {
 public:
  explicit SignalCatcher(bool enable) : enabled_(enable) {
    g_signal = 0;
    if (!enabled_) return;
    struct sigaction sa;
    std::memset(&sa, 0, sizeof(sa));
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
    sigaction(SIGHUP, &sa, &old_hup_);
  }
  ~SignalCatcher() {
    if (!enabled_) return;
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGHUP, &old_hup_, nullptr);
  }
  SignalCatcher(const SignalCatcher&) = delete;
  SignalCatcher& operator=(const SignalCatcher&) = delete;

 private:
  bool enabled_;
  struct sigaction old_int_, old_term_, old_hup_;
};

// A phase for a log.csv cell: ',', '"', '%' and control characters
// percent-encoded ("%2C"), so no phase can add a column or a row. Returns
// `phase` itself when nothing needs encoding.
const char* CsvCell(const char* phase, std::string* buf) {
  const auto special = [](unsigned char c) {
    return c == ',' || c == '"' || c == '%' || c < 0x20 || c == 0x7f;
  };
  const char* p = phase;
  while (*p && !special(static_cast<unsigned char>(*p))) ++p;
  if (!*p) return phase;
  buf->assign(phase, p);
  for (; *p; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (special(c)) {
      char hex[4];
      std::snprintf(hex, sizeof(hex), "%%%02X", c);
      *buf += hex;
    } else {
      *buf += static_cast<char>(c);
    }
  }
  return buf->c_str();
}

std::string ObjName(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

bool Finite(const mjtNum* v, int n, int* bad) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      *bad = i;
      return false;
    }
  }
  return true;
}

// per-actuator read-out plan
struct ActuatedJoint {
  std::string name;
  int actuator = -1;
  int joint = -1;  // the robot joint: actuator's own joint or linkage hinge
  int qadr = -1, dadr = -1;
  int loop = -1;  // index into loops, -1 for a direct joint
  double rated = 0;
  double peak_torque = 0, peak_ratio = 0;
  // |motor| / rated over the samples, in kRatioBin bins, and above rated
  std::vector<std::uint32_t> ratio_bins;
  std::int64_t ratio_samples = 0, over_rated = 0;
  // controls the runner clamped (+-inf, beyond +-mjMAXVAL)
  std::int64_t clamped = 0;
  double first_clamp_time = 0, first_clamp_value = 0;
};

// one sample's |motor| / rated into the joint's histogram
void CountRatio(ActuatedJoint* j, double ratio) {
  if (j->ratio_bins.empty()) j->ratio_bins.assign(kRatioBins, 0);
  const double b = std::floor(ratio / kRatioBin);
  ++j->ratio_bins[b < kRatioBins ? static_cast<size_t>(b) : kRatioBins - 1];
  ++j->ratio_samples;
  j->over_rated += ratio > 1;
}

// the nearest-rank `percent` percentile of the histogram, as its bin's
// upper edge
double RatioPercentile(const ActuatedJoint& j, int percent) {
  if (j.ratio_samples == 0) return 0;
  const std::int64_t rank = (percent * j.ratio_samples + 99) / 100;
  std::int64_t seen = 0;
  for (int b = 0; b < kRatioBins; ++b) {
    seen += j.ratio_bins[b];
    if (seen >= rank) return (b + 1) * kRatioBin;
  }
  return kRatioBins * kRatioBin;
}

// summary.json's `model_overrides`: the scenario's entries and what each
// actuator they name became
std::string OverridesJson(const ModelOverrides& asked,
                          const AppliedOverrides& o) {
  nlohmann::json motors = nlohmann::json::object();
  for (const MotorOverride& mo : asked.motors) {
    motors[mo.group] = {{"rating_scale", mo.rating_scale},
                        {"ctrlrange_scale", mo.ctrlrange_scale}};
    if (mo.screw_lead > 0) motors[mo.group]["screw_lead_m"] = mo.screw_lead;
  }
  nlohmann::json acts = nlohmann::json::object();
  for (const OverriddenActuator& a : o.actuators) {
    nlohmann::json j = {{"rated_torque_nm", a.rated_torque},
                        {"ctrl_min", a.ctrl_min},
                        {"ctrl_max", a.ctrl_max},
                        {"gear", a.gear}};
    if (a.screw_lead > 0) {
      j["screw_lead_m"] = a.screw_lead;
      j["screw_armature_kg"] = a.screw_armature;
    }
    acts[a.name] = j;
  }
  return nlohmann::json({{"motors", motors},
                         {"actuators", acts},
                         {"body_mass_scale", o.body_mass_scale},
                         {"total_mass_kg", o.total_mass},
                         {"noslip_iterations", o.noslip_iterations}})
      .dump();
}

}  // namespace

void SetVideoObserverFactory(VideoObserverFactory factory) {
  VideoFactory() = std::move(factory);
}

struct Runner::Impl : public StepContext {
  Scenario sc;
  RunOptions opt;
  ModelPtr model;
  DataPtr data, initial;
  std::unique_ptr<LoadedController> ctl;
  Params params;
  Signals signals;
  std::vector<LinkageLoop> loops;
  std::vector<ActuatedJoint> joints;
  std::unique_ptr<BalanceProbe> probe;
  std::unique_ptr<RunObserver> video;
  // summary.json `walk`: the cruise speed from the logged samples
  CruiseObserver cruise;
  AppliedOverrides overridden;  // the scenario's model_overrides, applied
  std::string model_xml;        // the model that runs (run folder model.xml)
  std::string model_mjb;        // the same, exact (model.mjb)
  std::unique_ptr<TerrainMonitor> terrain;
  // dc_motor: one per actuator, in actuator order (empty: ideal)
  std::vector<ActuatorDrive> drives;
  // the drives as set up, before any step (Restart starts from them)
  std::vector<ActuatorDrive> drives_at_start;

  // pushes, precomputed
  struct ActivePush {
    int body;
    double f[6];
    double point[3];  // body frame, from the COM; zero: at the COM
    bool at_com;
    double start, end;
  };
  std::vector<ActivePush> pushes;
  std::vector<int> pushed_bodies;

  // fall detection
  int pelvis = -1;
  std::vector<char> is_foot;  // per body: a foot or part of one
  bool have_feet = false;

  // log layout and scratch (sized once)
  std::vector<std::string> columns;
  std::vector<double> row;
  std::vector<mjtNum> saved_qpos, saved_qvel, saved_act, next_qpos, next_qvel,
      next_act;
  bool has_phase = false;
  std::string phase_buf;  // an escaped phase
  double gap = 0;         // largest loop gap of the last sample [m]
  std::int64_t log_every = 1, n_steps = 0;

  // one run: outputs, observers, statistics over the samples
  std::optional<LogWriter> csv;
  double step_log_cpu = 0;  // the closed step log's formatter CPU time [s]
  std::vector<RunObserver*> observers;
  double x0 = 0;  // pelvis x at the start [m]
  // pelvis above this height [m] = thrown into the air (a fall too)
  double thrown_z = INFINITY;
  std::int64_t ss_samples = 0, ss_inside = 0;
  // the controller's plan (its signal of role kPlannedSingleSupport), and the
  // walk's first lift-off and last touchdown (time, pelvis x) for its mean
  // speed
  const double* plan_single = nullptr;
  std::int64_t pss_samples = 0, pss_inside = 0;
  int feet_down_prev = -1, pelvis_qx = -1;
  double lift_t = -1, lift_x = 0, land_t = -1, land_x = 0;
  std::chrono::steady_clock::time_point wall0, last_draw;
  double cpu0 = 0;  // ThreadCpuSeconds() at wall0

  // step-wise use (StepOnce): its samples' statistics and the fall
  RunSummary stepwise;
  bool stepwise_started = false;

  // step context
  std::int64_t k = 0;
  double t = 0;
  BalanceState bal;  // the log's read-out of the last sample
  // the sensors (scenario `sensors`), the controller's readings of this tick
  std::unique_ptr<SensorReadout> readout;
  SensorReadings readings;
  // the controller runs every control_every steps; its ctrl held between
  std::int64_t control_every = 1;
  std::vector<mjtNum> held_ctrl;

  double time() const override { return t; }
  std::int64_t step() const override { return k; }
  double timestep() const override { return model->opt.timestep; }
  double control_period() const override {
    return static_cast<double>(control_every) * model->opt.timestep;
  }
  const SensorReadings& sensors() const override { return readings; }
  DriveLimitsView drive_limits(int a, double w) const override {
    DriveLimitsView v;
    if (a < 0 || a >= static_cast<int>(drives.size())) return v;
    const ActuatorDrive& ad = drives[a];
    const DriveLimits l = ad.drive.LimitsAt(w);
    v.modeled = true;
    v.motor_speed = w;
    v.ratio = ad.ratio;
    v.ctrl_max = l.command_max;
    v.ctrl_min = l.command_min;
    v.no_load_speed = l.no_load_speed;
    v.current_limit_torque = l.current_limit_torque;
    v.rated_torque = ad.rated_torque;
    v.winding_temperature = ad.drive.state().T_w;
    v.max_winding_temperature = ad.drive.spec().motor.T_max;
    return v;
  }
  DriveLimitsView drive_limits(int a) const override {
    if (a < 0 || a >= static_cast<int>(drives.size())) return {};
    return drive_limits(a, drives[a].ratio * data->qvel[drives[a].dof]);
  }

  // setup stages, in order
  void Setup();
  void LoadAndConfigureModel();
  void PlanSteps();
  void MakeInitialState();
  void StandOnTerrain(const mjModel* m, mjData* d) const;
  void MapActuatedJoints();
  void FindFeet();
  void PreparePushes();
  void SetUpSensors();
  void AddActivePush(int b, const Push& p);
  void CreateController();
  void CheckInitialState();
  void BuildColumns();
  void SizeScratch();
  void SetUpDrives(mjModel* m);

  // run stages
  RunSummary NewSummary() const;
  void BeginOutputs(const RunFolder* folder, RunObserver* observer);
  void StepAll(RunSummary* sum);
  bool OneStep(RunSummary* sum, const std::function<void()>* control = nullptr);
  void ControlStep(const std::function<void()>* control = nullptr);
  void RecordStep(const mjData* d) const;
  void SaveState();
  void CheckDivergence() const;
  void LogSample(RunSummary* sum);
  bool FallStep(RunSummary* sum) const;
  void ShowProgress(std::int64_t step);
  void ThrowIfSignalled() const;
  void Summarize(RunSummary* sum, std::int64_t steps);
  void WriteOutputs(RunFolder* folder, const RunSummary& sum);
  [[noreturn]] void Fail(RunFolder* folder, const RunSummary& sum);

  void FillRow(const mjData* d);
  std::string DrivesJson(const RunSummary& sum) const;
  void ApplyPushes(mjData* d) const;
  void GuardControls(mjData* d);
  bool CheckFall(const mjData* d, std::string* reason) const;
};

// ---------------------------------- setup -----------------------------------

void Runner::Impl::Setup() {
  LoadAndConfigureModel();  // model, integrator, timestep override
  PlanSteps();              // steps and log period
  MakeInitialState();       // keyframe, seeded perturbation, closed loops
  MapActuatedJoints();      // log read-out per actuator
  FindFeet();               // pelvis, feet, balance probe
  PreparePushes();          // disturbances on bodies
  SetUpSensors();           // sensor layout, realism, control rate
  CreateController();       // plugin, Reset, parameter check
  CheckInitialState();      // no warnings; the initial copy
  BuildColumns();           // log layout
  SizeScratch();            // per-sample buffers
}

void Runner::Impl::LoadAndConfigureModel() {
  // the scene, with the terrain's geoms merged in (flat: as it is)
  if (sc.terrain.Flat()) {
    model = LoadModel(sc.model);
  } else {
    model = LoadModelWithTerrain(sc.model, sc.terrain, sc.seed);
  }
  mjModel* m = model.get();
  if (m->opt.integrator == mjINT_RK4) {
    throw Error("model '" + sc.model +
                "': the runner steps with mj_step1/mj_step2, "
                "which do not support RK4; use Euler or implicit");
  }
  if (sc.timestep > 0 && sc.timestep != m->opt.timestep) {
    // keep the loop closures at 2*dt (the stiffest refsafe allows,
    // model/kubir.xml)
    const double old2 = 2 * m->opt.timestep;
    for (int i = 0; i < m->neq; ++i) {
      if (std::fabs(m->eq_solref[mjNREF * i] - old2) < 1e-12) {
        m->eq_solref[mjNREF * i] = 2 * sc.timestep;
      }
    }
    m->opt.timestep = sc.timestep;
  }
  // design-study overrides (ratings, screw lead, masses), before anything
  // reads the model
  overridden = ApplyModelOverrides(m, sc.overrides, sc.path);
  SetUpDrives(m);
  if (opt.edit_model) opt.edit_model(m);
  // the model as it now is, before anything else compiles XML
  model_xml = SaveLastModelXml(m);
  model_mjb = ModelBinary(m);
}

// `drives`: dc_motor (the default on a model with drive data) sets up a
// drive per actuator; ideal leaves the model as it is
void Runner::Impl::SetUpDrives(mjModel* m) {
  if (!DrivesModeled(m, sc.drives)) {
    if (!sc.drives.overrides.empty())
      throw Error(sc.path + ":" + std::to_string(sc.drives.overrides[0].line) +
                  ": 'drive_overrides': model '" + sc.model +
                  "' has no drive data, so its drives are ideal; there is "
                  "nothing to override");
    return;
  }
  drives =
      kubir::SetUpDrives(m, sc.drives, sc.path, ScrewLeadsSet(m, sc.overrides));
  drives_at_start = drives;
}

void Runner::Impl::PlanSteps() {
  const double dt = model->opt.timestep;
  if (opt.duration != -1 &&
      !(opt.duration > 0 && opt.duration <= kMaxRunDuration)) {
    throw Error("run duration " + FormatDouble(opt.duration) +
                " s: expected a number in (0, " +
                FormatDouble(kMaxRunDuration) + "] s");
  }
  const double duration = opt.duration > 0 ? opt.duration : sc.duration;
  if (duration < 0.5 * dt) {
    throw Error("run duration " + FormatDouble(duration) +
                " s: shorter than one timestep (" + FormatDouble(dt) + " s)");
  }
  n_steps = std::max<std::int64_t>(1, std::llround(duration / dt));
  log_every = std::llround(sc.log_period / dt);
  if (log_every < 1 || std::fabs(log_every * dt - sc.log_period) >
                           kPeriodRounding * sc.log_period + 1e-15) {
    throw Error(
        sc.path + ": 'outputs.log_period' " + FormatDouble(sc.log_period) +
        " s is not a whole number of timesteps (" + FormatDouble(dt) + " s)");
  }
}

void Runner::Impl::MakeInitialState() {
  const mjModel* m = model.get();
  if (data)
    mj_resetData(m, data.get());  // Restart: the same mjData
  else
    data = MakeData(m);
  mjData* d = data.get();
  if (!sc.keyframe.empty()) {
    int key = mj_name2id(m, mjOBJ_KEY, sc.keyframe.c_str());
    if (key < 0) {
      std::string known;
      for (int i = 0; i < m->nkey; ++i) {
        known += (known.empty() ? "" : ", ") + ObjName(m, mjOBJ_KEY, i);
      }
      throw Error(sc.path + ": 'initial.keyframe': model '" + sc.model +
                  "' has no keyframe '" + sc.keyframe +
                  "' (it has: " + (known.empty() ? "none" : known) + ")");
    }
    mj_resetDataKeyframe(m, d, key);
  }
  if (!sc.terrain.Flat()) StandOnTerrain(m, d);
  loops = FindLinkageLoops(m);
  if (sc.qpos_noise > 0) {
    std::mt19937_64 rng(sc.seed);
    std::normal_distribution<double> noise(0.0, sc.qpos_noise);
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] != mjTRN_JOINT) continue;
      int j = mj_name2id(m, mjOBJ_JOINT, ObjName(m, mjOBJ_ACTUATOR, a).c_str());
      if (j < 0) j = m->actuator_trnid[2 * a];
      if (m->jnt_type[j] == mjJNT_HINGE)
        d->qpos[m->jnt_qposadr[j]] += noise(rng);
    }
    if (!loops.empty()) CloseLoops(m, d, loops);
  }
  mj_forward(m, d);
}

// the robot starts standing on the ground under its soles: the root is
// raised by the highest terrain under the sole sites (a start on a landing)
void Runner::Impl::StandOnTerrain(const mjModel* m, mjData* d) const {
  if (m->njnt == 0 || m->jnt_type[0] != mjJNT_FREE) return;
  mj_kinematics(m, d);
  const std::vector<TerrainBox> boxes = TerrainBoxesFromModel(m);
  double top = 0;
  for (const char* site : {"left_sole", "right_sole"}) {
    const int id = mj_name2id(m, mjOBJ_SITE, site);
    if (id < 0) continue;
    top = std::max(
        top, SurfaceAt(boxes, d->site_xpos[3 * id], d->site_xpos[3 * id + 1])
                 .height);
  }
  d->qpos[m->jnt_qposadr[0] + 2] += top;
}

// actuated joints, named after their actuators
void Runner::Impl::MapActuatedJoints() {
  const mjModel* m = model.get();
  for (int a = 0; a < m->nu; ++a) {
    ActuatedJoint aj;
    aj.name = ObjName(m, mjOBJ_ACTUATOR, a);
    aj.actuator = a;
    if (aj.name.empty())
      throw Error("model '" + sc.model + "': actuator " + std::to_string(a) +
                  " has no name");
    for (size_t i = 0; i < loops.size(); ++i) {
      if (loops[i].actuator == a) aj.loop = static_cast<int>(i);
    }
    if (aj.loop >= 0) {
      aj.joint = loops[aj.loop].hinge;
      aj.rated = loops[aj.loop].rated_torque;
    } else {
      if (m->actuator_trntype[a] != mjTRN_JOINT) {
        throw Error("model '" + sc.model + "': actuator '" + aj.name +
                    "' must drive a joint");
      }
      aj.joint = m->actuator_trnid[2 * a];
      int rid =
          mj_name2id(m, mjOBJ_NUMERIC, ("rated_torque/" + aj.name).c_str());
      if (rid >= 0 && m->numeric_size[rid] > 0)
        aj.rated = m->numeric_data[m->numeric_adr[rid]];
    }
    aj.qadr = m->jnt_qposadr[aj.joint];
    aj.dadr = m->jnt_dofadr[aj.joint];
    joints.push_back(aj);
  }
}

// feet, pelvis and the balance probe
void Runner::Impl::FindFeet() {
  const mjModel* m = model.get();
  pelvis = mj_name2id(m, mjOBJ_BODY, "pelvis");
  if (pelvis < 0) pelvis = m->nbody > 1 ? 1 : 0;
  is_foot.assign(m->nbody, 0);
  const int feet[kFeet] = {mj_name2id(m, mjOBJ_BODY, "left_foot"),
                           mj_name2id(m, mjOBJ_BODY, "right_foot")};
  have_feet = feet[0] >= 0 && feet[1] >= 0;
  for (int b = 1; b < m->nbody; ++b) {
    for (int p = b; p > 0; p = m->body_parentid[p]) {
      if (p == feet[0] || p == feet[1]) is_foot[b] = 1;
    }
  }
  if (have_feet) probe = std::make_unique<BalanceProbe>(m);
  terrain = std::make_unique<TerrainMonitor>(m);
}

void Runner::Impl::PreparePushes() {
  const mjModel* m = model.get();
  for (const Push& p : sc.pushes) {
    int b = mj_name2id(m, mjOBJ_BODY, p.body.c_str());
    if (b < 0) {
      throw Error(sc.path + ":" + std::to_string(p.line) +
                  ": 'disturbances': model has no body '" + p.body + "'");
    }
    AddActivePush(b, p);
  }
}

// one push, precomputed, and its body among the pushed ones
void Runner::Impl::AddActivePush(int b, const Push& p) {
  pushes.push_back({b,
                    {p.force[0], p.force[1], p.force[2], p.torque[0],
                     p.torque[1], p.torque[2]},
                    {p.point[0], p.point[1], p.point[2]},
                    p.point.isZero(0),
                    p.start,
                    p.start + p.duration});
  if (std::find(pushed_bodies.begin(), pushed_bodies.end(), b) ==
      pushed_bodies.end()) {
    pushed_bodies.push_back(b);
  }
}

// the controller's sensors and rate (scenario `sensors`)
void Runner::Impl::SetUpSensors() {
  const mjModel* m = model.get();
  const double dt = m->opt.timestep;
  control_every = 1;
  if (sc.sensors.control_rate > 0) {
    const double ratio = 1.0 / (dt * sc.sensors.control_rate);
    control_every = std::llround(ratio);
    if (control_every < 1 ||
        std::fabs(ratio - static_cast<double>(control_every)) >
            kPeriodRounding * ratio) {
      throw Error(
          sc.path + ":" + std::to_string(sc.sensors.control_rate_line) +
          ": 'sensors.control_rate': " + FormatDouble(sc.sensors.control_rate) +
          " Hz does not divide the physics rate (" + FormatDouble(1.0 / dt) +
          " Hz): the controller runs every whole number of steps");
    }
  }
  held_ctrl.assign(m->nu, 0.0);
  readout = std::make_unique<SensorReadout>(m, data.get(), sc.sensors);
  readout->Size(&readings);
  readout->Start(data.get(), drives, sc.seed);
}

void Runner::Impl::CreateController() {
  ctl = LoadController(sc.controller);
  params = sc.params;
  ControllerSetup setup;
  setup.m = model.get();
  setup.d = data.get();
  setup.params = &params;
  setup.signals = &signals;
  setup.seed = sc.seed;
  setup.scenario_dir = sc.Dir();
  setup.context = this;  // the drives and readings of the initial state
  ctl->Reset(setup);
  for (const std::string& key : params.Unused()) {
    const int line = params.LineOf(key);
    throw Error((sc.path.empty() ? std::string("scenario") : sc.path) +
                (line > 0 ? ":" + std::to_string(line) : "") +
                ": 'controller.params." + key +
                "': unknown parameter for controller '" + sc.controller + "'");
  }
  has_phase = ctl->Phase() != nullptr;
  plan_single = signals.Role(SignalRole::kPlannedSingleSupport);
}

void Runner::Impl::CheckInitialState() {
  const mjModel* m = model.get();
  const mjData* d = data.get();
  if (WarningCount(d) > 0) {
    std::string w;
    for (const std::string& s : DescribeWarnings(d)) w += " " + s;
    throw Error("scenario '" + sc.name +
                "': MuJoCo warnings in the initial state:" + w);
  }
  initial = MakeData(m);
  mj_copyData(initial.get(), m, d);
}

void Runner::Impl::BuildColumns() {
  const mjModel* m = model.get();
  columns.clear();
  columns.push_back("time");
  for (int i = 0; i < m->nq; ++i)
    columns.push_back("qpos_" + std::to_string(i));
  for (int i = 0; i < m->nv; ++i)
    columns.push_back("qvel_" + std::to_string(i));
  for (const ActuatedJoint& j : joints) {
    for (const char* s : {"_q", "_qd", "_ctrl", "_tau"})
      columns.push_back(j.name + s);
    if (j.loop >= 0) {
      for (const char* s :
           {"_screw_d", "_screw_f", "_arm", "_motor_tau", "_rated_ratio"}) {
        columns.push_back(j.name + s);
      }
    }
    if (!drives.empty()) {
      for (const char* s : {"_motor_rpm", "_current", "_voltage", "_power",
                            "_winding_temp", "_drive_limit"})
        columns.push_back(j.name + s);
    }
  }
  if (probe) {
    for (const char* s :
         {"zmp_x", "zmp_y", "zmp_margin", "cop_x", "cop_y", "com_x", "com_y",
          "com_z", "left_contact", "right_contact", "left_fz", "right_fz"}) {
      columns.push_back(s);
    }
  }
  columns.push_back("max_loop_gap");
  for (const auto& [name, ptr] : signals.entries())
    columns.push_back("sig_" + name);
  if (has_phase) columns.push_back("phase");
}

// the numeric columns, in BuildColumns' order (phase is separate); needs bal
void Runner::Impl::FillRow(const mjData* d) {
  const mjModel* m = model.get();
  double* r = row.data();
  *r++ = d->time;
  r = std::copy(d->qpos, d->qpos + m->nq, r);
  r = std::copy(d->qvel, d->qvel + m->nv, r);
  for (ActuatedJoint& j : joints) {
    const double motor = d->actuator_force[j.actuator];
    *r++ = d->qpos[j.qadr];
    *r++ = d->qvel[j.dadr];
    *r++ = d->ctrl[j.actuator];
    double tau;
    if (j.loop >= 0) {
      const LinkageLoop& l = loops[j.loop];
      const double f = ScrewForce(m, d, l);
      const double arm = MomentArm(m, d, l);
      tau = f * arm;
      *r++ = tau;
      *r++ = ScrewLength(m, d, l);
      *r++ = f;
      *r++ = arm;
      *r++ = motor;
      *r++ = j.rated > 0 ? std::fabs(motor) / j.rated : 0.0;
    } else {
      tau = d->qfrc_actuator[j.dadr];
      *r++ = tau;
    }
    if (!drives.empty()) {
      const DriveState& ds = drives[j.actuator].drive.state();
      *r++ = ds.speed / kRpmToRadS;
      *r++ = ds.current;
      *r++ = ds.voltage;
      *r++ = ds.power;
      *r++ = ds.T_w;
      *r++ = static_cast<double>(static_cast<int>(ds.limit));
    }
    j.peak_torque = std::max(j.peak_torque, std::fabs(tau));
    if (j.rated > 0) {
      const double ratio = std::fabs(motor) / j.rated;
      j.peak_ratio = std::max(j.peak_ratio, ratio);
      CountRatio(&j, ratio);
    }
  }
  if (probe) {
    *r++ = bal.zmp[0];
    *r++ = bal.zmp[1];
    *r++ = bal.zmp_margin;
    *r++ = bal.cop[0];
    *r++ = bal.cop[1];
    *r++ = bal.com[0];
    *r++ = bal.com[1];
    *r++ = bal.com[2];
    *r++ = bal.feet[0].in_contact ? 1 : 0;
    *r++ = bal.feet[1].in_contact ? 1 : 0;
    *r++ = bal.feet[0].force[2];
    *r++ = bal.feet[1].force[2];
  }
  gap = loops.empty() ? 0.0 : MaxLoopGap(m, d, loops);
  *r++ = gap;
  for (const auto& [name, ptr] : signals.entries()) *r++ = *ptr;
}

void Runner::Impl::ApplyPushes(mjData* d) const {
  for (int b : pushed_bodies)
    std::fill(d->xfrc_applied + 6 * b, d->xfrc_applied + 6 * b + 6, 0.0);
  for (const ActivePush& p : pushes) {
    if (d->time >= p.start && d->time < p.end) {
      double* x = d->xfrc_applied + 6 * p.body;
      for (int i = 0; i < 6; ++i) x[i] += p.f[i];
      if (p.at_com) continue;
      // the moment of the force about the COM: (R point) x f
      double r[3], tau[3];
      mju_rotVecMat(r, p.point, d->xmat + 9 * p.body);
      mju_cross(tau, r, p.f);
      for (int i = 0; i < 3; ++i) x[3 + i] += tau[i];
    }
  }
}

// needs kinematics and contacts of the current state (valid after mj_step2)
bool Runner::Impl::CheckFall(const mjData* d, std::string* reason) const {
  const mjModel* m = model.get();
  if (d->xpos[3 * pelvis + 2] < sc.fall_height) {
    *reason = "pelvis below " + FormatDouble(sc.fall_height) + " m";
    return true;
  }
  // no gait lifts it so far: the robot was thrown (a push, a blow-up)
  if (d->xpos[3 * pelvis + 2] > thrown_z) {
    *reason =
        "pelvis above " + FormatDouble(thrown_z) + " m (thrown into the air)";
    return true;
  }
  if (!have_feet) return false;
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    if ((b1 == 0) == (b2 == 0)) continue;  // not robot-ground
    const int b = b1 == 0 ? b2 : b1;
    if (!is_foot[b]) {
      *reason = "body '" + ObjName(m, mjOBJ_BODY, b) + "' touches the ground";
      return true;
    }
  }
  return false;
}

void Runner::Impl::SizeScratch() {
  const mjModel* m = model.get();
  row.assign(columns.size() - (has_phase ? 1 : 0), 0.0);  // numeric cells
  saved_qpos.resize(m->nq);
  saved_qvel.resize(m->nv);
  saved_act.resize(m->na);
  next_qpos.resize(m->nq);
  next_qvel.resize(m->nv);
  next_act.resize(m->na);
}

// ---------------------------------- guards ----------------------------------

// Controls MuJoCo would reject (|u| > mjMAXVAL, inf) are clamped to the
// actuator's ctrlrange and counted; NaN is left for MuJoCo to reject (the run
// then fails as diverged).
void Runner::Impl::GuardControls(mjData* d) {
  const mjModel* m = model.get();
  for (ActuatedJoint& j : joints) {
    double& u = d->ctrl[j.actuator];
    if (!(std::fabs(u) > mjMAXVAL)) continue;
    if (!m->actuator_ctrllimited[j.actuator]) {
      throw Error("controller '" + sc.controller +
                  "' at t = " + FormatDouble(t) + " s: ctrl " +
                  FormatDouble(u) + " for actuator '" + j.name +
                  "', which has no ctrlrange to clamp it to");
    }
    if (j.clamped++ == 0) {
      j.first_clamp_time = t;
      j.first_clamp_value = u;
    }
    u = u > 0 ? m->actuator_ctrlrange[2 * j.actuator + 1]
              : m->actuator_ctrlrange[2 * j.actuator];
  }
}

double ThreadCpuSeconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0;
  return static_cast<double>(ts.tv_sec) +
         1e-9 * static_cast<double>(ts.tv_nsec);
}

Runner::Runner(const Scenario& scenario, const RunOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->sc = scenario;
  impl_->opt = options;
  const std::string video =
      !options.video_file.empty() ? options.video_file : scenario.video.file;
  if (!video.empty() && !VideoFactory()) {
    throw Error("video '" + video +
                "': video output is not available in this build yet "
                "(renderer integration pending); run without --video / "
                "outputs.video.file");
  }
  impl_->Setup();
  if (!video.empty()) {
    VideoOptions vo = scenario.video;
    vo.file = video;
    impl_->video = VideoFactory()(scenario, vo);
  }
}

Runner::~Runner() = default;

const mjModel* Runner::model() const { return impl_->model.get(); }
const mjData* Runner::initial_data() const { return impl_->initial.get(); }
const std::vector<std::string>& Runner::columns() const {
  return impl_->columns;
}
std::int64_t Runner::planned_steps() const { return impl_->n_steps; }
const Scenario& Runner::scenario() const { return impl_->sc; }
mjData* Runner::data() { return impl_->data.get(); }

// ------------------------------ step by step --------------------------------

bool Runner::StepOnce(const std::function<void()>& control,
                      std::string* fall_reason) {
  Impl& s = *impl_;
  if (!s.stepwise_started) {  // what StepAll sets up before its first step
    s.stepwise_started = true;
    s.stepwise = RunSummary();
    s.terrain->Start(s.model.get(), s.data.get());
    ClearMujocoWarnings();
  }
  // Run's step, its log read-out included: what it leaves in mjData is
  // part of the state the next step starts from
  s.OneStep(&s.stepwise, &control);
  ++s.k;
  if (fall_reason) *fall_reason = s.stepwise.fall_reason;
  return s.stepwise.fell;
}

void Runner::Restart(std::uint64_t seed) {
  Impl& s = *impl_;
  if (!s.sc.terrain.Flat() && seed != s.sc.seed) {
    throw Error("scenario '" + s.sc.name +
                "': its terrain is generated from seed " +
                std::to_string(s.sc.seed) + "; seed " + std::to_string(seed) +
                " needs a new run (a new model)");
  }
  s.sc.seed = seed;
  s.MakeInitialState();          // keyframe, seeded perturbation, closed loops
  s.drives = s.drives_at_start;  // windings at ambient, no counts
  s.readout->Start(s.data.get(), s.drives, seed);  // the initial readings
  s.signals.Clear();
  s.CreateController();   // the plugin again, Reset with the seed
  s.CheckInitialState();  // no warnings; the initial copy
  s.k = 0;
  s.t = s.data->time;
  s.stepwise_started = false;
  s.pushes.clear();  // the scenario's pushes only
  s.pushed_bodies.clear();
  s.PreparePushes();
}

void Runner::AddPush(const Push& push) {
  Impl& s = *impl_;
  const int b = mj_name2id(s.model.get(), mjOBJ_BODY, push.body.c_str());
  if (b <= 0) {
    throw Error("push: model has no body '" + push.body +
                "' (the world body cannot be pushed)");
  }
  s.AddActivePush(b, push);
}

void Runner::LogSteps(const std::string& path, RunObserver* observer) {
  Impl& s = *impl_;
  s.csv.reset();
  if (!path.empty()) {
    s.csv.emplace();
    s.csv->Open(path, s.columns);
  }
  s.observers.clear();
  if (observer) {
    s.observers.push_back(observer);
    observer->Begin(s.model.get(), s.data.get(), s.columns, s.ctl->get());
  }
}

void Runner::CloseStepLog() {
  Impl& s = *impl_;
  if (s.csv) {
    s.csv->Close();
    s.step_log_cpu = s.csv->formatter_cpu_seconds();
  }
  s.csv.reset();
}

double Runner::step_log_cpu_seconds() const {
  const Impl& s = *impl_;
  return s.csv ? s.csv->formatter_cpu_seconds() : s.step_log_cpu;
}

// ----------------------------------- run ------------------------------------

RunSummary Runner::Run(RunObserver* observer) {
  Impl& s = *impl_;
  RunSummary sum = s.NewSummary();
  std::optional<RunFolder> folder;
  if (!s.opt.out_dir.empty()) folder.emplace(s.opt.out_dir);
  SignalCatcher signals(s.opt.handle_signals);
  RunFolder* f = folder ? &*folder : nullptr;
  try {
    s.BeginOutputs(f, observer);  // log.csv.partial, observers' Begin
    s.StepAll(&sum);              // the stepping loop, samples, fall
    s.Summarize(&sum, s.k);       // statistics, observers' Finish
    s.WriteOutputs(f, sum);       // summary.json, files into the folder
  } catch (...) {
    s.Fail(f, sum);  // the failed state, then the error
  }
  for (RunObserver* o : s.observers) o->End(sum);
  return sum;
}

RunSummary Runner::Impl::NewSummary() const {
  RunSummary sum;
  sum.scenario = sc.name;
  sum.scenario_file = sc.path;
  sum.model = sc.model;
  sum.controller = sc.controller;
  sum.seed = sc.seed;
  sum.timestep = model->opt.timestep;
  if (!sc.overrides.Empty())
    sum.extra.emplace_back("model_overrides",
                           OverridesJson(sc.overrides, overridden));
  return sum;
}

void Runner::Impl::BeginOutputs(const RunFolder* folder,
                                RunObserver* observer) {
  if (folder) {
    WriteFile(folder->Temp(kModelXml), model_xml);
    if (sc.model_mjb) WriteFile(folder->Temp(kModelMjb), model_mjb);
    csv.emplace();
    csv->Open(folder->Temp(kLogPartial), columns);
  }
  observers.clear();
  observers.push_back(&cruise);
  if (video) observers.push_back(video.get());
  if (observer) observers.push_back(observer);
  for (RunObserver* o : observers)
    o->Begin(model.get(), data.get(), columns, ctl->get());
}

void Runner::Impl::StepAll(RunSummary* sum) {
  const mjModel* m = model.get();
  mjData* d = data.get();
  x0 = d->xpos[3 * pelvis];
  // the highest terrain surface (0: the floor)
  double top = 0;
  for (const TerrainBox& b : TerrainBoxesFromModel(m))
    top = std::max(top, b.center[2] + b.rot.row(2).cwiseAbs().dot(b.half));
  thrown_z = d->xpos[3 * pelvis + 2] + std::max(0.0, top) + kThrownHeight;
  terrain->Start(m, d);
  ss_samples = ss_inside = 0;
  pss_samples = pss_inside = 0;
  feet_down_prev = -1;
  lift_t = land_t = -1;
  // the pelvis's free joint gives its x at every sample
  pelvis_qx = -1;
  if (m->body_jntnum[pelvis] > 0 &&
      m->jnt_type[m->body_jntadr[pelvis]] == mjJNT_FREE) {
    pelvis_qx = m->jnt_qposadr[m->body_jntadr[pelvis]];
  }
  ClearMujocoWarnings();
  wall0 = last_draw = std::chrono::steady_clock::now();
  cpu0 = ThreadCpuSeconds();
  for (k = 0; k < n_steps; ++k) {
    ThrowIfSignalled();
    if (OneStep(sum)) {
      ++k;
      break;
    }
    ShowProgress(k);
  }
}

// step k: true when a fall ends the run
bool Runner::Impl::OneStep(RunSummary* sum,
                           const std::function<void()>* control) {
  const bool sample = k % log_every == 0;
  ControlStep(control);  // mj_step1, controller, pushes
  if (sample) SaveState();
  // actuation, accelerations, constraint forces, then integration
  mj_step2(model.get(), data.get());
  CheckDivergence();
  // the sensors of the state this step started from (time t)
  readout->Record(t, data.get(), drives);
  if (sample) LogSample(sum);
  return FallStep(sum);
}

// positions, velocities, collisions of the current state; the controller's
// ctrl (at its ticks; held between them); the pushes
void Runner::Impl::ControlStep(const std::function<void()>* control) {
  const mjModel* m = model.get();
  mjData* d = data.get();
  mj_step1(m, d);
  t = d->time;
  if (k % control_every == 0) {
    if (control && *control) {
      (*control)();  // step-wise use: the caller's controller
    } else {
      readout->Fill(d, &readings);
      ctl->Step(m, d, *this);
    }
    GuardControls(d);
    if (control_every > 1)
      std::copy(d->ctrl, d->ctrl + m->nu, held_ctrl.begin());
  } else {
    std::copy(held_ctrl.begin(), held_ctrl.end(), d->ctrl);
  }
  if (!drives.empty()) StepDrives(d, &drives, m->opt.timestep);
  if (!pushes.empty()) ApplyPushes(d);
  if (opt.step_record) RecordStep(d);
}

// bench: what mj_step2 starts from (RunOptions::step_record)
void Runner::Impl::RecordStep(const mjData* d) const {
  const mjModel* m = model.get();
  std::vector<double>& r = *opt.step_record;
  r.push_back(d->time);
  r.insert(r.end(), d->qpos, d->qpos + m->nq);
  r.insert(r.end(), d->qvel, d->qvel + m->nv);
  r.insert(r.end(), d->act, d->act + m->na);
  r.insert(r.end(), d->qacc_warmstart, d->qacc_warmstart + m->nv);
  r.insert(r.end(), d->ctrl, d->ctrl + m->nu);
  r.insert(r.end(), d->xfrc_applied, d->xfrc_applied + 6 * m->nbody);
}

// the state of t_k, put back by LogSample after mj_step2
void Runner::Impl::SaveState() {
  const mjModel* m = model.get();
  const mjData* d = data.get();
  std::copy(d->qpos, d->qpos + m->nq, saved_qpos.begin());
  std::copy(d->qvel, d->qvel + m->nv, saved_qvel.begin());
  std::copy(d->act, d->act + m->na, saved_act.begin());
}

// divergence: warnings (MuJoCo resets silently on bad qacc), NaN, time
void Runner::Impl::CheckDivergence() const {
  const mjModel* m = model.get();
  const mjData* d = data.get();
  if (WarningCount(d) > 0 || d->time <= t) {
    std::string w;
    for (const std::string& x : DescribeWarnings(d)) w += " " + x;
    for (const std::string& x : MujocoWarnings()) w += " [" + x + "]";
    if (w.empty()) w = " time did not advance";
    throw Error("scenario '" + sc.name + "': simulation diverged at t = " +
                FormatDouble(t) + " s (step " + std::to_string(k) + "):" + w);
  }
  int bad = -1;
  const char* what = nullptr;
  if (!Finite(d->qpos, m->nq, &bad))
    what = "qpos";
  else if (!Finite(d->qvel, m->nv, &bad))
    what = "qvel";
  else if (!Finite(d->qacc, m->nv, &bad))
    what = "qacc";
  if (what) {
    throw Error("scenario '" + sc.name + "': simulation diverged at t = " +
                FormatDouble(t) + " s (step " + std::to_string(k) +
                "): non-finite " + what + "[" + std::to_string(bad) + "]");
  }
}

// one log row: the state of t_k put back while reading out what mj_step2
// computed for it; balance statistics over the samples
void Runner::Impl::LogSample(RunSummary* sum) {
  const mjModel* m = model.get();
  mjData* d = data.get();
  std::copy(d->qpos, d->qpos + m->nq, next_qpos.begin());
  std::copy(d->qvel, d->qvel + m->nv, next_qvel.begin());
  std::copy(d->act, d->act + m->na, next_act.begin());
  const double t_next = d->time;
  std::copy(saved_qpos.begin(), saved_qpos.end(), d->qpos);
  std::copy(saved_qvel.begin(), saved_qvel.end(), d->qvel);
  std::copy(saved_act.begin(), saved_act.end(), d->act);
  d->time = t;
  // cacc: mj_step2's own (its sensor stage ran mj_rnePostConstraint on
  // this state) where the model's sensors make it compute it
  if (probe) probe->EvaluateAfterStep(m, d, &bal);
  if (probe) terrain->Sample(m, d, bal, t);
  FillRow(d);
  const char* phase = has_phase ? ctl->Phase() : nullptr;
  if (has_phase && !phase) phase = "";
  if (csv) {
    csv->Row(row.data(), static_cast<int>(row.size()),
             phase ? CsvCell(phase, &phase_buf) : nullptr);
  }
  for (RunObserver* o : observers) o->Sample(m, d, row.data(), bal, phase);
  std::copy(next_qpos.begin(), next_qpos.end(), d->qpos);
  std::copy(next_qvel.begin(), next_qvel.end(), d->qvel);
  std::copy(next_act.begin(), next_act.end(), d->act);
  d->time = t_next;
  ++sum->samples;

  if (probe) {
    const int feet_down =
        (bal.feet[0].in_contact ? 1 : 0) + (bal.feet[1].in_contact ? 1 : 0);
    if (feet_down == 1) {
      ++ss_samples;
      if (bal.zmp_margin >= kZmpMargin) ++ss_inside;
    }
    if (plan_single && *plan_single > 0.5) {
      ++pss_samples;
      if (bal.zmp_margin >= kZmpMargin) ++pss_inside;
    }
    if (pelvis_qx >= 0) {
      const double x = row[1 + pelvis_qx];  // the sample's qpos
      if (feet_down_prev == 2 && feet_down == 1 && lift_t < 0) {
        lift_t = t;
        lift_x = x;
      }
      if (feet_down_prev == 1 && feet_down == 2) {
        land_t = t;
        land_x = x;
      }
    }
    feet_down_prev = feet_down;
  }
  sum->max_loop_gap = std::max(sum->max_loop_gap, gap);
}

// the fall, checked every step; true when it ends the run
bool Runner::Impl::FallStep(RunSummary* sum) const {
  if (!sum->fell && CheckFall(data.get(), &sum->fall_reason)) {
    sum->fell = true;
    sum->fall_time = t;
    return sc.stop_on_fall;
  }
  return false;
}

void Runner::Impl::ShowProgress(std::int64_t step) {
  if (opt.progress && (step & 255) == 0) {
    const mjData* d = data.get();
    const double total_time = n_steps * model->opt.timestep;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw > std::chrono::milliseconds(100)) {
      last_draw = now;
      const double wall = std::chrono::duration<double>(now - wall0).count();
      DrawProgress("", static_cast<double>(step) / n_steps,
                   "t = %.2f / %.2f s  %.2fx real time", d->time, total_time,
                   wall > 0 ? d->time / wall : 0);
    }
  }
}

void Runner::Impl::Summarize(RunSummary* sum, std::int64_t steps) {
  const mjModel* m = model.get();
  mjData* d = data.get();
  // the log's formatting thread finishes the rows so far: its work is part
  // of the loop's wall time, and its CPU time part of the loop's
  if (csv) csv->Drain();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
          .count();
  if (opt.progress) {
    DrawProgress("", 1.0, "t = %.2f / %.2f s  %.2fx real time", d->time,
                 n_steps * m->opt.timestep, wall > 0 ? d->time / wall : 0);
    std::fprintf(stderr, "\n");
  }
  sum->steps = steps;
  sum->sim_time = d->time - initial->time;
  sum->wall_time = wall;
  sum->cpu_time =
      ThreadCpuSeconds() - cpu0 + (csv ? csv->formatter_cpu_seconds() : 0.0);
  sum->steps_per_s = wall > 0 ? steps / wall : 0;
  sum->realtime_factor = wall > 0 ? sum->sim_time / wall : 0;
  // d->xpos is of the last step's start; run kinematics for the end state
  mj_kinematics(m, d);
  sum->distance_forward = d->xpos[3 * pelvis] - x0;
  sum->single_support_time = ss_samples * log_every * m->opt.timestep;
  sum->zmp_inside_fraction =
      ss_samples > 0 ? static_cast<double>(ss_inside) / ss_samples : -1;
  sum->speed_time = lift_t >= 0 && land_t > lift_t ? land_t - lift_t : -1;
  sum->mean_forward_speed =
      sum->speed_time > 0 ? (land_x - lift_x) / sum->speed_time : 0;
  sum->planned_single_support_time =
      plan_single ? pss_samples * log_every * m->opt.timestep : -1;
  sum->zmp_inside_planned_fraction =
      pss_samples > 0 ? static_cast<double>(pss_inside) / pss_samples : -1;
  sum->extra.emplace_back("terrain", terrain->Json(m, d, sc.terrain));
  ctl->get()->SummaryEntries(&sum->extra);
  for (const ActuatedJoint& j : joints) {
    sum->joints.push_back(
        {j.name, j.peak_torque, j.peak_ratio, RatioPercentile(j, 95),
         j.ratio_samples > 0 ? static_cast<double>(j.over_rated) /
                                   static_cast<double>(j.ratio_samples)
                             : 0.0});
    if (j.clamped > 0) {
      sum->control_warnings.push_back(
          "actuator '" + j.name + "': ctrl " +
          FormatDouble(j.first_clamp_value) +
          " at t = " + FormatDouble(j.first_clamp_time) +
          " s clamped to its ctrlrange (" + std::to_string(j.clamped) +
          " step" + (j.clamped > 1 ? "s" : "") + " clamped)");
    }
  }
  sum->extra.emplace_back("drives", DrivesJson(*sum));
  sum->warnings = DescribeWarnings(d);
  for (const std::string& x : MujocoWarnings()) sum->warnings.push_back(x);
  for (RunObserver* o : observers) o->Finish(sum);
}

// summary.json's `drives` (scenarios/README.md): per joint and per run
std::string Runner::Impl::DrivesJson(const RunSummary& sum) const {
  using nlohmann::json;
  if (drives.empty()) return json({{"model", "ideal"}}).dump();
  const double dt = model->opt.timestep;
  const auto time_or_null = [](double t) {
    return t >= 0 ? json(t) : json(nullptr);
  };
  json joints = json::object();
  double energy = 0, net = 0;
  json first = nullptr;
  double first_t = -1;
  for (const ActuatorDrive& a : drives) {
    const MotorSpec& mo = a.drive.spec().motor;
    const double n = a.steps > 0 ? static_cast<double>(a.steps) : 1.0;
    json j = {
        {"motor", a.motor},
        {"no_load_speed_rpm", a.no_load_speed / kRpmToRadS},
        {"peak_speed_rpm", a.peak_speed / kRpmToRadS},
        {"peak_speed_ratio", a.peak_speed / a.no_load_speed},
        {"p95_speed_ratio", SpeedP95(a)},
        {"voltage_limit_fraction", a.at_voltage / n},
        {"current_limit_fraction", a.at_current / n},
        {"rms_torque_rated_ratio",
         std::sqrt(a.sum_torque2 / n) / a.rated_torque},
        {"first_voltage_limit_s", time_or_null(a.first_voltage)},
        {"first_current_limit_s", time_or_null(a.first_current)},
    };
    if (mo.kind == MotorKind::kDc) {
      // the motor's line for the report's torque-speed plane
      j["kM_nm_per_a"] = mo.kM;
      j["kn_rpm_per_v"] = mo.kn;
      j["resistance_ohm"] = mo.R25;
      j["supply_voltage_v"] = a.drive.spec().supply_voltage;
      j["current_limit_a"] = a.drive.spec().current_limit;
      j["rated_torque_nm"] = a.rated_torque;
      // the reductions' speed limits at the motor shaft (the report's
      // torque-speed plane): the gearhead's input, the RV's or Harmonic
      // Drive's input times the gearhead ratio
      if (a.max_input_speed > 0)
        j["max_input_speed_rpm"] = a.max_input_speed / kRpmToRadS;
      if (a.reducer_max_input_speed > 0)
        j["reducer_max_motor_speed_rpm"] = a.reducer_max_input_speed *
                                           (a.gearhead > 0 ? a.gearhead : 1) /
                                           kRpmToRadS;
      j["peak_winding_temp_c"] = a.peak_temperature;
      j["winding_temp_margin_c"] = mo.T_max - a.peak_temperature;
      j["electrical_energy_j"] = a.energy;
      j["net_electrical_energy_j"] = a.net_energy;
      energy += a.energy;
      net += a.net_energy;
    }
    json over = json::object();
    if (a.screw_lead > 0) {
      over["feed_force_over_intermittent_s"] = a.over_feed * dt;
      over["axial_load_over_dynamic_s"] = a.over_axial * dt;
    }
    if (a.stage_torque_rating > 0)
      over["gearhead_torque_over_intermittent_s"] = a.over_stage * dt;
    if (a.max_input_speed > 0)
      over["input_speed_over_max_s"] = a.over_input * dt;
    if (a.reducer_max_input_speed > 0)
      over["reducer_input_speed_over_max_s"] = a.over_reducer_input * dt;
    j["overloads"] = over;
    joints[a.name] = j;
    for (const auto& [t, what] :
         {std::pair<double, const char*>{a.first_current, "current"},
          std::pair<double, const char*>{a.first_voltage, "voltage"}}) {
      if (t >= 0 && (first_t < 0 || t < first_t)) {
        first_t = t;
        first = {{"joint", a.name}, {"limit", what}, {"time_s", t}};
      }
    }
  }
  const double mg = TotalMass(model.get()) * std::fabs(model->opt.gravity[2]);
  const double dist = std::fabs(sum.distance_forward);
  // below 5 cm of travel a cost of transport says nothing
  constexpr double kMinTravel = 0.05;
  json run = {
      {"electrical_energy_j", energy},
      {"net_electrical_energy_j", net},
      {"mean_electrical_power_w",
       sum.sim_time > 0 ? energy / sum.sim_time : 0.0},
      {"cost_of_transport", dist >= kMinTravel && mg > 0
                                ? json(energy / (mg * dist))
                                : json(nullptr)},
      {"first_limit", first},
  };
  return json({{"model", "dc_motor"}, {"run", run}, {"joints", joints}}).dump();
}

void Runner::Impl::ThrowIfSignalled() const {
  if (const int sig = g_signal) {
    throw RunInterrupted(sig, "scenario '" + sc.name + "': interrupted by " +
                                  SignalName(sig) +
                                  " at t = " + FormatDouble(data->time) + " s");
  }
}

void Runner::Impl::WriteOutputs(RunFolder* folder, const RunSummary& sum) {
  ThrowIfSignalled();  // a signal after the last step still interrupts
  if (!folder) return;
  csv->Close();
  csv.reset();
  WriteFile(folder->Temp(kSummaryPartial), SummaryJson(sum));
  Commit(folder->Temp(kLogPartial), folder->Temp(kLog));
  Commit(folder->Temp(kSummaryPartial), folder->Temp(kSummary));
  folder->Complete();
}

// The run ended without completing: the exception in flight becomes the
// failed state (summary.json with the status and the error, the log up to
// its last whole row), then is rethrown naming where that state is.
void Runner::Impl::Fail(RunFolder* folder, const RunSummary& sum) {
  if (opt.progress) std::fprintf(stderr, "\n");
  std::string status = "failed", error;
  int sig = 0;
  try {
    throw;
  } catch (const RunInterrupted& e) {
    status = "interrupted";
    sig = e.signal();
    error = e.what();
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unknown error";
  }
  if (!folder) throw;
  std::string where;
  try {
    try {
      if (csv) csv->Close();
    } catch (const Error&) {
      // a write error: the log keeps what reached the disk
    }
    csv.reset();
    TrimToLastRow(folder->Temp(kLogPartial));
    std::remove(folder->Temp(kSummaryPartial).c_str());
    nlohmann::json j = {{"status", status},
                        {"scenario", sum.scenario},
                        {"scenario_file", sum.scenario_file},
                        {"controller", sum.controller},
                        {"seed", sum.seed},
                        {"error", error},
                        // t: the failing step's start (MuJoCo's reset
                        // on bad accelerations sets data->time back to 0)
                        {"sim_time", std::max(data->time, t) - initial->time},
                        {"samples", sum.samples},
                        {"log", kLogPartial}};
    if (sig) j["signal"] = sig;
    WriteFile(
        folder->Temp(kSummary),
        j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    where = folder->Fail();
  } catch (const std::exception&) {
    where = "";  // the disk refused even the failed summary
  }
  const std::string note =
      where.empty() ? " (no failed-run summary could be written; the output "
                      "folder keeps the previous run)"
                    : " (failed run in '" + where + "')";
  if (sig) throw RunInterrupted(sig, error + note);
  try {
    throw;
  } catch (const Error&) {
    throw Error(error + note);
  }
  throw;  // not reached: the try rethrows
}

std::string SummaryJson(const RunSummary& s) {
  using nlohmann::json;
  auto num_or_null = [](double v, bool valid) {
    return valid ? json(v) : json(nullptr);
  };
  json joints = json::object();
  for (const JointPeak& j : s.joints) {
    joints[j.joint] = {{"peak_torque_nm", j.peak_torque},
                       {"peak_rated_ratio", j.peak_rated_ratio},
                       {"p95_rated_ratio", j.p95_rated_ratio},
                       {"over_rated_fraction", j.over_rated_fraction}};
  }
  json j = {
      {"status", "completed"},
      {"scenario", s.scenario},
      {"scenario_file", s.scenario_file},
      {"model", s.model},
      {"controller", s.controller},
      {"seed", s.seed},
      {"timestep", s.timestep},
      {"sim_time", s.sim_time},
      {"steps", s.steps},
      {"samples", s.samples},
      {"wall_time_s", s.wall_time},
      {"sim_steps_per_s", s.steps_per_s},
      {"realtime_factor", s.realtime_factor},
      {"fell", s.fell},
      {"fall_time", num_or_null(s.fall_time, s.fell)},
      {"fall_reason", s.fell ? json(s.fall_reason) : json(nullptr)},
      {"distance_forward_m", s.distance_forward},
      {"single_support_time_s", s.single_support_time},
      {"zmp_inside_fraction",
       num_or_null(s.zmp_inside_fraction, s.zmp_inside_fraction >= 0)},
      {"mean_forward_speed_mps",
       num_or_null(s.mean_forward_speed, s.speed_time > 0)},
      {"planned_single_support_time_s",
       num_or_null(s.planned_single_support_time,
                   s.planned_single_support_time >= 0)},
      {"zmp_inside_planned_single_support_fraction",
       num_or_null(s.zmp_inside_planned_fraction,
                   s.zmp_inside_planned_fraction >= 0)},
      {"max_loop_gap_m", s.max_loop_gap},
      {"joints", joints},
      {"warnings", s.warnings},
      {"control_warnings", s.control_warnings},
  };
  for (const auto& [key, text] : s.extra) j[key] = json::parse(text);
  // names from the scenario or the model may hold invalid UTF-8: replaced
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace kubir
