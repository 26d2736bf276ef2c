// The walk controller's step adjustment (controllers/walk/step_adjust.h): the
// landing moves by the capture-point error carried to the touchdown, within
// the legs' reach and never across the stance foot; later steps keep the
// path; nothing changes inside the dead band or late in the swing; at a
// moved step's touchdown the reference is re-based on the measured state
// (the preview generator's cart, the stabilizer's pendulum); a recovery
// step's timing lands the capture point within reach.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../controllers/walk/footstep_plan.h"
#include "../controllers/walk/generators.h"
#include "../controllers/walk/pattern_generator.h"
#include "../controllers/walk/preview_control.h"
#include "../controllers/walk/stabilizer.h"
#include "../controllers/walk/step_adjust.h"

namespace kubir::walk {
namespace {

// positions are a few sums and products: rounding only [m]
constexpr double kGeomTolerance = 1e-12;
// w = sqrt(9.81 / 1.0): the pendulum of a 1 m COM height [1/s]
const double kOmega = std::sqrt(9.81);
// the preview servo's and the stabilizer's sample [s]
constexpr double kDt = 0.001;
// one sample after a re-base the cart is where its state carried it: the
// acceleration's dt^2/2 |a| (|a| < 10 m/s^2 here: 5e-6 m) and the jerk's
// dt^3/6 |u| (|u| < 1e3 m/s^3: 2e-7 m) [m]
constexpr double kOneSample = 1e-5;
// the re-base moves the reference by centimetres: without it the cart is
// farther than this from the measured state [m]
constexpr double kFarFromMeasured = 0.02;
// one stabilizer step after its re-base the capture-point error is the
// velocity filter's lag over one step (the measured rate is low-passed with
// 10 ms: 0.1 of the rate change) over w: below 1 mm here [m]
constexpr double kRebasedError = 1e-3;

Footprint At(double x, double y, double yaw = 0) {
  Footprint f;
  f.p = Eigen::Vector2d(x, y);
  f.yaw = yaw;
  return f;
}

StepAdjustParams On() {
  StepAdjustParams p;
  p.enabled = true;
  return p;
}

// a straight walk: 4 steps of 0.2 m, right first, 0.15 + 0.65 s
FootstepPlan Walk() {
  StepParams s;
  s.steps = 4;
  s.step_length = 0.2;
  s.step_width = 0.2;
  s.ss_time = 0.65;
  s.ds_time = 0.15;
  Footprint feet[2] = {At(0, 0.1), At(0, -0.1)};
  return FootstepPlan::FromParams(s, feet, 1.0);
}

TEST(StepAdjust, LandingMovesByTheErrorCarriedToTouchdown) {
  const StepAdjustParams p = On();
  const Footprint stance = At(0, 0.1);      // left foot
  const Footprint planned = At(0.2, -0.1);  // right foot's plan
  const Eigen::Vector2d e(0.02, -0.01);
  const double t = 0.3;
  bool cut = true;
  const Footprint f =
      AdjustLanding(p, Side::kRight, stance, planned, e, kOmega, t, &cut);
  const double gain = std::exp(kOmega * t);
  EXPECT_NEAR(f.p.x(), 0.2 + gain * 0.02, kGeomTolerance);
  EXPECT_NEAR(f.p.y(), -0.1 - gain * 0.01, kGeomTolerance);
  EXPECT_FALSE(cut);
  // at the touchdown the error is moved as it is
  const Footprint now =
      AdjustLanding(p, Side::kRight, stance, planned, e, kOmega, 0, &cut);
  EXPECT_NEAR(now.p.x(), 0.22, kGeomTolerance);
}

TEST(StepAdjust, NoCrossOverAndTheReachIsKept) {
  const StepAdjustParams p = On();
  const Footprint stance = At(0, 0.1, 0);  // left foot
  bool cut = false;
  // a push to the left (the stance side): the right foot would cross over
  Footprint f = AdjustLanding(p, Side::kRight, stance, At(0.2, -0.1),
                              Eigen::Vector2d(0, 0.3), kOmega, 0.2, &cut);
  EXPECT_TRUE(cut);
  EXPECT_NEAR(f.p.y(), 0.1 - p.min_width, kGeomTolerance);
  EXPECT_NEAR(f.p.x(), 0.2, kGeomTolerance);  // the along part untouched
  // a left foot stepping from a right stance: its side is +y
  f = AdjustLanding(p, Side::kLeft, At(0, -0.1), At(0.2, 0.1),
                    Eigen::Vector2d(0, -0.3), kOmega, 0.2, &cut);
  EXPECT_TRUE(cut);
  EXPECT_NEAR(f.p.y(), -0.1 + p.min_width, kGeomTolerance);
  // far forward: the step length stops at max_forward, then the reach
  f = AdjustLanding(p, Side::kRight, stance, At(0.2, -0.1),
                    Eigen::Vector2d(1.0, 0), kOmega, 0.2, &cut);
  EXPECT_TRUE(cut);
  const Eigen::Vector2d d = f.p - stance.p;
  EXPECT_LE(d.x(), p.max_forward + kGeomTolerance);
  EXPECT_LE(d.norm(), p.max_reach + kGeomTolerance);
  EXPECT_NEAR(d.y(), -0.2, kGeomTolerance);  // the width kept
  // backwards and wide
  f = AdjustLanding(p, Side::kRight, stance, At(0.2, -0.1),
                    Eigen::Vector2d(-1.0, -1.0), kOmega, 0.2, &cut);
  EXPECT_NEAR(f.p.y(), 0.1 - p.max_width, kGeomTolerance);
  EXPECT_GE(f.p.x() - stance.p.x(), -p.max_backward - kGeomTolerance);
  EXPECT_LE((f.p - stance.p).norm(), p.max_reach + kGeomTolerance);
  // a turned stance foot: the limits in its frame (heading +90 deg: its
  // right is +x)
  f = AdjustLanding(p, Side::kRight, At(0, 0, M_PI / 2), At(0.2, 0.2),
                    Eigen::Vector2d(-0.5, 0), kOmega, 0, &cut);
  EXPECT_TRUE(cut);
  EXPECT_NEAR(f.p.x(), p.min_width, kGeomTolerance);
  EXPECT_NEAR(f.p.y(), 0.2, kGeomTolerance);
}

// the reach along a direction is the limits' (max_width sideways,
// max_forward ahead, max_backward behind), measured from the stance foot
TEST(StepAdjust, ReachAlongIsTheLimitThatWay) {
  const StepAdjustParams p = On();
  const Footprint stance = At(0.3, -0.1);
  // the left foot steps from the right one: to the left it reaches
  // max_width, ahead max_forward, behind max_backward
  EXPECT_NEAR(ReachAlong(p, Side::kLeft, stance, {0, 1}), p.max_width,
              kGeomTolerance);
  EXPECT_NEAR(ReachAlong(p, Side::kLeft, stance, {1, 0}), p.max_forward,
              kGeomTolerance);
  EXPECT_NEAR(ReachAlong(p, Side::kLeft, stance, {-1, 0}), p.max_backward,
              kGeomTolerance);
  // towards the stance side it cannot go: the landing stays min_width to
  // its own side, behind the direction
  EXPECT_LT(ReachAlong(p, Side::kLeft, stance, {0, -1}), 0);
}

// step timing: nominal when the capture point stays within reach; shorter,
// the double support first, when it would run past it, so that the
// pendulum's d0 exp(w (lead + ds + ss)) lands at the reach; the shortest
// times when even they are too long
TEST(StepAdjust, RecoveryTimingLandsTheCapturePointAtTheReach) {
  const StepTiming nominal{0.1, 0.5}, shortest{0.05, 0.25};
  constexpr double kLead = 0.05, kReach = 0.6;
  auto at_touchdown = [&](double d0, const StepTiming& t) {
    return d0 * std::exp(kOmega * (kLead + t.ds_time + t.ss_time));
  };
  // small: within reach at the nominal touchdown; running back: nominal
  for (double d0 : {0.05, -0.1, 0.0}) {
    const StepTiming t =
        RecoveryTiming(d0, kReach, kOmega, kLead, nominal, shortest);
    EXPECT_EQ(t.ds_time, nominal.ds_time) << d0;
    EXPECT_EQ(t.ss_time, nominal.ss_time) << d0;
  }
  // a little too far: only the double support shortens
  const double d_ds = kReach / std::exp(kOmega * (kLead + 0.08 + 0.5));
  StepTiming t = RecoveryTiming(d_ds, kReach, kOmega, kLead, nominal, shortest);
  EXPECT_NEAR(t.ds_time, 0.08, kGeomTolerance);
  EXPECT_EQ(t.ss_time, nominal.ss_time);
  EXPECT_NEAR(at_touchdown(d_ds, t), kReach, kGeomTolerance);
  // farther: the double support at its shortest, the swing shortened
  const double d_ss = kReach / std::exp(kOmega * (kLead + 0.05 + 0.3));
  t = RecoveryTiming(d_ss, kReach, kOmega, kLead, nominal, shortest);
  EXPECT_EQ(t.ds_time, shortest.ds_time);
  EXPECT_NEAR(t.ss_time, 0.3, kGeomTolerance);
  EXPECT_NEAR(at_touchdown(d_ss, t), kReach, kGeomTolerance);
  // too far for the shortest step, or already beyond the reach: shortest
  for (double d0 : {0.5, kReach, 1.0}) {
    t = RecoveryTiming(d0, kReach, kOmega, kLead, nominal, shortest);
    EXPECT_EQ(t.ds_time, shortest.ds_time) << d0;
    EXPECT_EQ(t.ss_time, shortest.ss_time) << d0;
  }
}

TEST(StepAdjust, AdjusterMovesTheCurrentStepAndKeepsThePath) {
  FootstepPlan plan = Walk();
  const FootstepPlan before = plan;
  StepAdjuster a;
  a.Reset(On());
  const int k = 1;  // the left foot's first step, from the right at 0.2 m
  const double t = plan.SingleStart(k) + 0.3;
  // inside the dead band: nothing
  EXPECT_EQ(a.Update(t, k, Eigen::Vector2d(0.02, 0.0), kOmega, &plan), -1);
  EXPECT_EQ(plan.step(k).pose.p, before.step(k).pose.p);
  // a forward error: step k moves ahead, the later ones with it (the step
  // lengths kept), the earlier ones stay
  const Eigen::Vector2d e(0.06, 0.0);
  ASSERT_EQ(a.Update(t, k, e, kOmega, &plan), k);
  const double gain = std::exp(kOmega * (plan.SingleEnd(k) - t));
  EXPECT_NEAR(plan.step(k).pose.p.x(), before.step(k).pose.p.x() + gain * 0.06,
              kGeomTolerance);
  const double moved = plan.step(k).pose.p.x() - before.step(k).pose.p.x();
  for (int i = 0; i < plan.size(); ++i) {
    if (i < k) {
      EXPECT_EQ(plan.step(i).pose.p, before.step(i).pose.p) << i;
    }
    if (i > k) {
      EXPECT_NEAR(plan.step(i).pose.p.x(), before.step(i).pose.p.x() + moved,
                  kGeomTolerance)
          << i;
      EXPECT_NEAR(plan.step(i).pose.p.y(), before.step(i).pose.p.y(),
                  kGeomTolerance)
          << i;
    }
    EXPECT_EQ(plan.SingleStart(i), before.SingleStart(i)) << i;
  }
  EXPECT_EQ(plan.Check(), "");
  EXPECT_EQ(a.adjusted_steps(), 1);
  // the move is from the plan, not from the last move: the same error
  // later leaves it where the carried error says
  const double t2 = t + 0.1;
  ASSERT_EQ(a.Update(t2, k, e, kOmega, &plan), k);
  const double gain2 = std::exp(kOmega * (plan.SingleEnd(k) - t2));
  EXPECT_NEAR(plan.step(k).pose.p.x(), before.step(k).pose.p.x() + gain2 * 0.06,
              kGeomTolerance);
  EXPECT_EQ(a.adjusted_steps(), 1);  // still the same step
  // the steps after it moved by the step's whole move once: each update
  // shifts them from where the last one left them (shifted from the plan
  // again they would carry both moves, 0.05 m more here)
  const double moved2 = plan.step(k).pose.p.x() - before.step(k).pose.p.x();
  ASSERT_GT(std::abs(moved2 - moved), 10 * kGeomTolerance);
  for (int i = k + 1; i < plan.size(); ++i) {
    EXPECT_NEAR(plan.step(i).pose.p.x(), before.step(i).pose.p.x() + moved2,
                kGeomTolerance)
        << i;
    EXPECT_NEAR(plan.step(i).pose.p.y(), before.step(i).pose.p.y(),
                kGeomTolerance)
        << i;
  }
  // late in the swing: no change
  const double late = plan.SingleStart(k) + 0.8 * plan.step(k).ss_time;
  EXPECT_EQ(a.Update(late, k, Eigen::Vector2d(0.3, 0), kOmega, &plan), -1);
}

TEST(StepAdjust, LaterStepsStayWithinReach) {
  FootstepPlan plan = Walk();
  StepAdjuster a;
  a.Reset(On());
  const int k = 0;  // the right foot's first step
  // far back and wide: clamped; the next (left) step stays on the path
  // unless it would be out of the right foot's reach
  ASSERT_EQ(a.Update(plan.SingleStart(k), k, Eigen::Vector2d(-0.4, -0.4),
                     kOmega, &plan),
            k);
  EXPECT_EQ(a.clamped_steps(), 1);
  const StepAdjustParams p = On();
  for (int i = 1; i < plan.size(); ++i) {
    const Footprint st = plan.FootBefore(i, Other(plan.step(i).side));
    bool cut = true;
    ClampLanding(p, plan.step(i).side, st, plan.step(i).pose, &cut);
    EXPECT_FALSE(cut) << i;  // already inside
  }
  EXPECT_EQ(plan.Check(), "");
}

// a two-step plan in place (the stand_step mode's): the first step moved,
// the closing step lands beside it where it was planned to be beside the
// first
TEST(StepAdjust, ClosingStepFollows) {
  Footprint feet[2] = {At(0, 0.1), At(0, -0.1)};
  std::vector<PlannedStep> steps(2);
  steps[0].side = Side::kRight;
  steps[0].pose = feet[1];
  steps[1].side = Side::kLeft;
  steps[1].pose = feet[0];
  for (PlannedStep& s : steps) {
    s.ss_time = 0.5;
    s.ds_time = 0.1;
  }
  FootstepPlan plan(feet, 2.0, steps);
  StepAdjuster a;
  a.Reset(On());
  const double t = plan.SingleEnd(0);  // at the touchdown: e moved as it is
  ASSERT_EQ(a.Update(plan.SingleStart(0), 0, Eigen::Vector2d(0.05, -0.04),
                     kOmega, &plan),
            0);
  ASSERT_EQ(a.Update(t - 0.5 * 0.5 + 1e-9, 0, Eigen::Vector2d(0.05, -0.04),
                     kOmega, &plan),
            0);
  const Eigen::Vector2d moved = plan.step(0).pose.p;
  EXPECT_GT(moved.x(), 0.05);
  EXPECT_LT(moved.y(), -0.1 - 0.04);
  EXPECT_NEAR(plan.step(1).pose.p.x(), moved.x(), kGeomTolerance);
  EXPECT_NEAR(plan.step(1).pose.p.y(), moved.y() + 0.2, kGeomTolerance);
  EXPECT_EQ(plan.Check(), "");
}

// single_only: no move in the double support before the swing (the error
// would be carried a whole step); gain scales the move
TEST(StepAdjust, DoubleSupportAndGain) {
  FootstepPlan plan = Walk();
  const FootstepPlan before = plan;
  StepAdjuster a;
  StepAdjustParams single = On();
  single.single_only = true;
  a.Reset(single);
  const int k = 1;
  const double ds = 0.5 * (plan.DoubleStart(k) + plan.SingleStart(k));
  const Eigen::Vector2d e(0.06, 0.0);
  EXPECT_EQ(a.Update(ds, k, e, kOmega, &plan), -1);
  EXPECT_EQ(plan.step(k).pose.p, before.step(k).pose.p);
  StepAdjustParams p = On();
  p.single_only = false;
  p.gain = 0.3;
  a.Reset(p);
  ASSERT_EQ(a.Update(ds, k, e, kOmega, &plan), k);
  const double carried = 0.3 * std::exp(kOmega * (plan.SingleEnd(k) - ds));
  EXPECT_NEAR(plan.step(k).pose.p.x(),
              before.step(k).pose.p.x() + carried * 0.06, kGeomTolerance);
}

TEST(StepAdjust, OffDoesNothing) {
  FootstepPlan plan = Walk();
  const FootstepPlan before = plan;
  StepAdjuster a;
  a.Reset(StepAdjustParams());  // enabled = false
  EXPECT_EQ(a.Update(plan.SingleStart(0), 0, Eigen::Vector2d(0.3, 0.3), kOmega,
                     &plan),
            -1);
  EXPECT_EQ(plan.step(0).pose.p, before.step(0).pose.p);
  // a step outside the plan
  a.Reset(On());
  EXPECT_EQ(a.Update(0, plan.size(), Eigen::Vector2d(0.3, 0), kOmega, &plan),
            -1);
  EXPECT_EQ(a.Update(0, -1, Eigen::Vector2d(0.3, 0), kOmega, &plan), -1);
}

TEST(StepAdjust, PreviewSetStateIsTheNewSample) {
  PreviewParams pp;
  pp.dt = kDt;
  pp.z_c = 1.0;
  PreviewGenerator g(pp);
  g.Reset(Eigen::Vector2d(0.1, 0.2));
  for (int k = 0; k < 10; ++k) {
    g.StepWith([](int) { return Eigen::Vector2d(0.1, 0.2); });
  }
  const Eigen::Vector2d c(0.3, -0.1), v(0.2, -0.4), a(1.0, -2.0);
  g.SetState(c, v, a);
  EXPECT_EQ(g.step_count(), 10);
  EXPECT_EQ(g.sample().c, c);
  EXPECT_EQ(g.sample().c_dot, v);
  EXPECT_EQ(g.sample().c_ddot, a);
  EXPECT_NEAR((g.sample().p - (c - a * pp.z_c / pp.g)).norm(), 0.0,
              kGeomTolerance);
  // the next sample goes on from it
  g.StepWith([&](int) { return Eigen::Vector2d(c - a * pp.z_c / pp.g); });
  EXPECT_NEAR((g.sample().c - (c + kDt * v)).norm(), 0.0, kOneSample);
}

// the preview generator's Replan with `rebase`: the cart from the measured
// COM state; without it, from where the plan had it
TEST(StepAdjust, PreviewGaitRebasesOnTheMeasuredState) {
  const FootstepPlan plan = Walk();
  GeneratorParams g;
  GeneratorStart start;
  start.com = Eigen::Vector2d(0.04, 0.0);
  start.com_height = 1.0;
  start.dt = kDt;
  std::string why;
  for (const bool rebase : {false, true}) {
    std::unique_ptr<PatternGenerator> gen = MakeGenerator("preview", g, &why);
    ASSERT_NE(gen, nullptr) << why;
    gen->Plan(plan, start);
    Reference r;
    const int k1 = static_cast<int>(
        std::lround((plan.SingleStart(1) + 0.2) / kDt));  // mid single support
    for (int k = 0; k <= k1; ++k) gen->Sample(k * kDt, &r);
    MeasuredState now;
    now.com = r.com + Eigen::Vector2d(0.03, -0.05);
    now.com_vel = r.com_vel + Eigen::Vector2d(0.1, -0.3);
    now.zmp = r.zmp;
    now.rebase = rebase;
    gen->Replan(plan, 1, now);
    gen->Sample((k1 + 1) * kDt, &r);
    const double off = (r.com - (now.com + kDt * now.com_vel)).norm();
    if (rebase) {
      EXPECT_LT(off, kOneSample);
      EXPECT_NEAR((r.com_vel - now.com_vel).norm(), 0.0,
                  kDt * r.com_acc.norm() + kOneSample);
    } else {
      EXPECT_GT(off, kFarFromMeasured);
    }
  }
}

TEST(StepAdjust, StabilizerRebaseZeroesTheCaptureError) {
  StabilizerGains gains;
  Stabilizer st;
  st.Configure(gains, SoleGeometry());
  st.Reset(kOmega, Eigen::Vector2d::Zero());
  Reference ref;
  ref.foot[0] = Eigen::Vector3d(0, 0.1, 0);
  ref.foot[1] = Eigen::Vector3d(0, -0.1, 0);
  ref.kind = PhaseKind::kDouble;
  Support both;
  // the robot drifts sideways at 0.3 m/s while the reference stands
  const Eigen::Vector2d v(0, -0.3);
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  for (int k = 0; k < 200; ++k) {
    com += kDt * v;
    st.Update(kDt, com, 0, ref, both);
  }
  EXPECT_GT((st.xi_meas() - st.xi_ref()).norm(), 0.05);
  st.Rebase(com);
  EXPECT_EQ(st.xi_meas(), st.xi_ref());
  EXPECT_EQ(st.com_target(), com);
  com += kDt * v;
  st.Update(kDt, com, 0, ref, both);
  EXPECT_LT((st.xi_meas() - st.xi_ref()).norm(), kRebasedError);
}

}  // namespace
}  // namespace kubir::walk
