// kubir run / list: scenarios with controller plugins (bench: bench_cmd.cc).
#include <unistd.h>

#include <chrono>
#include <csignal>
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

// A controller that ends the process itself (exit, quick_exit) in the
// middle of a run would leave exit status 0 and no summary of this run:
// while a run is under way, such an exit becomes an error.
volatile std::sig_atomic_t g_run_under_way = 0;
constexpr int kExitUnfinished = 3;  // the process ended inside a run

void ExitInsideRun() {
  if (!g_run_under_way) return;
  static const char kMsg[] =
      "kubir run: error: the process was ended (exit() or quick_exit() in a "
      "controller?) before the run finished: this run wrote no "
      "summary.json\n";
  ssize_t n = write(2, kMsg, sizeof kMsg - 1);
  (void)n;
  _exit(kExitUnfinished);
}

// marks the run under way for ExitInsideRun, for the scope's lifetime
class RunUnderWay {
 public:
  RunUnderWay() {
    static const bool registered = std::atexit(ExitInsideRun) == 0 &&
                                   std::at_quick_exit(ExitInsideRun) == 0;
    if (!registered)
      throw kubir::Error("kubir run: cannot register the exit check");
    g_run_under_way = 1;
  }
  ~RunUnderWay() { g_run_under_way = 0; }
  RunUnderWay(const RunUnderWay&) = delete;
  RunUnderWay& operator=(const RunUnderWay&) = delete;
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
  const RunUnderWay under_way;  // from the plugin's load to the summary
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
}

}  // namespace

KUBIR_CLI_COMMAND(10, Register);
