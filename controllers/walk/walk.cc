// walk: the plugin step of the walk controller (docs/WALKING.md,
// "Structure"). Per control step: the sensors (the ankle F/T sensors' ground
// forces and CoPs, the IMU's orientation: walk_sensors.h), the planner's
// reference (walk_planner.h),
// the stabilizer (stabilizer.h), leg IK (leg_ik.h) -> joint angles -> screw
// lengths (four-bar, eq 3.8), PD on each actuated coordinate plus static
// feed-forward (Jacobian-transpose statics of the ground reaction and each
// joint's distal subtree, through the screw's moment arm), and the landing
// control (a leg-length difference keeps the split of the normal forces on
// plan); the log signals.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "controller.h"
#include "controller_util.h"
#include "drive_plan.h"
#include "landing_control.h"
#include "leg_ik.h"
#include "sim/terrain_geoms.h"
#include "stabilizer.h"
#include "walk_planner.h"
#include "walk_sensors.h"
#include "walk_track.h"

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using kubir::ctl::Coordinate;
using kubir::ctl::Gains;
using kubir::walk::Side;

using kubir::walk::kGravity;
constexpr double kDegToRad = M_PI / 180.0;
// the model's six leg joints per side, base to tip
constexpr const char* kLegJoints[6] = {
    "waist_yaw", "waist_roll", "thigh", "knee", "ankle_pitch", "ankle_roll"};
enum LegJoint { kYaw, kRoll, kThigh, kKnee, kAnklePitch, kAnkleRoll };

class Walk : public kubir::Controller {
 public:
  void Reset(const kubir::ControllerSetup& s) override {
    const mjModel* m = s.m;
    const mjData* d = s.d;
    const kubir::Params& p = *s.params;
    planner_.ReadParams(p);
    dplan_ = kubir::walk::ReadDrivePlanParams(p);
    ReadLegParams(p);
    ReadGains(p, m);
    FindJoints(m, d);
    pelvis_ = kubir::ctl::BodyId(m, "pelvis");
    // what the walk senses the contacts and the pelvis's tilt with
    for (const char* sensor :
         {"left_ankle_force", "left_ankle_torque", "right_ankle_force",
          "right_ankle_torque", "imu_quat"}) {
      kubir::ctl::IdOf(m, mjOBJ_SENSOR, sensor, "sensor");
    }
    const kubir::walk::SoleGeometry sole = SoleBox(m);
    stab_.Configure(bal_, sole);
    for (const Side side : kubir::walk::kSides) {
      sole_site_[kubir::walk::Index(side)] = kubir::ctl::IdOf(
          m, mjOBJ_SITE, std::string(kubir::walk::Name(side)) + "_sole",
          "site");
    }
    // initial footprints, COM and pelvis
    kubir::walk::Footprint feet[2];
    double sole_z = 0;
    for (int i = 0; i < 2; ++i) {
      feet[i] = kubir::walk::SoleAt(d, sole_site_[i]);
      sole_z += 0.5 * d->site_xpos[3 * sole_site_[i] + 2];
    }
    const Vector3d com(d->subtree_com[0], d->subtree_com[1], d->subtree_com[2]);
    const Vector3d pel(d->xpos[3 * pelvis_], d->xpos[3 * pelvis_ + 1],
                       d->xpos[3 * pelvis_ + 2]);
    const double yaw0 = kubir::walk::BodyYaw(d, pelvis_);
    com_offset_ = kubir::walk::RotZ(-yaw0).topLeftCorner<2, 2>() *
                  (com.head<2>() - pel.head<2>());
    kubir::walk::GeneratorStart start;
    start.com = com.head<2>();
    start.com_height = std::max(0.3, com.z() - sole_z);
    start.pelvis_z = pel.z();
    start.sole_z = sole_z;
    start.dt = m->opt.timestep;
    planner_.Start(feet, start, kubir::TerrainBoxesFromModel(m), sole, p);
    // what the drive plan replans from at the first step (PlanWithinDrives)
    params_ = p;
    feet0_[0] = feet[0];
    feet0_[1] = feet[1];
    start0_ = start;
    sole0_ = sole;
    drives_modeled_ = false;
    dscale_ = kubir::walk::TimeScale();
    restarts_seen_ = 0;
    restart_scales_.clear();
    restart_scales_.reserve(kMaxRestartsKept);
    stab_clipped_ = 0;
    // state
    first_ = true;
    stab_.Reset(std::sqrt(kGravity / start.com_height), com.head<2>());
    landing_.Reset();
    phase_ = "start";
    track_.Start(pel.head<2>(), yaw0, 0.5 * (feet[0].yaw + feet[1].yaw));
    RegisterSignals(s.signals);
    // on modeled drives the walk's timing within them is found now, before
    // the run, from what the first step would see (the initial state, the
    // drives at rest): the search poses the plan's configurations in a copy
    // of the initial state
    planned_ = false;
    if (dplan_.enabled && s.context) {
      std::unique_ptr<mjData, void (*)(mjData*)> scratch(mj_makeData(m),
                                                         mj_deleteData);
      if (!scratch) throw kubir::Error("walk: cannot allocate mjData");
      mj_copyData(scratch.get(), m, d);
      PlanWithinDrives(m, scratch.get(), *s.context);
      planned_ = true;
    }
  }

