// D-H forward kinematics of the leg (Table 3.1, docs/ERRATA.md E13) vs
// MuJoCo's sole site for random leg poses and random pelvis poses.
//
// Frame 0 sits at the hip-yaw origin (yaw and roll axes intersect: d1 = 0)
// with z0 = the yaw axis, x0 = pelvis +y, y0 = pelvis -x; then theta1 = yaw,
// theta2 = roll - 90 deg (D-H zero is the leg along x0), theta3..theta6 =
// thigh, knee, ankle pitch, ankle roll, all with sign +1. Frame 6 ends at the
// sole site with x6 = foot -z, y6 = foot +y, z6 = foot +x.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "analytic/dh.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

// the same chain of rigid transforms: round-off only
constexpr double kPositionTol = 1e-9;     // [m]
constexpr double kOrientationTol = 1e-9;  // rotation matrix entries
constexpr int kPoses = 200;               // random poses per leg

// the leg as the model builds it (model/README.md)
dh::LegGeometry ModelLeg() {
  dh::LegGeometry g;
  g.d1 = 0.0;
  g.a2 = 0.04;
  g.a3 = 0.44;
  g.a4 = 0.44;
  g.a5 = 0.0;
  g.a6 = 0.10;
  return g;
}

Eigen::Matrix3d Mat(const mjtNum* m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[3 * i + j];
  return r;
}

TEST(CompareDh, SoleFrameMatchesTable31) {
  InstallMujocoHandlers();
  ModelPtr model = LoadModel(SourceDir() + "/model/kubir.xml");
  const mjModel* m = model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  std::mt19937 rng(20050101);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  Eigen::Matrix3d c0, c6;
  c0 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  c6 << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  const char* joints[6] = {"waist_yaw", "waist_roll",  "thigh",
                           "knee",      "ankle_pitch", "ankle_roll"};
  const double offset[6] = {0, -M_PI / 2, 0, 0, 0, 0};

  for (const std::string side : {"left", "right"}) {
    double worst_p = 0, worst_r = 0;
    const int site = mj_name2id(m, mjOBJ_SITE, (side + "_sole").c_str());
    const int yaw = mj_name2id(m, mjOBJ_JOINT, (side + "_waist_yaw").c_str());
    const int pelvis = mj_name2id(m, mjOBJ_BODY, "pelvis");
    ASSERT_GE(site, 0);
    for (int n = 0; n < kPoses; ++n) {
      mju_copy(d->qpos, m->qpos0, m->nq);
      // random pelvis pose
      for (int i = 0; i < 3; ++i) d->qpos[i] = unit(rng) - 0.5;
      Eigen::Quaterniond q(Eigen::Vector4d(unit(rng) - 0.5, unit(rng) - 0.5,
                                           unit(rng) - 0.5, unit(rng) - 0.5));
      q.normalize();
      d->qpos[3] = q.w();
      d->qpos[4] = q.x();
      d->qpos[5] = q.y();
      d->qpos[6] = q.z();
      // random leg angles within the joint ranges
      dh::Vector6d theta;
      for (int i = 0; i < 6; ++i) {
        const int j =
            mj_name2id(m, mjOBJ_JOINT, (side + "_" + joints[i]).c_str());
        const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
        const double v = lo + (hi - lo) * unit(rng);
        d->qpos[m->jnt_qposadr[j]] = v;
        theta[i] = v + offset[i];
      }
      mj_kinematics(m, d);
      const Eigen::Matrix4d t = dh::LegForward(ModelLeg(), theta);
      const Eigen::Matrix3d rp = Mat(d->xmat + 9 * pelvis);
      const Eigen::Vector3d hip(d->xanchor + 3 * yaw);
      const Eigen::Vector3d p = hip + rp * c0 * t.block<3, 1>(0, 3);
      const Eigen::Matrix3d r = rp * c0 * t.block<3, 3>(0, 0) * c6;
      const Eigen::Vector3d sp(d->site_xpos + 3 * site);
      const Eigen::Matrix3d sr = Mat(d->site_xmat + 9 * site);
      worst_p = std::max(worst_p, (p - sp).norm());
      worst_r = std::max(worst_r, (r - sr).cwiseAbs().maxCoeff());
      EXPECT_LT((p - sp).norm(), kPositionTol) << side << " pose " << n;
      EXPECT_LT((r - sr).cwiseAbs().maxCoeff(), kOrientationTol)
          << side << " pose " << n;
    }
    std::printf("%s leg: position worst %.3g m, orientation worst %.3g\n",
                side.c_str(), worst_p, worst_r);
  }
}

}  // namespace
}  // namespace kubir
