// Sagittal 7-link tree (eq 3.7, docs/ERRATA.md E11 variant b) vs MuJoCo's
// inverse dynamics of the full KUBIR with the left (support) foot held fixed,
// roll/yaw/arm/head joints locked at 0, and the six leg pitch joints on a
// cubic (eq 5.19) motion. Rigid variant: joint torques; linkage model: screw
// forces vs tau / (dd/dq).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analytic/cubic.h"
#include "analytic/planar_tree.h"
#include "compare/closed_chain_id.h"
#include "compare/rigid_variant.h"
#include "compare/sagittal_map.h"
#include "compare/tolerances.h"
#include "mujoco_fixture.h"
#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

// rigid variant, massless linkage, real linkage masses, lumped linkage
// parts: the reasons are in compare/tolerances.h (shared with `kubir thesis`)
constexpr double kRigidRelTol = tolerance::kSagittalRigidRel;
// tree COMs vs the model's link COMs: same geometry, round-off only [m]
constexpr double kComTol = 1e-12;
// linkage model with massless housings and nuts: exact virtual work
// tau = F dd/dq, so only round-off and the J' qvel difference remain
constexpr double kMasslessLinkageRelTol = 1e-6;
constexpr double kMissingLinkageTorqueTol =
    tolerance::kMissingLinkageTorque;  // [N m]
constexpr double kLumpedLinkageTorqueTol =
    tolerance::kLumpedLinkageTorque;  // [N m]

constexpr double kDuration = 0.5;  // [s] of the cubic motion
constexpr double kSample = 0.01;   // [s] between compared samples

std::string KubirXml() { return SourceDir() + "/model/kubir.xml"; }
std::string ModelDir() { return SourceDir() + "/model"; }

// motor-side effects that eq 3.7 does not model: rotor inertia, damping,
// friction; and no constraint solver (the projection does the loops)
void PureRigidBody(mjModel* m) {
  for (int v = 0; v < m->nv; ++v) {
    m->dof_armature[v] = 0;
    m->dof_damping[v] = 0;
    m->dof_frictionloss[v] = 0;
  }
  m->opt.disableflags |= mjDSBL_CONSTRAINT;
}

// the cubic of each pitch joint, model angles (support left, swing right)
struct Motion {
  std::vector<cubic::Cubic> c;
  Motion() {
    // support ankle, knee, thigh; swing thigh, knee, ankle [rad]
    const double q0[6] = {-0.10, 0.20, -0.10, 0.05, 0.20, -0.05};
    const double qf[6] = {-0.30, 0.60, -0.30, -0.60, 1.10, 0.30};
    for (int i = 0; i < 6; ++i) c.emplace_back(0.0, kDuration, q0[i], qf[i]);
  }
};

// prescribes the motion at time t on d: pitch joints from the cubics, all
// other robot joints 0, the support foot at the given pose
void Prescribe(const mjModel* m, mjData* d, const SagittalMap& map,
               const Motion& motion, double t,
               const std::vector<LinkageLoop>& loops, const BodyPose& foot,
               ClosedChainId* complete) {
  mju_copy(d->qpos, m->qpos0, m->nq);
  mju_zero(d->qvel, m->nv);
  mju_zero(d->qacc, m->nv);
  for (int i = 0; i < 6; ++i) {
    const cubic::Sample s = motion.c[i].At(t);
    const int j = map.joint[i];
    d->qpos[m->jnt_qposadr[j]] = s.pos;
    d->qvel[m->jnt_dofadr[j]] = s.vel;
    d->qacc[m->jnt_dofadr[j]] = s.acc;
  }
  if (!loops.empty()) CloseLoops(m, d, loops);
  PlaceRootForBody(m, d, map.support_foot, foot.pos, foot.mat);
  complete->CompleteVelocity(m, d);
  complete->CompleteAcceleration(m, d);
}

Eigen::VectorXd TreeQ(const mjModel* m, const mjData* d, const SagittalMap& map,
                      int field) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  for (int i = 0; i < 6; ++i) {
    const int j = map.joint[i];
    const double x = field == 0   ? d->qpos[m->jnt_qposadr[j]]
                     : field == 1 ? d->qvel[m->jnt_dofadr[j]]
                                  : d->qacc[m->jnt_dofadr[j]];
    q[i] = map.sign[i] * x + (field == 0 ? map.offset[i] : 0.0);
  }
  return q;
}

class SagittalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    rigid_ = LoadModelFromString(RigidVariantFromFile(KubirXml()), "rigid",
                                 ModelDir());
    PureRigidBody(rigid_.get());
    map_ = MakeSagittalMap(rigid_.get(), "left");
  }
  ModelPtr rigid_;
  SagittalMap map_;
  Motion motion_;
};

TEST_F(SagittalTest, TreeComsMatchTheModel) {
  const mjModel* m = rigid_.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  mj_kinematics(m, d);
  const BodyPose foot = PoseOf(d, map_.support_foot);
  ClosedChainId complete(m, {}, map_.support_foot, {0, 1, 2, 3, 4, 5});
  const planar::Tree tree = SagittalTree(map_, -m->opt.gravity[2]);
  Prescribe(m, d, map_, motion_, 0.3, {}, foot, &complete);
  const Eigen::VectorXd q = TreeQ(m, d, map_, 0);
  for (int l = 0; l < 7; ++l) {
    double mass = 0;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int b = 1; b < m->nbody; ++b) {
      if (map_.body_link[b] != l) continue;
      mass += m->body_mass[b];
      c += m->body_mass[b] *
           Eigen::Vector2d(d->xipos[3 * b], d->xipos[3 * b + 2]);
    }
    c = c / mass - map_.origin;
    EXPECT_LT((tree.ComPosition(q, l) - c).norm(), kComTol) << "link " << l + 1;
  }
}

TEST_F(SagittalTest, RigidVariantJointTorques) {
  const mjModel* m = rigid_.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  mj_kinematics(m, d);
  const BodyPose foot = PoseOf(d, map_.support_foot);
  ClosedChainId id(m, {}, map_.support_foot, {0, 1, 2, 3, 4, 5});
  const planar::Tree tree = SagittalTree(map_, -m->opt.gravity[2]);

  double worst = 0;
  for (double t = 0; t <= kDuration + 1e-9; t += kSample) {
    Prescribe(m, d, map_, motion_, t, {}, foot, &id);
    mj_inverse(m, d);
    const Eigen::VectorXd u = id.Project(m, d, d->qfrc_inverse);
    const Eigen::VectorXd tau = tree.InverseDynamics(
        TreeQ(m, d, map_, 0), TreeQ(m, d, map_, 1), TreeQ(m, d, map_, 2));
    Eigen::VectorXd sim(6), ana(6);
    for (int i = 0; i < 6; ++i) {
      sim[i] = u[m->jnt_dofadr[map_.joint[i]]];
      ana[i] = map_.sign[i] * tau[i];
    }
    const double rel =
        (sim - ana).cwiseAbs().maxCoeff() / ana.cwiseAbs().maxCoeff();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, kRigidRelTol) << "t = " << t << "\nsim " << sim.transpose()
                                 << "\nana " << ana.transpose();
  }
  RecordProperty("worst_rel", std::to_string(worst));
  std::printf("rigid: worst relative torque difference %.3g\n", worst);
}

