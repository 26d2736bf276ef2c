// kubir thesis --out DIR [--walk RUN_DIR]: the thesis's figures of chapters
// 4 and 5 beside the simulator (printed equation, corrected, simulated), and
// its two conclusions on motor sizing checked, in DIR/thesis.html. The
// options only: the page and the short walk it takes are report/thesis_page.h,
// the run runner/run_into.h.
#include <string>

#include "cli/registry.h"
#include "report/thesis_page.h"
#include "runner/run_into.h"
#include "runner/scenario.h"

namespace kubir::cli {

namespace {

using report::WalkDemand;

void MakeThesis(const std::string& out, const std::string& walk_dir) {
  // a bad --out, no gnuplot or a bad --walk fails before any work
  if (!walk_dir.empty()) report::CheckWalkRun(walk_dir);
  report::PrepareThesisOut(out);
  WalkDemand w;
  if (walk_dir.empty()) {
    // no --walk: the short walk (report::ShortWalk) into DIR/walk
    const report::ShortWalk walk;
    const std::string dir = out + "/walk";
    RunInto(LoadScenario(ResolveScenarioPath(walk.scenario)), dir,
            walk.duration);
    w = report::AnalyseWalk(dir, report::ShortWalkHow(walk));
  } else {
    w = report::AnalyseWalk(walk_dir, "given with --walk");
  }
  report::WriteThesisPage(out, w);
}

void Register(CLI::App& app) {
  auto out = std::make_shared<std::string>();
  auto walk = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "thesis",
      "The thesis's figures of chapters 4 and 5 (printed, corrected, "
      "simulated) and its conclusions checked: DIR/thesis.html");
  cmd->add_option("--out", *out, "Output folder (thesis.html, thesis/)")
      ->required();
  cmd->add_option(
      "--walk", *walk,
      "A finished walk run (e.g. `kubir run walk_forward_ideal`) for the "
      "conclusions; default: a short walk_forward_ideal run here");
  cmd->callback([out, walk] { MakeThesis(*out, *walk); });
}

}  // namespace

KUBIR_CLI_COMMAND(45, Register);

}  // namespace kubir::cli
