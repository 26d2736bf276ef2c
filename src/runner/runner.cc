#include "runner/runner.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>

#include "controllers/controller.h"
#include "log/log_writer.h"
#include "log/progress.h"
#include "runner/plugin.h"
#include "sim/handlers.h"
#include "sim/linkage.h"

namespace kubir {

namespace {

// a log period must be a whole number of steps, up to rounding of decimals
constexpr double kPeriodRounding = 1e-9;
// the ZMP counts as inside when at least this far inside the polygon [m]
// (the 1 cm margin)
constexpr double kZmpMargin = 0.01;
// a sample counts as single support when exactly one foot is in contact
constexpr int kFeet = 2;

VideoObserverFactory& VideoFactory() {
  static VideoObserverFactory f;
  return f;
}

void MakeDirs(const std::string& dir) {
  std::string p;
  for (size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || (dir[i] == '/' && i > 0)) {
      p = dir.substr(0, i);
      if (mkdir(p.c_str(), 0777) != 0 && errno != EEXIST) {
        throw Error("output folder '" + dir + "': cannot create '" + p +
                    "': " + std::strerror(errno));
      }
    }
  }
  struct stat st;
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw Error("output folder '" + dir + "': not a folder");
  }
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
};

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

  // pushes, precomputed
  struct ActivePush {
    int body;
    double f[6];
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
  double gap = 0;  // largest loop gap of the last sample [m]
  std::int64_t log_every = 1, n_steps = 0;

  // step context
  std::int64_t k = 0;
  double t = 0;
  mutable bool balance_ready = false;
  mutable BalanceState bal;

  double time() const override { return t; }
  std::int64_t step() const override { return k; }
  double timestep() const override { return model->opt.timestep; }
  const BalanceState& balance() const override {
    if (!balance_ready) {
      if (probe) {
        mjData* d = data.get();
        // the accelerations and contact forces of the current state, for the
        // ctrl now in d->ctrl (mj_step2 recomputes them with the new ctrl)
        mj_fwdActuation(model.get(), d);
        mj_fwdAcceleration(model.get(), d);
        mj_fwdConstraint(model.get(), d);
        probe->Evaluate(model.get(), d, &bal);
      }
      balance_ready = true;
    }
    return bal;
  }

  void Setup();
  void BuildColumns();
  void FillRow(const mjData* d);
  void ApplyPushes(mjData* d) const;
  bool CheckFall(const mjData* d, std::string* reason) const;
};