// screw forces of the linkage model vs tau / (dd/dq) of the rigid tree
double LinkageWorst(mjModel* m, const mjModel* rigid,
                    const SagittalMap& rigid_map, const Motion& motion,
                    bool massless, double rel_tol, double torque_tol) {
  PureRigidBody(m);
  // the same joints by name in the linkage model
  SagittalMap map = rigid_map;
  for (int i = 0; i < 6; ++i) {
    map.joint[i] = mj_name2id(
        m, mjOBJ_JOINT, mj_id2name(rigid, mjOBJ_JOINT, rigid_map.joint[i]));
  }
  map.support_foot = mj_name2id(m, mjOBJ_BODY, "left_foot");
  const std::vector<LinkageLoop> loops = FindLinkageLoops(m);
  if (massless) {
    for (const LinkageLoop& l : loops) {
      for (int b = 0; b < m->nbody; ++b) {
        const int hb = m->jnt_bodyid[l.pivot];
        if (b == hb || m->body_parentid[b] == hb) {
          m->body_mass[b] = 0;
          mju_zero3(m->body_inertia + 3 * b);
        }
      }
    }
  }
  const int foot = mj_name2id(m, mjOBJ_BODY, "left_foot");
  std::vector<int> connects, dep_motion = {0, 1, 2, 3, 4, 5},
                             dep_force = {0, 1, 2, 3, 4, 5};
  for (const LinkageLoop& l : loops) {
    connects.push_back(l.eq);
    dep_motion.push_back(m->jnt_dofadr[l.pivot]);
    dep_motion.push_back(m->jnt_dofadr[l.screw]);
    dep_force.push_back(m->jnt_dofadr[l.pivot]);
    dep_force.push_back(m->jnt_dofadr[l.hinge]);
  }
  // motion: hinges independent; forces: screws independent
  ClosedChainId motion_id(m, connects, foot, dep_motion);
  ClosedChainId force_id(m, connects, foot, dep_force);
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  CloseLoops(m, d, loops);
  const BodyPose foot_pose = PoseOf(d, foot);
  const planar::Tree tree = SagittalTree(map, -m->opt.gravity[2]);

  double worst = 0, worst_torque = 0;
  std::vector<double> peak(loops.size(), 0.0);
  std::vector<std::vector<std::pair<double, double>>> series(loops.size());
  for (double t = 0; t <= kDuration + 1e-9; t += kSample) {
    Prescribe(m, d, map, motion, t, loops, foot_pose, &motion_id);
    mj_inverse(m, d);
    const Eigen::VectorXd u = force_id.Project(m, d, d->qfrc_inverse);
    const Eigen::VectorXd tau = tree.InverseDynamics(
        TreeQ(m, d, map, 0), TreeQ(m, d, map, 1), TreeQ(m, d, map, 2));
    for (size_t k = 0; k < loops.size(); ++k) {
      int i = 0;
      while (i < 6 && map.joint[i] != loops[k].hinge) ++i;
      if (i == 6) continue;
      const double q = HingeAngle(m, d, loops[k]);
      const double f_ana = map.sign[i] * tau[i] / MomentArmAt(loops[k], q);
      const double f_sim = u[m->jnt_dofadr[loops[k].screw]];
      series[k].push_back({f_sim, f_ana});
      worst_torque = std::max(
          worst_torque, std::fabs((f_sim - f_ana) * MomentArmAt(loops[k], q)));
      peak[k] = std::max(peak[k], std::fabs(f_ana));
    }
  }
  for (size_t k = 0; k < loops.size(); ++k) {
    for (const auto& [f_sim, f_ana] : series[k]) {
      const double rel = std::fabs(f_sim - f_ana) / peak[k];
      worst = std::max(worst, rel);
      if (rel_tol > 0) {
        EXPECT_LT(rel, rel_tol) << loops[k].joint << ": sim " << f_sim
                                << " N, ana " << f_ana << " N";
      }
    }
  }
  if (torque_tol > 0) {
    EXPECT_LT(worst_torque, torque_tol);
  }
  std::printf("worst joint-torque equivalent difference %.4g N m\n",
              worst_torque);
  return worst;
}

TEST_F(SagittalTest, MasslessLinkageScrewForces) {
  // massless housings and nuts make the mass matrix singular by construction;
  // the comparison uses inverse dynamics only, which never solves with M
  test::ExpectMujocoWarnings("Inertia matrix is too close to singular");
  ModelPtr m = LoadModel(KubirXml());
  const double worst = LinkageWorst(m.get(), rigid_.get(), map_, motion_, true,
                                    kMasslessLinkageRelTol, 0);
  std::printf("massless linkage: worst relative screw force difference %.3g\n",
              worst);
}

TEST_F(SagittalTest, LinkageScrewForcesWithinLinkageMassEffect) {
  ModelPtr m = LoadModel(KubirXml());
  const double worst = LinkageWorst(m.get(), rigid_.get(), map_, motion_, false,
                                    0, kMissingLinkageTorqueTol);
  std::printf(
      "real linkage masses: worst screw force difference %.3g of peak\n",
      worst);
}

TEST_F(SagittalTest, LinkageScrewForcesWithLumpedLinkageParts) {
  ModelPtr m = LoadModel(KubirXml());
  // the tree with each housing and nut frozen into the link that carries it
  const SagittalMap lumped = MakeSagittalMap(m.get(), "left");
  const double worst = LinkageWorst(m.get(), m.get(), lumped, motion_, false, 0,
                                    kLumpedLinkageTorqueTol);
  std::printf(
      "lumped linkage parts: worst screw force difference %.3g of peak\n",
      worst);
}

}  // namespace
}  // namespace kubir
