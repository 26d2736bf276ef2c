// The robot's sensors for the controller (controllers/controller.h,
// SensorReadings), as MuJoCo computes them inside mj_step, with the
// scenario's realism (`sensors`: seeded noise, bias, latency in steps).
//
// After every mj_step2 the runner calls Record: the model's sensordata then
// belong to the state the step started from (positions and velocities of
// mj_step1, forces and accelerations of mj_step2's constraint solve for the
// ctrl just applied), and the drives' currents to that ctrl. Record keeps
// the last kMaxSensorLatency + 1 of them (noise and bias added once, when
// recorded); Fill hands the controller the one of each sensor's latency.
// Nothing is allocated after construction.
#ifndef KUBIR_RUNNER_SENSOR_READOUT_H_
#define KUBIR_RUNNER_SENSOR_READOUT_H_

#include <mujoco/mujoco.h>

#include <cstdint>
#include <random>
#include <vector>

#include "controllers/controller.h"
#include "runner/scenario.h"
#include "sim/drive_model.h"

namespace kubir {

class SensorReadout {
 public:
  // Finds the sensors by name (model/kubir.xml's: `<side>_ankle_force`,
  // `_torque`, `imu_gyro`, `imu_accel`, `imu_quat`, `<actuator>_pos`,
  // `_vel`); a model without them gets readings with present = false.
  // `d` is the initial state after mj_forward (the model constants of the
  // F/T sensors are taken from it).
  SensorReadout(const mjModel* m, const mjData* d, const SensorConfig& config);
  // sizes out's per-actuator vectors (once: Fill then allocates nothing)
  void Size(SensorReadings* out) const;

  // Back to the start: every recorded reading is `d`'s (the initial state
  // after mj_forward, as the sensors read it before the first step), the
  // noise generators seeded again.
  void Start(const mjData* d, const std::vector<ActuatorDrive>& drives,
             std::uint64_t seed);
  // after mj_step2: the readings of the state the step started from, of
  // time t
  void Record(double t, const mjData* d,
              const std::vector<ActuatorDrive>& drives);
  // the readings at a controller tick: each sensor's recorded reading of
  // its latency, the sensor poses and the base from the present kinematics
  void Fill(const mjData* d, SensorReadings* out) const;

 private:
  struct FtLayout {
    int force_adr = -1, torque_adr = -1, site = -1;
    int accel_adr = -1;        // the foot accelerometer, -1: none
    double accel_rot[9] = {};  // its site's frame to the F/T site's (constant)
    double mass_below = 0, sole_height = 0;
    double com_below[3] = {0, 0, 0};
  };
  // one recorded reading: time, then the values in the order of Slot()
  double* Slot(std::int64_t index) {
    return &ring_[static_cast<size_t>(index % kSlots) * width_];
  }
  const double* Slot(std::int64_t index) const {
    return &ring_[static_cast<size_t>(index % kSlots) * width_];
  }
  void Write(double t, const mjData* d,
             const std::vector<ActuatorDrive>& drives, double* slot);
  void AddNoise(double* slot);
  const double* Latest(int latency) const;

  static constexpr int kSlots = kMaxSensorLatency + 1;
  SensorConfig cfg_;
  FtLayout ft_[2];
  int gyro_adr_ = -1, accel_adr_ = -1, quat_adr_ = -1, imu_site_ = -1;
  std::vector<int> pos_adr_, vel_adr_;  // per actuator, -1: none
  int nu_ = 0, pelvis_ = -1, pelvis_qpos_ = -1, pelvis_qvel_ = -1;
  // offsets inside a slot
  // (per foot: force, torque, foot accelerometer)
  int ft_off_ = 1, imu_off_ = 19, joint_off_ = 29, current_off_ = 0;
  size_t width_ = 0;
  std::vector<double> ring_;
  std::int64_t recorded_ = 0;  // readings recorded so far (the next index)
  bool currents_ = false;      // the drives are modelled
  bool noisy_ = false;         // a channel has noise or bias (AddNoise)
  // one generator per sensor group, so that one group's noise does not
  // change another's draws
  std::mt19937_64 rng_ft_, rng_imu_, rng_enc_, rng_cur_;
};

}  // namespace kubir

#endif  // KUBIR_RUNNER_SENSOR_READOUT_H_
