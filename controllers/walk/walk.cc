// walk: a footstep plan, a pattern generator and a stabilizer on KUBIR's
// position-controlled joints (docs/WALKING.md). Per step:
//   1. walk state machine (walk_state.h): start, double support, single
//      support, stop; a single support ends at the touchdown detected from
//      the swing foot's force (early or late against the plan);
//   2. pattern generator (pattern_generator.h; `cubic`: gait.h) sampled at
//      the state machine's plan time: COM with rate and acceleration, ZMP,
//      pelvis height and heading, both sole poses, from the footstep plan
//      (footstep_plan.h);
//   3. stabilizer (stabilizer.h): a pendulum reference that tracks the
//      generator's COM with its ZMP kept on the feet (com_zmp.h); the
//      robot's measured capture point is made to follow it by a commanded
//      ZMP, which the ankle torques realise against the measured CoP of the
//      contact forces; the stance waist roll levels the trunk;
//   4. leg IK (leg_ik.h) -> joint angles -> screw lengths (four-bar, eq 3.8);
//   5. PD on each actuated coordinate plus static feed-forward: the joint
//      torques that balance the ground reaction and the gravity of each
//      joint's distal subtree (Jacobian-transpose statics), turned into
//      screw force through the moment arm;
//   6. landing control: a leg-length difference keeps the split of the
//      normal forces on plan.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "controller.h"
#include "controller_util.h"
#include "footstep_plan.h"
#include "leg_ik.h"
#include "pattern_generator.h"
#include "sim/terrain_geoms.h"
#include "stabilizer.h"
#include "step_adjust.h"
#include "terrain_steps.h"
#include "velocity_command.h"
#include "walk_state.h"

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
// a foot carries weight (for the landing control) above this force [N]
constexpr double kLoadedFoot = 20.0;

class Walk : public kubir::Controller {
 public:
  void Reset(const kubir::ControllerSetup& s) override {
    const mjModel* m = s.m;
    const mjData* d = s.d;
    const kubir::Params& p = *s.params;
    ReadGait(p);
    ReadGains(p, m);
    // leg coordinates, and every other actuator held at its initial angle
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
    pelvis_ = kubir::ctl::BodyId(m, "pelvis");
    // the sole box (foot frame: origin at the ankle) bounds the ZMP
    const int sole_geom = kubir::ctl::IdOf(m, mjOBJ_GEOM, "left_sole", "geom");
    kubir::walk::SoleGeometry sole;
    sole.centre_x = m->geom_pos[3 * sole_geom];
    sole.half[0] = m->geom_size[3 * sole_geom];
    sole.half[1] = m->geom_size[3 * sole_geom + 1];
    stab_.Configure(bal_, sole);
    cmd_.sole_centre_x = sole.centre_x;
    cmd_.sole_half_length = sole.half[0];
    cmd_.sole_half_width = sole.half[1];
    for (const Side side : kubir::walk::kSides) {
      sole_site_[kubir::walk::Index(side)] = kubir::ctl::IdOf(
          m, mjOBJ_SITE, std::string(kubir::walk::Name(side)) + "_sole",
          "site");
    }
    // initial footprints, COM and pelvis
    kubir::walk::Footprint feet[2];
    double sole_z = 0;
    for (int i = 0; i < 2; ++i) {
      feet[i] = SoleAt(d, sole_site_[i]);
      sole_z += 0.5 * d->site_xpos[3 * sole_site_[i] + 2];
    }
    const Vector3d com(d->subtree_com[0], d->subtree_com[1], d->subtree_com[2]);
    const Vector3d pel(d->xpos[3 * pelvis_], d->xpos[3 * pelvis_ + 1],
                       d->xpos[3 * pelvis_ + 2]);
    const double yaw0 = PelvisYaw(d);
    com_offset_ = kubir::walk::RotZ(-yaw0).topLeftCorner<2, 2>() *
                  (com.head<2>() - pel.head<2>());
    // the footstep plan: the scenario's list (in the start frame), the
    // command's first footsteps (velocity_command.h) or the regular walk of
    // the step parameters
    bout_t0_ = 0;
    planned_from_ = -1;
    walks_ = 1;
    if (command_mode_) {
      // the command in force when the walk begins
      const kubir::walk::VelocityCommand v = command_.At(gp_.walk_start());
      plan_ = kubir::walk::FootstepPlan(
          feet, gp_.walk_start(),
          kubir::walk::CommandStepper(cmd_).Plan(
              feet, kubir::walk::CommandStepper::FirstSwing(v, first_swing_),
              v));
    } else if (footsteps_.empty()) {
      plan_ =
          kubir::walk::FootstepPlan::FromParams(sp_, feet, gp_.walk_start());
    } else {
      const double yaw = 0.5 * (feet[0].yaw + feet[1].yaw);
      const Vector2d mid = 0.5 * (feet[0].p + feet[1].p);
      const Eigen::Matrix2d rot = kubir::walk::RotZ(yaw).topLeftCorner<2, 2>();
      std::vector<kubir::walk::PlannedStep> steps = footsteps_;
      for (kubir::walk::PlannedStep& f : steps) {
        f.pose.p = mid + rot * f.pose.p;
        f.pose.yaw += yaw;
      }
      plan_ = kubir::walk::FootstepPlan(feet, gp_.walk_start(), steps);
    }
    int bad_step = -1;
    const std::string bad = plan_.Check(&bad_step);
    if (!bad.empty()) {
      s.params->Fail(
          footsteps_.empty()
              ? std::string(command_mode_ ? "gait.command" : "gait.step_width")
              : "gait.footsteps." + std::to_string(bad_step) + ".side",
          bad);
    }
    kubir::walk::GeneratorStart start;
    start.com = com.head<2>();
    start.com_height = std::max(0.3, com.z() - sole_z);
    start.pelvis_z = pel.z();
    start.sole_z = sole_z;
    start.dt = m->opt.timestep;
    start_ = start;
    // known terrain (the model's terrain_* geoms): footholds, pelvis level,
    // swing apex and sole tilt from it (terrain_steps.h)
    ground_ = kubir::TerrainBoxesFromModel(m);
    on_terrain_ = !ground_.empty();
    gen_ = OnTerrain(std::move(gen_));
    try {
      gen_->Plan(plan_, start);
    } catch (const std::exception& e) {
      s.params->Fail("gait.generator", e.what());
    }
    fsm_.Reset(&plan_, touchdown_);
    adjust_.Reset(adjust_params_);
    stand_steps_ = 0;
    rebases_ = 0;
    // state
    first_ = true;
    stab_.Reset(std::sqrt(kGravity / start.com_height), com.head<2>());
    dz_diff_ = 0;
    phase_ = "start";
    pelvis_start_ = pel.head<2>();
    pelvis_end_ = pelvis_start_;
    yaw_start_ = yaw0;
    yaw_turned_ = 0;
    feet_yaw_start_ = 0.5 * (feet[0].yaw + feet[1].yaw);
    feet_yaw_turned_ = 0;
    RegisterSignals(s.signals);
  }

