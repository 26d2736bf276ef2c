// Roll-joint load (thesis §4.2, Fig 4.7; docs/ERRATA.md E12): static holds of
// the 4-link frontal chain over the thesis's angle ranges (theta1, theta2 in
// 0–7 deg, theta3, theta4 in 0–9 deg) in MuJoCo, on a rig generated from
// roll_load::DefaultChain(); simulated hold torques vs the true moment
// balance (tight) and vs the printed one-lever-per-mass form (reported).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic/roll_load.h"
#include "compare/roll_load_rig.h"
#include "compare/tolerances.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

// the same statics two ways (compare/tolerances.h)
constexpr double kTrueRelTol = tolerance::kRollLoadTrueRel;
// the ctrl that holds: qacc of a static balance with a 4x4 M, round-off
constexpr double kHoldAccTol = 1e-9;  // [rad/s^2]
constexpr int kSteps = 4;             // grid steps per angle (5^4 poses)
constexpr double kDeg = M_PI / 180;

TEST(CompareRollLoad, StaticHoldsOverTheThesisRanges) {
  InstallMujocoHandlers();
  const roll_load::Chain c = roll_load::DefaultChain();
  ModelPtr model = LoadModelFromString(RollLoadRigXml(c), "roll load rig");
  const mjModel* m = model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  Eigen::Vector4d worst_printed = Eigen::Vector4d::Zero();
  Eigen::Vector4d at_true = Eigen::Vector4d::Zero();
  double worst_true = 0;
  const double hi[4] = {7 * kDeg, 7 * kDeg, 9 * kDeg, 9 * kDeg};
  for (int n = 0; n < 625; ++n) {
    Eigen::Vector4d th;
    for (int i = 0, k = n; i < 4; ++i, k /= kSteps + 1) {
      th[i] = hi[i] * (k % (kSteps + 1)) / kSteps;
    }
    for (int i = 0; i < 4; ++i) d->qpos[i] = th[i];
    mju_zero(d->qvel, 4);
    mju_zero(d->qacc, 4);
    mj_inverse(m, d);
    // the actuator holds with -tau (roll_load.h)
    const Eigen::Vector4d sim(-d->qfrc_inverse[0], -d->qfrc_inverse[1],
                              -d->qfrc_inverse[2], -d->qfrc_inverse[3]);
    const Eigen::Vector4d tau = roll_load::GravityLoad(c, th);
    const Eigen::Vector4d printed = roll_load::PrintedLoad(c, th);
    const double scale = std::max(1.0, tau.cwiseAbs().maxCoeff());
    const double rel = (sim - tau).cwiseAbs().maxCoeff() / scale;
    worst_true = std::max(worst_true, rel);
    EXPECT_LT(rel, kTrueRelTol) << th.transpose() / kDeg;
    for (int i = 0; i < 4; ++i) {
      const double diff = std::fabs(printed[i] - sim[i]);
      if (diff > worst_printed[i]) {
        worst_printed[i] = diff;
        at_true[i] = sim[i];
      }
    }
    // the hold holds
    for (int i = 0; i < 4; ++i) d->ctrl[i] = d->qfrc_inverse[i];
    mj_forward(m, d);
    for (int i = 0; i < 4; ++i) EXPECT_LT(std::fabs(d->qacc[i]), kHoldAccTol);
  }
  std::printf("true moment balance: worst relative difference %.3g\n",
              worst_true);
  for (int i = 0; i < 4; ++i) {
    // reported, not asserted: the printed form drops the outboard levers
    std::printf(
        "tau%d printed - simulated: up to %.3f N m (simulated %.3f N m "
        "there)\n",
        i + 1, worst_printed[i], at_true[i]);
    RecordProperty("printed_minus_sim_tau" + std::to_string(i + 1),
                   std::to_string(worst_printed[i]));
  }
}

}  // namespace
}  // namespace kubir
