// Running a scenario in a test: MuJoCo's handlers installed and its warnings
// cleared (tests/mujoco_test_main.cc fails a test on any), the outputs in a
// folder of the test's choosing.
#ifndef KUBIR_TESTS_RUN_SCENARIO_H_
#define KUBIR_TESTS_RUN_SCENARIO_H_

#include <string>

#include "runner/run_into.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"

namespace kubir::testing {

// runs `sc` into out_dir for `duration` seconds (<= 0: the scenario's own)
inline RunSummary RunScenarioIn(const Scenario& sc, const std::string& out_dir,
                                double duration) {
  InstallMujocoHandlers();
  ClearMujocoWarnings();
  return RunInto(sc, out_dir, duration);
}

}  // namespace kubir::testing

#endif  // KUBIR_TESTS_RUN_SCENARIO_H_
