// Walking within the drives (controllers/walk/drive_plan.h): the predicted
// motor speed of a known motion, the envelope use, the time-scale search on
// a real plan (the walk planner's cubic gait, the leg IK, KUBIR's knee
// screw) against a DC line, the bound on step adjustment, bad parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "../controllers/controller_util.h"
#include "../controllers/walk/drive_plan.h"
#include "../controllers/walk/leg_ik.h"
#include "../controllers/walk/step_adjust.h"
#include "../controllers/walk/walk_planner.h"
#include "params_test_util.h"
#include "sim/error.h"
#include "sim/mujoco_handles.h"

namespace kubir::walk {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// a difference over 0.1 ms of a smooth motion: its error is of order h^2
// against the rate at the midpoint (relative)
constexpr double kRateTol = 1e-6;
constexpr double kUseTol = 1e-12;  // exact arithmetic on made-up numbers
// the plan of the scale tests: its pendulum and the robot's heights [m]
constexpr double kComHeight = 0.8;
constexpr double kPelvisZ = 0.98;
// a made-up drive of the knee: no-load speed as a share of the plan's
// nominal peak (the nominal timing asks twice what it has), torques [N m]
constexpr double kNoLoadShare = 0.5;
constexpr double kStallTorque = 2.0;
constexpr double kCurrentLimitTorque = 0.7;

mjModel* Model() {
  static ModelPtr m =
      LoadModel(std::string(KUBIR_TEST_DIR) + "/../model/scene.xml");
  return m.get();
}

// the DC line: ctrl_max falls from the stall torque to 0 at no-load (the
// current limit caps it), ctrl_min likewise for the other direction
DriveLimitsView DcLine(double n0, double w) {
  DriveLimitsView v;
  v.modeled = true;
  v.motor_speed = w;
  v.no_load_speed = n0;
  v.current_limit_torque = kCurrentLimitTorque;
  v.ctrl_max = std::min(kCurrentLimitTorque, kStallTorque * (1 - w / n0));
  v.ctrl_min = -std::min(kCurrentLimitTorque, kStallTorque * (1 + w / n0));
  return v;
}

TEST(DrivePlan, MotorSpeedOfADirectJointIsRatioTimesRate) {
  ctl::Coordinate c;  // a direct joint: x = q
  const double ratio = 160, qd = 2.5, h = 0.01, q0 = 0.3;
  EXPECT_NEAR(PredictedMotorSpeed(c, ratio, q0, q0 + qd * h, h), ratio * qd,
              kRateTol * ratio * qd);
  EXPECT_DOUBLE_EQ(MotorSpeed(ratio, CoordinateRate(1, qd)), ratio * qd);
}

TEST(DrivePlan, MotorSpeedOfTheKneeScrewIsRatioTimesArmTimesRate) {
  const ctl::Coordinate knee = ctl::FindCoordinate(Model(), "left_knee");
  ASSERT_TRUE(knee.linkage);
  const double ratio = 18000;  // motor rad per metre of screw
  const double qd = 1.5, h = 1e-4;
  for (const double q : {0.3, 0.8, 1.4}) {
    const double w = PredictedMotorSpeed(knee, ratio, q, q + qd * h, h);
    const double expected = ratio * knee.DxDq(q + 0.5 * qd * h) * qd;
    EXPECT_NEAR(w, expected, kRateTol * std::abs(expected)) << "q " << q;
    // the screw does move: a moment arm of centimetres
    EXPECT_GT(std::abs(knee.DxDq(q)), 0.01);
  }
}

TEST(DrivePlan, UseOfASampleAgainstTheDriveAtItsSpeed) {
  const double margin = 0.8, n0 = 800;
  const double w = 320;
  const DriveLimitsView at = DcLine(n0, w);
  // 320 of 0.8 x 800: half the speed envelope
  EnvelopeUse u = SampleUse(at, w, 0.2, margin);
  EXPECT_NEAR(u.speed_use, 0.5, kUseTol);
  EXPECT_NEAR(u.torque_use, 0.2 / (margin * at.ctrl_max), kUseTol);
  EXPECT_NEAR(u.use, std::max(u.speed_use, u.torque_use), kUseTol);
  // a braking torque against ctrl_min
  u = SampleUse(at, w, -0.6, margin);
  EXPECT_NEAR(u.torque_use, -0.6 / (margin * at.ctrl_min), kUseTol);
  EXPECT_TRUE(u.torque_bound());
  // beyond no-load the line gives nothing forward: out by the speed
  const double fast = 1.2 * n0;
  u = SampleUse(DcLine(n0, fast), fast, 0.1, margin);
  EXPECT_NEAR(u.speed_use, 1.2 / margin, kUseTol);
  EXPECT_NEAR(u.torque_use, u.speed_use, kUseTol);
  EXPECT_FALSE(u.torque_bound());
}

// The walk planner's cubic gait of `steps` steps, its knees' motor speed
// at time scale s against the made-up knee drive (n0; ratio of KUBIR's
// screw order), torque `tau` on every sample
struct KneePlan {
  WalkPlanner planner;
  Params p;
  Footprint feet[2];
  GeneratorStart start;
  ctl::Coordinate knee = ctl::FindCoordinate(Model(), "left_knee");
  double ratio = 18000;
  double n0 = 0;
  double tau = 0;
  double sample = 0.01;
  int evaluations = 0;

