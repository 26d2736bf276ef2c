// kubir thesis --out DIR [--walk RUN_DIR]: the thesis's figures of chapters
// 4 and 5 beside the simulator (printed equation, corrected, simulated), and
// its two conclusions on motor sizing checked, in DIR/thesis.html. The
// options and the short walk run here; the page is report/thesis_page.h.
#include <sys/stat.h>

#include <string>

#include "cli/registry.h"
#include "report/page.h"
#include "report/thesis_page.h"
#include "runner/runner.h"
#include "runner/scenario.h"

namespace kubir::cli {

namespace {

using report::Format;
using report::WalkDemand;

// the walk run when none is given: walk_forward's first two single supports
// (start 1.3 s, then per step 1.2 s double + 0.5 s single support)
constexpr double kShortWalkDuration = 5.0;  // [s]
constexpr char kWalkScenario[] = "walk_forward";

// a short walk_forward into DIR/walk
WalkDemand ShortWalk(const std::string& out) {
  const std::string dir = out + "/walk";
  mkdir(dir.c_str(), 0755);
  RunOptions opt;
  opt.out_dir = dir;
  opt.duration = kShortWalkDuration;
  Runner runner(LoadScenario(ResolveScenarioPath(kWalkScenario)), opt);
  runner.Run();
  return report::AnalyseWalk(dir, "run here: the first " +
                                      Format(kShortWalkDuration, "%.1f") +
                                      " s of " + kWalkScenario +
                                      " (pass --walk RUN_DIR to use "
                                      "a full run)");
}

void MakeThesis(const std::string& out, const std::string& walk_dir) {
  // a bad --out, no gnuplot or a bad --walk fails before any work
  if (!walk_dir.empty()) report::CheckWalkRun(walk_dir);
  report::PrepareThesisOut(out);
  const WalkDemand w = walk_dir.empty()
                           ? ShortWalk(out)
                           : report::AnalyseWalk(walk_dir, "given with --walk");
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
  cmd->add_option("--walk", *walk,
                  "A finished walk run (e.g. `kubir run walk_forward`) for the "
                  "conclusions; default: a short walk_forward run here");
  cmd->callback([out, walk] { MakeThesis(*out, *walk); });
}

}  // namespace

KUBIR_CLI_COMMAND(45, Register);

}  // namespace kubir::cli
