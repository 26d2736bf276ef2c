// main() of every test executable that links MuJoCo (all but analytic_*).
//
// As in MuJoCo's own test fixture, any MuJoCo warning or error during a test
// fails it: the KUBIR handlers are installed before the first test (an error
// then exits the test process with a message instead of waiting on stdin),
// and a listener fails each test after which MuJoCo warnings were recorded,
// unless the test declared them expected (tests/mujoco_fixture.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mujoco_fixture.h"
#include "sim/handlers.h"

namespace kubir::test {

std::vector<std::string>& AllowedWarnings() {
  static std::vector<std::string> allowed;
  return allowed;
}

namespace {

class MujocoWarningListener : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override {
    ClearMujocoWarnings();
    AllowedWarnings().clear();
  }
  void OnTestEnd(const ::testing::TestInfo&) override {
    std::string unexpected;
    for (const std::string& w : MujocoWarnings()) {
      bool allowed = false;
      for (const std::string& a : AllowedWarnings())
        allowed = allowed || w.find(a) != std::string::npos;
      if (!allowed) unexpected += "\n  " + w;
    }
    AllowedWarnings().clear();
    EXPECT_TRUE(unexpected.empty())
        << "MuJoCo warnings during the test:" << unexpected;
  }
};

}  // namespace
}  // namespace kubir::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  kubir::InstallMujocoHandlers();
  // after the default printer, so that its failure is reported with the test
  ::testing::UnitTest::GetInstance()->listeners().Append(
      new kubir::test::MujocoWarningListener);
  return RUN_ALL_TESTS();
}
