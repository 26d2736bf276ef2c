// The short stand scenario the runner's design-study tests build on
// (model_overrides, drives): the text, its parse error, the fixture.
#ifndef KUBIR_TESTS_STAND_SCENARIO_H_
#define KUBIR_TESTS_STAND_SCENARIO_H_

#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir::testing {

// the scenario's duration: long enough for the hold to load the knees,
// short for the suite [s]
constexpr double kStandSeconds = 0.3;

// kStandSeconds of the stand controller from the stand keyframe, named
// `name`, with `tail` from line 7 on
inline std::string StandScenario(const std::string& name,
                                 const std::string& tail) {
  return "name: " + name + "\nduration: " + std::to_string(kStandSeconds) +
         "\ninitial:\n  keyframe: stand\ncontroller:\n  name: stand\n" + tail;
}

// the message ParseScenario throws for `text` as design.yaml ("" if none)
inline std::string ScenarioParseError(const std::string& text) {
  try {
    ParseScenario(text, "design.yaml", SourceDir());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// MuJoCo's handlers, no warnings left over, the test plugins on the path
class StandRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
};

}  // namespace kubir::testing

#endif  // KUBIR_TESTS_STAND_SCENARIO_H_
