// The scenario runner: model + controller plugin + disturbances, stepped
// headless, streaming log.csv and writing summary.json (scenarios/README.md
// describes both).
//
// One step:  mj_step1 -> controller Step (writes ctrl; at its ticks, held
// between them) -> pushes -> mj_step2 -> the sensors recorded
// (sensor_readout.h). A logged sample at step k holds the state at time t_k
// with the forces, contacts and accelerations computed for that state (mj_step2
// computes them before it integrates; the runner reads them with the state of
// t_k put back for the duration of the read-out).
#ifndef KUBIR_RUNNER_RUNNER_H_
#define KUBIR_RUNNER_RUNNER_H_

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runner/scenario.h"
#include "sim/balance.h"
#include "sim/mujoco_handles.h"

namespace kubir {

class Controller;

struct RunOptions {
  std::string out_dir;     // where log.csv and summary.json go ("" : no files)
  double duration = -1;    // -1: the scenario's; else (0, kMaxRunDuration] [s]
  std::string video_file;  // --video (needs a registered video observer)
  bool progress = false;   // progress bar on stderr
  // SIGINT / SIGTERM / SIGHUP during Run end the run as "interrupted"
  // (RunInterrupted)
  bool handle_signals = false;
  // bench: the inputs of every step's mj_step2, appended (StepRecordSize
  // values per step, in this order: time, qpos, qvel, act, qacc_warmstart,
  // ctrl, xfrc_applied), so a bare mj_step can be timed on the run's states
  std::vector<double>* step_record = nullptr;
  // bench: edits of the loaded model's options (solver choices), applied
  // after the scenario's timestep override
  std::function<void(mjModel*)> edit_model;
};

// resolution of JointPeak::p95_rated_ratio (a histogram of the ratio over
// [0, kRatioBins * kRatioBin); larger ratios fall in the last bin)
constexpr double kRatioBin = 1e-3;
constexpr int kRatioBins = 10000;

struct JointPeak {
  std::string joint;
  double peak_torque = 0;       // largest |joint torque| [N m] over the samples
  double peak_rated_ratio = 0;  // largest |motor torque| / rated (0: no rating)
  // over the samples: the 95th percentile (nearest rank, rounded up to
  // kRatioBin) of |motor torque| / rated, and the share above rated
  double p95_rated_ratio = 0;
  double over_rated_fraction = 0;
};

struct RunSummary {
  std::string scenario, scenario_file, model, controller;
  std::uint64_t seed = 0;
  double timestep = 0;
  double sim_time = 0;  // [s] simulated
  std::int64_t steps = 0;
  std::int64_t samples = 0;  // log rows
  double wall_time = 0;      // [s] of the stepping loop
  double cpu_time = 0;       // [s] CPU time of the stepping loop's thread
                             // and of the log's formatting thread
  double steps_per_s = 0;
  double realtime_factor = 0;
  bool fell = false;
  double fall_time = -1;  // [s], < 0 if it did not fall
  std::string fall_reason;
  double distance_forward = 0;      // pelvis x, end minus start [m]
  double single_support_time = 0;   // [s] over the samples
  double zmp_inside_fraction = -1;  // < 0: no single support at all
  // from the first lift-off (two feet -> one) to the last touchdown (one ->
  // two), pelvis x over time [m/s]; < 0 time: none
  double mean_forward_speed = 0;
  double speed_time = -1;
  // samples the controller's SignalRole::kPlannedSingleSupport signal marks
  // (> 0.5);
  // < 0: the controller has no such signal
  double planned_single_support_time = -1;
  double zmp_inside_planned_fraction = -1;  // < 0: none, or no signal
  double max_loop_gap = 0;                  // [m]
  std::vector<JointPeak> joints;
  std::vector<std::string> warnings;  // MuJoCo warnings (a run with any fails)
  // controls of +-inf or beyond +-mjMAXVAL the runner clamped, per actuator
  std::vector<std::string> control_warnings;
  // observers' additions to summary.json: (top-level key, JSON text), e.g.
  // ("video", "{...}"), filled in RunObserver::Finish
  std::vector<std::pair<std::string, std::string>> extra;
};

// CPU time of the calling thread [s] (CLOCK_THREAD_CPUTIME_ID): what a
// loop costs whatever else the machine runs (bench)
double ThreadCpuSeconds();

// Receives every logged sample (the hook for video, src/render). Called with
// the state of the sample's time restored in d.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void Begin(const mjModel* m, const mjData* d,
                     const std::vector<std::string>& columns,
                     const Controller* controller) {
    (void)m, (void)d, (void)columns, (void)controller;
  }
  // `row` holds the numeric log columns (as named in Begin), `phase` the
  // controller's phase or nullptr
  virtual void Sample(const mjModel* m, const mjData* d, const double* row,
                      const BalanceState& balance, const char* phase) = 0;
  // After the last sample, before summary.json is written: flush outputs
  // (may throw kubir::Error; the run then fails) and add summary->extra.
  virtual void Finish(RunSummary* summary) { (void)summary; }
  virtual void End(const RunSummary& summary) { (void)summary; }
};

