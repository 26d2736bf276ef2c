// The probe's model ZMP comes from the robot's inertial wrench (the body
// forces mj_rnePostConstraint leaves in cfrc_int and cfrc_ext). Held here
// against eq 5.7 term by term: every body's COM acceleration and rate of
// angular momentum (mj_objectAcceleration, mj_objectVelocity), summed by
// zmp::ModelZmp, on KUBIR swaying under a PD hold and pushed at the pelvis.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include "analytic/zmp.h"
#include "model_test_util.h"
#include "sim/balance.h"
#include "sim/handlers.h"
#include "sim/model_stats.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

constexpr int kSteps = 800;           // 0.8 s at 1 ms: settling, sway, push
constexpr double kSwayTorque = 50.0;  // hip roll motor torque of the sway [N m]
constexpr double kPushForce = 120.0;  // sideways push at the pelvis [N]
constexpr double kPushStart = 0.5;    // [s]
constexpr double kPushEnd = 0.6;      // [s]
// the two sums group the same products differently (per tree, then about
// one point, against per body about the ground): round-off of sums of
// ~1e3 N m moments divided by ~900 N, measured below 3e-15 m
constexpr double kRegroupingZmp = 1e-12;   // [m]
constexpr double kRegroupingForce = 1e-9;  // [N], on ~1 000 N
// samples compared: the feet carry at least this share of the weight (the
// keyframe's settling drop has an instant of flight, where fz is ~0)
constexpr double kLeastLoad = 0.5;

// eq 5.7 body by body, the way the probe computed it before the wrench
zmp::Result PerBodyZmp(const mjModel* m, const mjData* d, double ground_z) {
  using Eigen::Map;
  using Eigen::Vector3d;
  using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  std::vector<zmp::BodyState> bodies;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_mass[b] <= 0) continue;
    zmp::BodyState s;
    s.mass = m->body_mass[b];
    s.com = Map<const Vector3d>(d->xipos + 3 * b);
    mjtNum acc[6], vel[6];
    mj_objectAcceleration(m, d, mjOBJ_BODY, b, acc, 0);
    mj_objectVelocity(m, d, mjOBJ_BODY, b, vel, 0);
    s.com_acc =
        Map<const Vector3d>(acc + 3) + Map<const Vector3d>(m->opt.gravity);
    const Map<const RowMat3> R(d->ximat + 9 * b);
    const Eigen::Matrix3d I =
        R * Map<const Vector3d>(m->body_inertia + 3 * b).asDiagonal() *
        R.transpose();
    const Vector3d w = Map<const Vector3d>(vel);
    s.T = I * Map<const Vector3d>(acc) + w.cross(I * w);
    bodies.push_back(s);
  }
  return zmp::ModelZmp(bodies, -m->opt.gravity[2], ground_z);
}

TEST(BalanceWrench, ModelZmpIsEq57BodyByBody) {
  InstallMujocoHandlers();
  testing::SwayingStand robot(kSwayTorque);
  ASSERT_TRUE(robot.found());
  const mjModel* m = robot.m();
  mjData* d = robot.d();
  BalanceProbe probe(m);
  const int pelvis = mj_name2id(m, mjOBJ_BODY, "pelvis");
  ASSERT_GT(pelvis, 0);
  const double total_weight = -m->opt.gravity[2] * mj_getTotalmass(m);
  double worst_zmp = 0, worst_force = 0, zmp_travel = 0;
  int compared = 0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  for (int k = 0; k < kSteps; ++k) {
    robot.Control();
    const bool push = d->time >= kPushStart && d->time < kPushEnd;
    d->xfrc_applied[6 * pelvis + 1] = push ? kPushForce : 0;
    mj_step(m, d);
    mj_forward(m, d);
    BalanceState bal;
    probe.Evaluate(m, d, &bal);  // mj_rnePostConstraint, then the wrench
    const zmp::Result ref = PerBodyZmp(m, d, bal.ground_z);
    worst_force = std::max(worst_force, std::fabs(bal.fz_model - ref.fz));
    // the ZMP is p = moment / fz: undefined in the settling drop's flight
    if (ref.fz < kLeastLoad * total_weight) continue;
    ++compared;
    ASSERT_TRUE(std::isfinite(bal.zmp.x()) && std::isfinite(bal.zmp.y()))
        << "step " << k;
    worst_zmp = std::max(worst_zmp, (bal.zmp - ref.p).cwiseAbs().maxCoeff());
    if (compared == 1) first = ref.p;
    zmp_travel = std::max(zmp_travel, (ref.p - first).norm());
  }
  EXPECT_EQ(WarningCount(d), 0);
  EXPECT_LE(worst_zmp, kRegroupingZmp);
  EXPECT_LE(worst_force, kRegroupingForce);
  // the comparison means something only if the ZMP moved
  EXPECT_GT(zmp_travel, 0.01);
  EXPECT_GT(compared, kSteps / 2);
  std::printf(
      "%d samples: largest difference ZMP %.2e m, fz %.2e N; ZMP travel "
      "%.3f m\n",
      compared, worst_zmp, worst_force, zmp_travel);
}

}  // namespace
}  // namespace kubir