  void Step(const mjModel* m, mjData* d,
            const kubir::StepContext& ctx) override {
    const double dt = ctx.control_period();
    // on modeled drives, before the walk moves: its timing within them
    // (found at Reset when the host gave the step context there)
    if (first_ && dplan_.enabled && !planned_) PlanWithinDrives(m, d, ctx);
    // the feet's forces and CoPs from the ankle F/T sensors
    const kubir::SensorReadings& sensed = ctx.sensors();
    kubir::walk::FeetFromSensors(sensed, kGravity, &feet_);
    ft_sig_[0] = feet_.feet[0].force.z();
    ft_sig_[1] = feet_.feet[1].force.z();
    const kubir::BalanceState& b = feet_;
    const kubir::walk::Reference& gs = PlanStep(d, ctx.time(), b);
    // a new walk from standing (stand_step, the command): its timing too
    if (drives_modeled_ && planner_.restarts() != restarts_seen_) {
      RestartWithinDrives(m, d, ctx);
    }

    // the IMU's orientation: the pelvis's (the imu site's trunk is fixed to
    // it); trunk roll about +x from its z axis (> 0: leans to the right)
    pelvis_rot_ = kubir::walk::QuatRot(sensed.imu.quat);
    trunk_roll_ = std::asin(std::max(-1.0, std::min(1.0, -pelvis_rot_(1, 2))));
    stab_.Update(dt, b.com.head<2>(), trunk_roll_, gs, support_);
    com_ref_[0] = gs.com.x();
    com_ref_[1] = gs.com.y();
    landing_.Update(b, gs, support_, stab_.com_target(), dt);

    SolveLegs(gs);
    for (int i = 0; i < 2; ++i) {
      sole_sig_[i] = d->site_xpos[3 * sole_site_[i] + 2];
      sole_ref_sig_[i] = gs.foot[i].z();
    }
    knee_sig_[0] = q_ref_[0][kKnee];
    knee_sig_[1] = q_ref_[1][kKnee];

    ControlLegs(m, d, b, gs, dt, ctx);
    first_ = false;
    TrackPose(d);
    for (size_t i = 0; i < others_.size(); ++i) {
      d->ctrl[others_[i].actuator] =
          kubir::ctl::Pd(others_[i], d, other_gain_[i], other_ref_[i]);
    }
  }

  const char* Phase() const override { return phase_; }

  void SummaryEntries(std::vector<std::pair<std::string, std::string>>* entries)
      const override {
    planner_.SummaryHead(entries);
    entries->emplace_back("walk_end", track_.Json());
    planner_.SummaryTail(entries);
    if (drives_modeled_) entries->emplace_back("drive_plan", DrivePlanJson());
  }

 private:
  // the planner's step: its input from the robot, the support it answers
  const kubir::walk::Reference& PlanStep(const mjData* d, double t,
                                         const kubir::BalanceState& b) {
    // the planner: state machine, replans, the reference at its plan time
    kubir::walk::PlannerInput in;
    in.t = t;
    in.fz[0] = b.feet[0].force.z();
    in.fz[1] = b.feet[1].force.z();
    for (int i = 0; i < 2; ++i)
      in.sole[i] = kubir::walk::SoleAt(d, sole_site_[i]);
    in.com = b.com.head<2>();
    in.cop = b.cop;
    const kubir::walk::Reference& gs = planner_.Update(in, &stab_);
    const kubir::walk::WalkStateMachine& fsm = planner_.state();
    support_ = fsm.support();
    phase_ = fsm.name();
    support_sig_ = support_.single ? kubir::walk::Index(support_.stance) : -1;
    return gs;
  }

