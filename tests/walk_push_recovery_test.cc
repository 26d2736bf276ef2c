// Push recovery by stepping (docs/WALKING.md, "Push recovery"): the
// push_standing_forward and _backward (60 N s each, 1.5 x the ankle's 40)
// and _left and _right (69 N s, 1.5 x the ankle's 46 sideways) are
// recovered by stand_step and end standing, and the same pushes tip the
// robot over with stepping off (the ankle alone); push_walk (30 N s
// sideways towards the swing side) is recovered by step adjustment with
// its re-base, and falls without stepping and without the re-base. ctest
// runs forward and short sideways runs, standing and walking; backward,
// sideways to standing, push_walk in full and a late backward push walking
// are DISABLED_ (about 5, 15, 11 and 6 s of wall time:
// --gtest_also_run_disabled_tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "run_scenario.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "test_util.h"

namespace kubir {
namespace {

// the floor for the standing pushes fore and aft [N s]
constexpr double kMinForeAftImpulse = 40;
// the standing pushes: at least 1.5 x the ankle-only limit (the issue),
// measured by scripts/push_limit.py with stepping off (docs/WALKING.md):
// 40 N s fore and aft, 46 N s sideways
constexpr double kOverAnkleLimit = 1.5;
constexpr double kAnkleOnlyForeAft = 40;
constexpr double kAnkleOnlySideways = 46;
// walking: phase 4 of scripts/push_limit.py (7.7 + 4 x 0.16 s) [s], and
// the late swing's descent, step_adjust.late_descent's default [m/s]
constexpr double kLatePushStart = 8.34;
constexpr double kLateDescent = 0.1;
// its push walking sideways [N s]
constexpr double kMinSidewaysImpulse = 30;
// a landing moved by the step adjustment: more than a few centimetres
// (push_walk's moves 0.2 m; an unpushed walk moves none) [m]
constexpr double kMovedLanding = 0.05;
// standing again: the pelvis moves less than this over the last 0.5 s of
// the run (a robot still stepping or tipping moves decimetres) [m]
constexpr double kStillDistance = 0.02;
constexpr double kStillWindow = 0.5;  // [s]
// both feet loaded at the end: each carries more than this [N] (92 kg:
// 900 N in all; a foot in the air carries none)
constexpr double kLoadedFoot = 100;
// the runs: the standing push at 4.0 s, its steps done, then the robot
// settles to the scenario's end at 8 s (measured at 60 N s forward: the
// pelvis moved 29 mm over 6.75-7.25 s, 20 mm over 7.0-7.5 s, 4 mm over
// 7.5-8.0 s; at 40 N s still by 6.2 s); with stepping off the fall comes
// 1.3-2.5 s after the push (docs/WALKING.md)
constexpr double kStandingDuration = 8.0;
// sideways the robot steps about 1 m away in ten steps (five recovery
// pairs), the last one done by 7.6 s (measured at 69 N s: still, 0 mm
// over the last 0.5 s of 12 s)
constexpr double kSidewaysStandingDuration = 12.0;

// the runs' folders: <build>/walk_test_out/<name>[_no_stepping][_<off>]
constexpr char kOut[] = "walk_test_out";
std::string RunName(const std::string& name, bool stepping) {
  return name + (stepping ? "" : "_no_stepping");
}

// stepping false: step_adjust and stand_step off; `off` more keys set false
RunSummary RunPush(const std::string& name, bool stepping, double duration,
                   Scenario* out_sc, const std::string& off = "") {
  Scenario sc = LoadScenario(ResolveScenarioPath(name));
  if (!stepping) {
    for (const char* k : {"step_adjust.enabled", "stand_step.enabled"}) {
      if (sc.params.Has(k))
        sc.params.Set(k, Params::Value{{"false"}, false, 0});
    }
  }
  if (!off.empty()) sc.params.Set(off, Params::Value{{"false"}, false, 0});
  *out_sc = sc;
  return testing::RunScenarioIn(
      sc,
      testing::TestOutDir(
          kOut, RunName(name, stepping) + (off.empty() ? "" : "_" + off)),
      duration);
}

double Impulse(const Push& p) { return p.force.norm() * p.duration; }

// the largest move of a landing by the step adjustment along `sign` y in
// the stepping run of `name` (a push along +y moves the left foot out: +1)
double LandingMoveAlongY(const std::string& name, double sign) {
  const testing::Csv log =
      testing::ReadCsv(testing::TestOutPath(kOut, name) + "/log.csv");
  double most = 0;
  for (size_t r = 0; r < log.size(); ++r) {
    most = std::max(most, sign * log.At(r, "sig_step_adjust_y"));
  }
  return most;
}

// recovered by stepping: no fall, steps taken, standing at the end
void ExpectRecoveredStanding(const std::string& name, double min_impulse,
                             double duration = kStandingDuration) {
  Scenario sc;
  const RunSummary s = RunPush(name, true, duration, &sc);
  ASSERT_EQ(sc.pushes.size(), 1u);
  EXPECT_GE(Impulse(sc.pushes[0]), min_impulse);
  EXPECT_FALSE(s.fell) << name << ": " << s.fall_reason;
  EXPECT_TRUE(s.warnings.empty());
  const testing::Csv log =
      testing::ReadCsv(testing::TestOutPath(kOut, name) + "/log.csv");
  ASSERT_GT(log.size(), 100u);
  // a step was taken after the push: a sole off the floor
  bool stepped = false;
  for (size_t r = 0; r < log.size(); ++r) {
    if (log.At(r, "time") < sc.pushes[0].start) continue;
    stepped |= log.At(r, "sig_sole_z_left") > 0.01 ||
               log.At(r, "sig_sole_z_right") > 0.01;
  }
  EXPECT_TRUE(stepped) << name;
  // standing again: the plan's stop phase, still, both feet loaded
  const size_t last = log.size() - 1;
  EXPECT_EQ(log.Phase(last), "stop") << name;
  size_t back = last;
  while (back > 0 &&
         log.At(back, "time") > log.At(last, "time") - kStillWindow) {
    --back;
  }
  const double moved =
      std::hypot(log.At(last, "qpos_0") - log.At(back, "qpos_0"),
                 log.At(last, "qpos_1") - log.At(back, "qpos_1"));
  EXPECT_LT(moved, kStillDistance) << name;
  EXPECT_GT(log.At(last, "left_fz"), kLoadedFoot) << name;
  EXPECT_GT(log.At(last, "right_fz"), kLoadedFoot) << name;
}

// the same push with stepping off: the ankle alone does not recover it
void ExpectFallsWithoutStepping(const std::string& name) {
  Scenario sc;
  const RunSummary s = RunPush(name, false, kStandingDuration, &sc);
  EXPECT_TRUE(s.fell) << name;
  EXPECT_GT(s.fall_time, sc.pushes[0].start) << name;
}

TEST(PushRecovery, StandingForwardRecoveredByStepping) {
  ExpectRecoveredStanding(
      "push_standing_forward_ideal",
      std::max(kMinForeAftImpulse, kOverAnkleLimit * kAnkleOnlyForeAft));
}
TEST(PushRecovery, StandingForwardFallsWithoutStepping) {
  ExpectFallsWithoutStepping("push_standing_forward_ideal");
}
TEST(PushRecovery, DISABLED_StandingBackward) {
  ExpectRecoveredStanding(
      "push_standing_backward_ideal",
      std::max(kMinForeAftImpulse, kOverAnkleLimit * kAnkleOnlyForeAft));
  ExpectFallsWithoutStepping("push_standing_backward_ideal");
}
// sideways: 69 N s, 1.5 x the ankle's 46 N s, with the wide, high, timed
// recovery steps (docs/WALKING.md, "Sideways")
TEST(PushRecovery, DISABLED_StandingSideways) {
  for (const char* name :
       {"push_standing_left_ideal", "push_standing_right_ideal"}) {
    ExpectRecoveredStanding(
        name,
        std::max(kMinSidewaysImpulse, kOverAnkleLimit * kAnkleOnlySideways),
        kSidewaysStandingDuration);
    ExpectFallsWithoutStepping(name);
  }
}

// the short version in ctest: push_standing_left up to 5.5 s (the first
// recovery pair done; stepping off it has fallen by 5.24 s, checked by
// DISABLED_StandingSideways): no fall, the pushed (left) foot sent outwards
constexpr double kSidewaysShortDuration = 5.5;
TEST(PushRecovery, StandingSidewaysShort) {
  Scenario sc;
  const RunSummary s =
      RunPush("push_standing_left_ideal", true, kSidewaysShortDuration, &sc);
  ASSERT_EQ(sc.pushes.size(), 1u);
  EXPECT_GE(Impulse(sc.pushes[0]), kOverAnkleLimit * kAnkleOnlySideways);
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_GT(LandingMoveAlongY("push_standing_left_ideal", +1), kMovedLanding);
}

// push_walk: the 30 N s sideways push towards the swing side in mid
// single support; the walk goes on to its end, a landing moved outwards
TEST(PushRecovery, DISABLED_WalkSidewaysTowardsTheSwingSide) {
  Scenario sc;
  const RunSummary s = RunPush("push_walk_ideal", true, 0, &sc);
  ASSERT_EQ(sc.pushes.size(), 1u);
  EXPECT_GE(Impulse(sc.pushes[0]), kMinSidewaysImpulse);
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_TRUE(s.warnings.empty());
  // the push is along -y: the right foot steps out
  EXPECT_GT(LandingMoveAlongY("push_walk_ideal", -1), kMovedLanding);
  // without stepping, and with stepping but no re-base, it falls
  Scenario off;
  const RunSummary no_step = RunPush("push_walk_ideal", false, 0, &off);
  EXPECT_TRUE(no_step.fell);
  EXPECT_GT(no_step.fall_time, off.pushes[0].start);
  const RunSummary no_rebase =
      RunPush("push_walk_ideal", true, 0, &off, "step_adjust.rebase");
  EXPECT_TRUE(no_rebase.fell);
  EXPECT_GT(no_rebase.fall_time, off.pushes[0].start);
}
// the short version in ctest: push_walk up to 10 s (the push at 8.1 s,
// the moved step down at 8.45 s): no fall, the right foot sent outwards
constexpr double kWalkShortDuration = 10.0;
TEST(PushRecovery, WalkSidewaysShort) {
  Scenario sc;
  const RunSummary s =
      RunPush("push_walk_ideal", true, kWalkShortDuration, &sc);
  ASSERT_EQ(sc.pushes.size(), 1u);
  EXPECT_GE(Impulse(sc.pushes[0]), kMinSidewaysImpulse);
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_GT(LandingMoveAlongY("push_walk_ideal", -1), kMovedLanding);
}

// The walking push-limit base (scenarios/push_limit/walk.yaml) with step
// adjustment, pushed 40 N s backward at 8.34 s (phase 4: 75 % of a swing,
// too late to move that foot): the next swing foot hangs above the floor
// past its planned end; going on down (step_adjust.late_descent) it finds
// the floor, held at the floor it does not and the walk falls
RunSummary RunLateBackward(double late_descent) {
  InstallMujocoHandlers();
  ClearMujocoWarnings();
  Scenario sc = LoadScenario(std::string(KUBIR_SOURCE_DIR) +
                             "/scenarios/push_limit/walk.yaml");
  sc.params.Set("step_adjust.enabled", Params::Value{{"true"}, false, 0});
  sc.params.Set("step_adjust.late_descent",
                Params::Value{{std::to_string(late_descent)}, false, 0});
  EXPECT_EQ(sc.pushes.size(), 1u);
  sc.pushes[0].start = kLatePushStart;
  sc.pushes[0].force =
      Eigen::Vector3d(-kMinForeAftImpulse / sc.pushes[0].duration, 0, 0);
  RunOptions opt;
  opt.out_dir = std::string(KUBIR_BINARY_DIR) +
                "/walk_test_out/push_late_backward_" +
                std::to_string(late_descent);
  opt.duration = sc.duration;
  Runner runner(sc, opt);
  return runner.Run();
}

TEST(PushRecovery, DISABLED_WalkBackwardLateInTheSwing) {
  const RunSummary on = RunLateBackward(kLateDescent);
  EXPECT_FALSE(on.fell) << on.fall_reason;
  const RunSummary off = RunLateBackward(0);
  EXPECT_TRUE(off.fell);
  EXPECT_GT(off.fall_time, kLatePushStart);
}

}  // namespace
}  // namespace kubir
