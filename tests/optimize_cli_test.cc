// `kubir optimize` on this machine: the known optimum of the bowl
// (tests/plugins/test_bowl.cc) found within a stated tolerance in a stated
// budget; resume and determinism (history.csv byte for byte); DIR/best/;
// the report; bad files one error before any run, with no folder made.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.h"

namespace {

using kubir::testing::CountLines;
using kubir::testing::Exists;
using kubir::testing::ReadFile;
using kubir::testing::RunKubir;
using Result = kubir::testing::CommandResult;

const std::string kBowl =
    std::string(KUBIR_TEST_DIR) + "/optimize/bowl_opt.yaml";
// the bowl's minimum (tests/optimize/bowl.yaml, the plugin's x0, y0)
constexpr double kX0 = 0.3, kY0 = -0.2;
// the budget of bowl_opt.yaml: gaco, 8 candidates, the initial generation
// and 7 more
constexpr int kEvaluations = 8 * 8;
// how close its best design comes in that budget: 0.05 in each variable
// (2.5 % of the box's side), f below 0.005 (the measured best, seed 1, is
// (0.345, -0.208), f = 0.0019)
constexpr double kOptimumTol = 0.05;
constexpr double kObjectiveTol = 0.005;

constexpr char kOut[] = "optimize_test_out";
std::string Base() { return kubir::testing::ThisTestDir(kOut) + "/"; }

class OptimizeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
};

// the bowl's best design: (x, y, f) from best/best.json
void ExpectOptimum(const std::string& dir) {
  const nlohmann::json b =
      nlohmann::json::parse(ReadFile(dir + "/best/best.json"));
  const double x =
      std::stod(b["variables"]["controller.params.x"].get<std::string>());
  const double y =
      std::stod(b["variables"]["controller.params.y"].get<std::string>());
  EXPECT_NEAR(x, kX0, kOptimumTol);
  EXPECT_NEAR(y, kY0, kOptimumTol);
  EXPECT_LT(b["objective"].get<double>(), kObjectiveTol);
  // the best run's own files are there, its scenario the design's
  EXPECT_TRUE(Exists(dir + "/best/summary.json"));
  const std::string sc = ReadFile(dir + "/best/scenario.yaml");
  EXPECT_NE(sc.find("test_bowl"), std::string::npos) << sc;
}

