// kubir bench: bare mj_step vs the full runner on the same trajectory, for
// one scenario or every shipped one (--all), MuJoCo's stage timers
// (--stages), solver choices against the walk's outcome (--solvers), then
// rendering and video (docs/PERFORMANCE.md). Timings depend on the machine
// and its load: only ratios within one run compare.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/registry.h"
#include "cli/render_cmd.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"
#include "sim/temp_files.h"

namespace kubir::cli {
namespace {

using Clock = std::chrono::steady_clock;
using ModelEdit = std::function<void(mjModel*)>;

// a bare replay whose final qpos is further than this from the run's has
// left the run's trajectory (open loop): its speed is of another motion [m]
constexpr double kReplayDrift = 1e-3;

struct BenchArgs {
  std::string scenario;
  std::string duration = "5";
  // the best of 5: on this VM the best of 3 still let a scenario's ratio
  // fall 3-5 points below its mean in about one table of two
  int repeats = 5;
  // steps per turn of the interleaved measurement (0: the whole run, then
  // the whole bare replay). Interleaved by default: both sides then share
  // the machine's state of the moment, which on a VM whose speed swings by
  // 2x within seconds a whole run and a whole replay may not
  // (docs/PERFORMANCE.md)
  int interleave = 250;
  bool all = false, stages = false, solvers = false, no_render = false;
};

// "1.84 1.56 2.09" (1, 5, 15 min) from /proc/loadavg
std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  if (!(in >> a >> b >> c)) return "unknown";
  return a + " " + b + " " + c;
}

double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// --duration: a plain decimal number of seconds in (0, kMaxRunDuration]
double Duration(const std::string& text) {
  double v = 0;
  if (!ParseDecimal(text, &v) || !(v > 0) || v > kMaxRunDuration) {
    char range[48];
    std::snprintf(range, sizeof(range), "(0, %g]", kMaxRunDuration);
    throw Error("kubir bench: --duration '" + text +
                "': expected a number of seconds in " + range);
  }
  return v;
}

// Reads solver statistics at each logged sample (after mj_step2: the solve
// of the sample's step) and keeps the runner's mjData for its timers.
class StepStats : public RunObserver {
 public:
  void Sample(const mjModel* m, const mjData* d, const double* row,
              const BalanceState& balance, const char* phase) override {
    (void)m, (void)row, (void)balance, (void)phase;
    data_ = d;
    ++samples_;
    iterations_ += d->solver_iter;
    contacts_ += d->ncon;
    rows_ += d->nefc;
  }
  const mjData* data() const { return data_; }
  double iterations() const { return Mean(iterations_); }
  double contacts() const { return Mean(contacts_); }
  double rows() const { return Mean(rows_); }

