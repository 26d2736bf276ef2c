// The walk scenarios in ctest: walk_forward and walk_no_balance in full,
// turn_in_place, walk_push, walk_preview, walk_fast, walk_fastest and the
// no-stabilizer twins shortened (the full runs are `kubir run <name>`,
// docs/WALKING.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "run_scenario.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"
#include "test_util.h"

namespace kubir {
namespace {

// turn: start (1.3 s) and three steps of the 15 deg turn (1.9 s each)
constexpr double kTurnDuration = 7.5;
// planned heading by then is about 20 deg; the full run measures 19 deg at
// 6 s. 10 deg leaves room for foot slip while still proving the turn
constexpr double kMinTurnDeg = 10.0;
// walk_push pushes at 12.1 s for 0.2 s; with the balance loop off it falls
// at 15.4 s, and falls after a push came at most 6 s later in the runs
// measured (docs/WALKING.md), so run 6.5 s past the push
constexpr double kPushDuration = 18.6;
constexpr double kPushStart = 12.1;
// the walk_forward criteria
constexpr int kMinSteps = 10;
constexpr double kMinDistance = 1.2;       // [m]
constexpr double kMaxLateralDrift = 0.15;  // [m]
constexpr double kMinZmpInside = 0.98;     // of single-support time
constexpr double kMaxLoopGap = 1e-4;       // [m] (0.1 mm)
// a swing counts as a step when its sole rose this far: the planned lift is
// 4 cm, a foot merely unloaded rises by millimetres [m]
constexpr double kStepLift = 0.01;
// the symmetric start (hold, then lowering, until 1.3 s) keeps the contact
// CoP on the centre line: 0.4 mm measured; a balance loop that chatters
// (as a full ankle share did, +-4 cm at 33 Hz) fails this [m]
constexpr double kQuietStart = 0.005;
constexpr double kStartEnd = 1.2;  // [s]
// the bound on the knee through the gait (IK singularity, four-bar
// moment arm); 19 deg measured [deg]
constexpr double kMinKneeDeg = 15.0;
// the published footsteps (sig_step<i>_*) against walk_forward's plan from
// the keyframe's feet: the walk reads the feet at its first control step,
// after the keyframe has settled on the floor for a physics step [m], [rad]
constexpr double kPlannedStepTol = 1e-3;
constexpr double kPlannedYawTol = 1e-3;

// walk_preview's first 8 s: the start and 8 steps of 0.25 m at 0.8 s (the
// full run is `kubir run walk_preview`, docs/WALKING.md); measured 2.12 m,
// ZMP 0.988 of the planned single support (0.981 contact-based)
constexpr double kPreviewDuration = 8.0;
constexpr int kMinPreviewSteps = 8;
// 8 steps of 0.25 m put the pelvis about 1.9 m ahead; 1.5 m still proves
// the steps were taken forward [m]
constexpr double kMinPreviewDistance = 1.5;
// the drift bound for walk_preview [m]
constexpr double kMaxPreviewDrift = 0.1;

// walk_fast's first 6 s: the start and 7 steps of 0.25 m at 0.6 s;
// measured 2.05 m, 0.436 m/s, ZMP 0.996 of the planned single support (the
// full run: 5.25 m, 0.456 m/s, 0.998)
constexpr double kFastDuration = 6.0;
// the speed for walk_fast [m/s]
constexpr double kMinFastSpeed = 0.4;
// walk_fastest's first 8 s (11 steps of 0.3 m at 0.5 s); measured 4.32 m,
// 0.646 m/s, ZMP 0.988 (the full run: 0.637 m/s, 0.992); the first steps
// are its worst (0.980 by 5 s), so the short run keeps 8 s
constexpr double kFastestDuration = 8.0;
// the anchors' best sample, which walk_fastest beats [m/s]
constexpr double kAnchorBestSpeed = 0.5;

RunSummary RunScenario(const std::string& name, double duration,
                       std::string* out, bool balance = true) {
  Scenario sc = LoadScenario(ResolveScenarioPath(name));
  if (!balance)
    sc.params.Set("balance.enabled", Params::Value{{"false"}, false, 0});
  *out = std::string(KUBIR_BINARY_DIR) + "/walk_test_out/" + name +
         (balance ? "" : "_balance_off");
  return testing::RunScenarioIn(sc, *out, duration);
}

using Log = kubir::testing::Csv;
using kubir::testing::ReadCsv;

// pelvis heading [deg] from the quaternion qpos_3..qpos_6 of the last row
double FinalYawDeg(const Log& log) {
  const int i = log.Col("qpos_3");
  if (i < 0 || log.size() == 0) return NAN;
  const size_t r = log.size() - 1;
  const double w = log.Num(r, i), x = log.Num(r, i + 1);
  const double y = log.Num(r, i + 2), z = log.Num(r, i + 3);
  return std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) * 180.0 /
         M_PI;
}

// single-support phases in which the swing sole really left the floor
int StepsTaken(const Log& log) {
  const int phase = log.Col("phase");
  const int zl = log.Col("sig_sole_z_left"), zr = log.Col("sig_sole_z_right");
  if (phase < 0 || zl < 0 || zr < 0 || log.size() == 0) return 0;
  const double z0 = std::min(log.Num(0, zl), log.Num(0, zr));
  int steps = 0;
  std::string current;
  double lift = 0;
  for (size_t r = 0; r < log.size(); ++r) {
    const std::string& p = log.Phase(r);
    if (p != current) {
      if (current.rfind("single", 0) == 0 && lift > kStepLift) ++steps;
      current = p;
      lift = 0;
    }
    if (p == "single_left") lift = std::max(lift, log.Num(r, zr) - z0);
    if (p == "single_right") lift = std::max(lift, log.Num(r, zl) - z0);
  }
  return steps;
}

// largest |contact CoP y| before t_end
double StartCopSway(const Log& log, double t_end) {
  const int t = log.Col("time"), y = log.Col("cop_y");
  double worst = 0;
  for (size_t r = 0; r < log.size() && log.Num(r, t) < t_end; ++r) {
    worst = std::max(worst, std::abs(log.Num(r, y)));
  }
  return worst;
}

// smallest knee angle of either leg after the start phase [deg]
double MinKneeDeg(const Log& log, double t_from) {
  const int t = log.Col("time");
  const int k[2] = {log.Col("left_knee_q"), log.Col("right_knee_q")};
  double worst = 1e9;
  for (size_t r = 0; r < log.size(); ++r) {
    if (log.Num(r, t) < t_from) continue;
    for (int c : k) worst = std::min(worst, log.Num(r, c) * 180.0 / M_PI);
  }
  return worst;
}

// no fall, no MuJoCo warning, the loops closed
void ExpectCleanRun(const RunSummary& s) {
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_LT(s.max_loop_gap, kMaxLoopGap);
}

double LateralDrift(const Log& log) {
  const int y = log.Col("qpos_1");
  if (y < 0 || log.size() == 0) return NAN;
  return log.Num(log.size() - 1, y) - log.Num(0, y);
}

TEST(WalkScenarios, TurnInPlaceTurns) {
  std::string dir;
  RunSummary s = RunScenario("turn_in_place_ideal", kTurnDuration, &dir);
  ExpectCleanRun(s);
  EXPECT_GT(FinalYawDeg(ReadCsv(dir + "/log.csv")), kMinTurnDeg);
}

// a dynamic walk's short run against the criteria: no fall, no
// MuJoCo warning, loop gap, lateral drift, the ZMP on the planned single
// support; returns the log for the walk's own checks
Log ExpectDynamicWalkCriteria(const std::string& scenario, double duration,
                              RunSummary* s) {
  std::string dir;
  *s = RunScenario(scenario, duration, &dir);
  Log log = ReadCsv(dir + "/log.csv");
  EXPECT_FALSE(s->fell) << scenario << ": " << s->fall_reason;
  EXPECT_TRUE(s->warnings.empty()) << scenario;
  EXPECT_LT(s->max_loop_gap, kMaxLoopGap) << scenario;
  EXPECT_LT(std::abs(LateralDrift(log)), kMaxPreviewDrift) << scenario;
  // the criterion is over the planned single-support time
  EXPECT_GE(s->zmp_inside_planned_fraction, kMinZmpInside) << scenario;
  return log;
}

// a walk with its stabilizer off misses the ZMP criterion (a fall would
// count too, but none of them falls)
void ExpectMissesZmpCriterion(const std::string& scenario, double duration) {
  std::string dir;
  RunSummary s = RunScenario(scenario, duration, &dir);
  EXPECT_TRUE(s.warnings.empty()) << scenario;
  EXPECT_GE(s.zmp_inside_planned_fraction, 0.0) << scenario;
  EXPECT_LT(s.zmp_inside_planned_fraction, kMinZmpInside) << scenario;
}

// the preview generator's dynamic walk, its first 8 steps
TEST(WalkScenarios, PreviewShortWalk) {
  RunSummary s;
  const Log log =
      ExpectDynamicWalkCriteria("walk_preview_ideal", kPreviewDuration, &s);
  EXPECT_GE(StepsTaken(log), kMinPreviewSteps);
  EXPECT_GT(s.distance_forward, kMinPreviewDistance);
  EXPECT_GE(s.zmp_inside_fraction, kMinZmpInside);
}

// the walk the issue asks for at >= 0.4 m/s, its first 7 steps
TEST(WalkScenarios, FastShortWalk) {
  RunSummary s;
  ExpectDynamicWalkCriteria("walk_fast_ideal", kFastDuration, &s);
  EXPECT_GE(s.mean_forward_speed, kMinFastSpeed);
}

// the fastest walk found, its first 11 steps
TEST(WalkScenarios, FastestShortWalk) {
  RunSummary s;
  ExpectDynamicWalkCriteria("walk_fastest_ideal", kFastestDuration, &s);
  EXPECT_GT(s.mean_forward_speed, kAnchorBestSpeed);
}

// walk_fast's gait (0.25 m steps, 0.45 s single and 0.15 s double support)
// on KUBIR's drives (`drives: dc_motor`), two steps and the closing one,
// its start and stop shortened to 0.2 s (x the scale): planned within the
// drives, 7.21 x slower (measured), it takes every step, and no leg drive
// is at its voltage line (the same gait at its own timing: 24 % of the
// steps, docs/DRIVES.md)
constexpr double kDrivesDuration = 16.5;  // the plan at 7.21 x ends at 16.1 s
constexpr int kDrivesSteps = 3;           // two steps and the closing one
// the feet land 0.5 m ahead; 0.495 m measured, 0.4 m still proves the
// steps were taken forward [m]
constexpr double kDrivesDistance = 0.4;
// the share of steps a leg drive may spend at its voltage line: 0 measured,
// 1 % would be a swing or a landing whose motion the plan did not see
constexpr double kMaxVoltageShare = 0.01;

TEST(WalkScenarios, FastGaitOnTheDrivesPlansWithinThem) {
  Scenario sc = LoadScenario(ResolveScenarioPath("walk_fast_ideal"));
  sc.drives.mode = DriveMode::kDcMotor;
  for (const auto& [key, value] :
       {std::pair<const char*, const char*>{"gait.steps", "2"},
        {"gait.start_time", "0.2"},
        {"gait.stop_time", "0.2"}}) {
    sc.params.Set(key, Params::Value{{value}, false, 0});
  }
  const std::string dir =
      std::string(KUBIR_BINARY_DIR) + "/walk_test_out/walk_fast_dc_motor";
  const RunSummary s = testing::RunScenarioIn(sc, dir, kDrivesDuration);
  ExpectCleanRun(s);
  const nlohmann::json j =
      nlohmann::json::parse(testing::ReadFile(dir + "/summary.json"));
  const nlohmann::json& plan = j["drive_plan"];
  EXPECT_TRUE(plan["feasible"].get<bool>());
  // its own timing asks ~5 x the knee's speed: slowed, within s_max
  EXPECT_GT(plan["scale"].get<double>(), 1);
  EXPECT_LT(plan["scale"].get<double>(), 8);
  EXPECT_LE(plan["limit"]["speed_share"].get<double>(), 0.8);
  const Log log = ReadCsv(dir + "/log.csv");
  EXPECT_EQ(StepsTaken(log), kDrivesSteps);
  EXPECT_EQ(log.Phase(log.size() - 1), "stop");
  EXPECT_GT(s.distance_forward, kDrivesDistance);
  for (const char* side : {"left_", "right_"}) {
    for (const char* joint : {"waist_yaw", "waist_roll", "thigh", "knee",
                              "ankle_pitch", "ankle_roll"}) {
      const std::string name = std::string(side) + joint;
      EXPECT_LE(
          j["drives"]["joints"][name]["voltage_limit_fraction"].get<double>(),
          kMaxVoltageShare)
          << name;
    }
  }
}

// the stabilizer off: walk_fast misses the ZMP criterion (measured 0.857 by
// 6 s, 0.855 in full), and so does walk_preview (0.959 by 8 s, 0.963 in
// full; at 0.6 s single + 0.2 s double support it met it, 1.000,
// docs/WALKING.md)
TEST(WalkScenarios, WithoutStabilizerDynamicWalksMissZmpCriterion) {
  ExpectMissesZmpCriterion("walk_fast_no_stabilizer_ideal", kFastDuration);
  ExpectMissesZmpCriterion("walk_preview_no_stabilizer_ideal",
                           kPreviewDuration);
}
// walk_forward's footsteps (10 of 0.2 m, 0.2 m apart, right first, then the
// closing one), from the keyframe's feet: the next three are published from
// the first single support on, and none after the last step
void ExpectPublishedPlan(const Log& log) {
  ModelPtr m = LoadModel(std::string(KUBIR_TEST_DIR) + "/../model/scene.xml");
  DataPtr d = MakeData(m.get());
  mj_resetDataKeyframe(m.get(), d.get(),
                       mj_name2id(m.get(), mjOBJ_KEY, "stand"));
  mj_forward(m.get(), d.get());
  const int l = mj_name2id(m.get(), mjOBJ_SITE, "left_sole");
  const int r = mj_name2id(m.get(), mjOBJ_SITE, "right_sole");
  ASSERT_GE(std::min(l, r), 0);
  double mid[2];
  for (int k = 0; k < 2; ++k) {
    mid[k] = 0.5 * (d->site_xpos[3 * l + k] + d->site_xpos[3 * r + k]);
  }
  size_t first = 0;
  // the first single support: on the left foot, the right one swings
  while (first < log.size() && log.Phase(first) != "single_left") ++first;
  ASSERT_LT(first, log.size());
  for (int i = 0; i < 3; ++i) {
    const std::string p = "sig_step" + std::to_string(i) + "_";
    const bool right = i % 2 == 0;
    EXPECT_EQ(log.At(first, p + "side"), right ? -1.0 : 1.0) << i;
    EXPECT_NEAR(log.At(first, p + "x"), mid[0] + 0.2 * (i + 1), kPlannedStepTol)
        << i;
    EXPECT_NEAR(log.At(first, p + "y"), mid[1] + (right ? -0.1 : 0.1),
                kPlannedStepTol)
        << i;
    EXPECT_NEAR(log.At(first, p + "yaw"), 0.0, kPlannedYawTol) << i;
    EXPECT_EQ(log.At(log.size() - 1, p + "side"), 0.0) << i;
  }
}

// the full walk_forward against every criterion of the issue
TEST(WalkScenarios, WalkForwardFull) {
  std::string dir;
  RunSummary s = RunScenario("walk_forward_ideal", 0, &dir);
  const Log log = ReadCsv(dir + "/log.csv");
  ExpectCleanRun(s);
  EXPECT_GE(StepsTaken(log), kMinSteps);
  EXPECT_GE(s.distance_forward, kMinDistance);
  EXPECT_LT(std::abs(LateralDrift(log)), kMaxLateralDrift);
  EXPECT_GE(s.zmp_inside_fraction, kMinZmpInside);
  EXPECT_LT(StartCopSway(log, kStartEnd), kQuietStart);
  EXPECT_GE(MinKneeDeg(log, kStartEnd), kMinKneeDeg);
  ExpectPublishedPlan(log);
}

// the same walk with the balance loop off misses the ZMP criterion that
// walk_forward meets (measured 0.802 against 1.000, docs/WALKING.md)
TEST(WalkScenarios, WalkWithoutBalanceMissesZmpCriterion) {
  std::string dir;
  RunSummary s = RunScenario("walk_no_balance_ideal", 0, &dir);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_GE(s.zmp_inside_fraction, 0.0);
  EXPECT_LT(s.zmp_inside_fraction, kMinZmpInside);
}

TEST(WalkScenarios, PushRecovered) {
  std::string dir;
  RunSummary s = RunScenario("walk_push_ideal", kPushDuration, &dir);
  ExpectCleanRun(s);
}

// the balance loop is what recovers the push: without it the robot falls
TEST(WalkScenarios, PushFallsWithoutBalance) {
  std::string dir;
  RunSummary s = RunScenario("walk_push_ideal", kPushDuration, &dir, false);
  EXPECT_TRUE(s.fell);
  EXPECT_GT(s.fall_time, kPushStart);
}

}  // namespace
}  // namespace kubir
