// Controller plugins: found on the search path, unknown names and wrong ABI
// versions refused clearly, and a plugin built from tests/ runs through the
// runner.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <sstream>
#include <string>

#include "runner/plugin.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "test_util.h"

namespace kubir {
namespace {

class RunnerPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
};

std::string Message(const std::string& name) {
  try {
    LoadController(name);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

Scenario PendulumScenario(const std::string& extra_params = "") {
  const std::string text =
      std::string("model: ") + KUBIR_TEST_DIR + "/plugins/pendulum.xml\n" +
      "duration: 0.2\ninitial: {keyframe: tilted}\n" +
      "controller:\n  name: test_hold\n  params:\n    kp: 30\n" + extra_params +
      "outputs: {log_period: 0.01}\n";
  return ParseScenario(text, "pendulum.yaml", KUBIR_TEST_DIR);
}

TEST_F(RunnerPlugin, SearchPathHasTheBuildFolderThenTheEnvironment) {
  const std::vector<std::string> path = PluginSearchPath();
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[0], BuiltinPluginDir());
  EXPECT_EQ(path[1], KUBIR_TEST_PLUGIN_DIR);
}

TEST_F(RunnerPlugin, FindsInTreeAndTestPlugins) {
  bool stand = false, test_hold = false;
  for (const PluginEntry& p : ListPlugins()) {
    stand |= p.name == "stand";
    test_hold |= p.name == "test_hold";
  }
  EXPECT_TRUE(stand);
  EXPECT_TRUE(test_hold);
  std::unique_ptr<LoadedController> c = LoadController("test_hold");
  ASSERT_NE(c->get(), nullptr);
  EXPECT_STREQ(c->get()->Phase(), "hold");
  EXPECT_EQ(c->path(), std::string(KUBIR_TEST_PLUGIN_DIR) + "/test_hold.so");
}

TEST_F(RunnerPlugin, UnknownNameListsTheControllersFound) {
  const std::string msg = Message("no_such_controller");
  EXPECT_NE(msg.find("controller 'no_such_controller' not found"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("stand"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test_hold"), std::string::npos) << msg;
  EXPECT_NE(msg.find(KUBIR_TEST_PLUGIN_DIR), std::string::npos) << msg;
}

TEST_F(RunnerPlugin, WrongAbiVersionIsRefused) {
  const std::string msg = Message("bad_abi");
  EXPECT_NE(
      msg.find("ABI version " + std::to_string(kControllerAbiVersion + 1)),
      std::string::npos)
      << msg;
  EXPECT_NE(msg.find("rebuild"), std::string::npos) << msg;
}

TEST_F(RunnerPlugin, LibraryWithoutEntryPointsIsRefused) {
  const std::string msg = Message("not_a_controller");
  EXPECT_NE(msg.find("not a KUBIR controller plugin"), std::string::npos)
      << msg;
}

TEST_F(RunnerPlugin, TestPluginRunsThroughTheRunner) {
  const std::string out =
      kubir::testing::TestOutDir("runner_test_out", "plugin_run");
  RunOptions opt;
  opt.out_dir = out;
  Runner runner(PendulumScenario(), opt);
  RunSummary s = runner.Run();
  EXPECT_EQ(s.steps, 200);  // 0.2 s at 1 ms
  EXPECT_EQ(s.samples, 20);
  EXPECT_FALSE(
      s.fell);  // the pendulum's pelvis is at 1 m, above the 0.55 m default
  EXPECT_TRUE(s.warnings.empty());
  std::ifstream log(out + "/log.csv");
  std::string header, first;
  std::getline(log, header);
  std::getline(log, first);
  EXPECT_EQ(header,
            "time,qpos_0,qvel_0,swing_q,swing_qd,swing_ctrl,swing_tau,max_loop_"
            "gap,sig_steps,sig_q_ref,"
            "phase");
  EXPECT_EQ(first.substr(0, 6), "0,0.3,");
  EXPECT_EQ(first.substr(first.size() - 5), ",hold");
}

TEST_F(RunnerPlugin, UnknownControllerParameterIsRejectedWithItsLine) {
  RunOptions opt;
  try {
    Runner runner(PendulumScenario("    kpp: 3\n"), opt);
    FAIL();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(":8: 'controller.params.kpp': unknown parameter for "
                       "controller 'test_hold'"),
              std::string::npos)
        << msg;
  }
}

TEST_F(RunnerPlugin, ControllerParameterErrorsComeThroughThePlugin) {
  RunOptions opt;
  try {
    Runner runner(PendulumScenario("    kd: -1\n"), opt);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'controller.params.kd'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace kubir
