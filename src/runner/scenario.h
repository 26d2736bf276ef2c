// Scenario files (scenarios/*.yaml): parsing and checking. The schema is in
// scenarios/README.md; every key is checked once here, at the boundary.
#ifndef KUBIR_RUNNER_SCENARIO_H_
#define KUBIR_RUNNER_SCENARIO_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "controllers/params.h"
#include "sim/drive_model.h"
#include "sim/model_overrides.h"
#include "sim/terrain.h"

namespace kubir {

// The longest run, from the command line or a scenario [s]: one hour of sim
// time bounds a run's disk use (~1 GB log).
constexpr double kMaxRunDuration = 3600;

// a push's force and torque, per component, at most (the parser's limits;
// kubir view clamps its drags to them): 5 kN / 1 kN m, far beyond any
// sensible push on a 92 kg robot
constexpr double kMaxPushForce = 5000;   // [N]
constexpr double kMaxPushTorque = 1000;  // [N m]

// a timed push: force (and torque) on `body`, world frame, during
// [start, start + duration); applied at `point` (body frame, from the body's
// COM), so a non-zero point adds the force's moment about the COM
struct Push {
  std::string body;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // [N m]
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // [m], body frame
  double start = 0;                                  // [s]
  double duration = 0;                               // [s]
  int line = 0;
};

// `outputs.video`: accepted and checked now, rendered by src/render later
struct VideoOptions {
  std::string file;  // empty: no video
  int width = 1280, height = 720;
  double fps = 30;
  std::string camera;  // empty: the renderer's default tracking camera
  bool overlay = true;
};

// `sensors`: the realism of the robot's sensors (controller.h,
// SensorReadings) and the controller's rate. Noise is a seeded Gaussian
// (standard deviation, per component, in the sensor's unit), bias a
// constant offset; latency in whole physics steps (1: MuJoCo's timing, the
// reading of the transition just taken).
struct SensorChannel {
  double noise = 0, bias = 0;
  bool Zero() const { return noise == 0 && bias == 0; }
};
struct SensorConfig {
  bool given = false;
  double control_rate = 0;  // [Hz]; 0: the physics rate
  int control_rate_line = 0;
  // force_torque: force [N], torque [N m]
  SensorChannel force, torque;
  int ft_latency = 1;
  // imu: gyro [rad/s], accel [m/s^2], orientation [rad] (a rotation
  // about each of the site's axes)
  SensorChannel gyro, accel, orientation;
  int imu_latency = 1;
  // encoders: position [rad], velocity [rad/s]
  SensorChannel position, velocity;
  int encoder_latency = 1;
  // currents: motor current [A]
  SensorChannel current;
  int current_latency = 1;
};
// the longest sensor latency, in steps (100 ms at the shipped 1 kHz)
constexpr int kMaxSensorLatency = 100;

struct Scenario {
  std::string path;  // the scenario file (or the origin given to Parse)
  std::string dir;   // folder relative paths resolve against
  std::string name;  // `name`, default the file stem
  std::string description;
  std::string model;      // resolved path
  double timestep = 0;    // 0: the model's own
  double duration = 5;    // [s]
  std::string keyframe;   // "" : the model's reference pose qpos0
  double qpos_noise = 0;  // std dev added to actuated joint angles [rad]
  std::uint64_t seed = 0;
  std::string controller;  // plugin name
  Params params;           // controller.params, flattened
  std::vector<Push> pushes;
  Terrain terrain;            // `terrain`: no parts = the flat floor
  double log_period = 0.005;  // [s] of sim time
  bool model_mjb = true;      // write model.mjb (exact) beside model.xml
  VideoOptions video;
  double fall_height = 0.55;  // pelvis below this height [m] = fell
  bool stop_on_fall = true;
  // `model_overrides`: applied to the compiled model by the runner
  ModelOverrides overrides;
  // `drives` and `drive_overrides` (sim/drive_model.h): the runner sets the
  // drives up on the loaded model
  DriveConfig drives;
  SensorConfig sensors;  // `sensors`

  // `dir`, or the source dir when empty
  std::string Dir() const;
};

// Parses and checks a scenario file; throws kubir::Error naming the file, the
// key path and the line on any unknown key, bad type or out-of-range value.
Scenario LoadScenario(const std::string& path);
// Same, from text (`origin` names it in messages, `dir` resolves paths).
Scenario ParseScenario(const std::string& text, const std::string& origin,
                       const std::string& dir);

// Finds a scenario given as a path or a bare name ("stand" ->
// <source>/scenarios/stand.yaml); throws listing the known ones.
std::string ResolveScenarioPath(const std::string& name_or_path);

// Scenario files in <source>/scenarios, sorted by name.
std::vector<std::string> ListScenarios();

// A file path's name without folder and extension ("a/b.yaml" -> "b"), and
// its folder ("a/b.yaml" -> "a", "b.yaml" -> ".").
std::string PathStem(const std::string& path);
std::string PathFolder(const std::string& path);

// The scenario `kubir run` uses without an argument: walk_forward.
std::string DefaultScenarioName();

}  // namespace kubir

#endif  // KUBIR_RUNNER_SCENARIO_H_
