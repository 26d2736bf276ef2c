// The thesis's figures of chapters 4 and 5: printed, corrected, simulated
// (see thesis_figures.h)
#include "compare/thesis_figures.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "analytic/cubic.h"
#include "analytic/motor_load.h"
#include "analytic/planar_tree.h"
#include "analytic/roll2link.h"
#include "analytic/roll_load.h"
#include "compare/closed_chain_id.h"
#include "compare/rigid_variant.h"
#include "compare/roll2link_rig.h"
#include "compare/roll_load_rig.h"
#include "compare/sagittal_map.h"
#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/mujoco_handles.h"

namespace kubir::thesis {

namespace {

namespace rig = roll2link_rig;

constexpr double kDeg = M_PI / 180;

std::string Num(double v) {
  char b[64];
  const std::to_chars_result r = std::to_chars(b, b + sizeof(b), v);
  return std::string(b, r.ptr);
}

// tree angles q1..q7 of the pose in d (compare_sagittal_test's mapping)
Eigen::VectorXd TreeAngles(const mjModel* m, const mjData* d,
                           const SagittalMap& map,
                           const std::array<int, 6>& joint) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  for (int i = 0; i < 6; ++i) {
    q[i] = map.sign[i] * d->qpos[m->jnt_qposadr[joint[i]]] + map.offset[i];
  }
  return q;
}

// the robot at rest at qpos0 with one joint at q, loops closed, the support
// foot at `foot`
void Pose(const mjModel* m, mjData* d, int joint, double q,
          const std::vector<LinkageLoop>& loops, int foot_body,
          const BodyPose& foot) {
  mju_copy(d->qpos, m->qpos0, m->nq);
  d->qpos[m->jnt_qposadr[joint]] = q;
  if (!loops.empty()) CloseLoops(m, d, loops);
  PlaceRootForBody(m, d, foot_body, foot.pos, foot.mat);
  mju_zero(d->qvel, m->nv);
  mju_zero(d->qacc, m->nv);
}

// eq 5.20 exactly as printed (docs/ERRATA.md E4: link 2, the rotational terms
// and the squares are missing, the conventions mixed)
double PrintedZmp(const roll2link::Params& p, const roll2link::State& s) {
  const double c1 = std::cos(s.q[0]), s1 = std::sin(s.q[0]);
  const double num =
      p.m1 * (-p.lc1 * c1 * s.qd[0] - p.lc1 * s1 * s.qdd[0]) * (p.lc1 * c1);
  const double den =
      p.m1 * (-p.lc1 * s1 * s.qd[1] + p.lc1 * c1 * s.qdd[1] + p.g);
  return p.lc1 * s1 - num / den;
}

}  // namespace

int Table::Col(const std::string& name) const {
  for (size_t i = 0; i < cols.size(); ++i) {
    if (cols[i] == name) return static_cast<int>(i);
  }
  return -1;
}

