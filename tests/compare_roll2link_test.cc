// Two-link roll benchmark (thesis §5, eq 5.14–5.17 and 5.7; thesis §5.3) vs
// MuJoCo on model/bench/roll2link.xml: inverse dynamics of the prescribed
// cubic (eq 5.19), a forward simulation that tracks it, and the ZMP from the
// reaction at the fixed ankle; conventions H and V; the thesis's case
// (theta2: 0 -> -10 deg, I2 idle) and one that exercises I2 (0 -> +10 deg).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic/roll2link.h"
#include "compare/roll2link_rig.h"
#include "compare/tolerances.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

using roll2link::Convention;
using roll2link::kDeg;

// inverse dynamics, forward tracking and ZMP: round-off only (the reasons
// are in compare/tolerances.h, shared with `kubir thesis`)
constexpr double kInverseRelTol = tolerance::kRoll2LinkInverseRel;
constexpr double kForwardRelTol = tolerance::kRoll2LinkForwardRel;
constexpr double kZmpTol = tolerance::kRoll2LinkZmp;  // [m]
// the model's masses and inertias are Table 5.1's to the digits written
constexpr double kParamTol = 1e-12;

using roll2link_rig::BaseZmp;
using roll2link_rig::kDuration;
using roll2link_rig::kSample;
using roll2link_rig::ModelOffset;

std::string BenchPath() { return roll2link_rig::ModelPath(); }

struct Case {
  const char* name;
  Convention convention;
  double theta2_final;
};

const Case kCases[] = {
    {"H, thesis (theta2 -> -10 deg)", Convention::kH, -10 * kDeg},
    {"V, thesis (theta2 -> -10 deg)", Convention::kV, -10 * kDeg},
    {"H, I2 case (theta2 -> +10 deg)", Convention::kH, 10 * kDeg},
    {"V, I2 case (theta2 -> +10 deg)", Convention::kV, 10 * kDeg},
};

roll2link::Params TableParams() { return roll2link_rig::RigParams(); }

// the analytic trajectory state at t (eq 5.19)
roll2link::State Trajectory(const Case& c, double t) {
  return roll2link_rig::Trajectory(c.theta2_final, t);
}

class Roll2LinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    model_ = LoadModel(BenchPath());
  }
  ModelPtr model_;
};

TEST_F(Roll2LinkTest, RigHoldsTable51) {
  const mjModel* m = model_.get();
  const roll2link::Params p = TableParams();
  const int b1 = mj_name2id(m, mjOBJ_BODY, "link1");
  const int b2 = mj_name2id(m, mjOBJ_BODY, "link2");
  EXPECT_NEAR(m->body_mass[b1], p.m1, kParamTol);
  EXPECT_NEAR(m->body_mass[b2], p.m2, kParamTol);
  EXPECT_NEAR(m->body_ipos[3 * b1 + 2], p.lc1, kParamTol);
  EXPECT_NEAR(m->body_ipos[3 * b2 + 2], p.lc2, kParamTol);
  EXPECT_NEAR(m->body_pos[3 * b2 + 2], p.l1, kParamTol);
  EXPECT_NEAR(m->body_pos[3 * b1 + 2], p.h_a, kParamTol);
  // inertia about x (diaginertia keeps the written axes)
  EXPECT_NEAR(m->body_inertia[3 * b1], p.I1com(), kParamTol);
  EXPECT_NEAR(m->body_inertia[3 * b2], p.I2com(), kParamTol);
  EXPECT_NEAR(-m->opt.gravity[2], p.g, kParamTol);
}

TEST_F(Roll2LinkTest, InverseDynamicsAndBaseZmp) {
  const mjModel* m = model_.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  const roll2link::Params p = TableParams();
  for (const Case& c : kCases) {
    double worst_tau = 0, worst_zmp = 0;
    for (int k = 0; k * kSample <= kDuration + 1e-12; ++k) {
      const double t = k * kSample;
      const roll2link::State s = Trajectory(c, t);
      d->qpos[0] = s.q[0] + ModelOffset(c.convention);
      d->qpos[1] = s.q[1];
      for (int i = 0; i < 2; ++i) {
        d->qvel[i] = s.qd[i];
        d->qacc[i] = s.qdd[i];
      }
      mj_inverse(m, d);
      const Eigen::Vector2d tau =
          roll2link::InverseDynamics(p, c.convention, s);
      const Eigen::Vector2d sim(d->qfrc_inverse[0], d->qfrc_inverse[1]);
      const double rel = (sim - tau).cwiseAbs().maxCoeff() / tau.norm();
      worst_tau = std::max(worst_tau, rel);
      EXPECT_LT(rel, kInverseRelTol) << c.name << " t = " << t;

      mj_rnePostConstraint(m, d);
      double y = 0, fz = 0;
      BaseZmp(m, d, &y, &fz);
      const zmp::Result z = roll2link::Zmp(p, c.convention, s);
      worst_zmp = std::max(worst_zmp, std::fabs(y - z.p.y()));
      EXPECT_NEAR(y, z.p.y(), kZmpTol) << c.name << " t = " << t;
      EXPECT_NEAR(fz, z.fz, kInverseRelTol * z.fz) << c.name << " t = " << t;
    }
    std::printf("%s: inverse dynamics worst rel %.3g, ZMP worst %.3g m\n",
                c.name, worst_tau, worst_zmp);
  }
}

TEST_F(Roll2LinkTest, ForwardTrackingActuatorForces) {
  const mjModel* m = model_.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  const roll2link::Params p = TableParams();
  // PD around the analytic feed-forward
  constexpr double kp = roll2link_rig::kKp, kd = roll2link_rig::kKd;
  for (const Case& c : kCases) {
    mj_resetData(m, d);
    d->qpos[0] = ModelOffset(c.convention);
    double worst = 0, worst_track = 0;
    const int steps =
        static_cast<int>(std::lround(kDuration / m->opt.timestep));
    for (int k = 0; k <= steps; ++k) {
      mj_step1(m, d);
      const double t = d->time;
      const roll2link::State want = Trajectory(c, t);
      const Eigen::Vector2d ff =
          roll2link::InverseDynamics(p, c.convention, want);
      roll2link::State sim;
      sim.q << d->qpos[0] - ModelOffset(c.convention), d->qpos[1];
      sim.qd << d->qvel[0], d->qvel[1];
      for (int i = 0; i < 2; ++i) {
        d->ctrl[i] =
            ff[i] + kp * (want.q[i] - sim.q[i]) + kd * (want.qd[i] - sim.qd[i]);
      }
      worst_track =
          std::max(worst_track, (want.q - sim.q).cwiseAbs().maxCoeff());
      mj_step2(m, d);  // qacc of the state above, then integrates
      // every thesis sample (0.005 s)
      if (k % static_cast<int>(std::lround(kSample / m->opt.timestep)) != 0)
        continue;
      sim.qdd << d->qacc[0], d->qacc[1];
      const Eigen::Vector2d tau =
          roll2link::InverseDynamics(p, c.convention, sim);
      const Eigen::Vector2d act(d->actuator_force[0], d->actuator_force[1]);
      const double rel = (act - tau).cwiseAbs().maxCoeff() / tau.norm();
      worst = std::max(worst, rel);
      EXPECT_LT(rel, kForwardRelTol) << c.name << " t = " << t;
    }
    EXPECT_EQ(WarningCount(d), 0);
    std::printf("%s: forward worst rel %.3g (tracking error %.3g rad)\n",
                c.name, worst, worst_track);
  }
}

}  // namespace
}  // namespace kubir
