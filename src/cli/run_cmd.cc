// kubir run / list / bench: scenarios with controller plugins.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "cli/registry.h"
#include "cli/render_cmd.h"
#include "runner/plugin.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace {

struct RunArgs {
  std::string scenario;
  std::string out = "runs/latest";
  std::string duration;  // checked by Duration()
  bool duration_given = false;
  std::string video;
  kubir::cli::VideoCliArgs vid;  // video options (src/cli/render_cmd.cc)
};

kubir::Scenario Load(const std::string& name) {
  const std::string n = name.empty() ? kubir::DefaultScenarioName() : name;
  return kubir::LoadScenario(kubir::ResolveScenarioPath(n));
}

// --duration: a plain decimal number of seconds in (0, kMaxRunDuration]
double Duration(const std::string& text, bool given, const char* command) {
  if (!given) return -1;
  double v = 0;
  if (!kubir::ParseDecimal(text, &v) || !(v > 0) ||
      v > kubir::kMaxRunDuration) {
    char range[48];
    std::snprintf(range, sizeof(range), "(0, %g]", kubir::kMaxRunDuration);
    throw kubir::Error(std::string(command) + ": --duration '" + text +
                       "': expected a number of seconds in " + range);
  }
  return v;
}

void Run(const RunArgs& a) {
  if (a.out.empty()) {
    throw kubir::Error("kubir run: --out '': expected an output folder");
  }
  const double duration = Duration(a.duration, a.duration_given, "kubir run");
  kubir::Scenario sc = Load(a.scenario);
  kubir::RunOptions opt;
  opt.out_dir = a.out;
  opt.duration = duration;
  opt.video_file = a.video;
  opt.progress = isatty(fileno(stderr));
  opt.handle_signals = true;
  // video: the renderer's observer (src/runner/video_observer.h)
  kubir::InstallVideoObserver(kubir::cli::ToOverrides(a.vid));
  if (!a.vid.frames.empty()) {
    if (!a.video.empty())
      throw kubir::Error(
          "kubir run: give --video FILE or --frames DIR, not both");
    kubir::cli::MakeFramesDir(a.vid.frames);
    opt.video_file = a.vid.frames;
  }
  kubir::Runner runner(sc, opt);
  kubir::RunSummary s;
  try {
    s = runner.Run();
  } catch (const kubir::RunInterrupted& e) {
    // a handled signal: the run ended as "interrupted"; exit as the signal
    std::fprintf(stderr, "kubir: %s\n", e.what());
    kubir::cli::SetExitCode(128 + e.signal());
    return;
  }
  for (const std::string& w : s.control_warnings)
    std::fprintf(stderr, "kubir run: warning: %s\n", w.c_str());
  std::fprintf(stderr,
               "kubir run %s: %s at t = %.3f s, %lld steps, %.3g steps/s "
               "(%.2fx real time), "
               "max loop gap %.3g m -> %s/summary.json\n",
               s.scenario.c_str(),
               s.fell ? ("FELL (" + s.fall_reason + ")").c_str() : "completed",
               s.fell ? s.fall_time : s.sim_time,
               static_cast<long long>(s.steps), s.steps_per_s,
               s.realtime_factor, s.max_loop_gap, a.out.c_str());
}

void List() {
  std::printf("scenarios (%s/scenarios):\n", kubir::SourceDir().c_str());
  for (const std::string& n : kubir::ListScenarios()) {
    std::printf("  %s%s\n", n.c_str(),
                n == kubir::DefaultScenarioName() ? "  (default)" : "");
  }
  std::printf("controllers (search path:");
  for (const std::string& d : kubir::PluginSearchPath())
    std::printf(" %s", d.c_str());
  std::printf("):\n");
  for (const kubir::PluginEntry& p : kubir::ListPlugins()) {
    std::printf("  %-16s %s\n", p.name.c_str(), p.path.c_str());
  }
}

struct BenchArgs {
  std::string scenario;
  std::string duration = "5";
  int repeats = 3;
};

