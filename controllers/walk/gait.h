// Gait generation for the walk controller: footsteps from the scenario's
// footstep parameters, then a timeline of phases whose key poses are joined
// by cubic segments (thesis eq 5.19; multi-segment form of
// analytic/cubic.h). Planned in the world frame; no MuJoCo.
#ifndef KUBIR_CONTROLLERS_WALK_GAIT_H_
#define KUBIR_CONTROLLERS_WALK_GAIT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "analytic/cubic.h"
#include "side.h"

namespace kubir::walk {

struct GaitParams {
  int steps = 10;               // swing phases before the closing step
  double step_length = 0.2;     // footprint spacing along the path [m]
  double step_width = 0.20;     // lateral distance between the footprints [m]
  double swing_height = 0.04;   // sole lift at mid-swing [m]
  double ss_time = 0.5;         // single support [s]
  double ds_time = 1.2;         // double support (COM transfer) [s]
  double turn = 0;              // heading change per step (waist yaw) [rad]
  double start_hold = 0.3;      // hold the initial pose [s]
  double start_time = 1.0;      // lower the pelvis to walking height [s]
  double stop_time = 0.8;       // final COM transfer to the midpoint [s]
  double pelvis_drop = 0.03;    // pelvis lowered from the initial pose [m]
  double com_shift = 1.0;       // 1: COM over the support foot centre
  double foot_centre_x = 0.04;  // foot centre ahead of the sole point [m]
  bool first_swing_right = true;
  // swing timing: horizontal motion within [lift, 1 - lift] of the swing
  double swing_lift_frac = 0.05;
  // sagittal COM overshoot of the support-foot centre (0 = static gait):
  // fraction of the step the COM runs ahead in single support
  double ss_com_advance = 0.0;
  // double-support COM transfer: two Hermite segments of constant
  // acceleration (true) or one eq 5.19 segment (false)
  bool ds_hermite2 = true;
};

// a flat foot on the ground: sole point (x, y) and heading
struct Footprint {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double yaw = 0;
};

enum class PhaseKind { kStart, kDouble, kSingle, kStop };

struct Phase {
  PhaseKind kind = PhaseKind::kStart;
  double t0 = 0, tf = 0;
  // single support: the stance foot; double support: the foot the COM moves
  // over (the stance foot of the next single support)
  Side stance = Side::kLeft;
  int lift = -1;  // index into the lift profiles (single support)
  Eigen::Vector2d com0 = Eigen::Vector2d::Zero(),
                  com1 = Eigen::Vector2d::Zero();
  Footprint feet[2];          // both footprints as the phase begins
  Footprint swing_to;         // single support: where the swing foot lands
  double yaw0 = 0, yaw1 = 0;  // pelvis heading from -> to
};

// desired motion at one instant (world frame)
struct GaitSample {
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  // COM ground projection
  Eigen::Vector2d com_vel = Eigen::Vector2d::Zero();
  double pelvis_z = 0;      // pelvis height
  double yaw = 0;           // pelvis heading
  Eigen::Vector3d foot[2];  // sole points, [Index(side)]
  double foot_yaw[2] = {0, 0};
  bool single_support = false;  // one foot on the ground: `stance`
  Side stance = Side::kLeft;    // single support only
  int phase = 0;                // index into phases()
  double swing_s = 0;           // single support progress 0..1

  // the foot on the ground in single support
  bool IsStance(Side s) const { return single_support && stance == s; }
  // the foot in the air in single support
  bool IsSwing(Side s) const { return single_support && stance != s; }
};

class Gait {
 public:
  // plans from the initial footprints (sole points on the ground), COM and
  // pelvis height
  void Plan(const GaitParams& p, const Footprint feet[2],
            const Eigen::Vector2d& com, double pelvis_z, double sole_z);

  // the motion at time t (clamped past the end); does not allocate
  void At(double t, GaitSample* out) const;

  const std::vector<Phase>& phases() const { return phases_; }
  double end_time() const { return phases_.empty() ? 0 : phases_.back().tf; }
  const char* PhaseName(int i) const;
  const GaitParams& params() const { return p_; }

 private:
  GaitParams p_;
  std::vector<Phase> phases_;
  // swing-foot lift of each phase (single support only): 0 -> h -> 0 in two
  // eq 5.19 segments (the multi-segment form, zero rate at each way-point)
  std::vector<cubic::CubicSequence> lift_;
  double z0_ = 0, sole_z_ = 0;
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_GAIT_H_