  KneePlan()
      : p(testing::ParamsOf({{"gait.steps", "4"},
                             {"gait.step_length", "0.2"},
                             {"gait.single_support_time", "0.5"},
                             {"gait.double_support_time", "0.2"}},
                            "walk_drive_plan_test")) {
    planner.ReadParams(p);
    feet[Index(Side::kLeft)].p = Vector2d(0, 0.1);
    feet[Index(Side::kRight)].p = Vector2d(0, -0.1);
    start.com_height = kComHeight;
    start.pelvis_z = kPelvisZ;
  }

  // the peak knee motor speed and the plan's use at scale s
  PlanUse UseAt(double s, double* peak = nullptr) {
    ++evaluations;
    planner.SetTimeScale(s);
    planner.Start(feet, start, {}, SoleGeometry{}, p);
    PatternGenerator& gen = *planner.mutable_generator();
    const double h = sample * s;
    const LegDims dims;
    PlanUse use;
    Reference r;
    double q_prev[2] = {0, 0};
    double top = 0;
    for (int k = 0; k * h <= gen.end_time(); ++k) {
      gen.Sample(k * h, &r);
      const Vector3d pelvis(r.com.x(), r.com.y(), r.pelvis_z);
      for (const Side side : kSides) {
        const int i = Index(side);
        LegAngles a;
        LegInverse(dims, side, r.foot[i] - pelvis, 0, &a);
        if (k > 0) {
          const double w =
              PredictedMotorSpeed(knee, ratio, q_prev[i], a.knee, h);
          top = std::max(top, std::abs(w));
          if (n0 > 0) use.Add(SampleUse(DcLine(n0, w), w, tau, 0.8), i, k * h);
        }
        q_prev[i] = a.knee;
      }
    }
    if (peak) *peak = top;
    return use;
  }
};

TEST(DrivePlan, SlowsAPlanThatAsksTooMuchOfTheKneeUntilItFits) {
  KneePlan plan;
  double nominal_peak = 0;
  plan.UseAt(1, &nominal_peak);
  ASSERT_GT(nominal_peak, 0);
  plan.n0 = kNoLoadShare * nominal_peak;
  plan.evaluations = 0;
  const DrivePlanParams p;
  const TimeScale ts =
      FindTimeScale([&](double s) { return plan.UseAt(s); }, p);
  EXPECT_TRUE(ts.feasible);
  // twice the speed asked, 0.8 of it allowed: about 2.5 x
  EXPECT_GT(ts.scale, 1 / kNoLoadShare);
  EXPECT_LT(ts.scale, p.s_max);
  // the predicted peak within the margin at the scale found...
  double peak = 0;
  plan.UseAt(ts.scale, &peak);
  EXPECT_LE(peak, p.margin * plan.n0);
  EXPECT_LE(ts.use.worst.use, 1);
  // ...and not at a scale one step of the tolerance below it: the smallest
  EXPECT_FALSE(plan.UseAt(ts.scale / (1 + 2 * p.tolerance)).fits());
  // cheap: a handful of plans
  constexpr int kMaxEvaluations = 8;
  EXPECT_LE(ts.evaluations, kMaxEvaluations);
}

TEST(DrivePlan, APlanThatFitsIsLeftAsItIs) {
  KneePlan plan;
  double nominal_peak = 0;
  plan.UseAt(1, &nominal_peak);
  plan.n0 = 2 * nominal_peak;  // a drive twice as fast as the plan asks
  const TimeScale ts =
      FindTimeScale([&](double s) { return plan.UseAt(s); }, {});
  EXPECT_EQ(ts.scale, 1);
  EXPECT_TRUE(ts.feasible);
  EXPECT_EQ(ts.evaluations, 1);
}

TEST(DrivePlan, TimeScaleOneIsThePlanAsRead) {
  KneePlan a, b;
  a.planner.Start(a.feet, a.start, {}, SoleGeometry{}, a.p);
  b.planner.SetTimeScale(1);
  b.planner.Start(b.feet, b.start, {}, SoleGeometry{}, b.p);
  ASSERT_EQ(a.planner.plan().size(), b.planner.plan().size());
  for (int k = 0; k <= a.planner.plan().size(); ++k) {
    EXPECT_EQ(a.planner.plan().DoubleStart(k), b.planner.plan().DoubleStart(k));
  }
  Reference ra, rb;
  for (double t = 0; t < a.planner.generator().end_time(); t += 0.05) {
    a.planner.mutable_generator()->Sample(t, &ra);
    b.planner.mutable_generator()->Sample(t, &rb);
    EXPECT_EQ(ra.com, rb.com) << "t " << t;
    EXPECT_EQ(ra.foot[0], rb.foot[0]) << "t " << t;
  }
  // and scale 2 doubles every phase but the initial hold
  b.planner.SetTimeScale(2);
  b.planner.Start(b.feet, b.start, {}, SoleGeometry{}, b.p);
  const GeneratorParams g;
  for (int k = 0; k < a.planner.plan().size(); ++k) {
    EXPECT_NEAR(b.planner.plan().step(k).ss_time,
                2 * a.planner.plan().step(k).ss_time, kUseTol);
    EXPECT_NEAR(b.planner.plan().step(k).ds_time,
                2 * a.planner.plan().step(k).ds_time, kUseTol);
  }
  EXPECT_NEAR(b.planner.plan().walk_start(), g.start_hold + 2 * g.start_time,
              kUseTol);
}

TEST(DrivePlan, ARestartIsPlannedAgainAtAnotherScale) {
  KneePlan a;
  a.planner.Start(a.feet, a.start, {}, SoleGeometry{}, a.p);
  std::vector<PlannedStep> steps(2);
  steps[0].side = Side::kRight;
  steps[0].pose = a.feet[Index(Side::kRight)];
  steps[1].side = Side::kLeft;
  steps[1].pose = a.feet[Index(Side::kLeft)];
  const double t = 20, lead = 0.05;
  a.planner.Restart(a.feet, steps, Vector2d::Zero(), t, lead);
  EXPECT_EQ(a.planner.restarts(), 1);
  EXPECT_EQ(a.planner.restart_time(), t);
  a.planner.SetTimeScale(3);
  a.planner.RedoRestart(3, 0.01);
  const FootstepPlan& plan = a.planner.plan();
  ASSERT_EQ(plan.size(), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(plan.step(k).ss_time, 3 * steps[k].ss_time, kUseTol);
    EXPECT_NEAR(plan.step(k).ds_time, 3 * steps[k].ds_time, kUseTol);
  }
  // it starts where it did, after its (stand_step-style, unscaled) lead
  EXPECT_NEAR(plan.walk_start(), t + lead, kUseTol);
  EXPECT_EQ(a.planner.restarts(), 1);  // planned again, not restarted
}

TEST(DrivePlan, AStaticTorqueNoSlowingBringsDownIsSaidAndTheSpeedsFitted) {
  KneePlan plan;
  double nominal_peak = 0;
  plan.UseAt(1, &nominal_peak);
  plan.n0 = kNoLoadShare * nominal_peak;
  plan.tau = kCurrentLimitTorque;  // 1 / 0.8 of the limit at every speed
  const DrivePlanParams p;
  const TimeScale ts =
      FindTimeScale([&](double s) { return plan.UseAt(s); }, p);
  EXPECT_FALSE(ts.feasible);
  EXPECT_TRUE(ts.speed_only);
  EXPECT_TRUE(ts.use.worst.torque_bound());
  EXPECT_GT(ts.use.worst.torque_use, 1);
  // the smallest scale at which the speeds fit
  EXPECT_LE(ts.use.worst_speed.speed_use, 1);
  EXPECT_GT(plan.UseAt(ts.scale / (1 + 2 * p.tolerance)).worst_speed.speed_use,
            1);
}

TEST(DrivePlan, ASpeedNoScaleReachesGivesTheLargestScale) {
  KneePlan plan;
  double nominal_peak = 0;
  plan.UseAt(1, &nominal_peak);
  plan.n0 = nominal_peak / 20;  // would need 25 x
  const DrivePlanParams p;
  const TimeScale ts =
      FindTimeScale([&](double s) { return plan.UseAt(s); }, p);
  EXPECT_FALSE(ts.feasible);
  EXPECT_FALSE(ts.speed_only);
  EXPECT_EQ(ts.scale, p.s_max);
  EXPECT_GT(ts.use.worst.speed_use, 1);
  EXPECT_NE(DescribeUse(ts.use.worst, "left_knee", p.margin).find("left_knee"),
            std::string::npos);
}

TEST(DrivePlan, StepAdjustmentStaysWithinTheDrivesBound) {
  StepParams sp;
  sp.steps = 4;
  Footprint feet[2];
  feet[Index(Side::kLeft)].p = Vector2d(0, 0.1);
  feet[Index(Side::kRight)].p = Vector2d(0, -0.1);
  FootstepPlan plan = FootstepPlan::FromParams(sp, feet, 1.0);
  StepAdjustParams ap;
  ap.enabled = true;
  ap.max_move = 0.05;  // [m]
  StepAdjuster adj;
  adj.Reset(ap);
  const int step = 1;
  const Vector2d planned = plan.step(step).pose.p;
  // a large forward capture-point error in the swing of step 1
  const double t = plan.SingleStart(step) + 0.1;
  const double omega = std::sqrt(kGravity / kComHeight);
  ASSERT_EQ(adj.Update(t, step, Vector2d(0.2, 0), omega, &plan), step);
  EXPECT_LE((plan.step(step).pose.p - planned).norm(), ap.max_move + kRateTol);
  EXPECT_GT((plan.step(step).pose.p - planned).norm(), 0.5 * ap.max_move);
  EXPECT_EQ(adj.drive_limited_steps(), 1);
  EXPECT_EQ(*adj.drive_limited_ptr(), 1);
  // without the bound the same error moves it further
  FootstepPlan free_plan = FootstepPlan::FromParams(sp, feet, 1.0);
  ap.max_move = -1;
  adj.Reset(ap);
  adj.Update(t, step, Vector2d(0.2, 0), omega, &free_plan);
  EXPECT_GT((free_plan.step(step).pose.p - planned).norm(), 2 * 0.05);
  EXPECT_EQ(adj.drive_limited_steps(), 0);
}

TEST(DrivePlan, BadParametersNameTheFileLineAndKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"drive_plan.margin", "1.5"},   {"drive_plan.margin", "0"},
      {"drive_plan.s_max", "0.5"},    {"drive_plan.sample", "0"},
      {"drive_plan.tolerance", "-1"}, {"drive_plan.enabled", "maybe"}};
  for (const auto& [key, value] : bad) {
    Params p("scenario.yaml");
    Params::Value v;
    v.items = {value};
    v.line = 12;
    p.Set(key, v);
    try {
      ReadDrivePlanParams(p);
      ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("scenario.yaml:12"), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << what;
    }
  }
  // the defaults
  const DrivePlanParams d = ReadDrivePlanParams(Params("scenario.yaml"));
  EXPECT_TRUE(d.enabled);
  EXPECT_EQ(d.margin, 0.8);
  EXPECT_EQ(d.s_max, 8);
}

}  // namespace
}  // namespace kubir::walk