  // the joint targets q_ref_ of both legs for reference gs
  void SolveLegs(const kubir::walk::Reference& gs) {
    // pelvis target: the COM target (the stabilizer's, or the generator's
    // with the loop off) - COM offset
    const Eigen::Matrix3d rz = kubir::walk::RotZ(gs.yaw);
    const Vector3d pelvis = PelvisFor(stab_.com_target(), gs, rz);

    // leg inverse kinematics, then the balance offsets on the stance leg(s)
    // measured pelvis tilt (roll, pitch) with the planned heading: the swing
    // foot is placed in the world, not where a tilted pelvis would carry it
    const Eigen::Matrix3d tilt = kubir::walk::Tilt(pelvis_rot_);
    for (const Side side : kubir::walk::kSides) {
      const int i = kubir::walk::Index(side);
      const bool swing = gs.support().IsSwing(side) && tilt_comp_;
      Vector3d local = rz.transpose() * (gs.foot[i] - pelvis);
      if (swing) local = tilt.transpose() * local;
      if (swing) local.z() -= land_depth_ * gs.swing_s * gs.swing_s;
      // a late touchdown with step adjustment on: the sole goes on down
      // (step_adjust.late_descent) until the foot finds the floor (the
      // reference is held at the swing's end, already double support)
      if (planner_.late_descent_on() && support_.IsSwing(side)) {
        local.z() -= planner_.late_drop();
      }
      // foot-force control: + dz_diff raises the left sole
      local.z() += 0.5 * kubir::walk::LateralSign(side) * landing_.dz_diff();
      double* q = q_ref_[i].data();
      SolveLeg(gs, rz, side, local, q);
      if (bal_.enabled && support_.IsStance(side)) {
        q[kRoll] += stab_.roll_offset();
      }
    }
  }

  // the pelvis for the COM ground point `com` of reference gs (heading rz)
  Vector3d PelvisFor(const Vector2d& com, const kubir::walk::Reference& gs,
                     const Eigen::Matrix3d& rz) const {
    const Vector2d off = rz.topLeftCorner<2, 2>() * com_offset_;
    return Vector3d(com.x() - off.x(), com.y() - off.y(), gs.pelvis_z);
  }

  // the joint angles q[6] of leg `side` for its sole at `local` (pelvis
  // frame, heading rz); out of reach: LegInverse gives the nearest pose (knee
  // at knee_min_), which is what the joints then track
  void SolveLeg(const kubir::walk::Reference& gs, const Eigen::Matrix3d& rz,
                Side side, const Vector3d& local, double* q) const {
    const int i = kubir::walk::Index(side);
    kubir::walk::LegAngles a;
    kubir::walk::LegInverseOnSurface(
        dims_, side, local, gs.foot_yaw[i] - gs.yaw,
        rz.transpose() * gs.foot_normal[i], &a, knee_min_);
    q[kYaw] = a.yaw;
    q[kRoll] = a.roll;
    q[kThigh] = a.thigh;
    q[kKnee] = a.knee;
    q[kAnklePitch] = a.ankle_pitch;
    q[kAnkleRoll] = a.ankle_roll;
  }

  // PD + static feed-forward on every leg coordinate
  void ControlLegs(const mjModel* m, mjData* d, const kubir::BalanceState& b,
                   const kubir::walk::Reference& gs, double dt,
                   const kubir::StepContext& ctx) {
    bool clipped = false;
    for (const Side side : kubir::walk::kSides) {
      const int i = kubir::walk::Index(side);
      for (int j = 0; j < 6; ++j) {
        const Coordinate& c = leg_[i][j];
        const double qr = q_ref_[i][j];
        const double qd = first_ ? 0.0 : (qr - q_prev_[i][j]) / dt;
        q_prev_[i][j] = qr;
        const bool ankle = j == kAnkleRoll || j == kAnklePitch;
        const Vector2d cop =
            ankle ? stab_.AnkleCop(b, gs, support_, side) : b.feet[i].cop;
        const double tau = ff_gain_ * StaticTorque(m, d, b, side, j, cop);
        const double gear = m->actuator_gear[6 * c.actuator];
        const double arm = c.DxDq(c.q(d));
        const double ff = (c.linkage ? tau / arm : tau) / gear;
        double u = kubir::ctl::PdJoint(c, d, leg_gain_[i][j], qr, qd, ff);
        // the stabilizer's joints (ankles, stance waist roll) on modeled
        // drives: their demand within the drive's range at its speed
        if (drives_modeled_ && (ankle || j == kRoll)) {
          const kubir::DriveLimitsView l = ctx.drive_limits(c.actuator);
          const double cut = std::clamp(u, l.ctrl_min, l.ctrl_max);
          clipped |= cut != u;
          u = cut;
        }
        d->ctrl[c.actuator] = u;
      }
    }
    if (clipped) ++stab_clipped_;
  }

