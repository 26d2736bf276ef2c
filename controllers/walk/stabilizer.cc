#include "stabilizer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "params.h"

namespace kubir::walk {

// a foot carries weight (for the ankle loop) above this normal force [N]
constexpr double kLoadedFoot = 20.0;

void Stabilizer::Reset(double omega, const Eigen::Vector2d& com) {
  com_meas_prev_ = com;
  com_vel_f_.setZero();
  reg_.Reset(omega, com, Eigen::Vector2d::Zero());
  com_target_ = xi_meas_ = xi_ref_ = com;
  zmp_ref_ = zmp_cmd_ = zmp_dcm_ = zmp_excess_ = Eigen::Vector2d::Zero();
  roll_off_ = 0;
}

// where the ZMP may go: the stance sole (single support) or the hull of
// both (double support), shrunk by the margin
void Stabilizer::SetRegion(const Reference& ref, const Support& support) {
  RegionKey key;
  for (const Side side : kSides) {
    const int i = Index(side);
    const bool ground = !support.IsSwing(side);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    key.v[i][0] = ground ? ref.foot[i].x() : nan;
    key.v[i][1] = ground ? ref.foot[i].y() : nan;
    key.v[i][2] = ground ? ref.foot_yaw[i] : nan;
  }
  if (region_key_valid_ && std::memcmp(&key, &region_key_, sizeof key) == 0) {
    return;  // the same bits in: the same region out
  }
  region_key_ = key;
  region_key_valid_ = true;
  Eigen::Vector2d corners[8];
  int n = 0;
  for (const Side side : kSides) {
    if (support.IsSwing(side)) continue;
    const int i = Index(side);
    const double yaw = ref.foot_yaw[i];
    const Eigen::Vector2d centre =
        ref.foot[i].head<2>() +
        sole_.centre_x * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    ConvexRegion::Rectangle(
        centre, yaw, std::max(0.0, sole_.half[0] - g_.zmp_margin),
        std::max(0.0, sole_.half[1] - g_.zmp_margin), corners + n);
    n += 4;
  }
  region_.SetHull(corners, n);
}

void Stabilizer::Update(double dt, const Eigen::Vector2d& com_meas,
                        double trunk_roll, const Reference& ref,
                        const Support& support) {
  // the measured COM's (low-passed) rate
  const Eigen::Vector2d v_raw = (com_meas - com_meas_prev_) / dt;
  com_meas_prev_ = com_meas;
  com_vel_f_ += std::min(1.0, dt / g_.vel_filter_tc) * (v_raw - com_vel_f_);
  if (!g_.enabled) {
    com_target_ = ref.com;
    zmp_ref_ = ref.zmp;
    zmp_cmd_ = zmp_ref_;
    zmp_excess_.setZero();
    roll_off_ = 0;
    return;
  }
  SetRegion(ref, support);
  ComZmpInput in;
  in.plan_c = ref.com;
  in.plan_v = ref.com_vel;
  in.plan_a = ref.com_acc;
  com_target_ = reg_.Step(dt, in, g_.reg, region_);
  Eigen::Vector2d ref_v = reg_.vel();
  zmp_ref_ = reg_.wanted_zmp();
  zmp_cmd_ = reg_.zmp();
  const double w = reg_.omega();
  if (!g_.pendulum_reference) {
    // the generator's motion itself as the reference (its ZMP clamped): for
    // comparison only, docs/WALKING.md
    com_target_ = ref.com;
    ref_v = ref.com_vel;
    zmp_ref_ = ref.zmp;
    zmp_cmd_ = region_.Clamp(zmp_ref_);
  }
  // divergent component of motion (capture point) tracking on the robot:
  // p = xi - xi_ref'/w + k (xi - xi_ref), realised by the stance ankle
  const Eigen::Vector2d xi_m = com_meas + com_vel_f_ / w;
  const Eigen::Vector2d xi_ref = com_target_ + ref_v / w;
  xi_meas_ = xi_m;
  xi_ref_ = xi_ref;
  const Eigen::Vector2d xi_ref_rate = ref_v + w * (com_target_ - zmp_cmd_);
  const Eigen::Vector2d p_dcm =
      xi_m - xi_ref_rate / w + g_.dcm_gain * (xi_m - xi_ref);
  zmp_dcm_ = region_.Clamp(p_dcm);
  zmp_excess_ = p_dcm - zmp_dcm_;
  // where the ankle saturates, the COM target takes a share of the excess
  // (a gain of 0 leaves everything bit for bit)
  if (g_.com_excess_gain != 0) com_target_ += g_.com_excess_gain * zmp_excess_;
  // waist roll (the thesis's balance joint) of the stance leg levels the
  // trunk, and takes a share of the lateral excess (along the pelvis
  // heading's left); + stance waist roll rolls the pelvis by -angle
  double roll = g_.roll_kp * trunk_roll;
  if (g_.waist_excess_gain != 0) {
    const Eigen::Vector2d left(-std::sin(ref.yaw), std::cos(ref.yaw));
    roll += g_.waist_excess_gain * left.dot(zmp_excess_);
  }
  roll_off_ = std::clamp(roll, -g_.waist_limit, g_.waist_limit);
}

void Stabilizer::Rebase(const Eigen::Vector2d& com) {
  reg_.Reset(reg_.omega(), com, com_vel_f_);
  com_target_ = com;
  xi_ref_ = xi_meas_ = com + com_vel_f_ / reg_.omega();
}

Eigen::Vector2d Stabilizer::AnkleCop(const BalanceState& b,
                                     const Reference& ref,
                                     const Support& support, Side side) const {
  const int i = Index(side);
  const Eigen::Vector2d cop = b.feet[i].cop;
  const bool loaded = b.feet[i].force.z() > kLoadedFoot;
  const bool act =
      g_.enabled && loaded &&
      (support.IsStance(side) || (!support.single && g_.double_support));
  if (!act) return cop;
  Eigen::Vector2d dz = zmp_dcm_ - b.cop;
  if (!g_.ankle_pitch) {
    const Eigen::Vector2d ey(-std::sin(ref.foot_yaw[i]),
                             std::cos(ref.foot_yaw[i]));
    dz = ey * ey.dot(dz);
  }
  return cop + g_.ankle_share * dz;
}

StabilizerGains ReadStabilizerGains(const Params& p) {
  constexpr double kDegToRad = M_PI / 180.0;
  StabilizerGains g;
  g.enabled = p.Bool("balance.enabled", true);
  g.reg.kp = p.Double("balance.com_kp", g.reg.kp, 1.0, 100);
  if (!(g.reg.kp > 1.0))
    p.Fail("balance.com_kp", "must be > 1 (the pendulum diverges)");
  g.reg.kd = p.Double("balance.com_kd", g.reg.kd, 0.0, 10);
  if (!(g.reg.kd > 0.0)) p.Fail("balance.com_kd", "must be > 0");
  g.zmp_margin = p.Double("balance.zmp_margin", g.zmp_margin, 0, 0.07);
  g.vel_filter_tc =
      p.Double("balance.velocity_filter_tc", g.vel_filter_tc, 0.001, 1);
  g.dcm_gain = p.Double("balance.capture_gain", g.dcm_gain, 0, 20);
  g.ankle_share = p.Double("balance.ankle_share", g.ankle_share, 0, 1);
  g.pendulum_reference =
      p.String("balance.reference", "pendulum") == "pendulum";
  if (!g.pendulum_reference && p.String("balance.reference", "") != "plan") {
    p.Fail("balance.reference", "expected 'pendulum' or 'plan'");
  }
  g.ankle_pitch = p.Bool("balance.ankle_pitch", g.ankle_pitch);
  g.double_support = p.Bool("balance.double_support", g.double_support);
  g.roll_kp = p.Double("balance.roll_kp", g.roll_kp, 0, 5);
  g.waist_limit = kDegToRad * p.Double("balance.waist_limit_deg", 6, 0, 20);
  g.waist_excess_gain =
      p.Double("balance.waist_excess_gain", g.waist_excess_gain, -50, 50);
  g.com_excess_gain =
      p.Double("balance.com_excess_gain", g.com_excess_gain, -2, 2);
  return g;
}

}  // namespace kubir::walk
