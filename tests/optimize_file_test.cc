// Optimisation files: every fault is one error naming the file, the line
// and the key, before any run (a probe run for the summary keys is tested
// through the command, tests/optimize_cli_test.cc); the mapping of integer
// and choice variables from the algorithm's box.
#include "optimize/optimize_file.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "sim/error.h"

namespace {

using kubir::DesignVariable;
using kubir::OptimizeFile;

const std::string kDir = std::string(KUBIR_TEST_DIR) + "/optimize";

class OptimizeFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
};

// the bowl file with `vars` as its variables and `tail` after them
std::string File(const std::string& vars, const std::string& objective,
                 const std::string& algorithm) {
  return "base: bowl.yaml\n"  // 1
         "variables:\n" +     // 2
         vars +               // 3...
         "objective: " +
         objective + "\n" + "algorithm: " + algorithm + "\n";
}
const std::string kVars =
    "  - {path: controller.params.x, min: -1, max: 1}\n"
    "  - {path: controller.params.y, min: -1, max: 1}\n";
const std::string kObjective = "{key: bowl.f, goal: min}";
const std::string kAlgorithm = "{name: gaco, population: 4, generations: 2}";

std::string Error(const std::string& text) {
  try {
    kubir::ParseOptimizeFile(text, "bad.yaml", kDir);
  } catch (const kubir::Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(OptimizeFileTest, TheBowlFileLoads) {
  const OptimizeFile f = kubir::LoadOptimizeFile(kDir + "/bowl_opt.yaml");
  ASSERT_EQ(f.variables.size(), 2u);
  EXPECT_EQ(f.variables[1].path, "controller.params.y");
  EXPECT_EQ(f.objective.text, "bowl.f");
  EXPECT_FALSE(f.maximize);
  ASSERT_EQ(f.constraints.size(), 1u);
  EXPECT_EQ(f.constraints[0].Label(), "bowl.g <= 0.9");
  EXPECT_EQ(f.algorithm.algorithm, "gaco");
  EXPECT_EQ(f.algorithm.bounds.size(), 2u);
}

// every shipped optimisation file passes the whole file check (each
// variable's extremes and choices through the sweep parser on its base):
// the check `kubir optimize` makes before any run
TEST(OptimizeFiles, EveryShippedFileLoads) {
  setenv(
      "KUBIR_PLUGIN_PATH",
      (std::string(KUBIR_TEST_PLUGIN_DIR) + ":" + KUBIR_BINARY_DIR + "/plugins")
          .c_str(),
      1);
  const std::string dir =
      std::string(KUBIR_TEST_DIR) + "/../scenarios/optimize";
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    ++files;
    const OptimizeFile f = kubir::LoadOptimizeFile(e.path().string());
    EXPECT_FALSE(f.variables.empty());
    EXPECT_EQ(f.objective.text, "walk.cruise_speed_mps");
    EXPECT_TRUE(f.maximize);
  }
  EXPECT_GE(files, 5);
}

TEST_F(OptimizeFileTest, UnknownPathNamesItsLine) {
  const std::string e =
      Error(File("  - {path: controller.params.x, min: -1, max: 1}\n"
                 "  - {path: controller.params.z, min: -1, max: 1}\n",
                 kObjective, kAlgorithm));
  EXPECT_NE(e.find("bad.yaml:4: 'variables[1].path'"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.params.z"), std::string::npos) << e;
}

TEST_F(OptimizeFileTest, AValueOfTheWrongKindIsRefused) {
  const std::string e =
      Error(File("  - {path: controller.params.x, choice: [a, b]}\n",
                 kObjective, kAlgorithm));
  EXPECT_NE(e.find("bad.yaml:3: 'variables[0].path'"), std::string::npos) << e;
}

TEST_F(OptimizeFileTest, EmptyAndInvertedBoundsAreRefused) {
  std::string e =
      Error(File("  - {path: controller.params.x, min: 1, max: 1}\n",
                 kObjective, kAlgorithm));
  EXPECT_NE(e.find("bad.yaml:3: 'variables[0].max'"), std::string::npos) << e;
  EXPECT_NE(e.find("empty"), std::string::npos) << e;
  e = Error(File("  - {path: controller.params.x, min: 1, max: -1}\n",
                 kObjective, kAlgorithm));
  EXPECT_NE(e.find("inverted"), std::string::npos) << e;
  e = Error(File("  - {path: controller.params.x, choice: []}\n", kObjective,
                 kAlgorithm));
  EXPECT_NE(e.find("bad.yaml:3: 'variables[0].choice'"), std::string::npos)
      << e;
}

TEST_F(OptimizeFileTest, AListChoiceGivesOneValuePerPath) {
  const OptimizeFile f = kubir::ParseOptimizeFile(
      File("  - path: [controller.params.x, controller.params.y]\n"
           "    choice: [[0.5, -0.25], [0, 1]]\n",
           kObjective, kAlgorithm),
      "zip.yaml", kDir);
  ASSERT_EQ(f.variables.size(), 1u);
  const DesignVariable& v = f.variables[0];
  EXPECT_TRUE(v.per_path);
  EXPECT_EQ(v.PathValue(v.Value(0), 0), "0.5");
  EXPECT_EQ(v.PathValue(v.Value(0), 1), "-0.25");
  EXPECT_EQ(v.PathValue(v.Value(1), 1), "1");
  // as many values as paths, all choices lists or none
  std::string e =
      Error(File("  - path: [controller.params.x, controller.params.y]\n"
                 "    choice: [[0.5, -0.25, 3]]\n",
                 kObjective, kAlgorithm));
  EXPECT_NE(e.find("bad.yaml:4: 'variables[0].choice[0]': has 3 values for 2 "
                   "paths"),
            std::string::npos)
      << e;
  e =
      Error(File("  - path: [controller.params.x, controller.params.y]\n"
                 "    choice: [[0.5, -0.25], 1]\n",
                 kObjective, kAlgorithm));
  EXPECT_NE(e.find("'variables[0].choice[1]': mixes lists and single values"),
            std::string::npos)
      << e;
}

TEST_F(OptimizeFileTest, UnknownAlgorithmAndOptionAreRefused) {
  std::string e = Error(
      File(kVars, kObjective, "{name: cmaes, population: 4, generations: 2}"));
  EXPECT_NE(e.find("bad.yaml:6: 'algorithm.name'"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown algorithm 'cmaes'"), std::string::npos) << e;
  EXPECT_NE(e.find("pso_gen, gaco"), std::string::npos) << e;
  e = Error(File(kVars, kObjective,
                 "{name: pso_gen, population: 4, generations: 2, options: "
                 "{omgea: 0.5}}"));
  EXPECT_NE(e.find("'algorithm.options.omgea': not an option of pso_gen"),
            std::string::npos)
      << e;
}

TEST_F(OptimizeFileTest, ObjectiveNeedsAGoalAndOneFigure) {
  std::string e = Error(File(kVars, "{key: bowl.f, goal: best}", kAlgorithm));
  EXPECT_NE(e.find("bad.yaml:5: 'objective.goal'"), std::string::npos) << e;
  e = Error(File(kVars, "{key: joints.*.peak, goal: max}", kAlgorithm));
  EXPECT_NE(e.find("'objective.key'"), std::string::npos) << e;
}

TEST_F(OptimizeFileTest, UnknownKeyIsRefused) {
  const std::string e = Error("bases: bowl.yaml\n");
  EXPECT_NE(e.find("bad.yaml:1: 'bases': unknown key"), std::string::npos) << e;
}

TEST_F(OptimizeFileTest, IntegerAndChoiceVariablesAreRoundedFromTheBox) {
  DesignVariable n;
  n.kind = DesignVariable::Kind::kInteger;
  n.min = 2;
  n.max = 5;
  EXPECT_EQ(n.Box(), std::make_pair(1.5, 5.5));
  EXPECT_EQ(n.Value(1.5), "2");
  EXPECT_EQ(n.Value(3.49), "3");
  EXPECT_EQ(n.Value(5.5), "5");
  DesignVariable c;
  c.kind = DesignVariable::Kind::kChoice;
  c.choices = {"RE40_148867", "RE50_578296", "x"};
  EXPECT_EQ(c.Box(), std::make_pair(-0.5, 2.5));
  EXPECT_EQ(c.Value(-0.5), "RE40_148867");
  EXPECT_EQ(c.Value(0.51), "RE50_578296");
  EXPECT_EQ(c.Value(2.5), "x");
  DesignVariable x;
  x.min = 0.002;
  x.max = 0.012;
  EXPECT_EQ(x.Value(0.0041), "0.0041");  // shortest round-trip text
  EXPECT_EQ(x.Value(1.0), "0.012");      // clamped into the bounds
}

}  // namespace