TEST_F(OptimizeCli, FindsTheBowlsOptimumAndResumes) {
  const std::string dir = Base() + "bowl";
  const Result r =
      RunKubir("optimize " + kBowl + " --out " + dir + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  // a progress line per generation with the best so far
  EXPECT_NE(r.out.find("generation 7/7: 8 evaluations (8 run now)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("best bowl.f = "), std::string::npos) << r.out;
  const std::string history = ReadFile(dir + "/history.csv");
  EXPECT_EQ(CountLines(history), 1 + kEvaluations);
  EXPECT_EQ(history.substr(0, history.find('\n')),
            "generation,index,controller.params.x,controller.params.y,bowl.f,"
            "margin bowl.g <= 0.9,feasible,fitness,status,run");
  EXPECT_TRUE(Exists(dir + "/gen/0007-0/runs/0007/summary.json"));
  ExpectOptimum(dir);

  // again on the same folder: every evaluation from its run folder, the
  // same history byte for byte
  const Result again = RunKubir("optimize " + kBowl + " --out " + dir);
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("(0 runs now, " + std::to_string(kEvaluations) +
                           " taken from their folders"),
            std::string::npos)
      << again.out;
  EXPECT_TRUE(ReadFile(dir + "/history.csv") == history);

  // the report recognises the folder
  const Result rep = RunKubir("report " + dir);
  ASSERT_EQ(rep.status, 0) << rep.out;
  EXPECT_TRUE(Exists(dir + "/report.html"));
  EXPECT_TRUE(Exists(dir + "/report/convergence.png"));
}

TEST_F(OptimizeCli, AnInterruptedRunResumesWhereItStopped) {
  // half the evaluations of generation 3 removed: re-running runs those
  // only and writes the history of an uninterrupted optimisation
  const std::string dir = Base() + "bowl";
  ASSERT_EQ(RunKubir("optimize " + kBowl + " --out " + dir).status, 0);
  const std::string history = ReadFile(dir + "/history.csv");
  for (int i = 0; i < 4; ++i)
    std::filesystem::remove_all(dir + "/gen/0003-0/runs/000" +
                                std::to_string(i));
  const Result again = RunKubir("optimize " + kBowl + " --out " + dir);
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("(4 runs now, " + std::to_string(kEvaluations - 4) +
                           " taken from their folders"),
            std::string::npos)
      << again.out;
  EXPECT_TRUE(ReadFile(dir + "/history.csv") == history);
}

// a file in this test's folder
std::string Write(const std::string& name, const std::string& text) {
  const std::string file = Base() + name + ".yaml";
  std::ofstream out(file);
  out << text;
  return file;
}

// the bowl's f (tests/plugins/test_bowl.cc) at (x, y), its minimum at
// (x0, kY0)
double BowlF(double x, double y, double x0 = kX0) {
  const double a = x - x0, b = y - kY0;
  return a * a + 4 * b * b + a * b;
}

// optimisation file `text` written as `name` and run into its own folder:
// history.csv's lines, the header first (empty, the test failed, when the
// run did not succeed)
std::vector<std::string> OptimizeHistory(const std::string& name,
                                         const std::string& text) {
  const std::string dir = Base() + name;
  const Result r = RunKubir("optimize " + Write(name, text) + " --out " + dir);
  if (r.status != 0) {
    ADD_FAILURE() << r.out;
    return {};
  }
  std::istringstream in(ReadFile(dir + "/history.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST_F(OptimizeCli, PsoGenIntegerChoiceAndTwoBases) {
  // pso_gen; x a whole number, y a choice; every design on both bowls, the
  // objective the worse of the two
  const std::string opt = std::string(KUBIR_TEST_DIR) + "/optimize/";
  const std::vector<std::string> history = OptimizeHistory(
      "two", "base: [" + opt + "bowl.yaml, " + opt + "bowl_shifted.yaml]\n" +
                 "variables:\n"
                 "  - {path: controller.params.x, min: -1, max: 1, integer: "
                 "true}\n"
                 "  - {path: controller.params.y, choice: [-0.2, 0.5]}\n"
                 "objective: {key: bowl.f, goal: min}\n"
                 "algorithm: {name: pso_gen, population: 4, generations: 1}\n");
  ASSERT_FALSE(history.empty());
  // history.csv (no quoted cells here): x, y, bowl.f are columns 2-4
  EXPECT_EQ(history[0].substr(0, history[0].find(",feasible")),
            "generation,index,controller.params.x,controller.params.y,bowl.f");
  int rows = 0;
  for (size_t i = 1; i < history.size(); ++i) {
    const std::string& line = history[i];
    ++rows;
    std::vector<double> v;
    std::stringstream ls(line);
    std::string cell;
    for (int c = 0; c < 5 && std::getline(ls, cell, ','); ++c)
      v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 5u) << line;
    const double x = v[2], y = v[3];
    // a whole number in [-1, 1], one of the choices
    EXPECT_EQ(x, std::round(x));
    EXPECT_LE(std::abs(x), 1);
    EXPECT_TRUE(y == -0.2 || y == 0.5) << y;
    // the worse bowl: f at x0 = 0.3 and at x0 = 0.5
    EXPECT_DOUBLE_EQ(v[4], std::max(BowlF(x, y), BowlF(x, y, 0.5)));
    // both bases' run folders
    EXPECT_NE(line.find(" gen/"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 8);
  EXPECT_TRUE(Exists(Base() + "two/gen/0001-1/runs/0003/summary.json"));
}

TEST_F(OptimizeCli, AListChoiceSetsEachPathItsValue) {
  // one choice over two paths, each choice a list: x and y set together to
  // (0.3, -0.2), the bowl's optimum, or to (0.5, 0.5)
  const std::vector<std::string> history = OptimizeHistory(
      "zip", "base: " + std::string(KUBIR_TEST_DIR) +
                 "/optimize/bowl.yaml\n"
                 "variables:\n"
                 "  - path: [controller.params.x, controller.params.y]\n"
                 "    choice: [[0.3, -0.2], [0.5, 0.5]]\n"
                 "objective: {key: bowl.f, goal: min}\n"
                 "algorithm: {name: gaco, population: 4, generations: 1}\n");
  ASSERT_FALSE(history.empty());
  int rows = 0;
  bool optimum = false;
  for (size_t i = 1; i < history.size(); ++i) {
    const std::string& line = history[i];
    ++rows;
    // generation,index,"[x, y]",bowl.f,...
    const size_t q0 = line.find('"'), q1 = line.find('"', q0 + 1);
    ASSERT_NE(q1, std::string::npos) << line;
    const std::string choice = line.substr(q0 + 1, q1 - q0 - 1);
    const double f = std::stod(line.substr(q1 + 2));
    if (choice == "[0.3, -0.2]") {
      EXPECT_DOUBLE_EQ(f, BowlF(0.3, -0.2)) << line;
      optimum = true;
    } else {
      EXPECT_EQ(choice, "[0.5, 0.5]") << line;
      EXPECT_DOUBLE_EQ(f, BowlF(0.5, 0.5)) << line;
    }
  }
  EXPECT_EQ(rows, 8);
  EXPECT_TRUE(optimum);
}

// a bad file: exit 1, one message naming file:line, no folder made
void ExpectRefused(const std::string& name, const std::string& text,
                   const std::string& want) {
  const std::string file = Write(name, text);
  const std::string dir = Base() + name + "_out";
  const Result r = RunKubir("optimize " + file + " --out " + dir);
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(file + ":" + want), std::string::npos) << r.out;
  EXPECT_FALSE(Exists(dir)) << name;
}

TEST_F(OptimizeCli, AnObjectiveKeyNoRunWritesIsRefusedBeforeAnyRun) {
  const std::string head = "base: " + std::string(KUBIR_TEST_DIR) +
                           "/optimize/bowl.yaml\n"
                           "variables:\n"
                           "  - {path: controller.params.x, min: -1, max: 1}\n";
  const std::string algo =
      "algorithm: {name: gaco, population: 4, generations: 1}\n";
  ExpectRefused("no_key", head + "objective: {key: bowl.h, goal: min}\n" + algo,
                "4: 'bowl.h': no such key in summary.json (a probe run of "
                "bowl has under 'bowl': f, g)");
  ExpectRefused(
      "no_constraint_key",
      head + "objective: {key: bowl.f, goal: min}\n" +
          "constraints:\n  - {key: drives.joints.*.margin, min: 0}\n" + algo,
      "6: 'drives.joints.*.margin': no such key");
  ExpectRefused("bad_path",
                head + "  - {path: controller.params.q, min: 0, max: 1}\n" +
                    "objective: {key: bowl.f, goal: min}\n" + algo,
                "4: 'variables[1].path'");
}

}  // namespace
