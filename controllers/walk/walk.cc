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
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "controller.h"
#include "controller_util.h"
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
    // state
    first_ = true;
    stab_.Reset(std::sqrt(kGravity / start.com_height), com.head<2>());
    landing_.Reset();
    phase_ = "start";
    track_.Start(pel.head<2>(), yaw0, 0.5 * (feet[0].yaw + feet[1].yaw));
    RegisterSignals(s.signals);
  }

  void Step(const mjModel* m, mjData* d,
            const kubir::StepContext& ctx) override {
    const double dt = ctx.control_period();
    // the feet's forces and CoPs from the ankle F/T sensors
    const kubir::SensorReadings& sensed = ctx.sensors();
    kubir::walk::FeetFromSensors(sensed, kGravity, &feet_);
    ft_sig_[0] = feet_.feet[0].force.z();
    ft_sig_[1] = feet_.feet[1].force.z();
    const kubir::BalanceState& b = feet_;
    const kubir::walk::Reference& gs = PlanStep(d, ctx.time(), b);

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

    ControlLegs(m, d, b, gs, dt);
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
    const Vector2d off = rz.topLeftCorner<2, 2>() * com_offset_;
    const Vector2d& com_target = stab_.com_target();
    const Vector3d pelvis(com_target.x() - off.x(), com_target.y() - off.y(),
                          gs.pelvis_z);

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
  }

  // PD + static feed-forward on every leg coordinate
  void ControlLegs(const mjModel* m, mjData* d, const kubir::BalanceState& b,
                   const kubir::walk::Reference& gs, double dt) {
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
          planner_.on_terrain() ? d->site_xpos[3 * sole_site_[i] + 2] : 0.0;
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
