// roll_sway: the thesis's Ch. 5 roll motion on the whole robot (thesis §5.3).
// From the `stand` keyframe the robot first leans its weight toward the
// other foot (`preshift_deg` on the ankle rolls, the opposite on the waist
// rolls, from `preshift_start` for `preshift_duration` s). Then, at `start`,
// the support ankle roll goes +ankle_roll_deg (10) and the support waist roll
// +waist_roll_deg (-10) from there by the cubic of eq 5.19 in `duration`
// (1) s, and holds. The other leg plays the same angles, so both feet stay
// flat and the pelvis level (a parallelogram). Physically this is a weight
// transfer in double support: the 10 deg sweep moves the COM ~18 cm
// sideways, which a 16 cm wide sole cannot carry in single support; with the
// pre-shift the sweep ends with the COM near the support foot's centre
// (scenarios/roll_sway.yaml gives the measured margins).
// Everything else holds the keyframe (pd_hold.h gains).
#include <cmath>

#include "analytic/cubic.h"
#include "controller.h"
#include "pd_hold.h"

namespace {

constexpr double kDeg = M_PI / 180.0;

class RollSway : public kubir::Controller {
 public:
  void Reset(const kubir::ControllerSetup& s) override {
    const kubir::Params& p = *s.params;
    hold_.Reset(s.m, p, p.String("keyframe", "stand"));
    const std::string support = p.String("support", "left");
    if (support != "left" && support != "right") {
      p.Fail("support", "expected left or right, got '" + support + "'");
    }
    const std::string other = support == "left" ? "right" : "left";
    const double p0 = p.Double("preshift_start", 0.2, 0, 3600);
    const double pf = p0 + p.Double("preshift_duration", 1.0, 0.05, 60);
    const double pre = p.Double("preshift_deg", -4, -15, 15) * kDeg;
    const double t0 = p.Double("start", 1.5, pf, 3600);
    const double tf = t0 + p.Double("duration", 1.0, 0.05, 60);
    // eq 5.19: theta1 0 -> 10 deg, theta2 0 -> -10 deg (Table 5.1 case)
    const double ankle = p.Double("ankle_roll_deg", 10, -30, 30) * kDeg;
    const double waist = p.Double("waist_roll_deg", -10, -30, 30) * kDeg;
    const bool follow = p.Bool("swing_follows", true);
    joints_.clear();
    for (const std::string& side : {support, other}) {
      if (side == other && !follow) break;
      Add(side + "_ankle_roll", {p0, pf, pre}, {t0, tf, ankle});
      Add(side + "_waist_roll", {p0, pf, -pre}, {t0, tf, waist});
    }
    p0_ = p0;
    t0_ = t0;
    tf_ = tf;
    s.signals->Add("ankle_roll_ref", &ankle_ref_);
    s.signals->Add("waist_roll_ref", &waist_ref_);
  }

  void Step(const mjModel*, mjData* d, const kubir::StepContext& ctx) override {
    hold_.Step(d);
    const double t = ctx.time();
    for (size_t i = 0; i < joints_.size(); ++i) {
      const Joint& j = joints_[i];
      const kubir::cubic::Sample a = j.pre.At(t), b = j.sway.At(t);
      const kubir::cubic::Sample ref{a.pos + b.pos, a.vel + b.vel,
                                     a.acc + b.acc};
      const kubir::ctl::Coordinate& c = hold_.coord(j.index);
      d->ctrl[c.actuator] = kubir::ctl::PdJoint(c, d, hold_.gains(j.index),
                                                j.q0 + ref.pos, ref.vel);
      if (i == 0) ankle_ref_ = b.pos;
      if (i == 1) waist_ref_ = b.pos;
    }
    phase_ = t < p0_   ? "settle"
             : t < t0_ ? "preshift"
             : t < tf_ ? "sway"
                       : "hold";
  }

  const char* Phase() const override { return phase_; }

 private:
  struct Segment {
    double t0, tf, delta;
  };
  struct Joint {
    int index;
    double q0;
    kubir::cubic::Cubic pre, sway;  // pre-shift, then the thesis's sweep
  };
  void Add(const std::string& name, Segment pre, Segment sway) {
    const int i = hold_.Index(name);
    joints_.push_back({i, hold_.key_angle(i),
                       kubir::cubic::Cubic(pre.t0, pre.tf, 0.0, pre.delta),
                       kubir::cubic::Cubic(sway.t0, sway.tf, 0.0, sway.delta)});
  }

  kubir::ctl::PdHold hold_;
  std::vector<Joint> joints_;
  double p0_ = 0, t0_ = 0, tf_ = 0;
  double ankle_ref_ = 0, waist_ref_ = 0;
  const char* phase_ = "settle";
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(RollSway)
