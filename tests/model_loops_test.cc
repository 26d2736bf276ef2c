// Four-bar loops: closed at qpos0 and `stand`, closed-form d(beta) and
// dd/dbeta (docs/ERRATA.md E8) against the simulated slide, and a 5 s stand.
#include <gtest/gtest.h>

#include <cmath>

#include "finite_difference.h"
#include "model_test_util.h"
#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/model_stats.h"

namespace kubir {
namespace {

using kubir::testing::CentralDifference;

// issue: every loop closed at qpos0 and `stand`
constexpr double kClosedGap = 1e-6;  // [m]
// issue: largest loop gap while standing under load (solref 2 dt, solimp
// 0.9999)
constexpr double kStandingGap = 50e-6;  // [m]
// issue: closed-form screw length vs the simulated slide
constexpr double kLengthTolerance = 1e-6;  // [m]
// issue: moment arm vs a finite difference of the slide position
constexpr double kArmRelTolerance = 1e-4;
// central-difference step: O(h^2) truncation ~1e-9 relative, far below 1e-4
constexpr double kFdStep = 1e-5;  // [rad]
// pelvis lower than this means the robot fell (stand height ~1.0 m)
constexpr double kFallHeight = 0.8;  // [m]

class LoopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    m_ = LoadModel(testing::ScenePath());
    d_ = MakeData(m_.get());
    loops_ = FindLinkageLoops(m_.get());
    ASSERT_EQ(loops_.size(), 6u);
  }
  ModelPtr m_;
  DataPtr d_;
  std::vector<LinkageLoop> loops_;
};

TEST_F(LoopTest, ClosedAtReferencePoseAndStand) {
  mj_forward(m_.get(), d_.get());
  for (const LinkageLoop& l : loops_) {
    EXPECT_LT(LoopGap(m_.get(), d_.get(), l), kClosedGap)
        << l.joint << " qpos0";
    // the reference pose is the intended geometry: slide = closed-form d
    EXPECT_NEAR(ScrewLength(m_.get(), d_.get(), l), ScrewLengthAt(l, 0.0),
                kLengthTolerance)
        << l.joint;
  }
  ResetToKeyframe(m_.get(), d_.get(), "stand");
  for (const LinkageLoop& l : loops_) {
    EXPECT_LT(LoopGap(m_.get(), d_.get(), l), kClosedGap)
        << l.joint << " stand";
  }
}

TEST_F(LoopTest, ClosedFormLengthAndMomentArmOverTheFullRange) {
  constexpr int kSamples = 25;
  for (const LinkageLoop& l : loops_) {
    const double lo = m_->jnt_range[2 * l.hinge];
    const double hi = m_->jnt_range[2 * l.hinge + 1];
    double worst_len = 0, worst_arm = 0;
    for (int i = 0; i < kSamples; ++i) {
      const double q = lo + (hi - lo) * i / (kSamples - 1);
      auto slide_at = [&](double angle) {
        mj_resetData(m_.get(), d_.get());
        d_->qpos[m_->jnt_qposadr[l.hinge]] = angle;
        EXPECT_LT(CloseLoops(m_.get(), d_.get(), loops_), 1e-12);
        return ScrewLength(m_.get(), d_.get(), l);
      };
      const double d = slide_at(q);
      worst_len = std::max(worst_len, std::fabs(d - ScrewLengthAt(l, q)));
      const double fd = CentralDifference(slide_at, q, kFdStep);
      const double arm = MomentArmAt(l, q);
      worst_arm = std::max(worst_arm, std::fabs(fd - arm) / std::fabs(arm));
    }
    EXPECT_LT(worst_len, kLengthTolerance) << l.joint;
    EXPECT_LT(worst_arm, kArmRelTolerance) << l.joint;
  }
}

TEST_F(LoopTest, StandsFiveSecondsUnderPdHold) {
  ResetToKeyframe(m_.get(), d_.get(), "stand");
  testing::KeyframeHold hold(m_.get(), d_.get());
  double worst_gap = 0, lowest = 1e9;
  const int steps = static_cast<int>(std::lround(5.0 / m_->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    mj_step1(m_.get(), d_.get());
    hold.Apply(m_.get(), d_.get());
    mj_step2(m_.get(), d_.get());
    worst_gap = std::max(worst_gap, MaxLoopGap(m_.get(), d_.get(), loops_));
    lowest = std::min(lowest, d_->qpos[2]);
  }
  EXPECT_NEAR(d_->time, 5.0, 1e-9);
  EXPECT_LT(worst_gap, kStandingGap);
  EXPECT_GT(lowest, kFallHeight);
  EXPECT_EQ(WarningCount(d_.get()), 0);
  RecordProperty("max_loop_gap_m", std::to_string(worst_gap));
}

}  // namespace
}  // namespace kubir
