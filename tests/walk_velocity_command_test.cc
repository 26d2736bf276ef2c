// Walking on a velocity command (controllers/walk/velocity_command.h): the
// schedule, the stepping limits, the stop, the foot order of side steps and
// turns, the soles' clearance, determinism. No simulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "../controllers/walk/footstep_plan.h"
#include "../controllers/walk/velocity_command.h"

namespace kubir::walk {
namespace {

// positions and headings are a few products of the parameters: rounding [m]
constexpr double kGeomTolerance = 1e-12;
// a ramp's value is one multiply-add: rounding [m/s]
constexpr double kRateTolerance = 1e-15;
constexpr double kDeg = M_PI / 180.0;
// the largest opening that keeps 1 cm between the soles, found apart by
// turning the sole boxes in 0.1 deg steps: between these [deg]
constexpr double kClearTurnFromDeg = 17.9;
constexpr double kClearTurnToDeg = 18.0;

CommandStepParams Params() {
  CommandStepParams p;
  p.step_width = 0.2;
  p.ss_time = 0.65;
  p.ds_time = 0.15;
  return p;
}

void Standing(Footprint f[2]) {
  f[0].p = Eigen::Vector2d(0.0, 0.1);
  f[1].p = Eigen::Vector2d(0.0, -0.1);
  f[0].yaw = f[1].yaw = 0;
}

// the pose of foot `a` in the frame of foot `b`: forward, left, heading
Eigen::Vector3d Relative(const Footprint& a, const Footprint& b) {
  const Eigen::Vector2d d = a.p - b.p;
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(),
          std::remainder(a.yaw - b.yaw, 2 * M_PI)};
}

// n steps under v from feet f (updated), the first swing `s`
std::vector<PlannedStep> Walk(const CommandStepper& st, Footprint f[2], Side s,
                              const VelocityCommand& v, int n) {
  std::vector<PlannedStep> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(st.Next(f, s, v));
    f[Index(s)] = out.back().pose;
    s = Other(s);
  }
  return out;
}

TEST(CommandSchedule, HoldsRampsAndStartsFromTheValueInForce) {
  std::vector<CommandPoint> pts(3);
  pts[0].t = 1.0;
  pts[0].v.vx = 0.2;
  pts[1].t = 5.0;
  pts[1].v.vy = 0.1;
  pts[1].ramp = 2.0;
  pts[2].t = 6.0;  // mid-ramp: starts from (0.1, 0.05)
  pts[2].v.wz = 0.4;
  pts[2].ramp = 1.0;
  ASSERT_EQ(CommandSchedule::Check(pts), "");
  const CommandSchedule c(pts);
  EXPECT_TRUE(c.At(0.5).IsZero());  // before the first item
  EXPECT_EQ(c.At(1.0).vx, 0.2);     // a step at once
  EXPECT_EQ(c.At(4.9).vx, 0.2);
  EXPECT_NEAR(c.At(5.5).vx, 0.15, kRateTolerance);
  EXPECT_NEAR(c.At(5.5).vy, 0.025, kRateTolerance);
  EXPECT_NEAR(c.At(6.5).vx, 0.05, kRateTolerance);
  EXPECT_NEAR(c.At(6.5).vy, 0.025, kRateTolerance);
  EXPECT_NEAR(c.At(6.5).wz, 0.2, kRateTolerance);
  // the ramp's end is the item's command exactly (a stop is a true zero)
  const VelocityCommand end = c.At(7.0);
  EXPECT_EQ(end.vx, 0.0);
  EXPECT_EQ(end.vy, 0.0);
  EXPECT_EQ(end.wz, 0.4);
  EXPECT_EQ(c.At(100).wz, 0.4);  // the last one holds
}

TEST(CommandSchedule, CheckNamesTheBadItem) {
  std::vector<CommandPoint> pts(2);
  pts[0].t = 1.0;
  pts[1].t = 1.0;
  int bad = -1;
  EXPECT_NE(CommandSchedule::Check(pts, &bad).find("command 1"),
            std::string::npos);
  EXPECT_EQ(bad, 1);
  pts[1].t = 2.0;
  pts[0].ramp = -1;
  EXPECT_NE(CommandSchedule::Check(pts, &bad).find("ramp"), std::string::npos);
  EXPECT_EQ(bad, 0);
  pts[0].ramp = 0;
  pts[0].t = -0.1;
  EXPECT_NE(CommandSchedule::Check(pts, &bad), "");
  EXPECT_EQ(bad, 0);
}

TEST(CommandStepper, ForwardStepsFollowTheCommand) {
  const CommandStepper st(Params());
  Footprint f[2];
  Standing(f);
  VelocityCommand v;
  v.vx = 0.25;  // 0.2 m per 0.8 s step
  const auto steps = Walk(st, f, Side::kRight, v, 4);
  for (size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].side, i % 2 == 0 ? Side::kRight : Side::kLeft);
    EXPECT_NEAR(steps[i].pose.p.x(), 0.2 * (i + 1), kGeomTolerance) << i;
    EXPECT_NEAR(steps[i].pose.p.y(), LateralSign(steps[i].side) * 0.1,
                kGeomTolerance);
    EXPECT_EQ(steps[i].ss_time, 0.65);
    EXPECT_EQ(steps[i].ds_time, 0.15);
    EXPECT_EQ(steps[i].height, 0.04);
  }
}

