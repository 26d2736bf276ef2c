// A live session without a window (src/viewer/session.h): push keys, a drag
// and velocity commands given while the physics steps, recorded into the
// session's scenario; `kubir run` of that scenario gives the live log byte
// for byte, and a push key moves the pelvis the way it pushes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "runner/run_folder.h"
#include "runner/scenario.h"
#include "test_util.h"
#include "viewer/controls.h"
#include "viewer/session.h"

namespace kubir::viewer {
namespace {

using kubir::testing::TestOutDir;

// the session's length: a push, a drag and two command changes in it, the
// changes after the walk's first lift-off (1.45 s) [s]
constexpr double kSessionTime = 3.6;
constexpr double kPushTime = 0.5, kDragStart = 0.8, kDragEnd = 1.0;
constexpr double kCommand1Time = 3.0, kCommand2Time = 3.2;
// before the walk has started (walk_command: start_time 1 s), after its
// start hold (0.3 s) has begun to shift the COM
constexpr double kEarlyCommandTime = 0.6;
// the drag's force and torque (world frame, at the trunk's COM)
constexpr double kDragForce = 60;  // [N] along +y
constexpr double kDragTorque = 4;  // [N m] about z
// steps of 1 ms (walk_command's model)
constexpr int kStepsPerSecond = 1000;

void StepTo(Session* s, double t) {
  while (s->time() < t - 0.5 * s->timestep()) ASSERT_TRUE(s->Step());
}

int PelvisBody(const mjModel* m) { return mj_name2id(m, mjOBJ_BODY, "pelvis"); }

TEST(ViewerSession, RecordedSessionReplaysBitForBit) {
  const std::string out = TestOutDir("viewer", "session_walk");
  Session s("walk_command_ideal", out, nullptr, kSessionTime);
  ASSERT_TRUE(s.command_mode());
  EXPECT_DOUBLE_EQ(s.command().vx, 0.25);  // the scenario's, from t = 0

  StepTo(&s, kPushTime);
  Eigen::Vector3d f;
  ASSERT_TRUE(PushForKey(Key::kL, kPushImpulses[kDefaultPushIndex], &f));
  s.Push("trunk", f, kPushDuration);

  StepTo(&s, kDragStart);
  const int trunk = mj_name2id(s.model(), mjOBJ_BODY, "trunk");
  s.SetDrag([trunk](const mjModel*, mjData*, int* body, double x[6]) {
    *body = trunk;
    const double v[6] = {0, kDragForce, 0, 0, 0, kDragTorque};
    std::copy(v, v + 6, x);
    return true;
  });
  StepTo(&s, kDragEnd);
  s.SetDrag({});

  StepTo(&s, kCommand1Time);
  Steering st(ReadCommandLimits(s.base().params), s.command());
  st.Key(Key::kDown, false);  // 0.2 m/s
  st.Key(Key::kLeft, false);  // and turning left
  // the re-run comes back to the state it left, bit for bit (once walking,
  // the walk reads its schedule only at the times it has reached)
  const int nq = s.model()->nq;
  const std::vector<double> before(s.data()->qpos, s.data()->qpos + nq);
  const double t_before = s.time();
  s.SetCommand(st.command());
  EXPECT_EQ(s.command(), st.command());
  EXPECT_EQ(s.time(), t_before);
  EXPECT_EQ(std::vector<double>(s.data()->qpos, s.data()->qpos + nq), before);
  StepTo(&s, kCommand2Time);
  st.Key(Key::kX, false);
  s.SetCommand(st.command());
  StepTo(&s, kSessionTime);
  EXPECT_TRUE(s.ended());
  EXPECT_FALSE(s.Step());

  // the record: one push, a hold every kDragSteps steps of the drag, the
  // commands at the times they were given
  const SessionRecord& r = s.record();
  const int holds = static_cast<int>(
      (kDragEnd - kDragStart) * kStepsPerSecond / kDragSteps + 0.5);
  ASSERT_EQ(static_cast<int>(r.pushes.size()), 1 + holds);
  EXPECT_EQ(r.pushes[0].force, f);
  EXPECT_EQ(r.pushes[1].torque[2], kDragTorque);
  ASSERT_EQ(r.commands.size(), 2u);
  EXPECT_NEAR(r.commands[0].t, kCommand1Time, 1e-9);

  const SessionEnd end = s.Finish();
  EXPECT_EQ(end.run_dir, out);
  EXPECT_TRUE(end.identical) << end.difference;
  EXPECT_EQ(end.summary.steps,
            static_cast<int>(kSessionTime * kStepsPerSecond));

  // the written scenario: the same pushes, bit for bit, and the command
  // schedule: the scenario's item at 0 s, then the two given by hand
  const Scenario back = LoadScenario(out + "/" + kSessionScenario);
  ASSERT_EQ(back.pushes.size(), r.pushes.size());
  for (size_t i = 0; i < r.pushes.size(); ++i) {
    EXPECT_EQ(back.pushes[i].body, r.pushes[i].body);
    EXPECT_EQ(back.pushes[i].force, r.pushes[i].force);
    EXPECT_EQ(back.pushes[i].torque, r.pushes[i].torque);
    EXPECT_EQ(back.pushes[i].start, r.pushes[i].start);
    EXPECT_EQ(back.pushes[i].duration, r.pushes[i].duration);
  }
  EXPECT_EQ(back.params.Double("gait.command.0.t"), 0);
  EXPECT_EQ(back.params.Double("gait.command.1.t"), r.commands[0].t);
  EXPECT_EQ(back.params.Double("gait.command.1.vx"), 0.2);
  EXPECT_EQ(back.params.Double("gait.command.1.yaw_rate_deg"), kYawDegStep);
  EXPECT_EQ(back.params.Double("gait.command.2.vx"), 0);
  EXPECT_FALSE(back.params.Has("gait.command.3.t"));
  // (kubir run of such a scenario, the program: viewer_window_test)
}

TEST(ViewerSession, ACommandBeforeTheWalkStartsChangesItsStart) {
  // the walk plans its first steps at its start from the command then in
  // force: a command given earlier changes the state it re-runs to
  // (docs/VIEWER.md)
  const std::string out = TestOutDir("viewer", "session_early_command");
  Session s("walk_command_ideal", out, nullptr, 2.0);
  StepTo(&s, kEarlyCommandTime);
  const int nq = s.model()->nq;
  const std::vector<double> before(s.data()->qpos, s.data()->qpos + nq);
  // a side step to the left instead of forward: the left foot lifts first,
  // so the COM has been shifting the other way since the start hold
  s.SetCommand({0, kVyStep, 0});
  EXPECT_NE(std::vector<double>(s.data()->qpos, s.data()->qpos + nq), before);
  StepTo(&s, 2.0);
  const SessionEnd end = s.Finish();
  EXPECT_TRUE(end.identical) << end.difference;
}

// the pelvis y of a stand session at time t, with a push of `impulse` N s
// along +y (J key) or -y (L key) at kPushTime, or none
double PelvisYAfter(Key key, double t) {
  const std::string out = TestOutDir("viewer", "session_stand");
  Session s("stand", out, nullptr, t);
  StepTo(&s, kPushTime);
  Eigen::Vector3d f;
  if (PushForKey(key, kPushImpulses[kDefaultPushIndex], &f))
    s.Push("trunk", f, kPushDuration);
  StepTo(&s, t);
  return s.data()->xpos[3 * PelvisBody(s.model()) + 1];
}

TEST(ViewerSession, PushKeysMoveThePelvisTheWayTheyPush) {
  // 0.3 s after a 20 N s push the pelvis has moved centimetres
  constexpr double kLook = kPushTime + 0.3;
  constexpr double kMinMove = 0.005;  // [m]: millimetres of sway are noise
  const double y0 = PelvisYAfter(Key::kNone, kLook);
  EXPECT_GT(PelvisYAfter(Key::kJ, kLook) - y0, kMinMove);   // +y: left
  EXPECT_LT(PelvisYAfter(Key::kL, kLook) - y0, -kMinMove);  // -y: right
}

TEST(ViewerSession, CommandsNeedAWalkOnCommands) {
  const std::string out = TestOutDir("viewer", "session_stand_cmd");
  Session s("stand", out, nullptr, 1.0);
  EXPECT_FALSE(s.command_mode());
  EXPECT_THROW(s.SetCommand({0.1, 0, 0}), Error);
}

TEST(ViewerSession, RestartForgetsTheRecord) {
  const std::string out = TestOutDir("viewer", "session_restart");
  Session s("stand", out, nullptr, 1.0);
  StepTo(&s, 0.2);
  s.Push("trunk", {100, 0, 0}, kPushDuration);
  StepTo(&s, 0.4);
  s.Restart();
  EXPECT_EQ(s.steps(), 0);
  EXPECT_TRUE(s.record().pushes.empty());
  StepTo(&s, 0.3);
  const SessionEnd end = s.Finish();
  EXPECT_TRUE(end.identical) << end.difference;
  EXPECT_TRUE(LoadScenario(out + "/" + kSessionScenario).pushes.empty());
}

TEST(ViewerSession, AWildDragIsClampedToWhatAScenarioAccepts) {
  const std::string out = TestOutDir("viewer", "session_wild_drag");
  Session s("stand", out, nullptr, 0.2);
  const int trunk = mj_name2id(s.model(), mjOBJ_BODY, "trunk");
  s.SetDrag([trunk](const mjModel*, mjData*, int* body, double x[6]) {
    *body = trunk;
    const double v[6] = {9000, -9000, 10, 0, 0, -2500};  // beyond the limits
    std::copy(v, v + 6, x);
    return true;
  });
  StepTo(&s, 0.05);
  ASSERT_FALSE(s.record().pushes.empty());
  EXPECT_EQ(s.record().pushes[0].force,
            Eigen::Vector3d(kMaxPushForce, -kMaxPushForce, 10));
  EXPECT_EQ(s.record().pushes[0].torque[2], -kMaxPushTorque);
  s.SetDrag({});
  StepTo(&s, 0.1);
  const SessionEnd end = s.Finish();  // the scenario parses, the run agrees
  EXPECT_TRUE(end.identical) << end.difference;
}

TEST(ViewerSession, APushNotRecordedShowsAsADifferentLog) {
  // the comparison itself: a push given to the runner behind the record's
  // back is not in the scenario, so the headless run differs
  const std::string out = TestOutDir("viewer", "session_unrecorded");
  Session s("stand", out, nullptr, 1.0);
  StepTo(&s, 0.2);
  kubir::Push p;
  p.body = "trunk";
  p.force = {200, 0, 0};
  p.start = s.time();
  p.duration = kPushDuration;
  s.runner().AddPush(p);
  StepTo(&s, 0.5);
  const SessionEnd end = s.Finish();
  EXPECT_FALSE(end.identical);
  EXPECT_NE(end.difference.find("line"), std::string::npos) << end.difference;
}

TEST(ViewerSession, SessionWithoutStepsWritesNoRun) {
  const std::string out = TestOutDir("viewer", "session_empty");
  Session s("stand", out, nullptr, 1.0);
  const SessionEnd end = s.Finish();
  EXPECT_TRUE(end.run_dir.empty());
  EXPECT_FALSE(kubir::testing::Exists(out + "/" + kLog));
}

}  // namespace
}  // namespace kubir::viewer
