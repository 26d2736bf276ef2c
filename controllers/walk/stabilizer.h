// The walk's stabilizer (docs/WALKING.md, "Balance loop"): fed by the
// pattern generator's reference, apart from it.
//   1. reference: a linear-inverted-pendulum regulator (com_zmp.h) that
//      tracks the generator's COM with its ZMP kept on the supporting feet;
//   2. capture-point (DCM) feedback: the robot's measured capture point is
//      made to follow the reference by a commanded ZMP;
//   3. realised by the ankle torques (AnkleCop: the CoP the ankle
//      feed-forward is computed for);
//   4. the stance waist roll levels the trunk.
// No MuJoCo: the measured quantities come in as numbers (sim/balance.h's
// BalanceState holds the contact forces and CoPs).
#ifndef KUBIR_CONTROLLERS_WALK_STABILIZER_H_
#define KUBIR_CONTROLLERS_WALK_STABILIZER_H_

#include <Eigen/Core>

#include "com_zmp.h"
#include "pattern_generator.h"
#include "side.h"
#include "sim/balance.h"

namespace kubir {
class Params;  // params.h
}

namespace kubir::walk {

struct StabilizerGains {
  bool enabled = true;
  ComZmpGains reg;           // COM-ZMP regulator (com_zmp.h)
  double zmp_margin = 0.02;  // commanded ZMP kept this far inside the feet [m]
  double vel_filter_tc = 0.01;  // measured COM velocity low-pass [s]
  double dcm_gain = 1.0;        // capture-point error gain k [-]
  double ankle_share = 0.7;     // share of the ZMP error the ankle takes [0..1]
  bool pendulum_reference =
      true;                 // false: the generator's COM is the reference
  bool ankle_pitch = true;  // the ankle loop also acts along the foot (pitch)
  bool double_support = true;  // the ankle loop also acts in double support
  double roll_kp = 0.5;        // stance waist roll per rad of trunk roll
  double waist_limit = 0.1;    // largest waist roll offset [rad]
  // where the ankle saturates: the part of the capture-point command the
  // feet cannot take (beyond the support region), `excess`, also goes to
  //   the stance waist roll: + waist_excess_gain * lateral excess [rad/m]
  //   the COM target: + com_excess_gain * excess [m/m]
  double waist_excess_gain = 0;
  double com_excess_gain = 0;
};

// balance.*: the gains by default the struct's (the waist limit in degrees,
// 6 by default)
StabilizerGains ReadStabilizerGains(const Params& p);

// the sole rectangle in the foot frame (origin at the sole point)
struct SoleGeometry {
  double centre_x = 0.04;         // sole centre ahead of the ankle [m]
  double half[2] = {0.13, 0.08};  // half-length, half-width [m]
};

class Stabilizer {
 public:
  void Configure(const StabilizerGains& g, const SoleGeometry& sole) {
    g_ = g;
    sole_ = sole;
    region_key_valid_ = false;
  }
  // w = sqrt(g / z_c); the robot at rest with its COM ground point at com
  void Reset(double omega, const Eigen::Vector2d& com);

  // one control step: measured COM ground point and trunk roll (about +x,
  // > 0 leaning right), the generator's reference, the feet on the ground
  void Update(double dt, const Eigen::Vector2d& com_meas, double trunk_roll,
              const Reference& ref, const Support& support);

  // the reference restarted from the robot: the pendulum at the measured
  // COM ground point `com` with the measured (low-passed) rate, so the
  // capture-point error starts again from zero (step adjustment's re-base at
  // an adjusted touchdown, step_adjust.h)
  void Rebase(const Eigen::Vector2d& com);

  // The CoP the ankle feed-forward of foot `side` is computed for: with the
  // loop on, the foot's measured CoP moved by ankle_share times the error
  // between the commanded ZMP and the measured one (CoP of all contacts);
  // laterally only unless ankle_pitch. Off, or the foot unloaded: its CoP.
  Eigen::Vector2d AnkleCop(const BalanceState& b, const Reference& ref,
                           const Support& support, Side side) const;

  const StabilizerGains& gains() const { return g_; }
  double omega() const { return reg_.omega(); }
  // COM target for the leg IK
  const Eigen::Vector2d& com_target() const { return com_target_; }
  const Eigen::Vector2d& zmp_ref() const { return zmp_ref_; }  // wanted
  const Eigen::Vector2d& zmp_cmd() const { return zmp_cmd_; }  // clamped
  const Eigen::Vector2d& zmp_dcm() const { return zmp_dcm_; }  // commanded
  // the capture-point command beyond the support region (0 inside)
  const Eigen::Vector2d& zmp_excess() const { return zmp_excess_; }
  // the last Update's capture points: measured and the reference's
  const Eigen::Vector2d& xi_meas() const { return xi_meas_; }
  const Eigen::Vector2d& xi_ref() const { return xi_ref_; }
  // the measured COM rate (low-passed) of the last Update
  const Eigen::Vector2d& com_vel_meas() const { return com_vel_f_; }
  double roll_offset() const { return roll_off_; }  // stance waist roll
  const double* roll_offset_ptr() const { return &roll_off_; }

 private:
  void SetRegion(const Reference& ref, const Support& support);

  // what SetRegion's region is made of: per side on the ground, its sole's
  // x, y and yaw (NaN for a swinging side); the region is made again only
  // when a bit of it changes (the stance feet stand still over a support)
  struct RegionKey {
    double v[2][3];
  };
  RegionKey region_key_{};
  bool region_key_valid_ = false;

  StabilizerGains g_;
  SoleGeometry sole_;
  ComZmpRegulator reg_;
  ConvexRegion region_;
  Eigen::Vector2d com_meas_prev_ = Eigen::Vector2d::Zero(),
                  com_vel_f_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_target_ = Eigen::Vector2d::Zero(),
                  zmp_ref_ = Eigen::Vector2d::Zero(),
                  zmp_cmd_ = Eigen::Vector2d::Zero(),
                  zmp_dcm_ = Eigen::Vector2d::Zero(),
                  zmp_excess_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d xi_meas_ = Eigen::Vector2d::Zero(),
                  xi_ref_ = Eigen::Vector2d::Zero();
  double roll_off_ = 0;
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_STABILIZER_H_