void Table::WriteCsv(const std::string& path) const {
  std::ofstream out(path);
  for (size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << "\n";
  for (const std::vector<double>& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << Num(r[i]);
    out << "\n";
  }
  out.close();
  if (!out) throw Error("thesis: cannot write '" + path + "'");
}

std::vector<PitchLoad> PitchLoads(int samples) {
  const std::string xml = SourceDir() + "/model/kubir.xml";
  const std::string dir = SourceDir() + "/model";
  // the rigid variant (for the tree and its hold torques) and the linkage
  // model (screw forces); statics, so no constraint solver: the holds come
  // from the closed-chain projection (compare_sagittal_test)
  ModelPtr rigid_model =
      LoadModelFromString(RigidVariantFromFile(xml), "rigid variant", dir);
  ModelPtr link_model = LoadModel(xml);
  mjModel* r = rigid_model.get();
  mjModel* m = link_model.get();
  r->opt.disableflags |= mjDSBL_CONSTRAINT;
  m->opt.disableflags |= mjDSBL_CONSTRAINT;
  const SagittalMap map = MakeSagittalMap(r, "left");
  const planar::Tree tree = SagittalTree(map, -r->opt.gravity[2]);
  // the same tree with each housing and nut frozen into the link that
  // carries it (compare_sagittal_test's lumped tree)
  const SagittalMap lumped_map = MakeSagittalMap(m, "left");
  const planar::Tree lumped = SagittalTree(lumped_map, -m->opt.gravity[2]);
  const std::vector<LinkageLoop> loops = FindLinkageLoops(m);
  std::array<int, 6> link_joint{};
  for (int i = 0; i < 6; ++i) {
    link_joint[i] =
        mj_name2id(m, mjOBJ_JOINT, mj_id2name(r, mjOBJ_JOINT, map.joint[i]));
  }
  const int r_foot = map.support_foot;
  const int m_foot = mj_name2id(m, mjOBJ_BODY, "left_foot");
  std::vector<int> connects, dep = {0, 1, 2, 3, 4, 5};
  for (const LinkageLoop& l : loops) {
    connects.push_back(l.eq);
    dep.push_back(m->jnt_dofadr[l.pivot]);
    dep.push_back(m->jnt_dofadr[l.hinge]);
  }
  ClosedChainId rigid_id(r, {}, r_foot, {0, 1, 2, 3, 4, 5});
  ClosedChainId force_id(m, connects, m_foot, dep);  // screws independent
  DataPtr rd = MakeData(r), md = MakeData(m);
  mj_kinematics(r, rd.get());
  const BodyPose r_pose = PoseOf(rd.get(), r_foot);
  CloseLoops(m, md.get(), loops);
  mj_kinematics(m, md.get());
  const BodyPose m_pose = PoseOf(md.get(), m_foot);
  const Eigen::VectorXd upright = TreeAngles(r, rd.get(), map, map.joint);
  const double g = tree.g();
  const motor_load::ScrewDrive drive;

  struct Want {
    const char *figure, *name;
    double kgf;  // M_i of eq 4.1–4.3 (thesis §4.1)
  };
  const Want want[3] = {
      {"4.4", "ankle", 89}, {"4.5", "knee", 86}, {"4.6", "thigh", 81}};
  std::vector<PitchLoad> out;
  for (int i = 0; i < 3; ++i) {
    PitchLoad pl;
    pl.figure = want[i].figure;
    pl.name = want[i].name;
    pl.thesis_kgf = want[i].kgf;
    pl.joint = mj_id2name(m, mjOBJ_JOINT, link_joint[i]);
    const LinkageLoop* loop = nullptr;
    for (const LinkageLoop& l : loops) {
      if (l.hinge == link_joint[i]) loop = &l;
    }
    if (!loop) throw Error("thesis: no four-bar loop on '" + pl.joint + "'");
    pl.rated = loop->rated_torque;
    // what joint i carries: links i..7 of the tree (the support leg's
    // links below it are on the fixed side)
    Eigen::Vector2d com = Eigen::Vector2d::Zero();
    for (int l = i; l < tree.n(); ++l) {
      pl.carried_kg += tree.link(l).mass;
      com += tree.link(l).mass * tree.ComPosition(upright, l);
    }
    com /= pl.carried_kg;
    // eq 4.1–4.3's lever L_i1: the shank (ankle) and thigh (knee) length,
    // the weight at the next joint up; eq 4.3's L_32 is in Fig 4.3 only:
    // read as the distance from the hip to the carried COM
    const Eigen::Vector2d j0 = tree.JointPosition(upright, i);
    pl.lever = i < 2 ? tree.link(i).length : (com - j0).norm();
    const Eigen::Vector2d dir0 =
        (i < 2 ? tree.JointPosition(upright, i + 1) : com) - j0;
    const double phi0 = std::atan2(dir0.y(), dir0.x()) -
                        upright.head(i + 1).sum();  // along link i+1

    pl.table.cols = {"beta_deg",      "q_deg",           "arm",
                     "carried_kg",    "f_printed",       "f_corrected",
                     "f_sim",         "f_rigid",         "f_lumped",
                     "motor_printed", "motor_corrected", "motor_sim",
                     "rated"};
    const double lo = m->jnt_range[2 * loop->hinge],
                 hi = m->jnt_range[2 * loop->hinge + 1];
    double peak_tree = 0;
    std::vector<double> rigid_diff;
    for (int k = 0; k < samples; ++k) {
      const double q = lo + (hi - lo) * (0.05 + 0.9 * k / (samples - 1));
      // rigid variant: the hold torque at the pose, and the tree's Phi
      Pose(r, rd.get(), map.joint[i], q, {}, r_foot, r_pose);
      mj_inverse(r, rd.get());
      const Eigen::VectorXd u_r =
          rigid_id.Project(r, rd.get(), rd->qfrc_inverse);
      const double tau_rigid = u_r[r->jnt_dofadr[map.joint[i]]];
      const Eigen::VectorXd qt = TreeAngles(r, rd.get(), map, map.joint);
      const double tau_tree = map.sign[i] * tree.Gravity(qt)[i];
      // linkage model: the screw force that holds it
      Pose(m, md.get(), link_joint[i], q, loops, m_foot, m_pose);
      mj_inverse(m, md.get());
      const Eigen::VectorXd u_m =
          force_id.Project(m, md.get(), md->qfrc_inverse);
      const double f_sim = u_m[m->jnt_dofadr[loop->screw]];
      const double tau_lumped =
          lumped_map.sign[i] *
          lumped.Gravity(
              TreeAngles(m, md.get(), lumped_map, lumped_map.joint))[i];
      // eq 4.1–4.3 read with the model's geometry: the thesis's weight at
      // one lever, g restored (kgf), Phi = M g (X_P - X_joint)
      const double phi = qt.head(i + 1).sum() + phi0;
      const double tau_printed =
          map.sign[i] * want[i].kgf * g * pl.lever * std::cos(phi);
      const double arm = MomentArmAt(*loop, q);
      const double f_corr = tau_tree / arm, f_print = tau_printed / arm;
      const double f_lumped = tau_lumped / arm;
      const auto motor = [&](double f) {
        return motor_load::MotorTorque(drive, std::fabs(f));
      };
      pl.table.Add({(loop->beta0 + loop->sign * q) / kDeg, q / kDeg, arm,
                    pl.carried_kg, f_print, f_corr, f_sim, tau_rigid / arm,
                    f_lumped, motor(f_print), motor(f_corr), motor(f_sim),
                    pl.rated});
      peak_tree = std::max(peak_tree, std::fabs(tau_tree));
      rigid_diff.push_back(std::fabs(tau_rigid - tau_tree));
      pl.worst_linkage_nm =
          std::max(pl.worst_linkage_nm, std::fabs((f_sim - f_corr) * arm));
      pl.worst_lumped_nm =
          std::max(pl.worst_lumped_nm, std::fabs((f_sim - f_lumped) * arm));
      pl.worst_printed_nm =
          std::max(pl.worst_printed_nm, std::fabs((f_print - f_sim) * arm));
      pl.peak_ratio_printed =
          std::max(pl.peak_ratio_printed, motor(f_print) / pl.rated);
      pl.peak_ratio_corrected =
          std::max(pl.peak_ratio_corrected, motor(f_corr) / pl.rated);
      pl.peak_ratio_sim = std::max(pl.peak_ratio_sim, motor(f_sim) / pl.rated);
    }
    for (double dtau : rigid_diff) {
      pl.worst_rigid_rel = std::max(pl.worst_rigid_rel, dtau / peak_tree);
    }
    out.push_back(pl);
  }
  return out;
}

RollLoads RollLoadFigures(int samples) {
  const roll_load::Chain c = roll_load::DefaultChain();
  ModelPtr model = LoadModelFromString(RollLoadRigXml(c), "roll load rig");
  const mjModel* m = model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  RollLoads out;
  // the actuator's holding torque at theta (statics: qfrc_inverse)
  const auto hold = [&](const Eigen::Vector4d& th) {
    for (int i = 0; i < 4; ++i) d->qpos[i] = th[i];
    mju_zero(d->qvel, 4);
    mju_zero(d->qacc, 4);
    mj_inverse(m, d);
    return Eigen::Vector4d(d->qfrc_inverse[0], d->qfrc_inverse[1],
                           d->qfrc_inverse[2], d->qfrc_inverse[3]);
  };
  const double hi[4] = {7 * kDeg, 7 * kDeg, 9 * kDeg, 9 * kDeg};
  const auto compare = [&](const Eigen::Vector4d& th, Eigen::Vector4d* sim,
                           Eigen::Vector4d* tru, Eigen::Vector4d* printed) {
    *sim = hold(th);
    // roll_load.h: tau is gravity's moment, the actuator holds with -tau
    *tru = -roll_load::GravityLoad(c, th);
    *printed = -roll_load::PrintedLoad(c, th);
    const double scale = std::max(1.0, tru->cwiseAbs().maxCoeff());
    out.worst_true_rel = std::max(out.worst_true_rel,
                                  (*sim - *tru).cwiseAbs().maxCoeff() / scale);
    out.worst_printed =
        out.worst_printed.cwiseMax((*printed - *sim).cwiseAbs());
  };
  out.table.cols = {"s",          "theta1_deg", "theta2_deg", "theta3_deg",
                    "theta4_deg", "printed1",   "printed2",   "printed3",
                    "printed4",   "true1",      "true2",      "true3",
                    "true4",      "sim1",       "sim2",       "sim3",
                    "sim4"};
  for (int k = 0; k < samples; ++k) {
    const double s = static_cast<double>(k) / (samples - 1);
    const Eigen::Vector4d th(hi[0] * s, hi[1] * s, hi[2] * s, hi[3] * s);
    Eigen::Vector4d sim, tru, printed;
    compare(th, &sim, &tru, &printed);
    std::vector<double> row = {s};
    for (int i = 0; i < 4; ++i) row.push_back(th[i] / kDeg);
    for (const Eigen::Vector4d* v : {&printed, &tru, &sim}) {
      for (int i = 0; i < 4; ++i) row.push_back((*v)[i]);
    }
    out.table.Add(row);
  }
  // the whole ranges (compare_roll_load_test's grid): the peaks
  constexpr int kSteps = 4;
  for (int n = 0; n < 625; ++n) {
    Eigen::Vector4d th;
    for (int i = 0, k = n; i < 4; ++i, k /= kSteps + 1) {
      th[i] = hi[i] * (k % (kSteps + 1)) / kSteps;
    }
    Eigen::Vector4d sim, tru, printed;
    compare(th, &sim, &tru, &printed);
    out.peak_true = out.peak_true.cwiseMax(tru.cwiseAbs());
    out.peak_printed = out.peak_printed.cwiseMax(printed.cwiseAbs());
    ++out.grid_poses;
  }
  return out;
}

Roll2LinkFigure Roll2LinkFigures(const std::string& convention) {
  Roll2LinkFigure out;
  out.convention = convention;
  const roll2link::Convention c =
      convention == "H" ? roll2link::Convention::kH : roll2link::Convention::kV;
  const double offset = rig::ModelOffset(c);
  ModelPtr model = LoadModel(rig::ModelPath());
  const mjModel* m = model.get();
  DataPtr inv = MakeData(m), fwd = MakeData(m);
  mjData* d = inv.get();
  mjData* e = fwd.get();
  const roll2link::Params p = rig::RigParams();
  out.table.cols = {"t",           "tau1",       "tau2",        "tau1_id",
                    "tau2_id",     "tau1_fwd",   "tau2_fwd",    "tau1_on_sim",
                    "tau2_on_sim", "theta1_sim", "theta1d_sim", "theta1dd_sim",
                    "zmp",         "zmp_sim",    "zmp_printed"};
  e->qpos[0] = offset;
  const int every =
      static_cast<int>(std::lround(rig::kSample / m->opt.timestep));
  const int steps =
      static_cast<int>(std::lround(rig::kDuration / m->opt.timestep));
  for (int k = 0; k <= steps; ++k) {
    // forward run: feed-forward + PD on the prescribed cubic
    mj_step1(m, e);
    // the step's nominal time (e->time adds up round-off: 1 s + 7e-16 would
    // already hold the cubic's end)
    const double t = k * m->opt.timestep;
    const roll2link::State want = rig::Trajectory(-10 * kDeg, t);
    const Eigen::Vector2d ff = roll2link::InverseDynamics(p, c, want);
    roll2link::State sim;
    sim.q << e->qpos[0] - offset, e->qpos[1];
    sim.qd << e->qvel[0], e->qvel[1];
    for (int i = 0; i < 2; ++i) {
      e->ctrl[i] = ff[i] + rig::kKp * (want.q[i] - sim.q[i]) +
                   rig::kKd * (want.qd[i] - sim.qd[i]);
    }
    out.worst_track =
        std::max(out.worst_track, (want.q - sim.q).cwiseAbs().maxCoeff());
    mj_step2(m, e);  // qacc of the state above, then integrates
    if (k % every != 0) continue;
    sim.qdd << e->qacc[0], e->qacc[1];
    const Eigen::Vector2d on_sim = roll2link::InverseDynamics(p, c, sim);
    const Eigen::Vector2d act(e->actuator_force[0], e->actuator_force[1]);
    out.worst_fwd_rel =
        std::max(out.worst_fwd_rel,
                 (act - on_sim).cwiseAbs().maxCoeff() / on_sim.norm());
    // inverse dynamics of the prescribed motion, and the base ZMP
    d->qpos[0] = want.q[0] + offset;
    d->qpos[1] = want.q[1];
    for (int i = 0; i < 2; ++i) {
      d->qvel[i] = want.qd[i];
      d->qacc[i] = want.qdd[i];
    }
    mj_inverse(m, d);
    const Eigen::Vector2d id(d->qfrc_inverse[0], d->qfrc_inverse[1]);
    out.worst_id_rel =
        std::max(out.worst_id_rel, (id - ff).cwiseAbs().maxCoeff() / ff.norm());
    mj_rnePostConstraint(m, d);
    double zmp_sim = 0, fz = 0;
    rig::BaseZmp(m, d, &zmp_sim, &fz);
    const double zmp = roll2link::Zmp(p, c, want).p.y();
    const double zmp_printed = PrintedZmp(p, want);
    out.worst_zmp = std::max(out.worst_zmp, std::fabs(zmp_sim - zmp));
    out.worst_zmp_printed =
        std::max(out.worst_zmp_printed, std::fabs(zmp_printed - zmp_sim));
    out.table.Add({t, ff[0], ff[1], id[0], id[1], act[0], act[1], on_sim[0],
                   on_sim[1], sim.q[0], sim.qd[0], sim.qdd[0], zmp, zmp_sim,
                   zmp_printed});
  }
  if (WarningCount(e) > 0 || WarningCount(d) > 0) {
    throw Error("thesis: MuJoCo warnings in the two-link benchmark (" +
                convention + ")");
  }
  return out;
}

CubicFigure CubicFigures(const Roll2LinkFigure& tracked) {
  CubicFigure out;
  const double theta0 = 0, theta1 = 10;  // [deg]
  const cubic::Cubic general(0, rig::kDuration, theta0, theta1);
  out.table.cols = {"t",           "pos_printed", "pos",     "pos_sim",
                    "vel_printed", "vel",         "vel_sim", "acc_printed",
                    "acc",         "acc_sim"};
  const Table& t = tracked.table;
  const int cq = t.Col("theta1_sim"), cqd = t.Col("theta1d_sim"),
            cqdd = t.Col("theta1dd_sim");
  for (size_t k = 0; k < t.rows.size(); ++k) {
    const std::vector<double>& r = t.rows[k];
    // the sample's nominal time (the run's clock differs by round-off, and
    // the general form holds its end value from t_f on)
    const double s = std::min(k * rig::kSample, rig::kDuration);
    // eq 5.19 as printed (t_f = 1 s): theta0 + 3 D t^2 - 2 D t^3
    const double dl = theta1 - theta0;
    const double pp = theta0 + 3 * dl * s * s - 2 * dl * s * s * s;
    const double vp = 6 * dl * s - 6 * dl * s * s;
    const double ap = 6 * dl - 12 * dl * s;
    const cubic::Sample g = general.At(s);
    const double ps = r[cq] / kDeg, vs = r[cqd] / kDeg, as = r[cqdd] / kDeg;
    out.table.Add({s, pp, g.pos, ps, vp, g.vel, vs, ap, g.acc, as});
    out.worst_printed =
        std::max({out.worst_printed, std::fabs(pp - g.pos),
                  std::fabs(vp - g.vel), std::fabs(ap - g.acc)});
    out.worst_sim_pos = std::max(out.worst_sim_pos, std::fabs(ps - g.pos));
    out.worst_sim_vel = std::max(out.worst_sim_vel, std::fabs(vs - g.vel));
    out.worst_sim_acc = std::max(out.worst_sim_acc, std::fabs(as - g.acc));
  }
  return out;
}

}  // namespace kubir::thesis
