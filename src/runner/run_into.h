// A whole run in one call: a scenario run into a folder, for its duration
// or a shorter one (the thesis page's short walk, the test suites' runs).
#ifndef KUBIR_RUNNER_RUN_INTO_H_
#define KUBIR_RUNNER_RUN_INTO_H_

#include <string>

#include "runner/runner.h"
#include "runner/scenario.h"

namespace kubir {

// `sc` run into `out_dir` (Runner::Run's files and errors) for `duration`
// seconds, or its own duration if `duration` is not > 0
inline RunSummary RunInto(const Scenario& sc, const std::string& out_dir,
                          double duration = 0) {
  RunOptions opt;
  opt.out_dir = out_dir;
  opt.duration = duration > 0 ? duration : sc.duration;
  Runner runner(sc, opt);
  return runner.Run();
}

}  // namespace kubir

#endif  // KUBIR_RUNNER_RUN_INTO_H_
