// Walking within the drives (docs/WALKING.md, "Walking within the drives"):
// the envelope a planned motion asks of each leg drive, and the time scale
// that brings it inside.
//   - the prediction: at each sample of the plan, an actuator's motor speed
//     (ratio x the rate of its servoed coordinate: the joint angle, or for
//     a four-bar joint the screw length) and the motor torque the plan
//     predicts (the walk's static feed-forward at the planned configuration
//     and ground reaction, divided by the gear), against the drive at that
//     speed (controller.h DriveLimitsView: the current limit and the DC line
//     at the supply voltage);
//   - the use of the envelope: |speed| / (margin x no-load speed), torque /
//     (margin x the ctrl limit at that speed), the larger; <= 1 fits;
//   - the time scale: the smallest s in [1, s_max] whose plan, all its
//     single support, double support, start and stop phases x s, fits
//     (bisection to a relative tolerance).
// The walk plugin (walk.cc) samples the plan and asks the drives; this part
// is plain numbers (tests/walk_drive_plan_test.cc).
#ifndef KUBIR_CONTROLLERS_WALK_DRIVE_PLAN_H_
#define KUBIR_CONTROLLERS_WALK_DRIVE_PLAN_H_

#include <functional>
#include <string>

#include "controller.h"
#include "controller_util.h"

namespace kubir {
class Params;  // params.h
}

namespace kubir::walk {

// drive_plan.*
struct DrivePlanParams {
  bool enabled = true;
  // the share of the speed and of the torque envelope a plan may use: the
  // motion tracked by PD lags and overshoots its plan, and the plan's load
  // model is static (no inertia, no impacts): 0.8 leaves a fifth of each
  // envelope for what the prediction does not see
  double margin = 0.8;
  double s_max = 8;  // the largest time scale tried
  // the plan's sampling period at s = 1 (x s at scale s: as many samples
  // per step at every scale) and the preview servo's period in the
  // prediction [s]: 20 ms resolves a 0.35 s swing in 17 samples; the scale
  // found is within 0.5 % of the one at 10 ms (walk_fast: 7.144, 7.175) at
  // half the cost
  double sample = 0.02;
  double tolerance = 0.02;  // the scale search's relative resolution
};

// drive_plan.enabled ... drive_plan.tolerance; bad values fail on p
DrivePlanParams ReadDrivePlanParams(const Params& p);

// the motor speed of an actuated coordinate moving at x_rate (rad/s or
// m/s of screw): ratio x x_rate [rad/s]
inline double MotorSpeed(double ratio, double x_rate) { return ratio * x_rate; }
// the servoed coordinate's rate of a joint moving at qd through dx/dq (1
// for a direct joint, the screw's moment arm for a linkage)
inline double CoordinateRate(double dx_dq, double qd) { return dx_dq * qd; }
// the motor speed of coordinate c whose joint went from q0 to q1 in h: the
// servoed coordinate's difference (the screw length through the four-bar
// for a linkage) over h, x ratio [rad/s]
inline double PredictedMotorSpeed(const ctl::Coordinate& c, double ratio,
                                  double q0, double q1, double h) {
  return MotorSpeed(ratio, (c.XFromQ(q1) - c.XFromQ(q0)) / h);
}

// The worst use of the envelope found: which actuator, when, at what speed
// and torque against which limits.
struct EnvelopeUse {
  double use = 0;         // max(speed use, torque use); <= 1 fits
  double speed_use = 0;   // |speed| / (margin x no-load) at that sample
  double torque_use = 0;  // torque / (margin x its limit) at that sample
  int actuator = -1;      // the caller's actuator index (-1: none sampled)
  double t = 0;           // plan time [s]
  double speed = 0, no_load_speed = 0;  // [rad/s]
  double torque = 0, torque_limit = 0;  // motor [N m]; the limit at speed
  bool torque_bound() const { return torque_use > speed_use; }
};

// the use of one sample: motor speed w, predicted motor torque tau, the
// drive's limits at w (the view's ctrl_max / ctrl_min / no_load_speed)
EnvelopeUse SampleUse(const DriveLimitsView& at_speed, double w, double tau,
                      double margin);

// The envelope use of a whole plan: the worst sample (use), and the worst
// speed use alone (what slowing down can always reduce).
struct PlanUse {
  EnvelopeUse worst;
  EnvelopeUse worst_speed;
  int samples = 0;
  void Add(const EnvelopeUse& u, int actuator, double t);
  bool fits() const { return worst.use <= 1; }
};

// The scale search's answer.
struct TimeScale {
  double scale = 1;
  bool feasible = true;  // the plan at `scale` fits (else: see `use`)
  // true: nothing at any s <= s_max fits, and `scale` is the smallest that
  // brings the speeds alone inside (the torque does not come down with s:
  // a static load); false and infeasible: not even the speeds fit at s_max
  bool speed_only = false;
  PlanUse use;  // the plan's use at `scale`
  int evaluations = 0;
};

// The smallest s in [1, p.s_max] for which use_at(s) fits, by bisection to
// p.tolerance (relative), taking the use to fall as s grows; where none
// fits, the smallest that brings the speeds within, else s_max
// (TimeScale::speed_only).
TimeScale FindTimeScale(const std::function<PlanUse(double)>& use_at,
                        const DrivePlanParams& p);

// "right_knee speed 0.97 of 0.8 x no-load" style text of the worst use, for
// the warning; names[actuator] names it
std::string DescribeUse(const EnvelopeUse& u, const std::string& name,
                        double margin);

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_DRIVE_PLAN_H_