  // leg coordinates, and every other actuator held at its initial angle
  void FindJoints(const mjModel* m, const mjData* d) {
    for (const Side side : kubir::walk::kSides) {
      const int i = kubir::walk::Index(side);
      const std::string pre = std::string(kubir::walk::Name(side)) + "_";
      for (int j = 0; j < 6; ++j) {
        leg_[i][j] = kubir::ctl::FindCoordinate(m, pre + kLegJoints[j]);
        const Coordinate& c = leg_[i][j];
        const double gear = m->actuator_gear[6 * c.actuator];
        const Gains direct = j == kAnkleRoll ? ankle_roll_ : leg_joint_;
        leg_gain_[i][j] =
            c.linkage ? screw_ : Gains{direct.kp / gear, direct.kd / gear};
        leg_body_[i][j] = m->jnt_bodyid[c.joint];
      }
    }
    others_.clear();
    other_gain_.clear();
    other_ref_.clear();
    for (const Coordinate& c : kubir::ctl::AllCoordinates(m)) {
      bool is_leg = false;
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 6; ++j) is_leg |= leg_[i][j].actuator == c.actuator;
      }
      if (is_leg) continue;
      const double gear = m->actuator_gear[6 * c.actuator];
      const bool head = c.name.find("neck") != std::string::npos ||
                        c.name.find("eye") != std::string::npos;
      const Gains g = head ? head_ : arm_;
      others_.push_back(c);
      other_gain_.push_back({g.kp / gear, g.kd / gear});
      other_ref_.push_back(c.x(d));
    }
  }

  // the sole box (foot frame: origin at the ankle) bounds the ZMP
  static kubir::walk::SoleGeometry SoleBox(const mjModel* m) {
    const int sole_geom = kubir::ctl::IdOf(m, mjOBJ_GEOM, "left_sole", "geom");
    kubir::walk::SoleGeometry sole;
    sole.centre_x = m->geom_pos[3 * sole_geom];
    sole.half[0] = m->geom_size[3 * sole_geom];
    sole.half[1] = m->geom_size[3 * sole_geom + 1];
    return sole;
  }

  // the leg's own gait.* and landing.* parameters (the planner reads the rest)
  void ReadLegParams(const kubir::Params& p) {
    landing_.Read(p);
    tilt_comp_ = p.Bool("gait.swing_tilt_compensation", true);
    land_depth_ = p.Double("gait.land_depth", 0.0, 0, 0.02);
    knee_min_ = kDegToRad * p.Double("gait.knee_min_deg", 15, 0, 60);
  }

  // the pelvis position and the unwrapped headings, for summary.json
  void TrackPose(const mjData* d) {
    const double fy[2] = {kubir::walk::SiteYaw(d, sole_site_[0]),
                          kubir::walk::SiteYaw(d, sole_site_[1])};
    track_.Update(Vector2d(d->xpos[3 * pelvis_], d->xpos[3 * pelvis_ + 1]),
                  kubir::walk::BodyYaw(d, pelvis_), fy);
    planner_.LogCommand(d->time);
  }

  void ReadGains(const kubir::Params& p, const mjModel* m) {
    // screw gains in N/m and N s/m at the screw, direct joints in N m/rad
    // (both converted to motor units through the gear)
    const double screw_gear = ScrewGear(m);
    screw_ = {p.Double("gains.screw_kp", 8e5, 0, 1e8) / screw_gear,
              p.Double("gains.screw_kd", 6e4, 0, 1e7) / screw_gear};
    leg_joint_ = {p.Double("gains.leg_kp", 6000, 0, 1e6),
                  p.Double("gains.leg_kd", 300, 0, 1e5)};
    ankle_roll_ = {p.Double("gains.ankle_roll_kp", leg_joint_.kp, 0, 1e6),
                   p.Double("gains.ankle_roll_kd", leg_joint_.kd, 0, 1e5)};
    arm_ = {p.Double("gains.arm_kp", 60, 0, 1e5),
            p.Double("gains.arm_kd", 2, 0, 1e4)};
    head_ = {p.Double("gains.head_kp", 5, 0, 1e4),
             p.Double("gains.head_kd", 0.2, 0, 1e3)};
    ff_gain_ = p.Double("gains.feedforward", 1.0, 0, 1.5);
    bal_ = kubir::walk::ReadStabilizerGains(p);
  }

  static double ScrewGear(const mjModel* m) {
    const Coordinate c = kubir::ctl::FindCoordinate(m, "left_knee");
    return m->actuator_gear[6 * c.actuator];
  }

  // Static joint torque for leg joint j: balances the measured ground
  // reaction on this leg's foot and the gravity of the joint's distal
  // subtree, tau = -axis . sum (r - p) x F.
  double StaticTorque(const mjModel* m, const mjData* d,
                      const kubir::BalanceState& b, Side side, int j,
                      const Vector2d& cop_xy) const {
    const int i = kubir::walk::Index(side);
    const kubir::FootContact& f = b.feet[i];
    if (!f.in_contact) return StaticTorqueAt(m, d, side, j, nullptr, f.force);
    // on the floor z = 0; on terrain the sole's own height (a CoP taken at
    // z = 0 under a foot 0.5 m up misplaces the friction's moment)
    const double cop_z =
        planner_.on_terrain() ? d->site_xpos[3 * sole_site_[i] + 2] : 0.0;
    const Vector3d cop(cop_xy.x(), cop_xy.y(), cop_z);
    return StaticTorqueAt(m, d, side, j, &cop, f.force);
  }

  // the same for a ground force `force` on the foot at `cop` (null: the
  // foot off the ground), in the configuration of d
  double StaticTorqueAt(const mjModel* m, const mjData* d, Side side, int j,
                        const Vector3d* cop, const Vector3d& force) const {
    const int i = kubir::walk::Index(side);
    const Coordinate& c = leg_[i][j];
    const int body = leg_body_[i][j];
    const Vector3d p(d->xanchor + 3 * c.joint);
    const Vector3d axis(d->xaxis + 3 * c.joint);
    Vector3d moment = Vector3d::Zero();
    if (cop) moment += (*cop - p).cross(force);
    const Vector3d com(d->subtree_com + 3 * body);
    const Vector3d weight(0, 0, -m->body_subtreemass[body] * kGravity);
    moment += (com - p).cross(weight);
    return -axis.dot(moment);
  }

  // ---- walking within the drives (drive_plan.h) -----------------------------
  // On modeled drives, at the first step (the drives are asked through the
  // step's context): the smallest time scale whose plan fits the drives,
  // and the walk planned anew with it (nothing has moved yet). With
  // `drives: ideal` nothing happens. The planned configurations are posed
  // in d itself (no second mjData: its arena costs more than the search),
  // which is then put back: its positions and their kinematics recomputed,
  // the same numbers as before.
  void PlanWithinDrives(const mjModel* m, mjData* d,
                        const kubir::StepContext& ctx) {
    if (!ctx.drive_limits(leg_[0][kKnee].actuator).modeled) return;
    drives_modeled_ = true;
    const auto wall0 = std::chrono::steady_clock::now();
    qpos0_.assign(d->qpos, d->qpos + m->nq);
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 6; ++j) {
        ratio_[i][j] = ctx.drive_limits(leg_[i][j].actuator, 0).ratio;
      }
    }
    const std::vector<kubir::TerrainBox> ground =
        kubir::TerrainBoxesFromModel(m);
    dscale_ = kubir::walk::FindTimeScale(
        [&](double s) {
          planner_.SetTimeScale(s);
          kubir::walk::GeneratorStart start = start0_;
          start.dt = dplan_.sample;  // the preview servo at the sampling
          planner_.Start(feet0_, start, ground, sole0_, params_);
          return PredictUse(m, d, ctx, s, 0);
        },
        dplan_);
    PutBack(m, d);
    // a step adjustment's move: the swing's speed grows with its length, and
    // a recovery step may use the margin the plan keeps: the longest planned
    // swing may grow by n0 / peak - 1 of it (none where the plan is out; a
    // plan without a swing (standing) says nothing of one: no bound)
    const double share = dscale_.use.worst_speed.speed_use * dplan_.margin;
    const double swing = planner_.LongestSwing();
    max_move_ = !(swing > 0)             ? -1
                : share > 0 && share < 1 ? swing * (1 / share - 1)
                                         : 0;
    planner_.LimitAdjustMove(max_move_);
    planner_.SetTimeScale(dscale_.scale);
    planner_.Start(feet0_, start0_, ground, sole0_, params_);
    plan_wall_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
            .count();
    if (!dscale_.feasible) Warn(dscale_, 0);
  }

  // the same for the new walk of a restart at plan time t (stand_step's
  // recovery steps, a command walk from standing), planned again at the
  // scale found, sampled from t on; the walk goes on at that scale
  void RestartWithinDrives(const mjModel* m, mjData* d,
                           const kubir::StepContext& ctx) {
    restarts_seen_ = planner_.restarts();
    const auto wall0 = std::chrono::steady_clock::now();
    qpos0_.assign(d->qpos, d->qpos + m->nq);
    const double t0 = planner_.restart_time();
    const kubir::walk::TimeScale ts = kubir::walk::FindTimeScale(
        [&](double s) {
          planner_.SetTimeScale(s);
          planner_.RedoRestart(s, dplan_.sample);
          return PredictUse(m, d, ctx, s, t0);
        },
        dplan_);
    PutBack(m, d);
    planner_.SetTimeScale(ts.scale);
    planner_.RedoRestart(ts.scale, start0_.dt);
    if (restart_scales_.size() < kMaxRestartsKept) {
      restart_scales_.push_back(ts.scale);
    }
    if (!ts.feasible) Warn(ts, t0);
    plan_wall_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
            .count();
  }

  // d back as it was: its positions (qpos0_), their kinematics recomputed
  void PutBack(const mjModel* m, mjData* d) const {
    std::copy(qpos0_.begin(), qpos0_.end(), d->qpos);
    mj_kinematics(m, d);
    mj_comPos(m, d);
  }

  void Warn(const kubir::walk::TimeScale& ts, double t) const {
    const kubir::walk::EnvelopeUse& w = ts.use.worst;
    std::fprintf(
        stderr,
        "walk: warning: drive_plan: no time scale up to %g fits the "
        "drives (walk from %.2f s); walking at %.2f: %s\n",
        dplan_.s_max, t, ts.scale,
        kubir::walk::DescribeUse(w, ActuatorName(w.actuator), dplan_.margin)
            .c_str());
  }

  // the envelope use of the planner's plan (planned at time scale s) from
  // plan time t0 on: sampled every drive_plan.sample x s (the motion s times
  // slower: as many samples per step at every scale), the leg IK of the
  // planned COM and feet, the screw lengths, their rates by differences,
  // the static feed-forward
  kubir::walk::PlanUse PredictUse(const mjModel* m, mjData* d,
                                  const kubir::StepContext& ctx, double s,
                                  double t0) {
    kubir::walk::PatternGenerator& gen = *planner_.mutable_generator();
    const double h = dplan_.sample * s;
    const int n = static_cast<int>(std::floor((gen.end_time() - t0) / h)) + 1;
    kubir::walk::PlanUse use;
    kubir::walk::Reference r;
    std::array<std::array<double, 6>, 2> q{}, q_prev{}, tau{};
    for (int k = 0; k < n; ++k) {
      const double t = t0 + k * h;
      gen.Sample(t, &r);
      const Eigen::Matrix3d rz = kubir::walk::RotZ(r.yaw);
      const Vector3d pelvis = PelvisFor(r.com, r, rz);
      for (const Side side : kubir::walk::kSides) {
        const int i = kubir::walk::Index(side);
        SolveLeg(r, rz, side, rz.transpose() * (r.foot[i] - pelvis),
                 q[i].data());
      }
      PlannedFeedForward(m, d, r, pelvis, q, &tau);
      for (int i = 0; i < 2 && k > 0; ++i) {
        for (int j = 0; j < 6; ++j) {
          const Coordinate& c = leg_[i][j];
          const double w = kubir::walk::PredictedMotorSpeed(
              c, ratio_[i][j], q_prev[i][j], q[i][j], h);
          use.Add(kubir::walk::SampleUse(ctx.drive_limits(c.actuator, w), w,
                                         tau[i][j], dplan_.margin),
                  6 * i + j, t);
        }
      }
      q_prev = q;
    }
    return use;
  }

  // the motor torque the walk's feed-forward gives at the planned
  // configuration (pelvis, joint angles q) under the planned ground reaction:
  // the robot's weight and the COM's planned acceleration, at the planned
  // ZMP on the stance foot, in double support split between the feet's
  // centres by where the ZMP lies between them
  // (posed in sd)
  void PlannedFeedForward(const mjModel* m, mjData* sd,
                          const kubir::walk::Reference& r,
                          const Vector3d& pelvis,
                          const std::array<std::array<double, 6>, 2>& q,
                          std::array<std::array<double, 6>, 2>* tau) {
    std::copy(qpos0_.begin(), qpos0_.end(), sd->qpos);
    const int root = m->jnt_qposadr[m->body_jntadr[pelvis_]];
    for (int k = 0; k < 3; ++k) sd->qpos[root + k] = pelvis[k];
    sd->qpos[root + 3] = std::cos(0.5 * r.yaw);
    sd->qpos[root + 4] = sd->qpos[root + 5] = 0;
    sd->qpos[root + 6] = std::sin(0.5 * r.yaw);
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 6; ++j) {
        const Coordinate& c = leg_[i][j];
        sd->qpos[c.qadr] = q[i][j];
        if (c.linkage) sd->qpos[c.xadr] = c.XFromQ(q[i][j]);
      }
    }
    mj_kinematics(m, sd);
    mj_comPos(m, sd);
    const double mass = m->body_subtreemass[pelvis_];
    const Vector3d force(mass * r.com_acc.x(), mass * r.com_acc.y(),
                         mass * kGravity);
    double share[2] = {0, 0};
    Vector3d cop[2];
    Vector2d centre[2];
    for (int i = 0; i < 2; ++i) {
      centre[i] = r.foot[i].head<2>() +
                  sole0_.centre_x * Vector2d(std::cos(r.foot_yaw[i]),
                                             std::sin(r.foot_yaw[i]));
    }
    Vector2d at[2] = {r.zmp, r.zmp};
    if (r.single_support()) {
      share[kubir::walk::Index(r.stance)] = 1;
    } else {
      const Vector2d span = centre[1] - centre[0];
      const double a =
          span.squaredNorm() > 0
              ? std::clamp((r.zmp - centre[0]).dot(span) / span.squaredNorm(),
                           0.0, 1.0)
              : 0.5;
      share[0] = 1 - a;
      share[1] = a;
      // each foot's CoP at its centre, both moved so that together they
      // are at the ZMP
      const Vector2d rest = r.zmp - (centre[0] + a * span);
      at[0] = centre[0] + rest;
      at[1] = centre[1] + rest;
    }
    for (const Side side : kubir::walk::kSides) {
      const int i = kubir::walk::Index(side);
      cop[i] = Vector3d(at[i].x(), at[i].y(),
                        planner_.on_terrain() ? r.foot[i].z() : 0.0);
      for (int j = 0; j < 6; ++j) {
        const Coordinate& c = leg_[i][j];
        const double t =
            ff_gain_ * StaticTorqueAt(m, sd, side, j,
                                      share[i] > 0 ? &cop[i] : nullptr,
                                      share[i] * force);
        const double gear = m->actuator_gear[6 * c.actuator];
        const double arm = c.DxDq(q[i][j]);
        (*tau)[i][j] = (c.linkage ? t / arm : t) / gear;
      }
    }
  }

  std::string ActuatorName(int k) const {
    return k >= 0 && k < 12 ? leg_[k / 6][k % 6].name : "none";
  }

  // summary.json's drive_plan record
  std::string DrivePlanJson() const {
    const kubir::walk::EnvelopeUse& w = dscale_.use.worst;
    char buf[1024];
    std::snprintf(
        buf, sizeof buf,
        "{\"scale\": %.4g, \"feasible\": %s, \"speed_only\": %s, "
        "\"margin\": %.3g, \"s_max\": %.3g, \"evaluations\": %d, "
        "\"planning_wall_s\": %.3g, \"limit\": {\"actuator\": \"%s\", "
        "\"bound\": \"%s\", \"plan_time\": %.3f, \"speed_rpm\": %.1f, "
        "\"no_load_rpm\": %.1f, \"speed_share\": %.4g, \"torque\": %.4g, "
        "\"torque_limit\": %.4g, \"torque_share\": %.4g}, "
        "\"step_adjust_max_move\": %.4g, \"stabilizer_clipped_steps\": %d, "
        "\"restarts\": %d, \"restart_scales\": [",
        dscale_.scale, dscale_.feasible ? "true" : "false",
        dscale_.speed_only ? "true" : "false", dplan_.margin, dplan_.s_max,
        dscale_.evaluations, plan_wall_, ActuatorName(w.actuator).c_str(),
        w.torque_bound() ? "torque" : "speed", w.t,
        std::abs(w.speed) * 30 / M_PI, w.no_load_speed * 30 / M_PI,
        w.speed_use * dplan_.margin, w.torque, w.torque_limit,
        w.torque_use * dplan_.margin, max_move_, stab_clipped_, restarts_seen_);
    std::string out = buf;
    for (size_t i = 0; i < restart_scales_.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%.4g", i ? ", " : "",
                    restart_scales_[i]);
      out += buf;
    }
    return out + "]}";
  }

  void RegisterSignals(kubir::Signals* s) {
    if (!s) return;
    const std::pair<const char*, const double*> signals[] = {
        {"zmp_ref_x", &stab_.zmp_ref()[0]},
        {"zmp_ref_y", &stab_.zmp_ref()[1]},
        {"zmp_dcm_x", &stab_.zmp_dcm()[0]},
        {"zmp_dcm_y", &stab_.zmp_dcm()[1]},
        {"zmp_cmd_x", &stab_.zmp_cmd()[0]},
        {"zmp_cmd_y", &stab_.zmp_cmd()[1]},
        {"com_plan_x", &com_ref_[0]},
        {"com_plan_y", &com_ref_[1]},
        {"com_target_x", &stab_.com_target()[0]},
        {"com_target_y", &stab_.com_target()[1]},
        {"waist_roll_off", stab_.roll_offset_ptr()},
        {"trunk_roll", &trunk_roll_},
        {"knee_ref_left", &knee_sig_[0]},
        {"knee_ref_right", &knee_sig_[1]},
        {"support", &support_sig_},
        {"leg_dz_diff", landing_.dz_diff_ptr()},
        {"sole_z_left", &sole_sig_[0]},
        {"sole_z_right", &sole_sig_[1]},
        {"sole_z_ref_left", &sole_ref_sig_[0]},
        {"sole_z_ref_right", &sole_ref_sig_[1]},
        // what the walk senses of the contacts (the F/T sensors')
        {"ft_fz_left", &ft_sig_[0]},
        {"ft_fz_right", &ft_sig_[1]},
        {"ft_cop_x", &feet_.cop[0]},
        {"ft_cop_y", &feet_.cop[1]}};
    for (const auto& [name, value] : signals) s->Add(name, value);
    planner_.RegisterSignals(s);
  }

  kubir::walk::WalkPlanner planner_;
  // the drive plan (drive_plan.h): its parameters, what the walk was planned
  // from at Reset, the positions at the first step (the planned
  // configurations' arms and head), the motor ratios, the scale found
  kubir::walk::DrivePlanParams dplan_;
  kubir::Params params_;
  kubir::walk::Footprint feet0_[2];
  kubir::walk::GeneratorStart start0_;
  kubir::walk::SoleGeometry sole0_;
  std::vector<mjtNum> qpos0_;
  std::array<std::array<double, 6>, 2> ratio_{};
  bool drives_modeled_ = false;
  kubir::walk::TimeScale dscale_;
  double max_move_ = -1;   // step adjustment's bound on the drives [m]
  double plan_wall_ = 0;   // the search's wall time [s]
  bool planned_ = false;   // the drive plan was made at Reset
  int stab_clipped_ = 0;   // steps a stabilizer joint's demand was cut
  int restarts_seen_ = 0;  // the planner's restarts planned within them
  // the restarts' scales (summary.json: the first kMaxRestartsKept)
  static constexpr size_t kMaxRestartsKept = 64;
  std::vector<double> restart_scales_;
  // summary.json: start and end of the pelvis, headings turned
  kubir::walk::WalkTrack track_;
  kubir::walk::Stabilizer stab_;
  kubir::walk::LegDims dims_;
  double knee_min_ = 0.26;
  bool tilt_comp_ = true;
  kubir::walk::LandingControl landing_;
  double land_depth_ = 0.0;  // swing sole aimed this far below the floor [m]
  Gains screw_, leg_joint_, ankle_roll_, arm_, head_;
  double ff_gain_ = 1;
  kubir::walk::StabilizerGains bal_;
  std::array<std::array<Coordinate, 6>, 2> leg_;
  std::array<std::array<Gains, 6>, 2> leg_gain_;
  std::array<std::array<int, 6>, 2> leg_body_;
  std::vector<Coordinate> others_;
  std::vector<Gains> other_gain_;
  std::vector<double> other_ref_;
  int pelvis_ = -1;
  int sole_site_[2] = {-1, -1};
  Vector2d com_offset_ = Vector2d::Zero();
  // state
  bool first_ = true;
  std::array<std::array<double, 6>, 2> q_ref_{}, q_prev_{};
  kubir::walk::Support support_;
  double trunk_roll_ = 0;
  kubir::BalanceState feet_;  // the sensed contacts of this tick
  Eigen::Matrix3d pelvis_rot_ = Eigen::Matrix3d::Identity();  // the IMU's
  const char* phase_ = "start";
  // signal mirrors
  double com_ref_[2] = {0, 0};
  double knee_sig_[2] = {0, 0};
  double sole_sig_[2] = {0, 0}, sole_ref_sig_[2] = {0, 0};
  double support_sig_ = -1;    // -1 double support, 0 left, 1 right stance
  double ft_sig_[2] = {0, 0};  // the sensed ground forces' z [N]
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(Walk)
