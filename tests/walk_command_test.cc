// Walking on a velocity command (walk_command.yaml) and the 180 deg turn
// (turn_in_place.yaml). In ctest: walk_command's first 21 s (the forward
// walk, the stop, the four side steps, the first steps of the turn). The full
// runs (docs/WALKING.md, "Walking on command"):
//   build/walk_command_test --gtest_also_run_disabled_tests
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_scenario.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "test_util.h"

namespace kubir {
namespace {

// the first 21 s: forward to 8.2 s (ten 0.2 m steps and the closing one),
// standing, the side step from 11.5 s, the turn from 17.5 s
constexpr double kShortDuration = 21.0;
// ten commanded steps of 0.2 m (0.25 m/s at 0.8 s a step) [m]
constexpr double kForward = 2.0;
// every landing of walk_preview's pace comes 2.4 cm long and landing.replan
// keeps the step lengths from there (docs/WALKING.md): 10 x 2.4 cm, and the
// pelvis sways a few centimetres about the feet's midpoint [m]
constexpr double kForwardTolerance = 0.3;
// two pairs of side steps, 2 x 2 x 0.05 m/s x 0.8 s [m]
constexpr double kSide = 0.16;
// the pelvis, standing, settles within a few centimetres of the feet's
// midpoint [m]
constexpr double kStandTolerance = 0.05;
constexpr int kSideSteps = 4;
// the walks forward and back: ten steps, then the closing one
constexpr int kStraightSteps = 11;
// the cubic walk on command: two steps of 0.1 m/s x 1.7 s, then standing
constexpr double kCubicDuration = 10.0;  // [s]
constexpr double kCubicForward = 0.34;   // [m]
// the bound for the end of walk_command [m]
constexpr double kMaxEndOffset = 0.3;
// the heading the full runs must reach: 180 deg commanded, hrpsys-base's
// sample robot turns 175 deg [deg]
constexpr double kMinTurnDeg = 175.0;
constexpr double kMaxTurnDeg = 185.0;
// the walks' criteria (issue 11): model ZMP >= 1 cm inside for this share of
// the planned single support, the loop gap
constexpr double kMinZmpInside = 0.98;
constexpr double kMaxLoopGap = 1e-4;  // [m]

struct WalkRun {
  RunSummary s;
  kubir::testing::Csv log;
  nlohmann::json summary;
};

WalkRun RunScenario(const std::string& name, double duration) {
  const std::string out = std::string(KUBIR_BINARY_DIR) +
                          "/walk_command_test_out/" + name + "_" +
                          std::to_string(static_cast<int>(duration));
  WalkRun r;
  r.s = kubir::testing::RunScenarioIn(LoadScenario(ResolveScenarioPath(name)),
                                      out, duration);
  r.log = kubir::testing::ReadCsv(out + "/log.csv");
  r.summary =
      nlohmann::json::parse(kubir::testing::ReadFile(out + "/summary.json"));
  return r;
}

// one stretch of the log in one phase
struct Segment {
  std::string phase;
  size_t first = 0, last = 0;  // rows
};

std::vector<Segment> Segments(const kubir::testing::Csv& log) {
  std::vector<Segment> out;
  for (size_t r = 0; r < log.size(); ++r) {
    if (out.empty() || out.back().phase != log.Phase(r)) {
      out.push_back({log.Phase(r), r, r});
    }
    out.back().last = r;
  }
  return out;
}

// the walks from standing: for each, its segments from `start` to `stop`
std::vector<std::vector<Segment>> Walks(const kubir::testing::Csv& log) {
  std::vector<std::vector<Segment>> walks;
  for (const Segment& s : Segments(log)) {
    if (s.phase == "start") walks.emplace_back();
    if (!walks.empty()) walks.back().push_back(s);
  }
  return walks;
}

int SingleSupports(const std::vector<Segment>& walk) {
  int n = 0;
  for (const Segment& s : walk) n += s.phase.rfind("single", 0) == 0;
  return n;
}

// the first single support's phase name (its stance foot)
std::string FirstSingle(const std::vector<Segment>& walk) {
  for (const Segment& s : walk) {
    if (s.phase.rfind("single", 0) == 0) return s.phase;
  }
  return "";
}

void ExpectWalkCriteria(const WalkRun& r) {
  EXPECT_FALSE(r.s.fell) << r.s.fall_reason;
  EXPECT_TRUE(r.s.warnings.empty());
  EXPECT_LT(r.s.max_loop_gap, kMaxLoopGap);
  EXPECT_GE(r.s.zmp_inside_planned_fraction, kMinZmpInside);
}

TEST(WalkCommand, ForwardStopSideStepAndTurnStart) {
  const WalkRun r = RunScenario("walk_command_ideal", kShortDuration);
  ExpectWalkCriteria(r);
  const auto walks = Walks(r.log);
  ASSERT_EQ(walks.size(), 3u);  // forward, side step, turn (begun)
  const int x = r.log.Col("qpos_0"), y = r.log.Col("qpos_1");
  // standing after the forward walk: the last row of its stop phase
  const size_t stand1 = walks[0].back().last;
  ASSERT_EQ(walks[0].back().phase, "stop");
  EXPECT_NEAR(r.log.Num(stand1, x), kForward, kForwardTolerance);
  EXPECT_NEAR(r.log.Num(stand1, y), 0.0, kStandTolerance);
  EXPECT_EQ(SingleSupports(walks[0]), kStraightSteps);
  // the side step: the left (leading) foot first, four steps, 16 cm left
  EXPECT_EQ(FirstSingle(walks[1]), "single_right");
  EXPECT_EQ(SingleSupports(walks[1]), kSideSteps);
  ASSERT_EQ(walks[1].back().phase, "stop");
  const size_t stand2 = walks[1].back().last;
  EXPECT_NEAR(r.log.Num(stand2, y) - r.log.Num(stand1, y), kSide,
              kStandTolerance);
  EXPECT_NEAR(r.log.Num(stand2, x), r.log.Num(stand1, x), kStandTolerance);
  // the turn to the left: the left foot opens first
  EXPECT_EQ(FirstSingle(walks[2]), "single_right");
  EXPECT_GT(r.summary["walk_end"]["feet_turned_deg"].get<double>(), 0.0);
  EXPECT_EQ(r.summary["command_walks"].get<int>(), 3);
}

// the full walk: forward 2 m, stop, 4 side steps, 180 deg turn, back 2 m
TEST(WalkCommand, DISABLED_Full) {
  const WalkRun r = RunScenario("walk_command_ideal", 0);
  ExpectWalkCriteria(r);
  const nlohmann::json& end = r.summary["walk_end"];
  EXPECT_LT(end["offset_m"].get<double>(), kMaxEndOffset);
  EXPECT_GE(end["feet_turned_deg"].get<double>(), kMinTurnDeg);
  EXPECT_LE(end["feet_turned_deg"].get<double>(), kMaxTurnDeg);
  EXPECT_GE(end["pelvis_turned_deg"].get<double>(), kMinTurnDeg);
  EXPECT_EQ(r.summary["command_walks"].get<int>(), 4);
  const auto walks = Walks(r.log);
  ASSERT_EQ(walks.size(), 4u);
  EXPECT_EQ(SingleSupports(walks[1]), kSideSteps);
  EXPECT_EQ(SingleSupports(walks[3]), kStraightSteps);
}

// turn_in_place in full: the heading reached, measured on the feet and the
// pelvis; it stays on the spot
TEST(WalkCommand, DISABLED_TurnInPlaceFull) {
  const WalkRun r = RunScenario("turn_in_place_ideal", 0);
  EXPECT_FALSE(r.s.fell) << r.s.fall_reason;
  EXPECT_TRUE(r.s.warnings.empty());
  EXPECT_LT(r.s.max_loop_gap, kMaxLoopGap);
  EXPECT_GE(r.s.zmp_inside_fraction, kMinZmpInside);
  const nlohmann::json& end = r.summary["walk_end"];
  EXPECT_GE(end["feet_turned_deg"].get<double>(), kMinTurnDeg);
  EXPECT_LE(end["feet_turned_deg"].get<double>(), kMaxTurnDeg);
  EXPECT_GE(end["pelvis_turned_deg"].get<double>(), kMinTurnDeg);
  EXPECT_LT(end["offset_m"].get<double>(), kStandTolerance);
}

// walk_forward (the cubic generator, 1.7 s a step) on a command that starts
// after the walk would: the first walk stands (no step), the command starts
// a second one from standing, which stops again
TEST(WalkCommand, CubicWalkStartsFromStandingAndStops) {
  InstallMujocoHandlers();
  ClearMujocoWarnings();
  std::ifstream in(ResolveScenarioPath("walk_forward_ideal"));
  std::stringstream yaml;
  std::string text;
  while (std::getline(in, text)) {
    bool regular = false;
    for (const char* k : {"steps:", "step_length:", "turn_deg:"})
      regular |= text.find(std::string("      ") + k) == 0;
    if (regular) continue;
    yaml << text << "\n";
    // from 3 s 0.1 m/s (0.17 m a step), zero from 6 s: the new walk lifts
    // off at 5.2 s and 6.9 s, so two steps and the closing one
    if (text == "    gait:") {
      yaml << "      command:\n        - {t: 3, vx: 0.1}\n"
           << "        - {t: 6, vx: 0}\n";
    }
  }
  const std::string dir =
      std::string(KUBIR_BINARY_DIR) + "/walk_command_test_out";
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/walk_command_cubic.yaml";
  std::ofstream(file) << yaml.str();
  Scenario sc = LoadScenario(file);
  RunOptions opt;
  opt.out_dir = dir + "/cubic";
  opt.duration = kCubicDuration;
  Runner runner(sc, opt);
  const RunSummary s = runner.Run();
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_GE(s.zmp_inside_fraction, kMinZmpInside);
  const kubir::testing::Csv log =
      kubir::testing::ReadCsv(opt.out_dir + "/log.csv");
  const auto walks = Walks(log);
  ASSERT_EQ(walks.size(), 2u);
  EXPECT_EQ(SingleSupports(walks[0]), 0);
  EXPECT_EQ(SingleSupports(walks[1]), 3);
  EXPECT_EQ(walks[1].back().phase, "stop");
  const int x = log.Col("qpos_0");
  EXPECT_NEAR(log.Num(log.size() - 1, x) - log.Num(walks[1].front().first, x),
              kCubicForward, kStandTolerance);
}

// walk_command.yaml with its command list's line `from` replaced by `to`
// (and `extra` added under gait:), written next to the test's output; the
// message of the error that loading or running it throws, with the file and
// the line the replaced text is on
std::string BadCommandError(const std::string& from, const std::string& to,
                            const std::string& extra, int* line) {
  std::ifstream in(ResolveScenarioPath("walk_command_ideal"));
  std::stringstream yaml;
  std::string text;
  int n = 0;
  *line = 0;
  while (std::getline(in, text)) {
    ++n;
    const size_t at = text.find(from);
    if (at != std::string::npos) {
      text.replace(at, from.size(), to);
      *line = n;
    }
    yaml << text << "\n";
    if (text == "    gait:" && !extra.empty()) {
      yaml << extra << "\n";
      ++n;
    }
  }
  const std::string dir =
      std::string(KUBIR_BINARY_DIR) + "/walk_command_test_out";
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/walk_command_bad.yaml";
  std::ofstream(file) << yaml.str();
  try {
    Scenario sc = LoadScenario(file);
    RunOptions opt;
    opt.out_dir = dir + "/bad";
    opt.duration = 0.01;
    Runner runner(sc, opt);
    runner.Run();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(WalkCommand, BadCommandsNameFileLineAndKey) {
  struct Case {
    const char* from;
    const char* to;
    const char* extra;
    const char* key;
    const char* what;
  } cases[] = {
      {"{t: 8.2, vx: 0}", "{t: 0, vx: 0}", "", "gait.command.1.t",
       "must be later than gait.command.0.t"},
      {"{t: 8.2, vx: 0}", "{t: 8.2, vx: 2}", "", "gait.command.1.vx",
       "outside [-1, 1]"},
      {"{t: 8.2, vx: 0}", "{t: 8.2, vx: 0, ramp: -1}", "",
       "gait.command.1.ramp", "outside [0, 3600]"},
      {"{t: 8.2, vx: 0}", "{vx: 0}", "", "gait.command.1.vx",
       "this item has no 't'"},
      {"{t: 8.2, vx: 0}", "{t: 8.2, vx: 0, yaw_rate: 3}", "",
       "gait.command.1.yaw_rate", "unknown parameter"},
      {"single_support_time: 0.65", "single_support_time: 0.65",
       "      steps: 10", "gait.steps", "not used with gait.command"},
  };
  for (const Case& c : cases) {
    int line = 0;
    const std::string msg = BadCommandError(c.from, c.to, c.extra, &line);
    EXPECT_NE(msg.find(std::string("'controller.params.") + c.key + "'"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
    if (c.extra[0] == '\0') {
      EXPECT_NE(msg.find("walk_command_bad.yaml:" + std::to_string(line)),
                std::string::npos)
          << msg;
    }
  }
}

}  // namespace
}  // namespace kubir