 private:
  double Mean(double sum) const { return samples_ > 0 ? sum / samples_ : 0; }
  const mjData* data_ = nullptr;
  std::int64_t samples_ = 0;
  double iterations_ = 0, contacts_ = 0, rows_ = 0;
};

struct BareResult {
  double steps_per_s = 0;
  double cpu_steps_per_s = 0;  // per second of the thread's CPU time
  bool warned = false;         // MuJoCo warnings in the replay
  mjData* data = nullptr;
};

// bare mj_step from each of the run's recorded states (the inputs of its
// mj_step2: RunOptions::step_record), so it steps exactly the run's
// trajectory; copying them in costs ~1 % of a step. `d` is stepped (its
// timers).
// mj_step from the recorded states of steps [from, to)
void BareChunk(const mjModel* m, const std::vector<double>& rec,
               std::int64_t from, std::int64_t to, mjData* d) {
  const int n = StepRecordSize(m);
  const auto put = [](const double*& p, mjtNum* to, int count) {
    std::copy(p, p + count, to);
    p += count;
  };
  for (std::int64_t k = from; k < to; ++k) {
    const double* p = rec.data() + k * n;
    d->time = *p++;
    put(p, d->qpos, m->nq);
    put(p, d->qvel, m->nv);
    put(p, d->act, m->na);
    put(p, d->qacc_warmstart, m->nv);
    put(p, d->ctrl, m->nu);
    put(p, d->xfrc_applied, 6 * m->nbody);
    mj_step(m, d);
  }
}

BareResult BareSteps(const mjModel* m, const mjData* init,
                     const std::vector<double>& rec, std::int64_t steps,
                     mjData* d) {
  mj_copyData(d, m, init);
  for (mjTimerStat& t : d->timer) t = mjTimerStat{};
  const auto t0 = Clock::now();
  const double cpu0 = ThreadCpuSeconds();
  BareChunk(m, rec, 0, steps, d);
  const double cpu = ThreadCpuSeconds() - cpu0;
  BareResult r;
  r.steps_per_s = steps / Seconds(Clock::now() - t0);
  r.cpu_steps_per_s = cpu > 0 ? steps / cpu : 0;
  r.warned = WarningCount(d) > 0;
  r.data = d;
  return r;
}

// the step record's memory for `steps` steps mapped and touched before the
// run (resize writes it, clear keeps it): the runner's loop then appends
// into resident pages instead of taking a page fault every few steps, which
// the bare replay, reading the pages afterwards, would not pay
void MakeRecordResident(const mjModel* m, std::int64_t steps,
                        std::vector<double>* rec) {
  rec->resize(static_cast<size_t>(steps) * StepRecordSize(m));
  rec->clear();
}

// the largest |qpos| difference of two states
double QposDrift(const mjModel* m, const mjData* a, const mjData* b) {
  double drift = 0;
  for (int i = 0; i < m->nq; ++i)
    drift = std::max(drift, std::fabs(a->qpos[i] - b->qpos[i]));
  return drift;
}

struct Measurement {
  double full = 0, bare = 0;          // steps per second
  double full_cpu = 0, bare_cpu = 0;  // steps per second of CPU time
  bool bare_warned = false;
  double drift = 0;  // largest |qpos| difference, run vs bare, at the end
  double iterations = 0, contacts = 0;  // per sample, mean
  RunSummary summary;
};

// One runner run (log written into dir), then the bare replay of its ctrl.
Measurement MeasureOnce(const Scenario& sc, double duration,
                        const std::string& dir, const ModelEdit& edit) {
  std::vector<double> ctrl;
  RunOptions opt;
  opt.out_dir = dir;
  opt.duration = duration;
  opt.step_record = &ctrl;
  opt.edit_model = edit;
  Runner runner(sc, opt);
  const mjModel* m = runner.model();
  MakeRecordResident(m, runner.planned_steps(), &ctrl);
  StepStats stats;
  Measurement r;
  r.summary = runner.Run(&stats);
  r.full = r.summary.steps_per_s;
  r.full_cpu =
      r.summary.cpu_time > 0 ? r.summary.steps / r.summary.cpu_time : 0;
  r.iterations = stats.iterations();
  r.contacts = stats.contacts();
  DataPtr bare = MakeData(m);
  const BareResult b =
      BareSteps(m, runner.initial_data(), ctrl, r.summary.steps, bare.get());
  r.bare = b.steps_per_s;
  r.bare_cpu = b.cpu_steps_per_s;
  r.bare_warned = b.warned;
  if (const mjData* d = stats.data()) {
    r.drift = QposDrift(m, d, b.data);
  }
  return r;
}

// The same two measurements in turns of `chunk` steps: the runner steps
// (Runner::StepOnce, Run's own step and log) a turn, then the bare replay
// steps the same turn from its recorded states, and so on; each side's
// times are summed over its turns. The two share the machine's state of the
// moment (load, frequency, the host), which a whole run followed by a whole
// replay does not. The runner's side includes closing its log (the
// formatter thread's last rows) and its CPU time the formatter's.
Measurement MeasureInterleaved(const Scenario& sc, double duration,
                               const std::string& dir, int chunk) {
  std::vector<double> rec;
  RunOptions opt;
  opt.duration = duration;
  opt.step_record = &rec;
  Runner runner(sc, opt);
  const mjModel* m = runner.model();
  const std::int64_t steps = runner.planned_steps();
  MakeRecordResident(m, steps, &rec);
  runner.LogSteps(dir + "/log.csv", nullptr);
  DataPtr bare = MakeData(m);
  mj_copyData(bare.get(), m, runner.initial_data());
  double run_wall = 0, run_cpu = 0, bare_wall = 0, bare_cpu = 0;
  std::int64_t done = 0;
  while (done < steps) {
    const std::int64_t end = std::min(steps, done + chunk);
    auto t0 = Clock::now();
    double c0 = ThreadCpuSeconds();
    for (std::int64_t k = done; k < end; ++k) runner.StepOnce();
    if (end == steps) runner.CloseStepLog();
    run_wall += Seconds(Clock::now() - t0);
    run_cpu += ThreadCpuSeconds() - c0;
    t0 = Clock::now();
    c0 = ThreadCpuSeconds();
    BareChunk(m, rec, done, end, bare.get());
    bare_wall += Seconds(Clock::now() - t0);
    bare_cpu += ThreadCpuSeconds() - c0;
    done = end;
  }
  run_cpu += runner.step_log_cpu_seconds();
  Measurement r;
  r.summary.steps = steps;
  r.summary.sim_time = steps * m->opt.timestep;
  r.summary.realtime_factor = run_wall > 0 ? r.summary.sim_time / run_wall : 0;
  r.full = run_wall > 0 ? steps / run_wall : 0;
  r.full_cpu = run_cpu > 0 ? steps / run_cpu : 0;
  r.bare = bare_wall > 0 ? steps / bare_wall : 0;
  r.bare_cpu = bare_cpu > 0 ? steps / bare_cpu : 0;
  r.bare_warned = WarningCount(bare.get()) > 0;
  r.drift = QposDrift(m, runner.data(), bare.get());
  return r;
}

struct Series {
  double best_full = 0, best_bare = 0, rtf = 0;
  double best_full_cpu = 0, best_bare_cpu = 0;  // of CPU time
  double ratio_min = 1e300, ratio_max = 0;      // runner / bare per repeat
  double drift = 0;                             // largest over the repeats
  std::int64_t steps = 0;
};

Series Measure(const Scenario& sc, double duration, int repeats,
               int interleave = 0, const ModelEdit& edit = nullptr) {
  TempDir dir("kubir_bench_", "kubir bench");
  Series s;
  for (int r = 0; r < repeats; ++r) {
    const Measurement m =
        interleave > 0
            ? MeasureInterleaved(sc, duration, dir.path(), interleave)
            : MeasureOnce(sc, duration, dir.path(), edit);
    s.steps = m.summary.steps;
    if (m.full > s.best_full) {
      s.best_full = m.full;
      s.rtf = m.summary.realtime_factor;
    }
    s.best_bare = std::max(s.best_bare, m.bare);
    s.best_full_cpu = std::max(s.best_full_cpu, m.full_cpu);
    s.best_bare_cpu = std::max(s.best_bare_cpu, m.bare_cpu);
    s.ratio_min = std::min(s.ratio_min, m.full / m.bare);
    s.ratio_max = std::max(s.ratio_max, m.full / m.bare);
    s.drift = std::max(s.drift, m.drift);
    if (m.bare_warned) {
      throw Error("bench " + sc.name +
                  ": the bare mj_step replay raised MuJoCo warnings");
    }
  }
  return s;
}

// how the two sides were timed, for the headers
std::string Method(int interleave) {
  if (interleave <= 0) return "the whole run, then the whole bare replay";
  return "interleaved, turns of " + std::to_string(interleave) + " steps";
}

void PrintOne(const Scenario& sc, const Series& s, int repeats,
              int interleave) {
  std::printf("bench %s: %lld steps, best of %d (%s)\n", sc.name.c_str(),
              static_cast<long long>(s.steps), repeats,
              Method(interleave).c_str());
  std::printf("  bare mj_step          %10.0f steps/s\n", s.best_bare);
  std::printf("  runner (ctrl + log)   %10.0f steps/s\n", s.best_full);
  std::printf("  ratio runner / bare   %10.3f  (per repeat %.3f - %.3f)\n",
              s.best_full / s.best_bare, s.ratio_min, s.ratio_max);
  std::printf(
      "  ratio in CPU time     %10.3f  (best / best, the thread's CPU time)\n",
      s.best_full_cpu / s.best_bare_cpu);
  std::printf("  real-time factor      %10.2f\n", s.rtf);
  std::printf(
      "  replay drift          %10.3g  (largest |qpos| difference at the "
      "end)\n",
      s.drift);
}

void All(const BenchArgs& a, double duration) {
  std::printf(
      "bench --all: %g s simulated per measurement, best of %d (ratio: best "
      "runner / best bare; range: runner / bare within each repeat; cpu ratio: "
      "the same in the threads' CPU time; %s)\n",
      duration, a.repeats, Method(a.interleave).c_str());
  const std::vector<std::string> names = ListScenarios();
  // the name column as wide as the longest name (the *_ideal variants)
  int width = 16;
  for (const std::string& n : names)
    width = std::max(width, static_cast<int>(n.size()));
  std::printf("%-*s %10s %10s %7s %15s %8s %9s %9s\n", width, "scenario",
              "bare/s", "runner/s", "ratio", "ratio range", "x real", "drift",
              "cpu ratio");
  for (const std::string& name : names) {
    const Scenario sc = LoadScenario(ResolveScenarioPath(name));
    const Series s = Measure(sc, duration, a.repeats, a.interleave);
    std::printf("%-*s %10.0f %10.0f %7.3f %7.3f-%-7.3f %8.2f %9.2g %9.3f\n",
                width, sc.name.c_str(), s.best_bare, s.best_full,
                s.best_full / s.best_bare, s.ratio_min, s.ratio_max, s.rtf,
                s.drift, s.best_full_cpu / s.best_bare_cpu);
    std::fflush(stdout);
  }
}

// mjcb_time: MuJoCo's stage timers in microseconds
mjtNum MicroSeconds() {
  static const Clock::time_point t0 = Clock::now();
  return 1e6 * Seconds(Clock::now() - t0);
}

// MuJoCo's own stage timers (mjcb_time) for the bare replay and the runner
// on the same trajectory: microseconds per step and calls per step.
void Stages(const Scenario& sc, double duration) {
  TempDir dir("kubir_bench_", "kubir bench");
  std::vector<double> ctrl;
  RunOptions opt;
  opt.out_dir = dir.path();
  opt.duration = duration;
  opt.step_record = &ctrl;
  Runner runner(sc, opt);
  MakeRecordResident(runner.model(), runner.planned_steps(), &ctrl);
  StepStats stats;
  mjcb_time = MicroSeconds;
  const RunSummary sum = runner.Run(&stats);
  const mjData* rd = stats.data();
  DataPtr bare = MakeData(runner.model());
  BareSteps(runner.model(), runner.initial_data(), ctrl, sum.steps, bare.get());
  mjcb_time = nullptr;
  if (!rd) throw Error("bench --stages: the run logged no sample");
  const double n = static_cast<double>(sum.steps);
  const struct {
    int timer;
    const char* name;
  } rows[] = {
      {mjTIMER_STEP, "step (mj_step / mj_step1 + mj_step2)"},
      {mjTIMER_POSITION, "  position (fwdPosition)"},
      {mjTIMER_POS_KINEMATICS, "    kinematics, com, transmission"},
      {mjTIMER_POS_INERTIA, "    inertia (CRB, factor M)"},
      {mjTIMER_POS_COLLISION, "    collision"},
      {mjTIMER_POS_MAKE, "    make constraints"},
      {mjTIMER_POS_PROJECT, "    project constraints"},
      {mjTIMER_VELOCITY, "  velocity"},
      {mjTIMER_ACTUATION, "  actuation"},
      {mjTIMER_ACCELERATION, "  acceleration (smooth)"},
      {mjTIMER_CONSTRAINT, "  constraint (solver)"},
  };
  std::printf(
      "bench --stages %s: %lld steps; MuJoCo timers, us per step (calls per "
      "step)\n",
      sc.name.c_str(), static_cast<long long>(sum.steps));
  std::printf("  %-40s %14s %14s\n", "stage", "bare mj_step", "runner");
  for (const auto& r : rows) {
    const mjTimerStat& b = bare->timer[r.timer];
    const mjTimerStat& f = rd->timer[r.timer];
    std::printf("  %-40s %7.2f (%4.2f) %7.2f (%4.2f)\n", r.name, b.duration / n,
                b.number / n, f.duration / n, f.number / n);
  }
  // what the runner spends outside MuJoCo's step: the controller's extra
  // actuation/acceleration/constraint calls (its balance read-out) and the
  // rest (controller, balance probe, log, runner)
  double extra = 0;
  for (int t : {mjTIMER_ACTUATION, mjTIMER_ACCELERATION, mjTIMER_CONSTRAINT}) {
    const mjTimerStat& f = rd->timer[t];
    const mjTimerStat& b = bare->timer[t];
    if (f.number > b.number && f.number > 0)
      extra += f.duration * (f.number - b.number) / f.number;
  }
  const double wall_us = 1e6 * sum.wall_time / n;
  const double step_us = rd->timer[mjTIMER_STEP].duration / n;
  std::printf("  %-40s %14s %7.2f\n", "runner loop, wall", "", wall_us);
  std::printf("  %-40s %14s %7.2f\n", "  controller's extra forward stages", "",
              extra / n);
  std::printf("  %-40s %14s %7.2f\n", "  the rest (ctrl, probe, log, runner)",
              "", wall_us - step_us - extra / n);
  std::printf(
      "  per sample: %.1f solver iterations, %.1f contacts, %.1f constraint "
      "rows\n",
      stats.iterations(), stats.contacts(), stats.rows());
}

// FNV-1a of a file's bytes (0 if it cannot be read)
std::uint64_t FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  std::uint64_t h = 1469598103934665603ull;
  char buf[1 << 16];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;
    }
  }
  return h;
}

