// A tiny controller plugin built from tests/ exactly as a user would build
// one: it includes only controllers/controller.h (and the tests' header-only
// held_joint.h) and links no KUBIR library.
// PD hold of one joint (the `joint` parameter) at its initial angle.
#include <cmath>
#include <limits>
#include <vector>

#include "controller.h"
#include "held_joint.h"

namespace {

class TestHold : public kubir::Controller {
 public:
  void Reset(const kubir::ControllerSetup& s) override {
    kp_ = s.params->Double("kp", 20, 0, 1e4);
    kd_ = s.params->Double("kd", 2, 0, 1e3);
    nan_at_ = s.params->Double("nan_at", -1);  // write NaN ctrl from then on
    held_.Find(s);
    use_balance_ = s.params->Bool("balance", false);
    // contacts(): read first (before balance(), if both)
    use_contacts_ = s.params->Bool("contacts", false);
    s.signals->Add("steps", &steps_);
    if (use_balance_ || use_contacts_) s.signals->Add("com_z", &com_z_);
    if (use_contacts_) s.signals->Add("contacts_zmp_x", &contacts_zmp_x_);
    if (use_balance_) s.signals->Add("balance_zmp_x", &balance_zmp_x_);
    s.signals->Add("q_ref", held_.target());
    // the held joint's drive limits (StepContext::drive_limits)
    use_limits_ = s.params->Bool("drive_limits", false);
    if (use_limits_) {
      s.signals->Add("drive_modeled", &modeled_);
      s.signals->Add("drive_speed", &speed_);
      s.signals->Add("drive_ctrl_max", &ctrl_max_);
      s.signals->Add("drive_ctrl_min", &ctrl_min_);
      s.signals->Add("drive_no_load_speed", &no_load_);
      s.signals->Add("drive_ctrl_max_at_no_load", &ctrl_max_n0_);
    }
  }
  void Step(const mjModel* m, mjData* d,
            const kubir::StepContext& ctx) override {
    d->ctrl[held_.actuator()] = held_.Pd(m, d, kp_, kd_);
    if (nan_at_ >= 0 && ctx.time() >= nan_at_) {
      d->ctrl[held_.actuator()] = std::numeric_limits<double>::quiet_NaN();
    }
    steps_ = static_cast<double>(ctx.step());
    if (use_limits_) {
      const kubir::DriveLimitsView l = ctx.drive_limits(held_.actuator());
      modeled_ = l.modeled ? 1 : 0;
      speed_ = l.motor_speed;
      ctrl_max_ = l.ctrl_max;
      ctrl_min_ = l.ctrl_min;
      no_load_ = l.no_load_speed;
      ctrl_max_n0_ =
          ctx.drive_limits(held_.actuator(), l.no_load_speed).ctrl_max;
    }
    if (use_contacts_) {
      com_z_ = ctx.contacts().com[2];
      contacts_zmp_x_ = ctx.contacts().zmp[0];
    }
    if (use_balance_) {
      com_z_ = ctx.balance().com[2];
      balance_zmp_x_ = ctx.balance().zmp[0];
    }
  }
  const char* Phase() const override { return "hold"; }

 private:
  kubir::test::HeldJoint held_;
  double kp_ = 0, kd_ = 0, nan_at_ = -1, steps_ = 0, com_z_ = 0;
  double contacts_zmp_x_ = 0, balance_zmp_x_ = 0;
  bool use_balance_ = false, use_contacts_ = false, use_limits_ = false;
  double modeled_ = 0, speed_ = 0, ctrl_max_ = 0, ctrl_min_ = 0;
  double no_load_ = 0, ctrl_max_n0_ = 0;
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(TestHold)
