// The viewer's input without a window (src/viewer/controls.h, pacing.h):
// keys to pushes and velocity commands within the walk's limits, and the
// real-time pacing with slow motion, fast forward, pause and single steps.
#include <gtest/gtest.h>

#include "runner/scenario.h"
#include "viewer/controls.h"
#include "viewer/pacing.h"

namespace kubir::viewer {
namespace {

// walk_command's gait: 0.65 + 0.15 s a step, the walk's default limits
constexpr double kStep = 0.8;  // [s]
// the limits are quotients of decimal numbers: a rounding of them [m/s]
constexpr double kLimitTol = 1e-12;

TEST(ViewerControls, KeyNamesRoundTrip) {
  for (const char* name : {"space", "up", "down", "left", "right", "i", "k",
                           "j", "l", "[", "]", ".", "backspace", "p", "r"}) {
    const Key k = KeyFromName(name);
    EXPECT_NE(k, Key::kNone) << name;
    EXPECT_STREQ(KeyName(k), name);
  }
  EXPECT_EQ(KeyFromName("hyperspace"), Key::kNone);
}

TEST(ViewerControls, PushKeysPushAlongTheWorldAxes) {
  Eigen::Vector3d f;
  const double j = kPushImpulses[kDefaultPushIndex];
  ASSERT_TRUE(PushForKey(Key::kI, j, &f));
  EXPECT_EQ(f, Eigen::Vector3d(j / kPushDuration, 0, 0));
  ASSERT_TRUE(PushForKey(Key::kK, j, &f));
  EXPECT_EQ(f, Eigen::Vector3d(-j / kPushDuration, 0, 0));
  ASSERT_TRUE(PushForKey(Key::kJ, j, &f));
  EXPECT_EQ(f, Eigen::Vector3d(0, j / kPushDuration, 0));
  ASSERT_TRUE(PushForKey(Key::kL, j, &f));
  EXPECT_EQ(f, Eigen::Vector3d(0, -j / kPushDuration, 0));
  EXPECT_FALSE(PushForKey(Key::kUp, j, &f));
  // the impulse: force x duration
  EXPECT_DOUBLE_EQ(-f[1] * kPushDuration, j);
}

TEST(ViewerControls, CommandLimitsFollowTheWalksSteppingLimits) {
  const Scenario s = LoadScenario(ResolveScenarioPath("walk_command_ideal"));
  const CommandLimits l = ReadCommandLimits(s.params);
  // walk_command sets none of max_step_length etc.: the walk's defaults
  EXPECT_NEAR(l.vx_max, 0.3 / kStep, kLimitTol);
  EXPECT_NEAR(l.vx_min, -0.15 / kStep, kLimitTol);
  EXPECT_NEAR(l.vy_max, 0.1 / (2 * kStep), kLimitTol);
  EXPECT_NEAR(l.yaw_deg_max, 20 / (2 * kStep), kLimitTol);
}

TEST(ViewerControls, ArrowsMoveTheCommandByNotchesWithinTheLimits) {
  CommandLimits l;
  l.vx_max = 0.12;
  l.vx_min = -0.07;
  l.vy_max = 0.06;
  l.yaw_deg_max = 12;
  Steering st(l);
  EXPECT_TRUE(st.Key(Key::kUp, false));
  EXPECT_DOUBLE_EQ(st.command().vx, kVxStep);
  EXPECT_TRUE(st.Key(Key::kUp, false));
  EXPECT_TRUE(st.Key(Key::kUp, false));  // 0.15 clamped
  EXPECT_DOUBLE_EQ(st.command().vx, 0.12);
  EXPECT_FALSE(st.Key(Key::kUp, false));  // at the limit: no change
  for (int i = 0; i < 10; ++i) st.Key(Key::kDown, false);
  EXPECT_DOUBLE_EQ(st.command().vx, -0.07);
  // left: yaw to the left (counter-clockwise); Shift+left: lateral left
  EXPECT_TRUE(st.Key(Key::kLeft, false));
  EXPECT_DOUBLE_EQ(st.command().yaw_deg, kYawDegStep);
  EXPECT_TRUE(st.Key(Key::kRight, false));
  EXPECT_EQ(st.command().yaw_deg, 0);
  EXPECT_TRUE(st.Key(Key::kRight, true));
  EXPECT_DOUBLE_EQ(st.command().vy, -kVyStep);
  for (int i = 0; i < 5; ++i) st.Key(Key::kRight, true);
  EXPECT_DOUBLE_EQ(st.command().vy, -0.06);
  EXPECT_TRUE(st.Key(Key::kX, false));
  EXPECT_EQ(st.command(), Command());
  EXPECT_FALSE(st.Key(Key::kX, false));
  EXPECT_FALSE(st.Key(Key::kI, false));
}

TEST(ViewerControls, NotchesUpAndDownComeBackToZero) {
  CommandLimits l{1, -1, 0.5, 90};
  Steering st(l);
  for (int i = 0; i < 7; ++i) st.Key(Key::kUp, false);
  for (int i = 0; i < 7; ++i) st.Key(Key::kDown, false);
  EXPECT_EQ(st.command().vx, 0);  // exactly: a zero command stands
}

TEST(ViewerControls, GamepadSticksGiveNotchedCommandsWithinTheLimits) {
  const CommandLimits l{0.375, -0.1875, 0.0625, 12.5};
  // at rest, or within the dead zone: zero
  EXPECT_EQ(CommandFromSticks(0, 0, 0, l), Command());
  EXPECT_EQ(CommandFromSticks(0.1, -0.1, 0.1, l), Command());
  // the left stick up all the way (GLFW: -1): forward at the last notch
  // below the limit
  Command c = CommandFromSticks(0, -1, 0, l);
  EXPECT_DOUBLE_EQ(c.vx, 0.35);
  EXPECT_LE(c.vx, l.vx_max);
  c = CommandFromSticks(0, 1, 0, l);  // down: backwards
  EXPECT_DOUBLE_EQ(c.vx, -0.15);
  EXPECT_GE(c.vx, l.vx_min);
  // left stick left (-1): to the left; right stick left: turning left
  c = CommandFromSticks(-1, 0, -1, l);
  EXPECT_DOUBLE_EQ(c.vy, 0.05);
  EXPECT_DOUBLE_EQ(c.yaw_deg, 10);
  c = CommandFromSticks(1, 0, 1, l);
  EXPECT_DOUBLE_EQ(c.vy, -0.05);
  EXPECT_DOUBLE_EQ(c.yaw_deg, -10);
  // a small movement of a held stick stays on its notch
  EXPECT_EQ(CommandFromSticks(0, -0.5, 0, l),
            CommandFromSticks(0, -0.52, 0, l));
}

constexpr double kDt = 0.001;  // [s]

TEST(ViewerPacing, RealTimeStepsWhatTheWallClockGives) {
  Pacer p(kDt);
  int total = 0;
  // 60 frames of 1/60 s: one second of sim time
  for (int i = 0; i < 60; ++i) total += p.StepsDue(1.0 / 60);
  EXPECT_NEAR(total, 1000, 1);  // the last part of a step stays owed
}

TEST(ViewerPacing, SlowMotionAndFastForward) {
  Pacer p(kDt);
  p.Slower();
  p.Slower();
  EXPECT_DOUBLE_EQ(p.speed(), 0.25);
  EXPECT_EQ(p.StepsDue(0.04), 10);
  p.RealTime();
  p.Faster();
  EXPECT_DOUBLE_EQ(p.speed(), 2);
  EXPECT_EQ(p.StepsDue(0.02), 40);
  for (int i = 0; i < 10; ++i) p.Faster();
  EXPECT_DOUBLE_EQ(p.speed(), 16);  // the fastest
  for (int i = 0; i < 20; ++i) p.Slower();
  EXPECT_DOUBLE_EQ(p.speed(), 1.0 / 16);  // the slowest
}

TEST(ViewerPacing, PauseAndSingleSteps) {
  Pacer p(kDt);
  p.TogglePause();
  EXPECT_TRUE(p.paused());
  EXPECT_EQ(p.StepsDue(1.0), 0);
  p.RequestStep();
  EXPECT_EQ(p.StepsDue(1.0), 1);
  EXPECT_EQ(p.StepsDue(1.0), 0);  // one step per request
  p.TogglePause();
  // the pause owes nothing afterwards
  EXPECT_EQ(p.StepsDue(0.005), 5);
}

TEST(ViewerPacing, ASlowMachineDropsTheDebt) {
  Pacer p(kDt);
  // a frame of 2 s (a stall): at most kMaxDebt of sim time at once
  EXPECT_EQ(p.StepsDue(2.0), static_cast<int>(kMaxDebt / kDt + 0.5));
  p.Ran(100, 2.0);
  p.Ran(100, 2.0);
  // measured: 0.1 s of sim per 2 s of wall time
  EXPECT_NEAR(p.rate(), 0.05, 1e-12);
}

}  // namespace
}  // namespace kubir::viewer
