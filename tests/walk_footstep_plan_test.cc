// The walk controller's footstep plan (controllers/walk/footstep_plan.h):
// footsteps and times from the step parameters, replanning, the checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../controllers/walk/footstep_plan.h"

namespace kubir::walk {
namespace {

// positions are sums of a few products of the parameters: rounding only [m]
constexpr double kGeomTolerance = 1e-12;
// times are sums of up to 2 x 11 durations: rounding only [s]
constexpr double kTimeTolerance = 1e-12;

StepParams Straight() {
  StepParams p;
  p.steps = 4;
  p.step_length = 0.2;
  p.step_width = 0.2;
  p.ss_time = 0.5;
  p.ds_time = 1.2;
  p.swing_height = 0.04;
  p.first_swing_right = true;
  return p;
}

void Feet(Footprint f[2]) {
  f[0].p = Eigen::Vector2d(0.0, 0.1);
  f[1].p = Eigen::Vector2d(0.0, -0.1);
}

TEST(FootstepPlan, StraightWalkFromParams) {
  Footprint feet[2];
  Feet(feet);
  const double walk_start = 1.3;
  const FootstepPlan plan =
      FootstepPlan::FromParams(Straight(), feet, walk_start);
  ASSERT_EQ(plan.size(), 5);  // 4 steps and the closing step
  for (int i = 0; i < plan.size(); ++i) {
    const PlannedStep& s = plan.step(i);
    // right first, then alternating
    EXPECT_EQ(s.side, i % 2 == 0 ? Side::kRight : Side::kLeft) << i;
    // footprint i on the path point (i + 1) L, the closing one beside the
    // last; +-w/2 to its side
    const double x = 0.2 * std::min(i + 1, 4);
    EXPECT_NEAR(s.pose.p.x(), x, kGeomTolerance) << i;
    EXPECT_NEAR(s.pose.p.y(), LateralSign(s.side) * 0.1, kGeomTolerance) << i;
    EXPECT_NEAR(s.pose.yaw, 0.0, kGeomTolerance) << i;
    EXPECT_EQ(s.height, 0.04);
    EXPECT_EQ(s.ss_time, 0.5);
    EXPECT_EQ(s.ds_time, 1.2);
    EXPECT_NEAR(plan.DoubleStart(i), walk_start + 1.7 * i, kTimeTolerance);
    EXPECT_NEAR(plan.SingleStart(i), walk_start + 1.7 * i + 1.2,
                kTimeTolerance);
    EXPECT_NEAR(plan.SingleEnd(i), walk_start + 1.7 * (i + 1), kTimeTolerance);
  }
  EXPECT_NEAR(plan.end_time(), walk_start + 5 * 1.7, kTimeTolerance);
  // the feet end side by side at 0.8 m
  for (Side s : kSides) {
    EXPECT_NEAR(plan.FootBefore(plan.size(), s).p.x(), 0.8, kGeomTolerance);
  }
  // before step 1 the left foot has not moved, the right one has
  EXPECT_NEAR(plan.FootBefore(1, Side::kLeft).p.x(), 0.0, kGeomTolerance);
  EXPECT_NEAR(plan.FootBefore(1, Side::kRight).p.x(), 0.2, kGeomTolerance);
  EXPECT_EQ(plan.Check(), "");
}

TEST(FootstepPlan, TurnOnTheSpotAndLeftFirst) {
  Footprint feet[2];
  Feet(feet);
  StepParams p = Straight();
  p.step_length = 0;
  p.turn = 0.25;
  p.first_swing_right = false;
  const FootstepPlan plan = FootstepPlan::FromParams(p, feet, 0.0);
  ASSERT_EQ(plan.size(), 5);
  EXPECT_EQ(plan.step(0).side, Side::kLeft);
  // the footprint heading turns by `turn` each step from the pelvis heading
  // (midway between the feet); the closing step keeps the heading
  double yaw = 0;
  Footprint f[2] = {feet[0], feet[1]};
  for (int i = 0; i < plan.size(); ++i) {
    const PlannedStep& s = plan.step(i);
    const double want = i + 1 < plan.size() ? yaw + 0.25 : yaw;
    EXPECT_NEAR(s.pose.yaw, want, kGeomTolerance) << i;
    // on the spot: w/2 from the start point, to its own side
    EXPECT_NEAR(s.pose.p.norm(), 0.1, kGeomTolerance) << i;
    const Eigen::Vector2d n(-std::sin(s.pose.yaw), std::cos(s.pose.yaw));
    EXPECT_NEAR(s.pose.p.dot(n), LateralSign(s.side) * 0.1, kGeomTolerance);
    yaw = 0.5 * (f[Index(Other(s.side))].yaw + s.pose.yaw);
    f[Index(s.side)] = s.pose;
  }
  EXPECT_EQ(plan.Check(), "");
}

TEST(FootstepPlan, ReplanKeepsEarlierSteps) {
  Footprint feet[2];
  Feet(feet);
  FootstepPlan plan = FootstepPlan::FromParams(Straight(), feet, 1.3);
  const FootstepPlan before = plan;
  PlannedStep wide = plan.step(2);
  wide.pose.p.y() += 0.05;
  wide.ss_time = 0.7;
  PlannedStep closing = plan.step(3);
  closing.side = Side::kRight;
  closing.pose.p = Eigen::Vector2d(0.6, -0.1);
  ASSERT_TRUE(plan.Replan(2, {wide, closing}));
  ASSERT_EQ(plan.size(), 4);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(plan.step(i).side, before.step(i).side);
    EXPECT_EQ(plan.step(i).pose.p, before.step(i).pose.p);
    EXPECT_EQ(plan.DoubleStart(i), before.DoubleStart(i));
    EXPECT_EQ(plan.SingleEnd(i), before.SingleEnd(i));
  }
  EXPECT_EQ(plan.step(2).pose.p.y(), wide.pose.p.y());
  // the longer swing moves every later time
  EXPECT_NEAR(plan.SingleEnd(2), before.SingleEnd(2) + 0.2, kTimeTolerance);
  EXPECT_NEAR(plan.end_time(), before.SingleEnd(2) + 0.2 + 1.7, kTimeTolerance);
  // out of range: nothing changes
  EXPECT_FALSE(plan.Replan(5, {}));
  EXPECT_FALSE(plan.Replan(-1, {}));
  EXPECT_EQ(plan.size(), 4);
  // from the end: appends
  ASSERT_TRUE(plan.Replan(4, {before.step(4)}));
  EXPECT_EQ(plan.size(), 5);
}

// a landing error moves the later steps along the landed foot's heading,
// not sideways; the step itself takes the measured pose; times stay
TEST(FootstepPlan, LandCarriesTheErrorAlongTheHeading) {
  Footprint feet[2];
  Feet(feet);
  FootstepPlan plan = FootstepPlan::FromParams(Straight(), feet, 1.3);
  const FootstepPlan before = plan;
  Footprint landed;
  landed.p = before.step(1).pose.p + Eigen::Vector2d(0.012, 0.003);
  landed.yaw = 0.02;
  ASSERT_TRUE(plan.Land(1, landed));
  ASSERT_EQ(plan.size(), before.size());
  EXPECT_EQ(plan.step(0).pose.p, before.step(0).pose.p);
  EXPECT_EQ(plan.step(1).pose.p, landed.p);
  EXPECT_EQ(plan.step(1).pose.yaw, landed.yaw);
  // the error (12, 3) mm projected on the heading 0.02 rad
  const Eigen::Vector2d ahead(std::cos(0.02), std::sin(0.02));
  const double along = 0.012 * ahead.x() + 0.003 * ahead.y();
  for (int i = 2; i < plan.size(); ++i) {
    const Eigen::Vector2d moved = plan.step(i).pose.p - before.step(i).pose.p;
    EXPECT_NEAR(moved.x(), along * ahead.x(), kGeomTolerance) << i;
    EXPECT_NEAR(moved.y(), along * ahead.y(), kGeomTolerance) << i;
    EXPECT_EQ(plan.step(i).pose.yaw, before.step(i).pose.yaw) << i;
  }
  for (int i = 0; i <= plan.size(); ++i) {
    EXPECT_EQ(plan.DoubleStart(std::min(i, plan.size())),
              before.DoubleStart(std::min(i, before.size())));
  }
  EXPECT_EQ(plan.Check(), "");
  // out of range: nothing changes
  const FootstepPlan kept = plan;
  EXPECT_FALSE(plan.Land(plan.size(), landed));
  EXPECT_FALSE(plan.Land(-1, landed));
  for (int i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(plan.step(i).pose.p, kept.step(i).pose.p);
  }
}

TEST(FootstepPlan, CheckNamesTheBadStep) {
  Footprint feet[2];
  Feet(feet);
  std::vector<PlannedStep> steps(2);
  steps[0].side = Side::kRight;
  steps[0].pose.p = Eigen::Vector2d(0.2, -0.1);
  steps[1].side = Side::kLeft;
  steps[1].pose.p = Eigen::Vector2d(0.4, 0.1);
  EXPECT_EQ(FootstepPlan(feet, 0, steps).Check(), "");
  // the left foot lands right of the right foot: crossed legs
  steps[1].pose.p = Eigen::Vector2d(0.4, -0.2);
  EXPECT_NE(FootstepPlan(feet, 0, steps).Check().find("footstep 1"),
            std::string::npos);
  // out of reach
  steps[1].pose.p = Eigen::Vector2d(1.2, 0.1);
  EXPECT_NE(FootstepPlan(feet, 0, steps).Check().find("footstep 1"),
            std::string::npos);
  steps[1].pose.p = Eigen::Vector2d(0.4, 0.1);
  steps[0].ss_time = 0;
  EXPECT_NE(FootstepPlan(feet, 0, steps).Check().find("footstep 0"),
            std::string::npos);
}

}  // namespace
}  // namespace kubir::walk