struct Variant {
  const char* name;
  ModelEdit edit;
};

std::vector<Variant> SolverVariants() {
  const auto set = [](int solver, int iterations, double tolerance, int cone) {
    return [=](mjModel* m) {
      m->opt.solver = solver;
      m->opt.iterations = iterations;
      m->opt.tolerance = tolerance;
      m->opt.cone = cone;
    };
  };
  const int pyr = mjCONE_PYRAMIDAL, ell = mjCONE_ELLIPTIC;
  return {
      {"shipped: Newton 50 it, tol 1e-10, pyramidal", nullptr},
      {"Newton 50 it, tol 1e-8", set(mjSOL_NEWTON, 50, 1e-8, pyr)},
      {"Newton 50 it, tol 1e-6", set(mjSOL_NEWTON, 50, 1e-6, pyr)},
      {"Newton 3 it, tol 1e-10", set(mjSOL_NEWTON, 3, 1e-10, pyr)},
      {"Newton 50 it, tol 1e-10, elliptic", set(mjSOL_NEWTON, 50, 1e-10, ell)},
      {"CG 50 it, tol 1e-10", set(mjSOL_CG, 50, 1e-10, pyr)},
      {"CG 100 it, tol 1e-8", set(mjSOL_CG, 100, 1e-8, pyr)},
      {"PGS 50 it, tol 1e-10", set(mjSOL_PGS, 50, 1e-10, pyr)},
      {"PGS 200 it, tol 1e-10", set(mjSOL_PGS, 200, 1e-10, pyr)},
      {"Newton, sparse Jacobian",
       [](mjModel* m) { m->opt.jacobian = mjJAC_SPARSE; }},
  };
}

