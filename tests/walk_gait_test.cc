// The walk controller's `cubic` pattern generator (controllers/walk/gait.h)
// and its state machine (walk_state.h): the reference's derivatives, the ZMP
// on the stance foot, the swing foot, replanning, touchdown events.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../controllers/walk/footstep_plan.h"
#include "../controllers/walk/gait.h"
#include "../controllers/walk/generators.h"
#include "../controllers/walk/pattern_generator.h"
#include "../controllers/walk/stabilizer.h"
#include "../controllers/walk/walk_state.h"
#include "finite_difference.h"

namespace kubir::walk {
namespace {

using kubir::testing::CentralDifference;

// central-difference step of the test's own derivative [s]
constexpr double kH = 1e-5;
// central difference of a cubic: error h^2/6 |x'''| (|x'''| < 10 m/s^3 on
// this gait: 0.1 m moved in 0.6 s) plus rounding eps |x| / h [m/s, m/s^2]
constexpr double kVelTolerance = 1e-8;
constexpr double kAccTolerance = 1e-4;
// sample points stay this far from a segment boundary, where the
// acceleration jumps (phase ends and the Hermite midpoint) [s]
constexpr double kBoundaryGap = 1e-3;
// closed-form positions: rounding only [m]
constexpr double kGeomTolerance = 1e-12;
// KUBIR's sole box (model/kubir.xml: the sole geom) and the stabilizer's
// 2 cm ZMP margin: the ZMP reference must lie in this rectangle [m]
constexpr double kSoleHalfLength = 0.13, kSoleHalfWidth = 0.08;
constexpr double kZmpMargin = 0.02;
// 1 ns before the swing's end the sole is down to rounding: the lift's
// slope is zero there [m]
constexpr double kLandedHeight = 1e-9;
// the preview servo's samples obey the trapezoid rule up to the held jerk's
// term dt^2 |u| / 12 (8e-6 for |u| < 100 m/s^3 on this walk; the rate of
// the acceleration is exact) [m/s, m/s^2]
constexpr double kPreviewDerivative = 1e-5;
// its ZMP is c - c'' z_c / g by construction: rounding only [m]
constexpr double kPreviewCartTable = 1e-12;
// the pendulum length of the test [m]
constexpr double kComHeight = 1.03;
// control step of the tests [s]
constexpr double kDt = 0.001;

struct Walk {
  FootstepPlan plan;
  CubicGait gait{GeneratorParams{}};
};

void MakeWalk(Walk* w, double turn = 0) {
  Footprint feet[2];
  feet[0].p = Eigen::Vector2d(0.0, 0.1);
  feet[1].p = Eigen::Vector2d(0.0, -0.1);
  StepParams p;
  p.steps = 4;
  p.turn = turn;
  const GeneratorParams g;
  w->plan = FootstepPlan::FromParams(p, feet, g.walk_start());
  GeneratorStart s;
  s.com = Eigen::Vector2d(0.03, 0.0);
  s.com_height = kComHeight;
  s.pelvis_z = 0.9;
  s.sole_z = 0.0;
  w->gait.Plan(w->plan, s);
}

// true when t is within kBoundaryGap of a phase end or a phase midpoint
bool NearBoundary(const CubicGait& g, double t) {
  for (const Phase& ph : g.phases()) {
    for (double b : {ph.t0, 0.5 * (ph.t0 + ph.tf), ph.tf}) {
      if (std::abs(t - b) < kBoundaryGap) return true;
    }
  }
  return false;
}

TEST(CubicGait, RateAndAccelerationAreTheDerivatives) {
  for (double turn : {0.0, 0.2}) {
    Walk w;
    MakeWalk(&w, turn);
    int checked = 0, moving = 0;
    for (double t = 0.0005; t < w.gait.end_time(); t += 0.0131) {
      if (NearBoundary(w.gait, t)) continue;
      Reference r;
      w.gait.At(t, &r);
      auto at = [&](double s) {
        Reference out;
        w.gait.At(s, &out);
        return out;
      };
      const Eigen::Vector2d v = CentralDifference(
          [&](double s) -> Eigen::Vector2d { return at(s).com; }, t, kH);
      const Eigen::Vector2d acc = CentralDifference(
          [&](double s) -> Eigen::Vector2d { return at(s).com_vel; }, t, kH);
      EXPECT_NEAR((r.com_vel - v).norm(), 0.0, kVelTolerance) << t;
      EXPECT_NEAR((r.com_acc - acc).norm(), 0.0, kAccTolerance) << t;
      // the reference ZMP is the pendulum's: p = c - c'' z_c / g
      EXPECT_NEAR((r.zmp - (r.com - r.com_acc * kComHeight / kGravity)).norm(),
                  0.0, kGeomTolerance);
      ++checked;
      moving += r.com_vel.norm() > 0.01;
    }
    // 809 samples in 10.6 s, a few near boundaries skipped; the COM moves in
    // each of the 6 transfers (7.2 of the 10.6 s)
    EXPECT_GT(checked, 780);
    EXPECT_GT(moving, 300);
  }
}

// how far inside the stance sole, shrunk by the margin about the foot
// centre (`centre_x` ahead of the sole point), the reference ZMP is, along
// and across the foot (< 0: outside) [m]
double StanceSoleMargin(const Reference& r, double centre_x) {
  const int st = Index(r.stance);
  const double yaw = r.foot_yaw[st];
  const Eigen::Vector2d ex(std::cos(yaw), std::sin(yaw)), ey(-ex.y(), ex.x());
  const Eigen::Vector2d d = r.zmp - r.foot[st].head<2>();
  return std::min(kSoleHalfLength - kZmpMargin - std::abs(d.dot(ex) - centre_x),
                  kSoleHalfWidth - kZmpMargin - std::abs(d.dot(ey)));
}

TEST(CubicGait, ZmpOnTheStanceFootInSingleSupport) {
  Walk w;
  MakeWalk(&w, 0.2);
  const GeneratorParams g;
  int single = 0;
  for (double t = 0; t < w.gait.end_time(); t += 0.001) {
    Reference r;
    w.gait.At(t, &r);
    if (!r.single_support()) continue;
    ++single;
    const int st = Index(r.stance);
    EXPECT_GE(StanceSoleMargin(r, g.foot_centre_x), 0.0) << t;
    // the static gait: the COM stands still over the stance foot
    EXPECT_NEAR(r.com_vel.norm(), 0.0, kGeomTolerance) << t;
    // the stance foot is where the plan put it before this step
    const Footprint f = w.plan.FootBefore(r.step, r.stance);
    EXPECT_NEAR((r.foot[st].head<2>() - f.p).norm(), 0.0, kGeomTolerance);
  }
  EXPECT_GE(single, 2495);  // 5 single supports of 0.5 s at 1 ms
}

TEST(CubicGait, SwingFootLiftsAndLandsOnTheFootstep) {
  Walk w;
  MakeWalk(&w);
  for (int i = 0; i < w.plan.size(); ++i) {
    const PlannedStep& s = w.plan.step(i);
    const int sw = Index(s.side);
    const double t0 = w.plan.SingleStart(i), tf = w.plan.SingleEnd(i);
    Reference a, mid, b;
    w.gait.At(t0 + 1e-9, &a);
    w.gait.At(0.5 * (t0 + tf), &mid);
    w.gait.At(tf - 1e-9, &b);
    ASSERT_EQ(a.kind, PhaseKind::kSingle);
    EXPECT_EQ(a.stance, Other(s.side));
    EXPECT_EQ(a.step, i);
    const Footprint from = w.plan.FootBefore(i, s.side);
    EXPECT_NEAR((a.foot[sw].head<2>() - from.p).norm(), 0, kGeomTolerance);
    EXPECT_NEAR(mid.foot[sw].z(), s.height, kGeomTolerance);
    EXPECT_NEAR((b.foot[sw].head<2>() - s.pose.p).norm(), 0, kGeomTolerance);
    EXPECT_NEAR(b.foot[sw].z(), 0.0, kLandedHeight);
  }
  Reference end;
  w.gait.At(w.gait.end_time() + 1, &end);
  EXPECT_EQ(end.kind, PhaseKind::kStop);
  EXPECT_STREQ(PhaseName(end.kind, end.stance), "stop");
}

TEST(CubicGait, ReplanKeepsTheMotionBeforeTheStep) {
  Walk w;
  MakeWalk(&w);
  Walk old;
  MakeWalk(&old);
  std::vector<PlannedStep> rest(w.plan.steps().begin() + 2,
                                w.plan.steps().end());
  rest[0].pose.p.x() += 0.05;
  ASSERT_TRUE(w.plan.Replan(2, rest));
  w.gait.Replan(w.plan, 2, MeasuredState{});
  const double t_from = w.plan.DoubleStart(2);
  bool moved = false;
  for (double t = 0; t < w.gait.end_time(); t += 0.01) {
    Reference a, b;
    w.gait.At(t, &a);
    old.gait.At(t, &b);
    const double d = (a.com - b.com).norm() + (a.foot[0] - b.foot[0]).norm() +
                     (a.foot[1] - b.foot[1]).norm();
    if (t < t_from) {
      EXPECT_EQ(d, 0.0) << t;
    }
    moved |= d > 0.01;
  }
  EXPECT_TRUE(moved);
}

// The preview generator on a dynamic walk (0.25 m steps, 0.6 s single and
// 0.2 s double support): its ZMP, p = c - c'' z_c / g of the servo's cart,
// stays on the stance sole (shrunk by the stabilizer's margin) in every
// single support, and its rate and acceleration are the derivatives of its
// position (the servo's samples, 1 ms apart).
TEST(PreviewGait, ZmpOnTheStanceFootAndConsistentDerivatives) {
  Footprint feet[2];
  feet[0].p = Eigen::Vector2d(0.0, 0.1);
  feet[1].p = Eigen::Vector2d(0.0, -0.1);
  StepParams sp;
  sp.steps = 6;
  sp.step_length = 0.25;
  sp.ss_time = 0.6;
  sp.ds_time = 0.2;
  const GeneratorParams g;
  const FootstepPlan plan = FootstepPlan::FromParams(sp, feet, g.walk_start());
  GeneratorStart s;
  s.com = Eigen::Vector2d(0.04, 0.0);
  s.com_height = kComHeight;
  s.dt = kDt;
  std::string why;
  std::unique_ptr<PatternGenerator> gen = MakeGenerator("preview", g, &why);
  ASSERT_NE(gen, nullptr) << why;
  gen->Plan(plan, s);
  Reference prev, r;
  int single = 0;
  double worst_margin = 1e9;
  for (int k = 0; k * kDt < gen->end_time(); ++k) {
    prev = r;
    gen->Sample(k * kDt, &r);
    if (k > 0) {
      // the cart's sampled state: c(k) - c(k-1) = dt (v(k) + v(k-1)) / 2 up
      // to the jerk's dt^3 term
      EXPECT_NEAR(
          ((r.com - prev.com) / kDt - 0.5 * (r.com_vel + prev.com_vel)).norm(),
          0.0, kPreviewDerivative)
          << k;
      EXPECT_NEAR(
          ((r.com_vel - prev.com_vel) / kDt - 0.5 * (r.com_acc + prev.com_acc))
              .norm(),
          0.0, kPreviewDerivative)
          << k;
    }
    EXPECT_NEAR((r.zmp - (r.com - r.com_acc * kComHeight / kGravity)).norm(),
                0.0, kPreviewCartTable);
    if (!r.single_support()) continue;
    ++single;
    worst_margin = std::min(worst_margin, StanceSoleMargin(r, g.foot_centre_x));
  }
  EXPECT_GE(single, 7 * 600 - 7);
  EXPECT_GE(worst_margin, 0.0);
}

TEST(PatternGenerator, Names) {
  std::string why;
  EXPECT_NE(MakeGenerator("cubic", GeneratorParams{}, &why), nullptr);
  EXPECT_NE(MakeGenerator("preview", GeneratorParams{}, &why), nullptr);
  EXPECT_EQ(MakeGenerator("linear", GeneratorParams{}, &why), nullptr);
  EXPECT_NE(why.find("'linear'"), std::string::npos);
}

// --- the state machine, on forces made up by the test ----------------------

// an event is seen at the first control step after it [s]
constexpr double kEventTolerance = 1.5 * kDt;
constexpr double kLoaded = 400, kAir = 0;  // foot normal forces [N]

// runs the state machine to t_end; `touchdown` is when the swing foot of
// step 0 lands (it leaves at lift-off)
struct StateRun {
  double plan_time = 0;
  double single_end = 0;  // the state's end of the first single support
  int landings = 0;       // control steps that reported a landed step
  int landed = -1;        // the step they reported
  double landed_at = 0;   // when
};

StateRun RunTo(WalkStateMachine* fsm, const FootstepPlan& plan,
               double touchdown, double t_end) {
  StateRun out;
  const int sw = Index(plan.step(0).side);
  bool was_single = false;
  for (int k = 0; k * kDt < t_end; ++k) {
    const double t = k * kDt;
    double fz[2] = {kLoaded, kLoaded};
    if (t >= plan.SingleStart(0) && t < touchdown) fz[sw] = kAir;
    out.plan_time = fsm->Step(t, fz);
    if (fsm->landed_step() >= 0) {
      ++out.landings;
      out.landed = fsm->landed_step();
      out.landed_at = t;
    }
    if (was_single && !fsm->single_support() && out.single_end == 0) {
      out.single_end = t;
    }
    was_single = fsm->single_support();
  }
  return out;
}

TEST(WalkStateMachine, EarlyTouchdownEndsSingleSupport) {
  Walk w;
  MakeWalk(&w);
  WalkStateMachine fsm;
  fsm.Reset(&w.plan, TouchdownParams{});
  const double end = w.plan.SingleEnd(0);
  const StateRun r = RunTo(&fsm, w.plan, end - 0.05, end + 0.1);
  EXPECT_NEAR(r.single_end, end - 0.05, kEventTolerance);
  EXPECT_EQ(fsm.state(), PhaseKind::kDouble);
  EXPECT_EQ(fsm.step(), 1);
  EXPECT_EQ(fsm.early_touchdowns(), 1);
  EXPECT_NEAR(fsm.last_touchdown_offset(), -0.05, kEventTolerance);
  // step 0's landing is reported once, at the touchdown (the walk replans
  // the footsteps from it)
  EXPECT_EQ(r.landings, 1);
  EXPECT_EQ(r.landed, 0);
  EXPECT_NEAR(r.landed_at, end - 0.05, kEventTolerance);
  // the plan runs on the clock
  EXPECT_EQ(fsm.delay(), 0.0);
  EXPECT_NEAR(r.plan_time, end + 0.1, kEventTolerance);
}

TEST(WalkStateMachine, LateTouchdownHoldsThePlan) {
  Walk w;
  MakeWalk(&w);
  WalkStateMachine fsm;
  fsm.Reset(&w.plan, TouchdownParams{});
  const double end = w.plan.SingleEnd(0);
  const StateRun r = RunTo(&fsm, w.plan, end + 0.1, end + 0.2);
  EXPECT_NEAR(r.single_end, end + 0.1, kEventTolerance);
  EXPECT_EQ(fsm.late_touchdowns(), 1);
  EXPECT_EQ(fsm.missed_touchdowns(), 0);
  EXPECT_EQ(r.landings, 1);
  EXPECT_NEAR(r.landed_at, end + 0.1, kEventTolerance);
  // the plan waited 0.1 s at the end of the swing
  EXPECT_NEAR(fsm.delay(), 0.1, kEventTolerance);
  EXPECT_NEAR(r.plan_time, end + 0.1, kEventTolerance);
}

TEST(WalkStateMachine, NoTouchdownWaitsAtMostMaxLate) {
  Walk w;
  MakeWalk(&w);
  WalkStateMachine fsm;
  TouchdownParams p;
  p.max_late = 0.2;
  fsm.Reset(&w.plan, p);
  const double end = w.plan.SingleEnd(0);
  const StateRun r = RunTo(&fsm, w.plan, 1e9, end + 0.5);
  EXPECT_EQ(fsm.missed_touchdowns(), 1);
  // given up, not landed: nothing to replan from
  EXPECT_EQ(r.landings, 0);
  EXPECT_NEAR(fsm.delay(), 0.2, kEventTolerance);
}

TEST(WalkStateMachine, LoadBeforeMidSwingIsNoTouchdown) {
  Walk w;
  MakeWalk(&w);
  WalkStateMachine fsm;
  fsm.Reset(&w.plan, TouchdownParams{});
  // the swing foot is loaded again a quarter into the swing (a stumble):
  // not a touchdown before min_swing, one at once after it
  const double t0 = w.plan.SingleStart(0), ss = w.plan.step(0).ss_time;
  const StateRun r = RunTo(&fsm, w.plan, t0 + 0.25 * ss, t0 + ss);
  EXPECT_NEAR(r.single_end, t0 + TouchdownParams{}.min_swing * ss,
              kEventTolerance);
}

// --- the stabilizer's saturation terms, on made-up measurements -----------

// the same arithmetic in both stabilizers, one adds a product: rounding [m]
constexpr double kStabRounding = 1e-12;
// the measured COM moved sideways in one control step: its rate (low-passed
// over 10 ms) puts the capture-point command about 65 times as far aside:
// 2 mm gives 0.13 m, past the sole's 6 cm (0.08 m less the 2 cm margin);
// 1 cm gives 0.65 m; 0.1 mm gives 7 mm, inside [m]
constexpr double kOutside = 0.002, kFarOff = 0.01, kInside = 1e-4;

// one Update of two stabilizers alike but for the excess gains
struct StabPair {
  Stabilizer with, without;
};

void StepPair(StabPair* p, const StabilizerGains& g,
              const Eigen::Vector2d& moved) {
  StabilizerGains off = g;
  off.com_excess_gain = 0;
  off.waist_excess_gain = 0;
  p->with.Configure(g, SoleGeometry{});
  p->without.Configure(off, SoleGeometry{});
  const double omega = std::sqrt(kGravity / kComHeight);
  const Eigen::Vector2d com(0.04, 0.1);  // over the left sole's centre
  p->with.Reset(omega, com);
  p->without.Reset(omega, com);
  Reference ref;
  ref.kind = PhaseKind::kSingle;
  ref.stance = Side::kLeft;
  ref.com = com;
  ref.zmp = com;
  ref.foot[0] = Eigen::Vector3d(0.0, 0.1, 0.0);
  ref.foot[1] = Eigen::Vector3d(0.1, -0.1, 0.05);
  Support sup;
  sup.single = true;
  sup.stance = Side::kLeft;
  p->with.Update(kDt, com + moved, 0.0, ref, sup);
  p->without.Update(kDt, com + moved, 0.0, ref, sup);
}

// the capture-point command beyond the sole (the ankle saturated) moves
// the COM target and the stance waist roll by their gains
TEST(Stabilizer, SaturationGoesToTheComAndTheWaistRoll) {
  StabilizerGains g;
  g.roll_kp = 0;
  g.com_excess_gain = -0.25;
  g.waist_excess_gain = -5;
  g.waist_limit = 1.0;  // not reached: the gain alone shows
  StabPair p;
  StepPair(&p, g, Eigen::Vector2d(0.0, kOutside));
  const Eigen::Vector2d ex = p.with.zmp_excess();
  // the command is clamped alike; the excess is what the clamp removed
  EXPECT_GT(ex.norm(), kStabRounding);
  EXPECT_EQ(p.with.zmp_dcm(), p.without.zmp_dcm());
  EXPECT_EQ(p.without.zmp_excess(), ex);
  const Eigen::Vector2d d = p.with.com_target() - p.without.com_target();
  EXPECT_NEAR(d.x(), -0.25 * ex.x(), kStabRounding);
  EXPECT_NEAR(d.y(), -0.25 * ex.y(), kStabRounding);
  EXPECT_NEAR(p.with.roll_offset(), -5 * ex.y(), kStabRounding);
  EXPECT_EQ(p.without.roll_offset(), 0.0);
  // the waist roll stays within its limit
  g.waist_limit = 0.1;
  StepPair(&p, g, Eigen::Vector2d(0.0, kFarOff));
  EXPECT_EQ(p.with.roll_offset(), -0.1);
  // a command inside the sole: nothing moves, bit for bit
  g.waist_limit = 1.0;
  StepPair(&p, g, Eigen::Vector2d(0.0, kInside));
  EXPECT_EQ(p.with.zmp_excess(), Eigen::Vector2d::Zero());
  EXPECT_EQ(p.with.com_target(), p.without.com_target());
  EXPECT_EQ(p.with.roll_offset(), 0.0);
}

}  // namespace
}  // namespace kubir::walk
