// Four-bar ball-screw joints (thesis §3.4; docs/ERRATA.md E8): in static holds
// over each joint's range, the screw force F times the moment arm dd/dq
// (virtual work, tau = F dd/dbeta) vs the torque the pin actually delivers to
// the joint (qfrc_constraint on the hinge) and vs the rigid variant's joint
// torque at the same pose. The pelvis is fixed (legs hanging), every other
// joint at 0; the hold forces come from the closed-chain projection and are
// checked to hold (qacc ~ 0) with MuJoCo's own constraint solver.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "analytic/fourbar.h"
#include "compare/closed_chain_id.h"
#include "compare/rigid_variant.h"
#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

// moment arm from the null space of the connect Jacobian vs the cosine-law
// dd/dq: the same geometry, loop closed to 1e-13 m [m]
constexpr double kArmTol = 1e-9;
// the hold holds: the open-loop feed-forward was computed before the soft
// connects' um deflection under load, so the held pose drifts slowly
// (measured <= 9e-5) [1/s^2 or m/s^2]
constexpr double kHoldAccTol = 2e-4;
// the pose moves only by the connects' deflection under load (um at the
// pin, 0.07 m lever) [rad]
constexpr double kHoldDriftTol = 1e-4;
// settling steps of the hold (0.2 s = 100 connect time constants)
constexpr int kSettleSteps = 200;
// F dd/dq - (load of housing and nut along the loop) vs qfrc_constraint:
// exact virtual work in the same model (ideal constraints do no work); left
// is the soft connect's um gap (relative to 1 N m or the torque)
constexpr double kVirtualWorkRelTol = 1e-6;
// F dd/dq vs the rigid variant, which has no housings and nuts (1.05 kg per
// loop): the difference is exactly the weight of this loop's parts along its
// motion plus the hold torque of the parts the distal side carries. Left:
// the residual hold acceleration (kHoldAccTol) times the screw armature
// reflected to the hinge, 1000 kg * (0.05 m)^2 = 2.5 kg m^2, i.e. 5e-4 N m,
// against 1 N m or the held torque (measured 1.2e-5)
constexpr double kRigidExplainedRelTol = 2e-5;
// samples per joint range, kept 5 % inside the range ends
constexpr int kSamples = 9;

std::string KubirXml() { return SourceDir() + "/model/kubir.xml"; }

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() &&
         s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// torque about hinge j that holds the weight of the linkage parts (housings,
// nuts) carried by j's distal body, at the pose in d
double DistalLinkageHold(const mjModel* m, const mjData* d, int j) {
  const int distal = m->jnt_bodyid[j];
  const mjtNum* axis = d->xaxis + 3 * j;
  const mjtNum* anchor = d->xanchor + 3 * j;
  double hold = 0;
  for (int b = 1; b < m->nbody; ++b) {
    const std::string name = mj_id2name(m, mjOBJ_BODY, b);
    if (!EndsWith(name, "_housing") && !EndsWith(name, "_nut")) continue;
    int a = b;
    while (a > 0 && a != distal) a = m->body_parentid[a];
    if (a != distal) continue;
    mjtNum r[3], w[3], t[3];
    mju_sub3(r, d->xipos + 3 * b, anchor);
    mju_scl3(w, m->opt.gravity, m->body_mass[b]);
    mju_cross(t, r, w);
    hold -= mju_dot3(t, axis);
  }
  return hold;
}