// src/render registers this to make video observers for --video /
// outputs.video.file; without one, asking for a video is an error.
using VideoObserverFactory = std::function<std::unique_ptr<RunObserver>(
    const Scenario& scenario, const VideoOptions& video)>;
void SetVideoObserverFactory(VideoObserverFactory factory);

// Thrown by Run when a handled signal ended the run (exit 128 + signal).
class RunInterrupted : public Error {
 public:
  RunInterrupted(int signal, const std::string& what)
      : Error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

class Runner {
 public:
  // Loads the model, creates the controller and the initial state; throws
  // kubir::Error on any bad input (before any file is written).
  Runner(const Scenario& scenario, const RunOptions& options);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // Runs to the end (or the fall, if the scenario stops on a fall). The
  // files are written into a fresh folder next to out_dir and moved into
  // out_dir when the run is complete (log.csv, summary.json with status
  // "completed"; the previous run's files there are replaced). Any failure
  // (divergence, a controller exception, a write error, a handled signal)
  // throws kubir::Error (RunInterrupted for a signal) after leaving a
  // failed run: summary.json with status "failed" or "interrupted" and the
  // error, and log.csv.partial up to its last whole row. It goes into
  // out_dir unless out_dir holds a complete run, which is kept: then into
  // out_dir + ".failed". The error message names the folder.
  RunSummary Run(RunObserver* observer = nullptr);

  const mjModel* model() const;
  const mjData* initial_data() const;  // the state before the first step
  const Scenario& scenario() const;

  // Step by step (the Python module's Sim): the state Run steps, advanced
  // one physics step at a time with no files, observers or summary; not
  // mixed with Run. A step is Run's, the same computation: mj_step1, the
  // controller (or `control` in its place, which writes d->ctrl), the ctrl
  // guard, the pushes, mj_step2, the divergence check (kubir::Error) and,
  // every log period, the log's read-out (so that mjData is left as Run
  // leaves it). Returns true once the robot has fallen (`fall_reason` says
  // why); stepping goes on after a fall.
  mjData* data();
  bool StepOnce(const std::function<void()>& control = {},
                std::string* fall_reason = nullptr);
  // Back to the initial state drawn again with `seed` (the perturbation,
  // the controller's seed) and the controller reset. A terrain other than
  // the flat floor is generated from the constructor's seed: another seed
  // throws kubir::Error (make a new Runner).
  void Restart(std::uint64_t seed);
  // Step-wise use (the live viewer, src/viewer): a push added while
  // stepping, acting from the next step on as a scenario's push does (the
  // scenario's own stay; Restart drops the added ones). Throws kubir::Error
  // naming an unknown body.
  void AddPush(const Push& push);
  // Step-wise use: the samples StepOnce reads out go, from the next step on,
  // to log.csv rows in `path` (Run's writer and format; "": no file) and to
  // `observer` (may be null; its Begin is called now, End never).
  void LogSteps(const std::string& path, RunObserver* observer);
  // flushes and closes LogSteps' file; throws kubir::Error on a write error
  void CloseStepLog();
  // CPU seconds the LogSteps file's formatting thread has spent (after
  // CloseStepLog: all of it; LogWriter::formatter_cpu_seconds)
  double step_log_cpu_seconds() const;
  const std::vector<std::string>& columns() const;
  std::int64_t planned_steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// values per step in RunOptions::step_record
inline int StepRecordSize(const mjModel* m) {
  return 1 + m->nq + 2 * m->nv + m->na + m->nu + 6 * m->nbody;
}

// summary.json's text
std::string SummaryJson(const RunSummary& s);

}  // namespace kubir

#endif  // KUBIR_RUNNER_RUNNER_H_
