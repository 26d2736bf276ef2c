// `kubir model info`: prints the model, and fails clearly on bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "test_util.h"

namespace {

using kubir::testing::CountLines;
using kubir::testing::RunKubir;
using Result = kubir::testing::CommandResult;

TEST(ModelCli, InfoPrintsTheTable) {
  const Result r = RunKubir("model info");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("actuated robot joints 25"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left_knee"), std::string::npos);
  EXPECT_NE(r.out.find("largest loop gap"), std::string::npos);
}

TEST(ModelCli, InfoJsonIsValidShape) {
  const Result r = RunKubir("model info --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"total_mass_kg\""), std::string::npos);
  EXPECT_NE(r.out.find("\"fourbar_loops\""), std::string::npos);
}

TEST(ModelCli, MissingModelFileIsOneClearError) {
  const Result r = RunKubir("model info /nonexistent/kubir.xml");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(CountLines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/kubir.xml"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not found"), std::string::npos) << r.out;
}

TEST(ModelCli, MalformedMjcfIsOneClearError) {
  const std::string path = ::testing::TempDir() + "/malformed.xml";
  std::ofstream(path)
      << "<mujoco><worldbody><body><geom type=\"box\"></worldbody>";
  const Result r = RunKubir("model info " + path);
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(CountLines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(path), std::string::npos) << r.out;
}

}  // namespace