// Each solver choice: speed (runner and bare, one run each), solver
// iterations, loop gap and the walk's outcome, and whether the log is
// byte-identical to the shipped settings'.
void Solvers(const Scenario& sc, double duration) {
  std::printf(
      "bench --solvers %s: %g s simulated per choice (one run each; speeds "
      "noisy)\n",
      sc.name.c_str(), duration);
  std::printf("%-40s %8s %8s %6s %6s %5s %5s %9s %5s %7s %6s %s\n", "solver",
              "bare/s", "runner/s", "ratio", "speed", "iter", "ncon",
              "loop gap", "fell", "dist m", "zmp in", "log");
  std::uint64_t shipped = 0;
  double shipped_full = 0;
  for (const Variant& v : SolverVariants()) {
    TempDir dir("kubir_bench_", "kubir bench");
    const Measurement m = MeasureOnce(sc, duration, dir.path(), v.edit);
    const std::uint64_t h = FileHash(dir.path() + "/log.csv");
    if (!v.edit) shipped = h, shipped_full = m.full;
    const RunSummary& s = m.summary;
    char bare[16];
    // a replay that left the run's trajectory (or warned) is no reference
    if (m.bare_warned || m.drift > kReplayDrift)
      std::snprintf(bare, sizeof(bare), "%s", m.bare_warned ? "warn" : "drift");
    else
      std::snprintf(bare, sizeof(bare), "%.0f", m.bare);
    std::printf(
        "%-40s %8s %8.0f %6.3f %6.3f %5.1f %5.1f %9.3g %5s %7.3f %6.3f %s\n",
        v.name, bare, m.full, m.full / m.bare, m.full / shipped_full,
        m.iterations, m.contacts, s.max_loop_gap, s.fell ? "yes" : "no",
        s.distance_forward, s.zmp_inside_fraction,
        h == shipped ? "identical" : "differs");
    std::fflush(stdout);
  }
}