TEST(CompareFourbar, StaticHoldsOverTheJointRange) {
  InstallMujocoHandlers();
  const std::string xml = FixedPelvisXml(ReadTextFile(KubirXml()));
  ModelPtr lm =
      LoadModelFromString(xml, "fixed pelvis", SourceDir() + "/model");
  ModelPtr rm = LoadModelFromString(RigidVariantXml(xml), "fixed pelvis rigid",
                                    SourceDir() + "/model");
  mjModel* m = lm.get();
  mjModel* r = rm.get();
  // statics: armature, damping and friction do not enter at rest, but the
  // screw's armature keeps the soft connects from yielding (MUJOCO_NOTES)
  const std::vector<LinkageLoop> loops = FindLinkageLoops(m);
  ASSERT_EQ(loops.size(), 6u);
  std::vector<int> connects, dep_motion, dep_force;
  for (const LinkageLoop& l : loops) {
    connects.push_back(l.eq);
    dep_motion.push_back(m->jnt_dofadr[l.pivot]);
    dep_motion.push_back(m->jnt_dofadr[l.screw]);
    dep_force.push_back(m->jnt_dofadr[l.pivot]);
    dep_force.push_back(m->jnt_dofadr[l.hinge]);
  }
  ClosedChainId motion(m, connects, -1, dep_motion);
  ClosedChainId force(m, connects, -1, dep_force);
  DataPtr ld = MakeData(m), rd = MakeData(r);
  mjData* d = ld.get();
  mjData* e = rd.get();

  for (const LinkageLoop& l : loops) {
    const int hinge_dof = m->jnt_dofadr[l.hinge];
    const int pivot_dof = m->jnt_dofadr[l.pivot];
    const int screw_dof = m->jnt_dofadr[l.screw];
    const int rj = mj_name2id(r, mjOBJ_JOINT, l.joint.c_str());
    const double lo = m->jnt_range[2 * l.hinge],
                 hi = m->jnt_range[2 * l.hinge + 1];
    double worst_vw = 0, worst_rigid = 0, worst_weight = 0, worst_acc = 0,
           worst_explained = 0;
    for (int k = 0; k < kSamples; ++k) {
      const double q = lo + (hi - lo) * (0.05 + 0.9 * k / (kSamples - 1));
      // pose: this joint at q, all else at 0, loops closed, at rest
      mju_copy(d->qpos, m->qpos0, m->nq);
      d->qpos[m->jnt_qposadr[l.hinge]] = q;
      ASSERT_LT(CloseLoops(m, d, loops), 1e-12);
      mju_zero(d->qvel, m->nv);
      mju_zero(d->qacc, m->nv);

      // loop rates per unit hinge rate: dp/dq, dd/dq (null space)
      d->qvel[hinge_dof] = 1;
      motion.CompleteVelocity(m, d);
      const double dp = d->qvel[pivot_dof], dd = d->qvel[screw_dof];
      EXPECT_NEAR(dd, MomentArmAt(l, q), kArmTol) << l.joint << " q " << q;
      mju_zero(d->qvel, m->nv);

      // hold forces (statics: qfrc_inverse = gravity), as motor ctrl
      m->opt.disableflags |= mjDSBL_CONSTRAINT;
      mj_inverse(m, d);
      const Eigen::VectorXd u = force.Project(m, d, d->qfrc_inverse);
      for (int a = 0; a < m->nu; ++a) {
        d->ctrl[a] = u[m->jnt_dofadr[m->actuator_trnid[2 * a]]] /
                     m->actuator_gear[6 * a];
      }
      // with MuJoCo's constraint solver: the soft connects take up the load
      // by a um-sized deflection (time constant 2 dt, critically damped):
      // hold the ctrl until that has settled, then read the pin's torque
      m->opt.disableflags &= ~mjDSBL_CONSTRAINT;
      for (int n = 0; n < kSettleSteps; ++n) mj_step(m, d);
      mj_forward(m, d);
      const double q_held = d->qpos[m->jnt_qposadr[l.hinge]];
      EXPECT_NEAR(q_held, q, kHoldDriftTol) << l.joint;
      double acc = 0;
      for (int v = 0; v < m->nv; ++v)
        acc = std::max(acc, std::fabs(d->qacc[v]));
      EXPECT_LT(acc, kHoldAccTol) << l.joint << " q " << q;
      worst_acc = std::max(worst_acc, acc);
      const double f = d->qfrc_actuator[screw_dof];
      const double tau_screw = f * MomentArmAt(l, q_held);
      const double delivered = d->qfrc_constraint[hinge_dof];
      // weight (and the residual inertia and damping) of housing and nut
      // along the loop's motion: (M qacc + bias - passive) . (dp, dd)/dq
      std::vector<mjtNum> mqacc(m->nv);
      mj_mulM(m, d, mqacc.data(), d->qacc);
      const auto load = [&](int v) {
        return mqacc[v] + d->qfrc_bias[v] - d->qfrc_passive[v];
      };
      const double weight = load(pivot_dof) * dp + load(screw_dof) * dd;
      const double scale = std::max(1.0, std::fabs(delivered));
      const double vw = std::fabs(tau_screw - weight - delivered) / scale;
      EXPECT_LT(vw, kVirtualWorkRelTol) << l.joint << " q " << q;

      // rigid variant at the same pose: the joint torque that holds it
      mju_zero(e->qpos, r->nq);
      for (int j = 0; j < r->njnt; ++j) {
        const int lj =
            mj_name2id(m, mjOBJ_JOINT, mj_id2name(r, mjOBJ_JOINT, j));
        e->qpos[r->jnt_qposadr[j]] = d->qpos[m->jnt_qposadr[lj]];
      }
      mju_zero(e->qvel, r->nv);
      mju_zero(e->qacc, r->nv);
      mj_inverse(r, e);
      const double rigid = e->qfrc_inverse[r->jnt_dofadr[rj]];
      const double carried = DistalLinkageHold(m, d, l.hinge);
      const double explained = std::fabs(tau_screw - rigid - weight - carried) /
                               std::max(1.0, std::fabs(rigid));
      worst_explained = std::max(worst_explained, explained);
      EXPECT_LT(explained, kRigidExplainedRelTol)
          << l.joint << " q " << q << ": F dd/dq " << tau_screw << ", rigid "
          << rigid << ", own parts " << weight << ", carried parts " << carried;
      worst_vw = std::max(worst_vw, vw);
      worst_rigid = std::max(worst_rigid, std::fabs(tau_screw - rigid));
      worst_weight = std::max(worst_weight, std::fabs(weight));
    }
    std::printf(
        "%-18s virtual work worst rel %.2g; F dd/dq - rigid worst %.3f N m; "
        "own-part weight term up to %.3f N m; unexplained %.2g; hold qacc up "
        "to %.2g\n",
        l.joint.c_str(), worst_vw, worst_rigid, worst_weight, worst_explained,
        worst_acc);
  }
}

}  // namespace
}  // namespace kubir
