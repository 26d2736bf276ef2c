// Every shipped scenario on KUBIR's drives (issue 28): each scenarios/*.yaml
// but the *_ideal comparison variants runs with dc_motor drives, and each
// X_ideal.yaml is the ideal-drive twin of an X.yaml. In ctest: the drive
// plan each walk states in its header (at the first control step, 0.02 s
// runs), walk_fastest and the standing pushes forward and backward in full.
// Every drive scenario in full against the goal its header states:
// DISABLED_EveryScenarioInFull (about 3 min in RelWithDebInfo):
//   walk_scenarios_drives_test --gtest_also_run_disabled_tests
//   --gtest_filter='*EveryScenarioInFull'
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "run_scenario.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/drive_model.h"
#include "sim/mujoco_handles.h"
#include "test_util.h"

namespace kubir {
namespace {

const std::string kIdealSuffix = "_ideal";

bool IsIdealVariant(const std::string& name) {
  return name.size() > kIdealSuffix.size() &&
         name.compare(name.size() - kIdealSuffix.size(), kIdealSuffix.size(),
                      kIdealSuffix) == 0;
}

// the shipped scenarios on the drives (the 20 of issue 28's split, stand,
// roll_sway, walk_drives) and their ideal-drive variants (the 20 and
// walk_drives_ideal): fewer means a file went missing
constexpr size_t kDriveScenarios = 23;
constexpr size_t kIdealVariants = 21;

TEST(ShippedScenarios, AllButTheIdealVariantsRunOnTheDrives) {
  const std::vector<std::string> names = ListScenarios();
  const std::set<std::string> known(names.begin(), names.end());
  std::map<std::string, ModelPtr> models;  // by path: one load each
  size_t drives = 0, ideal = 0;
  for (const std::string& name : names) {
    const Scenario sc = LoadScenario(ResolveScenarioPath(name));
    EXPECT_EQ(sc.name, name) << "a scenario's name is its file's";
    if (IsIdealVariant(name)) {
      ++ideal;
      EXPECT_TRUE(sc.drives.given && sc.drives.mode == DriveMode::kIdeal)
          << name << ": an _ideal variant says `drives: ideal`";
      const std::string twin =
          name.substr(0, name.size() - kIdealSuffix.size());
      EXPECT_EQ(known.count(twin), 1u) << name << " has no " << twin << ".yaml";
      continue;
    }
    ++drives;
    ModelPtr& m = models[sc.model];
    if (!m) m = LoadModel(sc.model);
    ASSERT_TRUE(m) << sc.model;
    EXPECT_TRUE(HasDriveData(m.get())) << name << ": " << sc.model;
    EXPECT_TRUE(DrivesModeled(m.get(), sc.drives))
        << name << " runs on ideal drives; only *_ideal variants may";
  }
  EXPECT_GE(drives, kDriveScenarios);
  EXPECT_GE(ideal, kIdealVariants);
}

// runs a shipped scenario (its own duration when `duration` <= 0) into
// walk_test_out/drives_<name>; its summary.json
nlohmann::json RunShipped(const std::string& name, double duration,
                          RunSummary* s, std::string* dir) {
  const Scenario sc = LoadScenario(ResolveScenarioPath(name));
  *dir = std::string(KUBIR_BINARY_DIR) + "/walk_test_out/drives_" + name;
  *s = testing::RunScenarioIn(sc, *dir, duration);
  return nlohmann::json::parse(testing::ReadFile(*dir + "/summary.json"));
}

// the drive plan is found at the first control step: a run of a few steps
// records it
constexpr double kPlanDuration = 0.02;  // [s]

// the walks whose drive plan stretches their timing to fit the drives (the
// scale each header states; 1.9-7.2 x measured)
const char* const kStretched[] = {"walk_forward",
                                  "walk_no_balance",
                                  "walk_push",
                                  "walk_fast",
                                  "walk_fast_no_stabilizer",
                                  "walk_preview",
                                  "walk_preview_no_stabilizer",
                                  "push_walk",
                                  "turn_in_place"};
// the scale search's upper end (drive_plan.s_max's default)
constexpr double kMaxScale = 8;

TEST(DriveScenarios, TheWalksPlanWithinTheDrives) {
  for (const char* name : kStretched) {
    RunSummary s;
    std::string dir;
    const nlohmann::json j = RunShipped(name, kPlanDuration, &s, &dir);
    ASSERT_TRUE(j.contains("drive_plan")) << name;
    const nlohmann::json& plan = j["drive_plan"];
    EXPECT_TRUE(plan["feasible"].get<bool>()) << name;
    EXPECT_GT(plan["scale"].get<double>(), 1) << name;
    EXPECT_LT(plan["scale"].get<double>(), kMaxScale) << name;
  }
  // walk_command's pace and commands are slowed in the file: they fit as
  // they are (no stretch, which would lengthen a commanded step)
  {
    RunSummary s;
    std::string dir;
    const nlohmann::json j =
        RunShipped("walk_command", kPlanDuration, &s, &dir);
    ASSERT_TRUE(j.contains("drive_plan"));
    EXPECT_TRUE(j["drive_plan"]["feasible"].get<bool>());
    EXPECT_EQ(j["drive_plan"]["scale"].get<double>(), 1);
  }
  // stairs_down: no scale fits the prediction; it walks at the most
  {
    RunSummary s;
    std::string dir;
    const nlohmann::json j = RunShipped("stairs_down", kPlanDuration, &s, &dir);
    ASSERT_TRUE(j.contains("drive_plan"));
    EXPECT_FALSE(j["drive_plan"]["feasible"].get<bool>());
    EXPECT_EQ(j["drive_plan"]["scale"].get<double>(), kMaxScale);
  }
}

// the walk criterion (docs/WALKING.md): the model ZMP >= 1 cm inside the
// support for this share of the planned single support
constexpr double kMinZmpInside = 0.98;
// scripts/capability.py's DISTANCE_MIN_SHARE: a walk that stalls or loses
// ground walks less than this share of its planned distance
constexpr double kDistanceShare = 0.9;
// walk_fastest: 8 steps of 0.2 m [m]
constexpr double kFastestPlanned = 1.6;
// walk_fastest's cruise: 0.110 m/s measured (walk_drives); the next fastest
// pace found (3.44 x, docs/CAPABILITIES.md) cruises at 0.100 [m/s]
constexpr double kFastestCruise = 0.105;

TEST(DriveScenarios, WalkFastestSustained) {
  RunSummary s;
  std::string dir;
  const nlohmann::json j = RunShipped("walk_fastest", 0, &s, &dir);
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_GE(j["zmp_inside_planned_single_support_fraction"].get<double>(),
            kMinZmpInside);
  EXPECT_GE(s.distance_forward, kDistanceShare * kFastestPlanned);
  EXPECT_GE(j["walk"]["cruise_speed_mps"].get<double>(), kFastestCruise);
}

// a run's planned single supports: the push_standing_* files plan none, so
// any is a recovery step [s]
double SingleSupport(const nlohmann::json& j) {
  return j["single_support_time_s"].get<double>();
}

// the standing pushes forward and backward: 45 N s, above the ankle's own
// limit on the drives (41, 39 N s), within stepping's (50, 51 N s):
// recovered by stepping, and the ankle alone falls
TEST(DriveScenarios, StandingPushesRecoveredByStepping) {
  for (const char* name : {"push_standing_forward", "push_standing_backward"}) {
    RunSummary s;
    std::string dir;
    const nlohmann::json j = RunShipped(name, 0, &s, &dir);
    EXPECT_FALSE(s.fell) << name << ": " << s.fall_reason;
    EXPECT_GT(SingleSupport(j), 0) << name << " recovered without a step";
    Scenario ankle = LoadScenario(ResolveScenarioPath(name));
    for (const char* key : {"step_adjust.enabled", "stand_step.enabled"})
      ankle.params.Set(key, Params::Value{{"false"}, false, 0});
    const RunSummary a = testing::RunScenarioIn(ankle, dir + "_ankle_only", 0);
    EXPECT_TRUE(a.fell) << name << ": the ankle alone recovered it";
  }
}

// ---- every drive scenario in full (DISABLED_: about 3 min) ----------------

enum class Goal {
  kWalk,       // no fall, the walk criteria, its plan walked to the stop
  kMissesZmp,  // a no-stabilizer comparison: misses the ZMP criterion
  kPushWalk,   // a push while walking: no fall, the plan walked to the stop
  kStand,      // a standing push: no fall
  kTurn,       // no fall, the ZMP criterion, the soles turned
  kCommand,    // no fall, the ZMP criterion, the 180 deg turn
  kClimb,      // no fall, the soles' height changed by the plan
};

struct FullRun {
  const char* name;
  Goal goal;
  double planned;  // distance [m], turn [deg] or height [m]
};

// the plans: walk_forward 10 x 0.2 m, walk_fast 18 x 0.25 m, walk_preview
// 20 x 0.25 m; turn_in_place 18 x 15 deg as planned from its feet (180.8);
// stairs 5 x rise; slopes 2 m x sin(angle); rough to x = 2.86 m
const FullRun kFull[] = {
    {"walk_forward", Goal::kWalk, 2.0},
    {"walk_no_balance", Goal::kWalk, 2.0},
    {"walk_push", Goal::kPushWalk, 2.0},
    {"walk_fast", Goal::kWalk, 4.5},
    {"walk_fast_no_stabilizer", Goal::kMissesZmp, 0},
    {"walk_preview", Goal::kWalk, 5.0},
    {"walk_preview_no_stabilizer", Goal::kMissesZmp, 0},
    {"walk_fastest", Goal::kWalk, kFastestPlanned},
    {"push_walk", Goal::kPushWalk, 0},
    {"push_standing_forward", Goal::kStand, 0},
    {"push_standing_backward", Goal::kStand, 0},
    {"push_standing_left", Goal::kStand, 0},
    {"push_standing_right", Goal::kStand, 0},
    {"turn_in_place", Goal::kTurn, 180.8},
    {"walk_command", Goal::kCommand, 180},
    {"stairs_up", Goal::kClimb, 5 * 0.08125},
    {"stairs_down", Goal::kClimb, -5 * 0.15},
    {"slope_up", Goal::kClimb, 0.100303},     // 2 m x sin 2.875 deg
    {"slope_down", Goal::kClimb, -0.069799},  // 2 m x sin 2 deg
    {"rough", Goal::kWalk, 2.86},             // the last footholds' x
};
// scripts/capability.py's judge_terrain: the height within this of the plan
constexpr double kClimbTolerance = 0.03;  // [m]
// judge_turn: the soles turned at least this share of the plan
constexpr double kTurnShare = 0.95;
// walk_command's turn (tests/walk_command_test.cc's bounds) [deg]
constexpr double kCommandTurnTolerance = 5;

TEST(DriveScenarios, DISABLED_EveryScenarioInFull) {
  for (const FullRun& f : kFull) {
    SCOPED_TRACE(f.name);
    RunSummary s;
    std::string dir;
    const nlohmann::json j = RunShipped(f.name, 0, &s, &dir);
    const double zmp =
        j["zmp_inside_planned_single_support_fraction"].is_null()
            ? 0
            : j["zmp_inside_planned_single_support_fraction"].get<double>();
    if (f.goal == Goal::kMissesZmp) {
      EXPECT_LT(zmp, kMinZmpInside);
      continue;
    }
    EXPECT_FALSE(s.fell) << s.fall_reason;
    const testing::Csv log = testing::ReadCsv(dir + "/log.csv");
    if (f.goal == Goal::kWalk || f.goal == Goal::kTurn ||
        f.goal == Goal::kCommand) {
      EXPECT_GE(zmp, kMinZmpInside);
    }
    if (f.goal == Goal::kWalk || f.goal == Goal::kPushWalk) {
      EXPECT_GE(s.distance_forward, kDistanceShare * f.planned);
      EXPECT_EQ(log.Phase(log.size() - 1), "stop");
    }
    const double turned = j.contains("walk_end")
                              ? j["walk_end"].value("feet_turned_deg", 0.0)
                              : 0;
    if (f.goal == Goal::kTurn) {
      EXPECT_GE(turned, kTurnShare * f.planned);
    }
    if (f.goal == Goal::kCommand) {
      EXPECT_NEAR(turned, f.planned, kCommandTurnTolerance);
    }
    if (f.goal == Goal::kClimb) {
      EXPECT_NEAR(j["terrain"]["height_climbed_m"].get<double>(), f.planned,
                  kClimbTolerance);
    }
  }
}

}  // namespace
}  // namespace kubir
