// kubir view: the live window on a scenario, or the replay of a run folder
// (src/viewer, docs/VIEWER.md).
#include <CLI/CLI.hpp>
#include <memory>

#include "cli/registry.h"
#include "sim/error.h"
#include "viewer/view.h"

namespace {

void AddView(CLI::App& app) {
  auto o = std::make_shared<kubir::viewer::ViewOptions>();
  CLI::App* v = app.add_subcommand(
      "view",
      "Watch, push and steer a scenario live in a window (every session is a "
      "run: --out), or replay a run folder with a timeline");
  v->add_option("target", o->target,
                "scenario name or file (live), or a run folder (replay)")
      ->required();
  v->add_option("--out", o->out_dir,
                "the live session's run folder (log.csv, summary.json, "
                "scenario.yaml)")
      ->capture_default_str();
  v->add_option("--script", o->script,
                "timed input events (keys, drags, screenshots; "
                "docs/VIEWER.md)");
  v->add_option("--duration", o->duration,
                "live: the session's longest sim time [s] (default: the "
                "scenario's)");
  v->add_option("--width", o->width, "window width [px]")
      ->check(CLI::Range(320, 3840));
  v->add_option("--height", o->height, "window height [px]")
      ->check(CLI::Range(240, 2160));
  v->callback([o]() {
    if (o->out_dir.empty())
      throw kubir::Error("kubir view: --out '': expected an output folder");
    kubir::cli::SetExitCode(kubir::viewer::RunView(*o));
  });
}

}  // namespace

KUBIR_CLI_COMMAND(12, AddView);