  void Step(const mjModel* m, mjData* d,
            const kubir::StepContext& ctx) override {
    const double t = ctx.time();
    const double dt = ctx.timestep();
    const kubir::BalanceState& b = ctx.contacts();  // before ctrl is written
    // the walk's state from the feet's normal forces, then the reference at
    // its plan time
    const double fz[2] = {b.feet[0].force.z(), b.feet[1].force.z()};
    // plan times are on the current walk's clock (it restarts when a
    // command walk starts again from standing: bout_t0_)
    if (stand_step_.enabled && fsm_.step() >= plan_.size()) {
      StandStep(d, t - bout_t0_, fz);
    }
    double local = fsm_.Step(t - bout_t0_, fz);
    if (command_mode_ && StartOnCommand(t)) local = fsm_.Step(t - bout_t0_, fz);
    plan_time_ = bout_t0_ + local;
    plan_delay_ = fsm_.delay();
    touchdown_offset_ = fsm_.last_touchdown_offset();
    if (replan_on_landing_ && fsm_.landed_step() >= 0) {
      // the footsteps from the measured landing on (FootstepPlan::Land)
      const int k = fsm_.landed_step();
      const int site = sole_site_[kubir::walk::Index(plan_.step(k).side)];
      kubir::walk::Footprint landed = SoleAt(d, site);
      // the measured heading next to the planned one (a walk that turns
      // past +-180 deg keeps its headings continuous)
      const double planned = plan_.step(k).pose.yaw;
      landed.yaw = planned + std::remainder(landed.yaw - planned, 2 * M_PI);
      plan_.Land(k, landed);
      gen_->Replan(plan_, k, Measured(b));
    }
    if (adjust_params_.rebase && fsm_.landed_step() >= 0 &&
        adjust_.Moved(fsm_.landed_step())) {
      // a moved step came down: the reference restarts from the robot
      // (step_adjust.h `rebase`)
      kubir::walk::MeasuredState now = Measured(b);
      now.com_vel = stab_.com_vel_meas();
      now.rebase = true;
      now.zmp = b.cop;
      gen_->Replan(plan_, fsm_.landed_step(), now);
      stab_.Rebase(now.com);
      ++rebases_;
    }
    if (command_mode_) PlanFromCommand(t, b);
    // step adjustment (step_adjust.h): the capture-point error of the last
    // step (measured against the generator's plan, or the stabilizer's
    // pendulum: step_adjust.error_from) moves the current footstep (after
    // the command's replan, which would undo it)
    const Vector2d xi_ref =
        adjust_from_plan_ ? Vector2d(ref_.com + ref_.com_vel / stab_.omega())
                          : stab_.xi_ref();
    const int adjusted = adjust_.Update(
        local, fsm_.step(), stab_.xi_meas() - xi_ref, stab_.omega(), &plan_);
    if (adjusted >= 0) {
      gen_->Replan(plan_, adjusted, Measured(b));
    }
    if (!fsm_.single_support()) delay_at_liftoff_ = fsm_.delay();
    gen_->Sample(local, &ref_);
    const kubir::walk::Reference& gs = ref_;
    support_.single = fsm_.single_support();
    support_.stance = fsm_.stance();
    phase_ = fsm_.name();
    support_sig_ = support_.single ? kubir::walk::Index(support_.stance) : -1;
    planned_single_ = gs.single_support() ? 1 : 0;

    // trunk roll about +x from the pelvis z axis (> 0: leans to the right)
    const mjtNum* r = d->xmat + 9 * pelvis_;
    trunk_roll_ = std::asin(std::max(-1.0, std::min(1.0, -r[5])));
    stab_.Update(dt, b.com.head<2>(), trunk_roll_, gs, support_);
    com_ref_[0] = gs.com.x();
    com_ref_[1] = gs.com.y();
    UpdateFootForce(b, gs, dt);

    // pelvis target: the COM target (the stabilizer's, or the generator's
    // with the loop off) - COM offset
    const Eigen::Matrix3d rz = kubir::walk::RotZ(gs.yaw);
    const Vector2d off = rz.topLeftCorner<2, 2>() * com_offset_;
    const Vector2d& com_target = stab_.com_target();
    const Vector3d pelvis(com_target.x() - off.x(), com_target.y() - off.y(),
                          gs.pelvis_z);

    // leg inverse kinematics, then the balance offsets on the stance leg(s)
    // measured pelvis tilt (roll, pitch) with the planned heading: the swing
    // foot is placed in the world, not where a tilted pelvis would carry it
    const Eigen::Matrix3d tilt = PelvisTilt(d);
    for (const Side side : kubir::walk::kSides) {
      const int i = kubir::walk::Index(side);
      const bool swing = gs.IsSwing(side) && tilt_comp_;
      Vector3d local = rz.transpose() * (gs.foot[i] - pelvis);
      if (swing) local = tilt.transpose() * local;
      if (swing) local.z() -= land_depth_ * gs.swing_s * gs.swing_s;
      // a late touchdown with step adjustment on: the sole goes on down
      // (step_adjust.late_descent) until the foot finds the floor (the
      // reference is held at the swing's end, already double support)
      if (late_descent_ > 0 && support_.IsSwing(side)) {
        local.z() -= late_descent_ * (fsm_.delay() - delay_at_liftoff_);
      }
      // foot-force control: + dz_diff_ raises the left sole
      local.z() += 0.5 * kubir::walk::LateralSign(side) * dz_diff_;
      // out of reach: LegInverse gives the nearest pose (knee at knee_min_),
      // which is what the joints then track
      kubir::walk::LegAngles a;
      kubir::walk::LegInverseOnSurface(
          dims_, side, local, gs.foot_yaw[i] - gs.yaw,
          rz.transpose() * gs.foot_normal[i], &a, knee_min_);
      double* q = q_ref_[i].data();
      q[kYaw] = a.yaw;
      q[kRoll] = a.roll;
      q[kThigh] = a.thigh;
      q[kKnee] = a.knee;
      q[kAnklePitch] = a.ankle_pitch;
      q[kAnkleRoll] = a.ankle_roll;
      if (bal_.enabled && support_.IsStance(side)) {
        q[kRoll] += stab_.roll_offset();
      }
    }
    for (int i = 0; i < 2; ++i) {
      sole_sig_[i] = d->site_xpos[3 * sole_site_[i] + 2];
      sole_ref_sig_[i] = gs.foot[i].z();
    }
    knee_sig_[0] = q_ref_[0][kKnee];
    knee_sig_[1] = q_ref_[1][kKnee];

    // PD + static feed-forward on every leg coordinate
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
        d->ctrl[c.actuator] =
            kubir::ctl::PdJoint(c, d, leg_gain_[i][j], qr, qd, ff);
      }
    }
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
    entries->emplace_back("generator", std::string("\"") + gen_->name() + "\"");
    // where the walk ended against where it began: pelvis position, and the
    // heading turned (unwrapped) of the pelvis and of the feet's mean
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "{\"pelvis_start_m\": [%.4f, %.4f], \"pelvis_end_m\": "
                  "[%.4f, %.4f], \"offset_m\": %.4f, \"pelvis_turned_deg\": "
                  "%.2f, \"feet_turned_deg\": %.2f}",
                  pelvis_start_.x(), pelvis_start_.y(), pelvis_end_.x(),
                  pelvis_end_.y(), (pelvis_end_ - pelvis_start_).norm(),
                  yaw_turned_ / kDegToRad, feet_yaw_turned_ / kDegToRad);
    entries->emplace_back("walk_end", buf);
    if (command_mode_) {
      entries->emplace_back("command_walks", std::to_string(walks_));
    }
    if (adjust_params_.enabled) {
      entries->emplace_back("step_adjust_steps",
                            std::to_string(adjust_.adjusted_steps()));
      entries->emplace_back("step_adjust_clamped_steps",
                            std::to_string(adjust_.clamped_steps()));
      entries->emplace_back("stand_step_triggers",
                            std::to_string(stand_steps_));
      entries->emplace_back("step_adjust_rebases", std::to_string(rebases_));
    }
  }

 private:
  void ReadGait(const kubir::Params& p) {
    generator_name_ = p.String("gait.generator", "cubic");
    kubir::walk::StepParams& st = sp_;
    st.swing_height = p.Double("gait.swing_height", 0.04, 0.0, 0.15);
    st.ss_time = p.Double("gait.single_support_time", 0.5, 0.1, 10);
    st.ds_time = p.Double("gait.double_support_time", 1.2, 0.05, 10);
    ReadFootsteps(p);
    ReadCommand(p);
    if (footsteps_.empty() && !command_mode_) {
      st.steps = p.Int("gait.steps", 10);
      if (st.steps < 0 || st.steps > 200) {
        p.Fail("gait.steps", "expected 0..200");
      }
      st.step_length = p.Double("gait.step_length", 0.2, -0.3, 0.3);
      st.step_width = p.Double("gait.step_width", 0.20, 0.12, 0.4);
      st.turn = kDegToRad * p.Double("gait.turn_deg", 0, -30, 30);
      const std::string first = p.String("gait.first_swing", "right");
      if (first != "right" && first != "left") {
        p.Fail("gait.first_swing",
               "expected 'left' or 'right', got '" + first + "'");
      }
      st.first_swing_right = first == "right";
    }
    kubir::walk::GeneratorParams& g = gp_;
    g.start_hold = p.Double("gait.start_hold", 0.3, 0, 10);
    g.start_time = p.Double("gait.start_time", 1.0, 0.05, 10);
    g.stop_time = p.Double("gait.stop_time", 0.8, 0.05, 10);
    g.pelvis_drop = p.Double("gait.pelvis_drop", 0.03, 0, 0.2);
    g.com_shift = p.Double("gait.com_shift", 1.0, 0, 1.5);
    g.swing_lift_frac = p.Double("gait.swing_lift_fraction", 0.05, 0, 0.45);
    g.ss_com_advance = p.Double("gait.ss_com_advance", 0.0, 0, 1);
    g.ds_hermite2 = p.String("gait.com_profile", "hermite2") == "hermite2";
    if (!g.ds_hermite2 && p.String("gait.com_profile", "") != "cubic") {
      p.Fail("gait.com_profile", "expected 'hermite2' or 'cubic'");
    }
    const std::string& generator = generator_name_;
    if (generator == "preview") {
      g.preview_time = p.Double("gait.preview_time", g.preview_time, 0.01, 5);
      cmd_.lookahead_time = g.preview_time;
      g.preview_q = p.Double("gait.preview_q", g.preview_q, 1e-12, 1e12);
      g.preview_r = p.Double("gait.preview_r", g.preview_r, 1e-12, 1e12);
    }
    std::string why;
    gen_ = kubir::walk::MakeGenerator(generator, g, &why);
    if (!gen_) p.Fail("gait.generator", why);
    touchdown_.force = p.Double("landing.touchdown_force", 60, 1, 2000);
    touchdown_.max_late = p.Double("landing.max_late_time", 0.3, 0, 2);
    replan_on_landing_ = p.Bool("landing.replan", false);
    ff_.gain = p.Double("landing.force_gain", 2e-4, 0, 1e-2);
    ff_.relax = p.Double("landing.relax_time", 0.3, 0.01, 100);
    ff_.limit = p.Double("landing.limit", 0.01, 0, 0.1);
    tilt_comp_ = p.Bool("gait.swing_tilt_compensation", true);
    land_depth_ = p.Double("gait.land_depth", 0.0, 0, 0.02);
    knee_min_ = kDegToRad * p.Double("gait.knee_min_deg", 15, 0, 60);
    terrain_.clearance = p.Double("terrain.clearance", 0.05, 0, 0.3);
    terrain_.lift = p.Double("terrain.lift_fraction", 0.25, 0.05, 0.45);
    terrain_.reach = p.Double("terrain.edge_reach", 0.0, 0, 0.3);
    terrain_.step_down_share = p.Double("terrain.step_down_share", 0, 0, 1);
    terrain_.keep_footholds = p.Bool("terrain.keep_footholds", false);
    ReadStepAdjust(p);
  }

  // Standing (every planned step taken): when the capture-point command
  // lies beyond the support region (the feet) by more than
  // stand_step.threshold, a new plan from now: the foot on the side
  // the capture point went (the less loaded one for a push along the feet)
  // steps, in place as planned and moved by the step adjustment, then the
  // other foot closes beside it; a new generator from the reference's
  // state, at the pelvis height it had (no start phase motion).
  void StandStep(const mjData* d, double t, const double fz[2]) {
    // the ankles cannot take the capture-point command: it is beyond the
    // support region by more than the threshold
    if (!(stab_.zmp_excess().norm() > stand_step_.threshold)) return;
    const Vector2d e = stab_.xi_meas() - stab_.xi_ref();
    const kubir::walk::Footprint feet[2] = {SoleAt(d, sole_site_[0]),
                                            SoleAt(d, sole_site_[1])};
    const double yaw = 0.5 * (feet[0].yaw + feet[1].yaw);
    const double lateral = Vector2d(-std::sin(yaw), std::cos(yaw)).dot(e);
    Side first = lateral >= 0 ? Side::kLeft : Side::kRight;
    if (std::abs(lateral) < stand_step_.along_share * e.norm()) {
      first = fz[0] < fz[1] ? Side::kLeft : Side::kRight;
    }
    std::vector<kubir::walk::PlannedStep> steps(2);
    const Side sides[2] = {first, kubir::walk::Other(first)};
    const kubir::walk::StepTiming timing = RecoveryTiming(feet, first, e);
    for (int k = 0; k < 2; ++k) {
      steps[k].side = sides[k];
      steps[k].pose = feet[kubir::walk::Index(sides[k])];
      steps[k].height = stand_step_.swing_height;
      steps[k].ss_time = timing.ss_time;
      steps[k].ds_time = timing.ds_time;
    }
    kubir::walk::GeneratorParams g = gp_;
    g.start_hold = t;
    g.start_time = stand_step_.lead_time;
    StartWalk(g, feet, steps, stab_.com_target());
    adjust_.Reset(adjust_params_);
    ++stand_steps_;
  }

  // The recovery steps' double and single support: stand_step's
  // double_support_time and single_support_time, or with a shortest one
  // (min_*) below them, shortened until the capture point (running along
  // the error `e` from the foot that stays) is still within the stepping
  // foot's reach at the touchdown (step_adjust.h RecoveryTiming;
  // docs/WALKING.md, "Step timing")
  kubir::walk::StepTiming RecoveryTiming(const kubir::walk::Footprint feet[2],
                                         Side first, const Vector2d& e) {
    const kubir::walk::StepTiming nominal{stand_step_.ds_time,
                                          stand_step_.ss_time};
    if (!stand_step_.timed() || !(e.norm() > 0)) return nominal;
    const Vector2d dir = e.normalized();
    const kubir::walk::Footprint& stance =
        feet[kubir::walk::Index(kubir::walk::Other(first))];
    const double d0 = (stab_.xi_meas() - stance.p).dot(dir);
    const double reach =
        kubir::walk::ReachAlong(adjust_params_, first, stance, dir);
    return kubir::walk::RecoveryTiming(
        d0, reach, stab_.omega(), stand_step_.lead_time, nominal,
        {stand_step_.min_ds_time, stand_step_.min_ss_time});
  }

  // A new walk from the feet where they stand, with its own plan, generator
  // (the scenario's kind, on the terrain) and state machine: from `com` and
  // the reference's pelvis height (no pelvis drop: already at walking
  // height); g.start_hold and g.start_time say when its first step begins.
  void StartWalk(kubir::walk::GeneratorParams g,
                 const kubir::walk::Footprint feet[2],
                 const std::vector<kubir::walk::PlannedStep>& steps,
                 const Vector2d& com) {
    g.pelvis_drop = 0;
    std::string why;
    auto gen = kubir::walk::MakeGenerator(generator_name_, g, &why);
    // refused at Reset already if it could be
    if (!gen) throw std::runtime_error("gait.generator: " + why);
    gen_ = OnTerrain(std::move(gen));
    plan_ = kubir::walk::FootstepPlan(feet, g.walk_start(), steps);
    kubir::walk::GeneratorStart start = start_;
    start.com = com;
    start.pelvis_z = ref_.pelvis_z;
    gen_->Plan(plan_, start);
    fsm_.Reset(&plan_, touchdown_);
  }

  // step_adjust.*: off by default (the walks log as before)
  void ReadStepAdjust(const kubir::Params& p) {
    kubir::walk::StepAdjustParams& a = adjust_params_;
    a.enabled = p.Bool("step_adjust.enabled", false);
    a.threshold = p.Double("step_adjust.threshold", a.threshold, 0, 0.5);
    a.max_forward = p.Double("step_adjust.max_forward", a.max_forward, 0, 0.6);
    a.max_backward =
        p.Double("step_adjust.max_backward", a.max_backward, 0, 0.6);
    // 0.18 m: the soles (0.16 m wide) 2 cm apart; less lets them touch
    a.min_width = p.Double("step_adjust.min_width", a.min_width, 0.18, 0.6);
    a.max_width = p.Double("step_adjust.max_width", a.max_width, 0.18, 0.6);
    if (a.max_width < a.min_width)
      p.Fail("step_adjust.max_width", "must be >= step_adjust.min_width");
    a.max_reach = p.Double("step_adjust.max_reach", a.max_reach, 0.18, 0.6);
    if (a.max_reach < a.min_width)
      p.Fail("step_adjust.max_reach", "must be >= step_adjust.min_width");
    a.latest_swing = p.Double("step_adjust.latest_swing", a.latest_swing, 0, 1);
    a.gain = p.Double("step_adjust.gain", a.gain, 0, 2);
    a.single_only = p.Bool("step_adjust.single_support_only", a.single_only);
    a.rebase = p.Bool("step_adjust.rebase", a.rebase);
    // the capture-point error against the generator's plan (its COM and
    // rate) or against the stabilizer's pendulum, which leaves the plan
    // where its ZMP is clamped to the feet and is what the ankle follows
    const std::string from = p.String("step_adjust.error_from", "plan");
    if (from != "plan" && from != "pendulum") {
      p.Fail("step_adjust.error_from",
             "expected 'plan' or 'pendulum', got '" + from + "'");
    }
    adjust_from_plan_ = from == "plan";
    late_descent_ =
        a.enabled ? p.Double("step_adjust.late_descent", 0.1, 0, 1) : 0;
    // stand_step.*: steps from standing (needs step_adjust.enabled)
    stand_step_.enabled = p.Bool("stand_step.enabled", false);
    if (stand_step_.enabled && !a.enabled)
      p.Fail("stand_step.enabled", "needs step_adjust.enabled: true");
    stand_step_.threshold =
        p.Double("stand_step.threshold", stand_step_.threshold, 0, 0.5);
    stand_step_.ss_time =
        p.Double("stand_step.single_support_time", stand_step_.ss_time, 0.1, 2);
    stand_step_.ds_time = p.Double("stand_step.double_support_time",
                                   stand_step_.ds_time, 0.05, 2);
    stand_step_.lead_time =
        p.Double("stand_step.lead_time", stand_step_.lead_time, 0.05, 1);
    // the recovery steps' sole lift (a foot lifted 4 cm off a rolling
    // body comes down early and short: docs/WALKING.md, "Sideways")
    stand_step_.swing_height =
        p.Double("stand_step.swing_height", sp_.swing_height, 0, 0.15);
    // step timing: off unless a shortest time is set below its nominal
    stand_step_.min_ss_time = p.Double("stand_step.min_single_support_time",
                                       stand_step_.ss_time, 0.1, 2);
    if (stand_step_.min_ss_time > stand_step_.ss_time) {
      p.Fail("stand_step.min_single_support_time",
             "must be <= stand_step.single_support_time");
    }
    stand_step_.min_ds_time = p.Double("stand_step.min_double_support_time",
                                       stand_step_.ds_time, 0.05, 2);
    if (stand_step_.min_ds_time > stand_step_.ds_time) {
      p.Fail("stand_step.min_double_support_time",
             "must be <= stand_step.double_support_time");
    }
  }

  // gait.footsteps: a list of maps (flattened to gait.footsteps.<i>.<field>),
  // poses in the start frame; scenarios/README.md has the schema
  void ReadFootsteps(const kubir::Params& p) {
    footsteps_.clear();
    if (p.Has("gait.footsteps")) {
      p.Fail("gait.footsteps", "expected a list of maps (side, x, y, ...)");
    }
    for (int i = 0;; ++i) {
      const std::string pre = "gait.footsteps." + std::to_string(i) + ".";
      bool any = false;
      for (const auto& kv : p.values()) any |= kv.first.rfind(pre, 0) == 0;
      if (!any) break;
      if (i == 0) {
        // the regular walk's parameters have no meaning beside a list
        for (const char* k : {"steps", "step_length", "step_width", "turn_deg",
                              "first_swing"}) {
          const std::string key = std::string("gait.") + k;
          if (p.Has(key)) p.Fail(key, "not used with gait.footsteps");
        }
      }
      kubir::walk::PlannedStep f;
      const std::string side = p.String(pre + "side", "");
      if (side != "left" && side != "right") {
        p.Fail(pre + "side", "expected 'left' or 'right', got '" + side + "'");
      }
      f.side = side == "left" ? Side::kLeft : Side::kRight;
      f.pose.p.x() = p.Double(pre + "x", 0, -100, 100);
      f.pose.p.y() = p.Double(pre + "y", 0, -100, 100);
      f.pose.yaw = kDegToRad * p.Double(pre + "yaw_deg", 0, -180, 180);
      f.height = p.Double(pre + "height", sp_.swing_height, 0.0, 0.15);
      f.ss_time = p.Double(pre + "single_support_time", sp_.ss_time, 0.1, 10);
      f.ds_time = p.Double(pre + "double_support_time", sp_.ds_time, 0.05, 10);
      footsteps_.push_back(f);
    }
  }

  // gait.command: a list of maps (flattened to gait.command.<i>.<field>), the
  // commanded velocities in time (velocity_command.h, scenarios/README.md)
  void ReadCommand(const kubir::Params& p) {
    command_mode_ = false;
    cmd_ = kubir::walk::CommandStepParams();
    if (p.Has("gait.command")) {
      p.Fail("gait.command", "expected a list of maps (t, vx, vy, ...)");
    }
    std::vector<kubir::walk::CommandPoint> points;
    for (int i = 0;; ++i) {
      const std::string pre = "gait.command." + std::to_string(i) + ".";
      std::string any;  // one of the item's keys, for its line
      for (const auto& kv : p.values()) {
        if (any.empty() && kv.first.rfind(pre, 0) == 0) any = kv.first;
      }
      if (any.empty()) break;
      kubir::walk::CommandPoint c;
      if (!p.Has(pre + "t")) {
        p.Fail(any, "this item has no 't' (its start time, required)");
      }
      c.t = p.Double(pre + "t", 0, 0, 3600);
      if (i > 0 && !(c.t > points.back().t)) {
        p.Fail(pre + "t", "must be later than gait.command." +
                              std::to_string(i - 1) + ".t");
      }
      c.v.vx = p.Double(pre + "vx", 0, -1, 1);
      c.v.vy = p.Double(pre + "vy", 0, -0.5, 0.5);
      c.v.wz = kDegToRad * p.Double(pre + "yaw_rate_deg", 0, -90, 90);
      c.ramp = p.Double(pre + "ramp", 0, 0, 3600);
      points.push_back(c);
    }
    if (points.empty()) return;
    command_mode_ = true;
    if (!footsteps_.empty()) {
      p.Fail("gait.command.0.t", "not used with gait.footsteps");
    }
    // footsteps come from the command: a walk's own parameters mean nothing
    for (const char* k : {"steps", "step_length", "turn_deg"}) {
      const std::string key = std::string("gait.") + k;
      if (p.Has(key)) p.Fail(key, "not used with gait.command");
    }
    int bad = -1;
    const std::string why = kubir::walk::CommandSchedule::Check(points, &bad);
    if (!why.empty()) p.Fail("gait.command." + std::to_string(bad) + ".t", why);
    command_ = kubir::walk::CommandSchedule(points);
    kubir::walk::CommandStepParams& c = cmd_;
    c.step_width = p.Double("gait.step_width", 0.20, 0.12, 0.4);
    c.max_forward = p.Double("gait.max_step_length", c.max_forward, 0, 0.3);
    c.max_backward = p.Double("gait.max_back_step", c.max_backward, 0, 0.3);
    c.max_side = p.Double("gait.max_side_step", c.max_side, 0, 0.2);
    c.max_turn = kDegToRad * p.Double("gait.max_turn_deg", 20, 0, 45);
    c.clearance = p.Double("gait.sole_clearance", c.clearance, 0, 0.1);
    c.swing_height = sp_.swing_height;
    c.ss_time = sp_.ss_time;
    c.ds_time = sp_.ds_time;
    const std::string first = p.String("gait.first_swing", "right");
    if (first != "right" && first != "left") {
      p.Fail("gait.first_swing",
             "expected 'left' or 'right', got '" + first + "'");
    }
    first_swing_ = first == "right" ? Side::kRight : Side::kLeft;
  }

  // Walking on command, at each lift-off: the footsteps after the swing
  // that begins, from the command in force (it is taken to hold). A zero
  // command plans the closing step, or none, and the walk ends standing.
  void PlanFromCommand(double t, const kubir::BalanceState& b) {
    if (!fsm_.single_support() || fsm_.step() == planned_from_) return;
    const int k = fsm_.step();
    planned_from_ = k;
    const kubir::walk::Footprint feet[2] = {
        plan_.FootBefore(k + 1, Side::kLeft),
        plan_.FootBefore(k + 1, Side::kRight)};
    const Side next = kubir::walk::Other(plan_.step(k).side);
    plan_.Replan(k + 1, kubir::walk::CommandStepper(cmd_).Plan(feet, next,
                                                               command_.At(t)));
    gen_->Replan(plan_, k + 1, Measured(b));
  }

  // Standing after a walk and commanded to move: a new walk from the feet
  // where they stand (a fresh plan, generator and state machine on a clock
  // that starts now; no start hold, the pelvis already at walking height,
  // `gait.start_time` before the first double support). True when it began.
  bool StartOnCommand(double t) {
    if (fsm_.state() != kubir::walk::PhaseKind::kStop) return false;
    if (t - bout_t0_ - fsm_.delay() < gen_->end_time()) return false;
    const kubir::walk::VelocityCommand v = command_.At(t);
    if (v.IsZero()) return false;
    const kubir::walk::Footprint feet[2] = {
        plan_.FootBefore(plan_.size(), Side::kLeft),
        plan_.FootBefore(plan_.size(), Side::kRight)};
    kubir::walk::GeneratorParams g = gp_;
    g.start_hold = 0;
    StartWalk(
        g, feet,
        kubir::walk::CommandStepper(cmd_).Plan(
            feet, kubir::walk::CommandStepper::FirstSwing(v, first_swing_), v),
        ref_.com);
    bout_t0_ = t;
    planned_from_ = -1;
    ++walks_;
    return true;
  }

  // the pelvis position and the unwrapped headings, for summary.json
  void TrackPose(const mjData* d) {
    pelvis_end_ = Vector2d(d->xpos[3 * pelvis_], d->xpos[3 * pelvis_ + 1]);
    const double yaw = PelvisYaw(d);
    yaw_turned_ += std::remainder(yaw - (yaw_start_ + yaw_turned_), 2 * M_PI);
    double fy[2];
    for (int i = 0; i < 2; ++i) {
      fy[i] = SiteYaw(d, sole_site_[i]);
    }
    // the mean of the two headings, by the half of their (wrapped) difference
    const double feet = fy[1] + 0.5 * std::remainder(fy[0] - fy[1], 2 * M_PI);
    feet_yaw_turned_ +=
        std::remainder(feet - (feet_yaw_start_ + feet_yaw_turned_), 2 * M_PI);
    if (command_mode_) {
      const kubir::walk::VelocityCommand v = command_.At(d->time);
      cmd_sig_[0] = v.vx;
      cmd_sig_[1] = v.vy;
      cmd_sig_[2] = v.wz;
    }
  }

  // `gen` on the known terrain (terrain_steps.h) when the model has one
  std::unique_ptr<kubir::walk::PatternGenerator> OnTerrain(
      std::unique_ptr<kubir::walk::PatternGenerator> gen) const {
    if (!on_terrain_ || !gen) return gen;
    return std::make_unique<kubir::walk::TerrainGait>(std::move(gen), ground_,
                                                      terrain_);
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
    bal_.enabled = p.Bool("balance.enabled", true);
    bal_.reg.kp = p.Double("balance.com_kp", bal_.reg.kp, 1.0, 100);
    if (!(bal_.reg.kp > 1.0))
      p.Fail("balance.com_kp", "must be > 1 (the pendulum diverges)");
    bal_.reg.kd = p.Double("balance.com_kd", bal_.reg.kd, 0.0, 10);
    if (!(bal_.reg.kd > 0.0)) p.Fail("balance.com_kd", "must be > 0");
    bal_.zmp_margin = p.Double("balance.zmp_margin", bal_.zmp_margin, 0, 0.07);
    bal_.vel_filter_tc =
        p.Double("balance.velocity_filter_tc", bal_.vel_filter_tc, 0.001, 1);
    bal_.dcm_gain = p.Double("balance.capture_gain", bal_.dcm_gain, 0, 20);
    bal_.ankle_share = p.Double("balance.ankle_share", bal_.ankle_share, 0, 1);
    bal_.pendulum_reference =
        p.String("balance.reference", "pendulum") == "pendulum";
    if (!bal_.pendulum_reference &&
        p.String("balance.reference", "") != "plan") {
      p.Fail("balance.reference", "expected 'pendulum' or 'plan'");
    }
    bal_.ankle_pitch = p.Bool("balance.ankle_pitch", bal_.ankle_pitch);
    bal_.double_support = p.Bool("balance.double_support", bal_.double_support);
    bal_.roll_kp = p.Double("balance.roll_kp", bal_.roll_kp, 0, 5);
    bal_.waist_limit =
        kDegToRad * p.Double("balance.waist_limit_deg", 6, 0, 20);
    bal_.waist_excess_gain =
        p.Double("balance.waist_excess_gain", bal_.waist_excess_gain, -50, 50);
    bal_.com_excess_gain =
        p.Double("balance.com_excess_gain", bal_.com_excess_gain, -2, 2);
  }

  static double ScrewGear(const mjModel* m) {
    const Coordinate c = kubir::ctl::FindCoordinate(m, "left_knee");
    return m->actuator_gear[6 * c.actuator];
  }

  // the pelvis rotation without its heading: Rz(-yaw) R
  Eigen::Matrix3d PelvisTilt(const mjData* d) const {
    Eigen::Matrix3d r;
    for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = d->xmat[9 * pelvis_ + i];
    return kubir::walk::RotZ(-PelvisYaw(d)) * r;
  }

  // a site's heading (its x axis about world z)
  static double SiteYaw(const mjData* d, int site) {
    const mjtNum* r = d->site_xmat + 9 * site;
    return std::atan2(r[3], r[0]);
  }
  // a sole site's footprint: its ground position and heading
  static kubir::walk::Footprint SoleAt(const mjData* d, int site) {
    kubir::walk::Footprint f;
    f.p = Vector2d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1]);
    f.yaw = SiteYaw(d, site);
    return f;
  }
  // the measured state a replan starts from: the COM over the ground
  static kubir::walk::MeasuredState Measured(const kubir::BalanceState& b) {
    kubir::walk::MeasuredState now;
    now.com = b.com.head<2>();
    return now;
  }

  double PelvisYaw(const mjData* d) const {
    const mjtNum* r = d->xmat + 9 * pelvis_;
    return std::atan2(r[3], r[0]);
  }

  // Foot-force difference control (landing compliance): the leg-length
  // difference dz_diff_ (left minus right, + raises the left sole) moves so
  // that the measured split of the normal forces follows the planned one:
  // all on the stance foot in single support, by the COM target's place
  // between the feet in double support. Absorbs early or late touch-down and
  // a tilted pelvis (a foot left hanging in double support).
  void UpdateFootForce(const kubir::BalanceState& b,
                       const kubir::walk::Reference& gs, double dt) {
    const double fl = b.feet[0].force.z(), fr = b.feet[1].force.z();
    const double total = fl + fr;
    if (!(ff_.gain > 0) || total < kLoadedFoot) return;
    double alpha = 0.5;  // left share
    if (support_.single) {
      alpha = support_.stance == Side::kLeft ? 1.0 : 0.0;
    } else {
      const Vector2d a(gs.foot[0].x(), gs.foot[0].y());
      const Vector2d c(gs.foot[1].x(), gs.foot[1].y());
      const Vector2d ab = a - c;
      alpha = std::max(0.0, std::min(1.0, (stab_.com_target() - c).dot(ab) /
                                              ab.squaredNorm()));
    }
    const double e = (fl - fr) - (2 * alpha - 1) * total;
    dz_diff_ += dt * (ff_.gain * e - dz_diff_ / ff_.relax);
    dz_diff_ = std::max(-ff_.limit, std::min(ff_.limit, dz_diff_));
  }

  // Static joint torque for leg joint j: balances the measured ground
  // reaction on this leg's foot and the gravity of the joint's distal
  // subtree, tau = -axis . sum (r - p) x F.
  double StaticTorque(const mjModel* m, const mjData* d,
                      const kubir::BalanceState& b, Side side, int j,
                      const Vector2d& cop_xy) const {
    const int i = kubir::walk::Index(side);
    const Coordinate& c = leg_[i][j];
    const int body = leg_body_[i][j];
    const Vector3d p(d->xanchor + 3 * c.joint);
    const Vector3d axis(d->xaxis + 3 * c.joint);
    const kubir::FootContact& f = b.feet[i];
    Vector3d moment = Vector3d::Zero();
    if (f.in_contact) {
      // on the floor z = 0; on terrain the sole's own height (a CoP taken at
      // z = 0 under a foot 0.5 m up misplaces the friction's moment)
      const double cop_z =
          on_terrain_ ? d->site_xpos[3 * sole_site_[i] + 2] : 0.0;
      const Vector3d cop(cop_xy.x(), cop_xy.y(), cop_z);
      moment += (cop - p).cross(f.force);
    }
    const Vector3d com(d->subtree_com + 3 * body);
    const Vector3d weight(0, 0, -m->body_subtreemass[body] * kGravity);
    moment += (com - p).cross(weight);
    return -axis.dot(moment);
  }

  void RegisterSignals(kubir::Signals* s) {
    if (!s) return;
    s->Add("zmp_ref_x", &stab_.zmp_ref()[0]);
    s->Add("zmp_ref_y", &stab_.zmp_ref()[1]);
    s->Add("zmp_dcm_x", &stab_.zmp_dcm()[0]);
    s->Add("zmp_dcm_y", &stab_.zmp_dcm()[1]);
    s->Add("zmp_cmd_x", &stab_.zmp_cmd()[0]);
    s->Add("zmp_cmd_y", &stab_.zmp_cmd()[1]);
    s->Add("com_plan_x", &com_ref_[0]);
    s->Add("com_plan_y", &com_ref_[1]);
    s->Add("com_target_x", &stab_.com_target()[0]);
    s->Add("com_target_y", &stab_.com_target()[1]);
    s->Add("waist_roll_off", stab_.roll_offset_ptr());
    s->Add("trunk_roll", &trunk_roll_);
    s->Add("knee_ref_left", &knee_sig_[0]);
    s->Add("knee_ref_right", &knee_sig_[1]);
    s->Add("support", &support_sig_);
    s->Add("leg_dz_diff", &dz_diff_);
    s->Add("sole_z_left", &sole_sig_[0]);
    s->Add("sole_z_right", &sole_sig_[1]);
    s->Add("sole_z_ref_left", &sole_ref_sig_[0]);
    s->Add("sole_z_ref_right", &sole_ref_sig_[1]);
    s->Add("plan_time", &plan_time_);
    s->Add("plan_delay", &plan_delay_);
    s->Add("touchdown_offset", &touchdown_offset_);
    // the runner's planned single-support figures (summary.json)
    s->Add("planned_single_support", &planned_single_);
    if (command_mode_) {
      s->Add("cmd_vx", &cmd_sig_[0]);
      s->Add("cmd_vy", &cmd_sig_[1]);
      s->Add("cmd_yaw_rate", &cmd_sig_[2]);
    }
    if (adjust_params_.enabled) {
      // only with step adjustment on: the other walks' logs stay as they were
      s->Add("step_adjust_x", &adjust_.offset()[0]);
      s->Add("step_adjust_y", &adjust_.offset()[1]);
      s->Add("capture_error_x", &adjust_.error()[0]);
      s->Add("capture_error_y", &adjust_.error()[1]);
    }
  }

  kubir::walk::StepParams sp_;
  kubir::walk::GeneratorParams gp_;
  std::vector<kubir::walk::PlannedStep> footsteps_;  // gait.footsteps, if given
  kubir::walk::FootstepPlan plan_;
  // walking on command (gait.command): the schedule, the stepping limits;
  // each walk from standing runs on its own clock from bout_t0_
  bool command_mode_ = false;
  kubir::walk::CommandSchedule command_;
  kubir::walk::CommandStepParams cmd_;
  Side first_swing_ = Side::kRight;
  std::string generator_name_;
  kubir::walk::GeneratorStart start_;
  double bout_t0_ = 0;
  int planned_from_ = -1;  // the lift-off the footsteps were last planned at
  int walks_ = 1;          // walks from standing so far
  double cmd_sig_[3] = {0, 0, 0};
  // summary.json: start and end of the pelvis, headings turned
  Vector2d pelvis_start_ = Vector2d::Zero(), pelvis_end_ = Vector2d::Zero();
  double yaw_start_ = 0, yaw_turned_ = 0;
  double feet_yaw_start_ = 0, feet_yaw_turned_ = 0;
  std::unique_ptr<kubir::walk::PatternGenerator> gen_;
  kubir::walk::TouchdownParams touchdown_;
  kubir::walk::WalkStateMachine fsm_;
  kubir::walk::StepAdjustParams adjust_params_;
  kubir::walk::StepAdjuster adjust_;
  struct {
    bool enabled = false;
    double threshold = 0.02;   // command beyond the feet that steps [m]
    double along_share = 0.3;  // lateral error below this share: along
    double ss_time = 0.5;      // the recovery steps' single support [s]
    double ds_time = 0.1;      // and double support [s]
    double lead_time = 0.05;   // from the trigger to the first double [s]
    // step timing (RecoveryTiming): the shortest single and double support
    double min_ss_time = 0.5, min_ds_time = 0.1;  // [s]
    double swing_height = 0.04;  // the recovery steps' lift [m]
    bool timed() const {
      return min_ss_time < ss_time || min_ds_time < ds_time;
    }
  } stand_step_;
  int stand_steps_ = 0;  // stand_step triggers so far
  int rebases_ = 0;      // re-based references at moved touchdowns so far
  bool adjust_from_plan_ = false;  // step_adjust.error_from: plan
  // step_adjust.late_descent [m/s] (0: off), and the state machine's total
  // late wait when the current swing began
  double late_descent_ = 0, delay_at_liftoff_ = 0;
  kubir::walk::Stabilizer stab_;
  kubir::walk::LegDims dims_;
  double knee_min_ = 0.26;
  kubir::walk::TerrainStepParams terrain_;  // terrain.* (terrain_steps.h)
  bool on_terrain_ = false;                 // the model has terrain_* geoms
  std::vector<kubir::TerrainBox> ground_;   // those geoms
  bool tilt_comp_ = true;
  // the footsteps after a touchdown move by its landing error
  bool replan_on_landing_ = false;
  struct {
    double gain = 2e-4;  // leg-length rate per N of force-split error [m/(N s)]
    double relax = 0.3;  // return to equal legs [s]
    double limit = 0.01;  // largest leg-length difference [m]
  } ff_;
  double dz_diff_ = 0;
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
  kubir::walk::Reference ref_;
  kubir::walk::Support support_;
  double trunk_roll_ = 0;
  const char* phase_ = "start";
  // signal mirrors
  double com_ref_[2] = {0, 0};
  double knee_sig_[2] = {0, 0};
  double sole_sig_[2] = {0, 0}, sole_ref_sig_[2] = {0, 0};
  double plan_time_ = 0, plan_delay_ = 0, touchdown_offset_ = 0;
  double planned_single_ = 0;  // 1 in the plan's single support, else 0
  double support_sig_ =
      -1;  // logged: -1 double support, 0 left, 1 right stance
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(Walk)