// bare mj_step on the runner's model from the runner's initial state,
// replaying the ctrl the runner's controller produced: the same trajectory
double BareStepsPerSecond(const mjModel* m, const mjData* init,
                          const std::vector<double>& ctrl, std::int64_t steps) {
  kubir::DataPtr d = kubir::MakeData(m);
  mj_copyData(d.get(), m, init);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < steps; ++k) {
    const double* u = ctrl.data() + k * m->nu;
    for (int i = 0; i < m->nu; ++i) d->ctrl[i] = u[i];
    mj_step(m, d.get());
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  if (kubir::WarningCount(d.get()) > 0) {
    throw kubir::Error("bench: the bare mj_step replay raised MuJoCo warnings");
  }
  return steps / wall;
}

void Bench(const BenchArgs& a) {
  const double duration = Duration(a.duration, true, "kubir bench");
  kubir::Scenario sc = Load(a.scenario);
  char tmpl[] = "/tmp/kubir_bench_XXXXXX";
  if (!mkdtemp(tmpl))
    throw kubir::Error("bench: cannot create a temporary folder");
  const std::string dir = tmpl;
  double best_full = 0, best_bare = 0, rtf = 0;
  std::int64_t steps = 0;
  for (int r = 0; r < a.repeats; ++r) {
    std::vector<double> ctrl;
    kubir::RunOptions opt;
    opt.out_dir = dir;
    opt.duration = duration;
    opt.ctrl_record = &ctrl;
    kubir::Runner runner(sc, opt);
    ctrl.reserve(static_cast<size_t>(runner.planned_steps()) *
                 runner.model()->nu);
    kubir::RunSummary s = runner.Run();
    steps = s.steps;
    if (s.steps_per_s > best_full) {
      best_full = s.steps_per_s;
      rtf = s.realtime_factor;
    }
    best_bare = std::max(
        best_bare, BareStepsPerSecond(runner.model(), runner.initial_data(),
                                      ctrl, s.steps));
  }
  for (const char* f : {"/log.csv", "/summary.json"})
    std::remove((dir + f).c_str());
  rmdir(dir.c_str());
  std::printf("bench %s: %lld steps, best of %d\n", sc.name.c_str(),
              static_cast<long long>(steps), a.repeats);
  std::printf("  bare mj_step          %10.0f steps/s\n", best_bare);
  std::printf("  runner (ctrl + log)   %10.0f steps/s\n", best_full);
  std::printf("  ratio runner / bare   %10.3f\n", best_full / best_bare);
  std::printf("  real-time factor      %10.2f\n", rtf);
  // ---- rendering (src/cli/render_cmd.cc) ----
  kubir::cli::BenchRender(sc, duration);
}

void Register(CLI::App& app) {
  auto run_args = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand(
      "run", "Run a scenario headless; write log.csv and summary.json");
  run->add_option("scenario", run_args->scenario,
                  "scenario file or name in scenarios/ (default: " +
                      kubir::DefaultScenarioName() + ")");
  run->add_option("--out", run_args->out, "output folder")
      ->capture_default_str();
  CLI::Option* duration = run->add_option(
      "--duration", run_args->duration,
      "simulated seconds, at most 3600 (overrides the scenario)");
  run->add_option("--video", run_args->video, "also record a video to FILE");
  kubir::cli::AddVideoCliOptions(run, &run_args->vid);
  run->callback([run_args, duration] {
    run_args->duration_given = duration->count() > 0;
    Run(*run_args);
  });

  auto* list =
      app.add_subcommand("list", "List the scenarios and controllers found");
  list->callback([] { List(); });

  auto bench_args = std::make_shared<BenchArgs>();
  auto* bench = app.add_subcommand(
      "bench", "Bare mj_step vs the full runner, steps per second");
  bench->add_option("scenario", bench_args->scenario, "scenario file or name");
  bench
      ->add_option("--duration", bench_args->duration,
                   "simulated seconds per measurement")
      ->capture_default_str();
  bench
      ->add_option("--repeats", bench_args->repeats,
                   "measurements (the best counts)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  bench->callback([bench_args] { Bench(*bench_args); });
}

}  // namespace

KUBIR_CLI_COMMAND(10, Register);