void Bench(const BenchArgs& a) {
  const double duration = Duration(a.duration);
  std::printf("load average before: %s\n", LoadAverage().c_str());
  const Scenario sc = LoadScenario(ResolveScenarioPath(
      a.scenario.empty() ? DefaultScenarioName() : a.scenario));
  if (a.all) {
    All(a, duration);
  } else {
    PrintOne(sc, Measure(sc, duration, a.repeats, a.interleave), a.repeats,
             a.interleave);
  }
  if (a.stages) Stages(sc, duration);
  if (a.solvers) Solvers(sc, duration);
  if (!a.no_render) BenchRender(sc, duration);
  std::printf("load average after: %s\n", LoadAverage().c_str());
}

void RegisterBench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* bench = app.add_subcommand(
      "bench", "Bare mj_step vs the full runner, steps per second");
  bench->add_option("scenario", args->scenario,
                    "scenario file or name (default: " + DefaultScenarioName() +
                        "; with --stages / --solvers / the video: theirs)");
  bench
      ->add_option("--duration", args->duration,
                   "simulated seconds per measurement")
      ->capture_default_str();
  bench
      ->add_option("--repeats", args->repeats, "measurements (the best counts)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  bench
      ->add_option("--interleave", args->interleave,
                   "time the runner and the bare replay in alternating turns "
                   "of this many steps (0: the whole run, then the whole "
                   "replay)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  bench->add_flag("--all", args->all, "every shipped scenario, one table");
  bench->add_flag("--stages", args->stages,
                  "MuJoCo's stage timers, bare vs runner");
  bench->add_flag("--solvers", args->solvers,
                  "solver choices: speed, loop gap, walking outcome");
  bench->add_flag("--no-render", args->no_render,
                  "skip the rendering and video section");
  bench->callback([args] { Bench(*args); });
}

}  // namespace
}  // namespace kubir::cli

KUBIR_CLI_COMMAND(10, kubir::cli::RegisterBench);