TEST(CommandStepper, StepsStayWithinTheirLimits) {
  const CommandStepParams p = Params();
  const CommandStepper st(p);
  Footprint f[2];
  Standing(f);
  // far beyond each limit
  VelocityCommand fast, back, side, turn;
  fast.vx = 1.0;
  back.vx = -1.0;
  side.vy = 0.5;
  turn.wz = 1.5;
  EXPECT_NEAR(Relative(st.Next(f, Side::kRight, fast).pose, f[0]).x(),
              p.max_forward, kGeomTolerance);
  EXPECT_NEAR(Relative(st.Next(f, Side::kRight, back).pose, f[0]).x(),
              -p.max_backward, kGeomTolerance);
  // the leading (left) foot steps out by max_side beyond the width
  EXPECT_NEAR(Relative(st.Next(f, Side::kLeft, side).pose, f[1]).y(),
              p.step_width + p.max_side, kGeomTolerance);
  // a turn opens the leading foot by at most max_turn, less where the soles
  // would come closer than the clearance
  const Footprint opened = st.Next(f, Side::kLeft, turn).pose;
  const double yaw = Relative(opened, f[1]).z();
  EXPECT_GT(yaw, 0.0);
  EXPECT_LE(yaw, p.max_turn + kGeomTolerance);
  EXPECT_TRUE(st.SolesClear(opened, f[1]));
  // every step of a long combined walk: within reach, never crossing
  Footprint g[2];
  Standing(g);
  VelocityCommand mix;
  mix.vx = 0.6;
  mix.vy = -0.3;
  mix.wz = 1.0;
  const auto steps = Walk(st, g, Side::kRight, mix, 30);
  EXPECT_EQ(FootstepPlan(f, 0, steps).Check(), "");
}

TEST(CommandStepper, SideStepMovesTheLeadingFootFirst) {
  const CommandStepParams p = Params();
  const CommandStepper st(p);
  VelocityCommand left;
  left.vy = 0.05;  // 4 cm per step pair of 0.8 s steps: 8 cm out, then in
  ASSERT_EQ(CommandStepper::FirstSwing(left, Side::kRight), Side::kLeft);
  Footprint f[2];
  Standing(f);
  const auto steps = Walk(st, f, Side::kLeft, left, 4);
  for (size_t i = 0; i < steps.size(); ++i) {
    const bool leading = steps[i].side == Side::kLeft;
    // width from the stance foot: out by 2 vy T for the leading foot, back
    // to the standing width for the trailing one: never narrower
    const Footprint& stance =
        i == 0 ? Footprint{{0.0, -0.1}, 0} : steps[i - 1].pose;
    const double width =
        LateralSign(steps[i].side) * Relative(steps[i].pose, stance).y();
    EXPECT_NEAR(width, leading ? 0.28 : 0.2, kGeomTolerance) << i;
    EXPECT_NEAR(steps[i].pose.p.x(), 0.0, kGeomTolerance);
  }
  // two pairs moved the feet 2 x 8 cm to the left
  EXPECT_NEAR(f[0].p.y(), 0.1 + 0.16, kGeomTolerance);
  EXPECT_NEAR(f[1].p.y(), -0.1 + 0.16, kGeomTolerance);
  // to the right: the right foot leads
  VelocityCommand right;
  right.vy = -0.05;
  EXPECT_EQ(CommandStepper::FirstSwing(right, Side::kLeft), Side::kRight);
  Standing(f);
  // the trailing foot (left) asked to move first does not step inwards
  const PlannedStep trail = st.Next(f, Side::kLeft, right);
  EXPECT_NEAR(trail.pose.p.y(), 0.1, kGeomTolerance);
}

TEST(CommandStepper, TurnInPlaceOpensTheLeadingFootAndClosesTheOther) {
  const CommandStepParams p = Params();
  const CommandStepper st(p);
  VelocityCommand turn;
  turn.wz = 10 * kDeg;  // 16 deg opening per 0.8 s step pair
  ASSERT_EQ(CommandStepper::FirstSwing(turn, Side::kRight), Side::kLeft);
  VelocityCommand cw;
  cw.wz = -turn.wz;
  EXPECT_EQ(CommandStepper::FirstSwing(cw, Side::kLeft), Side::kRight);
  Footprint f[2];
  Standing(f);
  const auto steps = Walk(st, f, Side::kLeft, turn, 22);
  for (size_t i = 0; i < steps.size(); ++i) {
    const Footprint& stance =
        i == 0 ? Footprint{{0.0, -0.1}, 0} : steps[i - 1].pose;
    const Eigen::Vector3d r = Relative(steps[i].pose, stance);
    if (steps[i].side == Side::kLeft) {
      EXPECT_NEAR(r.z(), 16 * kDeg, kGeomTolerance) << i;  // opens
    } else {
      EXPECT_NEAR(r.z(), 0.0, kGeomTolerance) << i;  // closes, parallel
      EXPECT_NEAR(r.y(), -p.step_width, kGeomTolerance) << i;
      EXPECT_NEAR(r.x(), 0.0, kGeomTolerance) << i;
    }
    EXPECT_TRUE(st.SolesClear(steps[i].pose, stance)) << i;
  }
  // 11 pairs: 176 deg, and the midpoint stays where it was
  EXPECT_NEAR(f[0].yaw, 176 * kDeg, kGeomTolerance);
  EXPECT_NEAR(f[1].yaw, 176 * kDeg, kGeomTolerance);
  EXPECT_LT((0.5 * (f[0].p + f[1].p)).norm(), kGeomTolerance);
}

