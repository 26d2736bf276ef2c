// A tiny controller plugin built from tests/ exactly as a user would build
// one: it includes only controllers/controller.h (and the tests' header-only
// held_joint.h) and links no KUBIR library.
// PD hold of one joint (the `joint` parameter) at its initial angle.
#include <cmath>
#include <limits>
#include <utility>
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
    // the sensors (StepContext::sensors): what of them the log shows
    use_sensors_ = s.params->Bool("sensors", false);
    ticks_ = 0;
    s.signals->Add("steps", &steps_);
    if (use_sensors_) {
      s.signals->Add("ticks", &ticks_);
      const std::pair<const char*, double*> sig[] = {
          {"com_z", &com_z_},
          {"left_fz", &left_fz_},
          {"left_tx", &left_tx_},
          {"ft_stamp", &ft_stamp_},
          {"imu_qw", &imu_qw_},
          {"imu_gyro_x", &gyro_x_},
          {"imu_stamp", &imu_stamp_},
          {"enc_q", &enc_q_},
          {"enc_qd", &enc_qd_},
          {"enc_stamp", &enc_stamp_},
          {"current", &current_},
          {"current_stamp", &current_stamp_},
          {"sole_height", &sole_height_},
          {"mass_below", &mass_below_},
          {"period", &period_}};
      for (const auto& [name, v] : sig) s.signals->Add(name, v);
    }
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
    ticks_ += 1;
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
    if (use_sensors_) {
      const kubir::SensorReadings& r = ctx.sensors();
      const int a = held_.actuator();
      com_z_ = r.base.com[2];
      left_fz_ = r.foot[0].force[2];
      left_tx_ = r.foot[0].torque[0];
      ft_stamp_ = r.foot[0].stamp;
      sole_height_ = r.foot[0].sole_height;
      mass_below_ = r.foot[0].mass_below;
      imu_qw_ = r.imu.quat[0];
      gyro_x_ = r.imu.gyro[0];
      imu_stamp_ = r.imu.stamp;
      enc_q_ = r.joints.present[a] ? r.joints.q[a] : -1;
      enc_qd_ = r.joints.qd[a];
      enc_stamp_ = r.joints.stamp;
      current_ = r.joints.currents_modeled ? r.joints.current[a] : -1;
      current_stamp_ = r.joints.current_stamp;
      period_ = ctx.control_period();
    }
  }
  const char* Phase() const override { return "hold"; }

 private:
  kubir::test::HeldJoint held_;
  double kp_ = 0, kd_ = 0, nan_at_ = -1, steps_ = 0, ticks_ = 0, com_z_ = 0;
  double left_fz_ = 0, left_tx_ = 0, ft_stamp_ = 0, imu_qw_ = 0, gyro_x_ = 0;
  double imu_stamp_ = 0, enc_q_ = 0, enc_qd_ = 0, enc_stamp_ = 0;
  double current_ = 0, current_stamp_ = 0, sole_height_ = 0, mass_below_ = 0;
  double period_ = 0;
  bool use_sensors_ = false, use_limits_ = false;
  double modeled_ = 0, speed_ = 0, ctrl_max_ = 0, ctrl_min_ = 0;
  double no_load_ = 0, ctrl_max_n0_ = 0;
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(TestHold)