void Runner::Impl::Setup() {
  model = LoadModel(sc.model);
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
  const double dt = m->opt.timestep;
  const double duration = opt.duration > 0 ? opt.duration : sc.duration;
  n_steps = std::max<std::int64_t>(1, std::llround(duration / dt));
  log_every = std::llround(sc.log_period / dt);
  if (log_every < 1 || std::fabs(log_every * dt - sc.log_period) >
                           kPeriodRounding * sc.log_period + 1e-15) {
    throw Error(
        sc.path + ": 'outputs.log_period' " + FormatDouble(sc.log_period) +
        " s is not a whole number of timesteps (" + FormatDouble(dt) + " s)");
  }

  // initial state: keyframe, seeded perturbation, closed loops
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

  // actuated joints, named after their actuators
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

  // feet, pelvis and the balance probe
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

  // pushes
  for (const Push& p : sc.pushes) {
    int b = mj_name2id(m, mjOBJ_BODY, p.body.c_str());
    if (b < 0) {
      throw Error(sc.path + ":" + std::to_string(p.line) +
                  ": 'disturbances': model has no body '" + p.body + "'");
    }
    ActivePush ap{b,
                  {p.force[0], p.force[1], p.force[2], p.torque[0], p.torque[1],
                   p.torque[2]},
                  p.start,
                  p.start + p.duration};
    pushes.push_back(ap);
    if (std::find(pushed_bodies.begin(), pushed_bodies.end(), b) ==
        pushed_bodies.end()) {
      pushed_bodies.push_back(b);
    }
  }

  // the controller
  ctl = LoadController(sc.controller);
  params = sc.params;
  ControllerSetup setup;
  setup.m = m;
  setup.d = d;
  setup.params = &params;
  setup.signals = &signals;
  setup.seed = sc.seed;
  setup.scenario_dir = sc.Dir();
  ctl->get()->Reset(setup);
  for (const std::string& key : params.Unused()) {
    const int line = params.LineOf(key);
    throw Error((sc.path.empty() ? std::string("scenario") : sc.path) +
                (line > 0 ? ":" + std::to_string(line) : "") +
                ": 'controller.params." + key +
                "': unknown parameter for controller '" + sc.controller + "'");
  }
  has_phase = ctl->get()->Phase() != nullptr;
  if (WarningCount(d) > 0) {
    std::string w;
    for (const std::string& s : DescribeWarnings(d)) w += " " + s;
    throw Error("scenario '" + sc.name +
                "': MuJoCo warnings in the initial state:" + w);
  }
  initial = MakeData(m);
  mj_copyData(initial.get(), m, d);

  BuildColumns();
  row.assign(columns.size() - (has_phase ? 1 : 0), 0.0);  // numeric cells
  saved_qpos.resize(m->nq);
  saved_qvel.resize(m->nv);
  saved_act.resize(m->na);
  next_qpos.resize(m->nq);
  next_qvel.resize(m->nv);
  next_act.resize(m->na);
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
    j.peak_torque = std::max(j.peak_torque, std::fabs(tau));
    if (j.rated > 0)
      j.peak_ratio = std::max(j.peak_ratio, std::fabs(motor) / j.rated);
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
      for (int i = 0; i < 6; ++i) d->xfrc_applied[6 * p.body + i] += p.f[i];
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

namespace {

void WriteFile(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw Error("cannot create '" + path + "': " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw Error("cannot write '" + path + "'");
}

void Commit(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    throw Error("cannot rename '" + from + "' to '" + to +
                "': " + std::strerror(errno));
  }
}

}  // namespace

RunSummary Runner::Run(RunObserver* observer) {
  Impl& s = *impl_;
  const mjModel* m = s.model.get();
  mjData* d = s.data.get();
  Controller* c = s.ctl->get();
  RunSummary sum;
  sum.scenario = s.sc.name;
  sum.scenario_file = s.sc.path;
  sum.model = s.sc.model;
  sum.controller = s.sc.controller;
  sum.seed = s.sc.seed;
  sum.timestep = m->opt.timestep;

  // outputs under temporary names; stale finished outputs are removed first
  const bool files = !s.opt.out_dir.empty();
  std::string log_path, sum_path;
  LogWriter csv;
  if (files) {
    MakeDirs(s.opt.out_dir);
    log_path = s.opt.out_dir + "/log.csv";
    sum_path = s.opt.out_dir + "/summary.json";
    std::remove(log_path.c_str());
    std::remove(sum_path.c_str());
    csv.Open(log_path + ".partial", s.columns);
  }
  std::vector<RunObserver*> observers;
  if (s.video) observers.push_back(s.video.get());
  if (observer) observers.push_back(observer);
  for (RunObserver* o : observers) o->Begin(m, d, s.columns, c);

  const double x0 = d->xpos[3 * s.pelvis];
  std::int64_t ss_samples = 0, ss_inside = 0;
  const double total_time = s.n_steps * m->opt.timestep;
  ClearMujocoWarnings();
  const int nrow = static_cast<int>(s.row.size());
  const auto wall0 = std::chrono::steady_clock::now();
  auto last_draw = wall0;
  std::int64_t k = 0;
  try {
    for (k = 0; k < s.n_steps; ++k) {
      // positions, velocities, collisions of the current state
      mj_step1(m, d);
      s.k = k;
      s.t = d->time;
      s.balance_ready = false;
      c->Step(m, d, s);
      if (!s.pushes.empty()) s.ApplyPushes(d);
      if (s.opt.ctrl_record)
        s.opt.ctrl_record->insert(s.opt.ctrl_record->end(), d->ctrl,
                                  d->ctrl + m->nu);
      const bool sample = k % s.log_every == 0;
      if (sample) {
        std::copy(d->qpos, d->qpos + m->nq, s.saved_qpos.begin());
        std::copy(d->qvel, d->qvel + m->nv, s.saved_qvel.begin());
        std::copy(d->act, d->act + m->na, s.saved_act.begin());
      }
      // actuation, accelerations, constraint forces, then integration
      mj_step2(m, d);

      // divergence: warnings (MuJoCo resets silently on bad qacc), NaN, time
      if (WarningCount(d) > 0 || d->time <= s.t) {
        std::string w;
        for (const std::string& x : DescribeWarnings(d)) w += " " + x;
        for (const std::string& x : MujocoWarnings()) w += " [" + x + "]";
        if (w.empty()) w = " time did not advance";
        throw Error("scenario '" + s.sc.name +
                    "': simulation diverged at t = " + FormatDouble(s.t) +
                    " s (step " + std::to_string(k) + "):" + w);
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
        throw Error("scenario '" + s.sc.name +
                    "': simulation diverged at t = " + FormatDouble(s.t) +
                    " s (step " + std::to_string(k) + "): non-finite " + what +
                    "[" + std::to_string(bad) + "]");
      }

      if (sample) {
        // put the state of t_k back while reading out what mj_step2 computed
        std::copy(d->qpos, d->qpos + m->nq, s.next_qpos.begin());
        std::copy(d->qvel, d->qvel + m->nv, s.next_qvel.begin());
        std::copy(d->act, d->act + m->na, s.next_act.begin());
        const double t_next = d->time;
        std::copy(s.saved_qpos.begin(), s.saved_qpos.end(), d->qpos);
        std::copy(s.saved_qvel.begin(), s.saved_qvel.end(), d->qvel);
        std::copy(s.saved_act.begin(), s.saved_act.end(), d->act);
        d->time = s.t;
        if (s.probe) s.probe->Evaluate(m, d, &s.bal);
        s.FillRow(d);
        const char* phase = s.has_phase ? c->Phase() : nullptr;
        if (s.has_phase && !phase) phase = "";
        if (files) csv.Row(s.row.data(), nrow, phase);
        for (RunObserver* o : observers)
          o->Sample(m, d, s.row.data(), s.bal, phase);
        std::copy(s.next_qpos.begin(), s.next_qpos.end(), d->qpos);
        std::copy(s.next_qvel.begin(), s.next_qvel.end(), d->qvel);
        std::copy(s.next_act.begin(), s.next_act.end(), d->act);
        d->time = t_next;
        ++sum.samples;

        // balance statistics over the samples
        if (s.probe) {
          const int feet_down = (s.bal.feet[0].in_contact ? 1 : 0) +
                                (s.bal.feet[1].in_contact ? 1 : 0);
          if (feet_down == 1) {
            ++ss_samples;
            if (s.bal.zmp_margin >= kZmpMargin) ++ss_inside;
          }
        }
        sum.max_loop_gap = std::max(sum.max_loop_gap, s.gap);
      }

      if (!sum.fell && s.CheckFall(d, &sum.fall_reason)) {
        sum.fell = true;
        sum.fall_time = s.t;
        if (s.sc.stop_on_fall) {
          ++k;
          break;
        }
      }
      if (s.opt.progress && (k & 255) == 0) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_draw > std::chrono::milliseconds(100)) {
          last_draw = now;
          const double wall =
              std::chrono::duration<double>(now - wall0).count();
          DrawProgress("", static_cast<double>(k) / s.n_steps,
                       "t = %.2f / %.2f s  %.2fx real time", d->time,
                       total_time, wall > 0 ? d->time / wall : 0);
        }
      }
    }
  } catch (const Error& e) {
    if (s.opt.progress) std::fprintf(stderr, "\n");
    if (files) {
      try {
        csv.Close();  // keeps log.csv.partial for inspection
        nlohmann::json j = {
            {"status", "failed"}, {"scenario", s.sc.name}, {"error", e.what()}};
        WriteFile(sum_path, j.dump(2) + "\n");
      } catch (const Error&) {
        // the divergence is the error to report
      }
    }
    throw;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
          .count();
  if (s.opt.progress) {
    DrawProgress("", 1.0, "t = %.2f / %.2f s  %.2fx real time", d->time,
                 total_time, wall > 0 ? d->time / wall : 0);
    std::fprintf(stderr, "\n");
  }

  sum.steps = k;
  sum.sim_time = d->time - s.initial->time;
  sum.wall_time = wall;
  sum.steps_per_s = wall > 0 ? k / wall : 0;
  sum.realtime_factor = wall > 0 ? sum.sim_time / wall : 0;
  // d->xpos is of the last step's start; run kinematics for the end state
  mj_kinematics(m, d);
  sum.distance_forward = d->xpos[3 * s.pelvis] - x0;
  sum.single_support_time = ss_samples * s.log_every * m->opt.timestep;
  sum.zmp_inside_fraction =
      ss_samples > 0 ? static_cast<double>(ss_inside) / ss_samples : -1;
  for (const ActuatedJoint& j : s.joints)
    sum.joints.push_back({j.name, j.peak_torque, j.peak_ratio});
  sum.warnings = DescribeWarnings(d);
  for (const std::string& x : MujocoWarnings()) sum.warnings.push_back(x);
  for (RunObserver* o : observers) o->Finish(&sum);

  if (files) {
    csv.Close();
    Commit(log_path + ".partial", log_path);
    WriteFile(sum_path + ".partial", SummaryJson(sum));
    Commit(sum_path + ".partial", sum_path);
  }
  for (RunObserver* o : observers) o->End(sum);
  return sum;
}

std::string SummaryJson(const RunSummary& s) {
  using nlohmann::json;
  auto num_or_null = [](double v, bool valid) {
    return valid ? json(v) : json(nullptr);
  };
  json joints = json::object();
  for (const JointPeak& j : s.joints) {
    joints[j.joint] = {{"peak_torque_nm", j.peak_torque},
                       {"peak_rated_ratio", j.peak_rated_ratio}};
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
      {"max_loop_gap_m", s.max_loop_gap},
      {"joints", joints},
      {"warnings", s.warnings},
  };
  for (const auto& [key, text] : s.extra) j[key] = json::parse(text);
  return j.dump(2) + "\n";
}

}  // namespace kubir