TEST(CommandStepper, ClearanceShortensATurnThatWouldCrossTheSoles) {
  CommandStepParams p = Params();
  p.max_turn = 45 * kDeg;
  const CommandStepper st(p);
  VelocityCommand turn;
  turn.wz = 1.0;
  Footprint f[2];
  Standing(f);
  const Footprint opened = st.Next(f, Side::kLeft, turn).pose;
  const double yaw = Relative(opened, f[1]).z();
  EXPECT_LT(yaw, 45 * kDeg);  // the soles would overlap at 45 deg
  EXPECT_TRUE(st.SolesClear(opened, f[1]));
  // turned a little further (about the feet's midpoint) they would not
  // keep the clearance
  Footprint further = opened;
  further.yaw += 1e-3;
  const double c = std::cos(1e-3), s = std::sin(1e-3);
  further.p = Eigen::Vector2d(c * opened.p.x() - s * opened.p.y(),
                              s * opened.p.x() + c * opened.p.y());
  EXPECT_FALSE(st.SolesClear(further, f[1]));
  // the soles' boxes (0.26 x 0.16 m, 0.2 m apart) turned about the feet's
  // midpoint keep 1 cm up to 17.9 deg (computed apart)
  EXPECT_GE(yaw, kClearTurnFromDeg * kDeg);
  EXPECT_LE(yaw, kClearTurnToDeg * kDeg);
}

TEST(CommandStepper, ZeroCommandClosesTheFeetThenStands) {
  const CommandStepper st(Params());
  Footprint f[2];
  Standing(f);
  VelocityCommand v;
  v.vx = 0.25;
  v.wz = 0.2;
  Walk(st, f, Side::kRight, v, 3);  // right, left, right: left swings next
  const VelocityCommand stop;
  const std::vector<PlannedStep> close = st.Plan(f, Side::kLeft, stop);
  ASSERT_EQ(close.size(), 1u);
  EXPECT_EQ(close[0].side, Side::kLeft);
  const Eigen::Vector3d r = Relative(close[0].pose, f[1]);
  EXPECT_NEAR(r.x(), 0.0, kGeomTolerance);
  EXPECT_NEAR(r.y(), 0.2, kGeomTolerance);
  EXPECT_NEAR(r.z(), 0.0, kGeomTolerance);
  // side by side: no step at all
  f[0] = close[0].pose;
  EXPECT_TRUE(st.Plan(f, Side::kRight, stop).empty());
  EXPECT_TRUE(st.Plan(f, Side::kLeft, stop).empty());
}

TEST(CommandStepper, PlansAheadOverTheLookaheadThenCloses) {
  CommandStepParams p = Params();
  p.lookahead_time = 1.6;  // the preview horizon: two 0.8 s steps
  const CommandStepper st(p);
  Footprint f[2];
  Standing(f);
  VelocityCommand v;
  v.vx = 0.25;
  const std::vector<PlannedStep> steps = st.Plan(f, Side::kRight, v);
  ASSERT_EQ(steps.size(), 4u);  // 1 + ceil(1.6 / 0.8) steps, then closing
  EXPECT_NEAR(steps[2].pose.p.x(), 0.6, kGeomTolerance);
  EXPECT_NEAR(steps[3].pose.p.x(), 0.6, kGeomTolerance);  // beside it
  EXPECT_EQ(steps[3].side, Side::kLeft);
  p.lookahead_time = 0;  // the cubic gait: one step and the closing one
  EXPECT_EQ(CommandStepper(p).Plan(f, Side::kRight, v).size(), 2u);
}

TEST(CommandStepper, Deterministic) {
  const CommandStepper st(Params());
  VelocityCommand v;
  v.vx = 0.17;
  v.vy = 0.03;
  v.wz = -0.21;
  Footprint a[2], b[2];
  Standing(a);
  Standing(b);
  const auto s1 = Walk(st, a, Side::kRight, v, 25);
  const auto s2 = Walk(st, b, Side::kRight, v, 25);
  ASSERT_EQ(s1.size(), s2.size());
  for (size_t i = 0; i < s1.size(); ++i) {
    EXPECT_EQ(std::memcmp(&s1[i].pose.p, &s2[i].pose.p, sizeof(double) * 2), 0);
    EXPECT_EQ(s1[i].pose.yaw, s2[i].pose.yaw);
  }
}

}  // namespace
}  // namespace kubir::walk
