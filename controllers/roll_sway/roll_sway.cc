// roll_sway: the thesis's Ch. 5 roll motion on the whole robot (spec §5.2).
// From the `stand` keyframe, after `start` s, the support ankle roll goes
// 0 -> ankle_roll_deg and the support waist roll 0 -> waist_roll_deg by the
// cubic of eq 5.19 in `duration` s, then holds. The other leg plays the same
// angles, so both feet stay flat and the pelvis level (a parallelogram): the
// motion shifts the weight over the support foot in double support, which
// keeps it physically sensible (no impact, no stance switch).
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
    const double t0 = p.Double("start", 0.5, 0, 3600);
    const double tf = t0 + p.Double("duration", 1.0, 0.05, 60);
    // eq 5.19: theta1 0 -> 10 deg, theta2 0 -> -10 deg (Table 5.1 case)
    const double ankle = p.Double("ankle_roll_deg", 10, -30, 30) * kDeg;
    const double waist = p.Double("waist_roll_deg", -10, -30, 30) * kDeg;
    const bool follow = p.Bool("swing_follows", true);
    joints_.clear();
    Add(support + "_ankle_roll", t0, tf, ankle);
    Add(support + "_waist_roll", t0, tf, waist);
    if (follow) {
      Add(other + "_ankle_roll", t0, tf, ankle);
      Add(other + "_waist_roll", t0, tf, waist);
    }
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
      const kubir::cubic::Sample ref = j.traj.At(t);
      const kubir::ctl::Coordinate& c = hold_.coord(j.index);
      d->ctrl[c.actuator] =
          kubir::ctl::PdJoint(c, d, hold_.gains(j.index), j.q0 + ref.pos, ref.vel);
      if (i == 0) ankle_ref_ = ref.pos;
      if (i == 1) waist_ref_ = ref.pos;
    }
    phase_ = t < t0_ ? "settle" : t < tf_ ? "sway" : "hold";
  }

  const char* Phase() const override { return phase_; }

 private:
  struct Joint {
    int index;
    double q0;
    kubir::cubic::Cubic traj;
  };
  void Add(const std::string& name, double t0, double tf, double delta) {
    const int i = hold_.Index(name);
    joints_.push_back({i, hold_.key_angle(i), kubir::cubic::Cubic(t0, tf, 0.0, delta)});
  }

  kubir::ctl::PdHold hold_;
  std::vector<Joint> joints_;
  double t0_ = 0, tf_ = 0;
  double ankle_ref_ = 0, waist_ref_ = 0;
  const char* phase_ = "settle";
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(RollSway)
