// The KUBIR-Sim controller plugin interface.
//
// A controller is a shared library loaded by the runner at run time by name
// (like a Gazebo model plugin). Write a class derived from kubir::Controller
// and register it once, at namespace scope, in one .cc file:
//
//   #include "controller.h"
//   class MyController : public kubir::Controller { ... };
//   KUBIR_REGISTER_CONTROLLER(MyController)
//
// Build it as a MODULE library named <name>.so (kubir_add_controller() in
// controllers/CMakeLists.txt does this) and put its folder on
// KUBIR_PLUGIN_PATH; scenarios then select it with `controller: {name: ...}`.
//
// Only this header (plus params.h, MuJoCo's, Eigen's and sim/balance.h for
// the BalanceState type) is needed: a plugin links no KUBIR library. Build
// plugins with hidden symbols (kubir_add_controller sets
// CXX_VISIBILITY_PRESET hidden): only the C entry points of
// KUBIR_REGISTER_CONTROLLER are exported.
//
// Standard-library types (std::string, std::vector, std::map in Params and
// ControllerSetup, exceptions) cross the dlopen boundary. That is sound only
// when the plugin and the simulator use the same compiler and standard
// library: the register macro records both (KUBIR_CONTROLLER_TOOLCHAIN) and
// the runner refuses a plugin built with another one.
//
// Exceptions thrown from Reset or Step, of any type, are caught by the runner
// while the plugin is still loaded and end the run as failed with their
// message. A crash inside a plugin (a bad pointer, abort) cannot be caught: it
// ends the simulator process, and the run folder keeps the previous run.
//
// Bump kControllerAbiVersion whenever anything in this header changes layout
// or meaning; the runner refuses plugins built against another version.
#ifndef KUBIR_CONTROLLERS_CONTROLLER_H_
#define KUBIR_CONTROLLERS_CONTROLLER_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "params.h"
#include "sim/balance.h"
#include "sim/error.h"

// 2: the toolchain record (kubir_controller_toolchain)
// 3: Controller::SummaryEntries
// 4: StepContext::contacts() (the balance read-out without the model ZMP)
// 5: BalanceState::ground_z (the plane of the ZMP and CoP on terrain)
// 6: Signals' declared roles (SignalRole)
// 7: StepContext::drive_limits (the drives' limits, issue 25)
// 8: StepContext::sensors() (the robot's sensors as MuJoCo computes them in
//    mj_step) and control_period(); contacts() and balance() removed (they
//    cost a second constraint solve per step, issue 27)
#define KUBIR_CONTROLLER_ABI_VERSION 9

#define KUBIR_CONTROLLER_STR2(x) #x
#define KUBIR_CONTROLLER_STR(x) KUBIR_CONTROLLER_STR2(x)

// The compiler and standard library this header is compiled with, e.g.
// "gcc 12.2.0; libstdc++ 20220819; cxx11-abi 1".
#if defined(__clang__)
#define KUBIR_CONTROLLER_COMPILER "clang " __clang_version__
#elif defined(__GNUC__)
#define KUBIR_CONTROLLER_COMPILER "gcc " __VERSION__
#else
#define KUBIR_CONTROLLER_COMPILER "unknown compiler"
#endif
#if defined(__GLIBCXX__)
#define KUBIR_CONTROLLER_STDLIB      \
  "libstdc++ " KUBIR_CONTROLLER_STR( \
      __GLIBCXX__) "; cxx11-abi " KUBIR_CONTROLLER_STR(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define KUBIR_CONTROLLER_STDLIB "libc++ " KUBIR_CONTROLLER_STR(_LIBCPP_VERSION)
#else
#define KUBIR_CONTROLLER_STDLIB "unknown standard library"
#endif
#define KUBIR_CONTROLLER_TOOLCHAIN \
  KUBIR_CONTROLLER_COMPILER "; " KUBIR_CONTROLLER_STDLIB

namespace kubir {

constexpr int kControllerAbiVersion = KUBIR_CONTROLLER_ABI_VERSION;

// What the runner reads a signal for, beyond logging it (declared by the
// controller, never guessed from the name).
enum class SignalRole {
  // 1 while the controller's plan is in single support, else 0: the
  // summary's planned single-support figures (runner.h RunSummary)
  kPlannedSingleSupport,
};

// Named scalar signals a controller exposes to the log ("sig_<name>" columns)
// and to video overlays: register pointers to your own members at Reset();
// the runner reads them at each logged sample, so updating them costs nothing.
class Signals {
 public:
  void Add(const std::string& name, const double* value) {
    entries_.emplace_back(name, value);
  }
  // a signal the runner also reads for `role` (the last one declared counts)
  void Add(const std::string& name, const double* value, SignalRole role) {
    Add(name, value);
    roles_.emplace_back(role, value);
  }
  const std::vector<std::pair<std::string, const double*>>& entries() const {
    return entries_;
  }
  // the signal declared for `role`, or null
  const double* Role(SignalRole role) const {
    const double* found = nullptr;
    for (const auto& [r, value] : roles_) {
      if (r == role) found = value;
    }
    return found;
  }
  void Clear() {
    entries_.clear();
    roles_.clear();
  }

 private:
  std::vector<std::pair<std::string, const double*>> entries_;
  std::vector<std::pair<SignalRole, const double*>> roles_;
};

class StepContext;

// What a controller receives once, before the first step. `d` holds the
// initial state (keyframe, perturbation) after mj_forward.
struct ControllerSetup {
  const mjModel* m = nullptr;
  const mjData* d = nullptr;
  // the step context as the first step will see it, for planning before the
  // run (ABI 9): its drive_limits are the drives' at the initial state (the
  // windings at ambient), as at the first step, whose drives have not yet
  // stepped; time and sensors are the initial ones. Null when a controller
  // is reset outside a run (then plan at the first step).
  const StepContext* context = nullptr;
  const Params* params = nullptr;
  Signals* signals = nullptr;  // register log signals here
  std::uint64_t seed = 0;      // the scenario's seed (for your own mt19937_64)
  std::string scenario_dir;    // folder of the scenario file (for data files)
};

// What one actuator's drive can give (StepContext::drive_limits), in the
// units of ctrl (motor torque, N m) and of the motor shaft (rad/s). The
// drive turns a ctrl into current ctrl / kM and cuts it to what the
// amplifier's current limit and its supply voltage at the motor's speed
// allow (scenarios/README.md, `drives`).
struct DriveLimitsView {
  bool modeled = false;    // false: `drives: ideal`, the ctrlrange is the limit
  double motor_speed = 0;  // the speed these limits are for [rad/s]
  double ratio = 0;        // motor rad per unit of the actuated dof (rad or m)
  // the ctrl range the drive passes at that speed (beyond it, it is cut)
  double ctrl_max = 0, ctrl_min = 0;
  double no_load_speed = 0;         // at the supply voltage [rad/s]
  double current_limit_torque = 0;  // kM x the amplifier's current limit
  double rated_torque = 0;          // the motor's continuous torque [N m]
  double winding_temperature = 0, max_winding_temperature = 0;  // [C]
};

// ---- the robot's sensors (StepContext::sensors) ----------------------------
// What the model's sensors (model/kubir.xml <sensor>) read, as MuJoCo
// computes them inside mj_step: at a controller tick of step k, a sensor of
// latency L (whole steps, default 1) gives its reading of the state of step
// k - L (its `stamp`), with the scenario's noise and bias (scenarios/
// README.md, `sensors`). Latency 1 is MuJoCo's own timing: the readings of
// the transition just taken (state t_{k-1} with ctrl t_{k-1}; forces,
// contacts and accelerations included), no second solve.

// A 6-axis force/torque sensor: the model's `force` and `torque` sensors on
// one site (KUBIR: `<side>_ankle_force` / `_torque` on `<side>_ankle_ft`).
struct ForceTorqueReading {
  bool present = false;
  double stamp = 0;  // time of the state read [s]
  // the reading, site frame, about the site's origin: the wrench the body
  // above the sensor exerts on the part below it (the foot), MuJoCo's sign
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // [N m]
  // the sensor's pose in the world at this tick: the robot's kinematics
  // (the ideal estimator's base and the joints), not a measurement
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();  // site to world
  // the foot's accelerometer at the COM of the part below the sensor
  // (`<side>_foot_accel`; same latency and stamp), in this site's frame:
  // a - g, +g up at rest (for the part's inertia compensation)
  bool accel_present = false;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // [m/s^2]
  // constants of the model: the part below the sensor (taken as rigid),
  // its mass [kg] and COM (site frame) [m], and the sole plane's depth
  // below the sensor along the site's -z [m] (0: no `<side>_sole` site)
  double mass_below = 0;
  Eigen::Vector3d com_below = Eigen::Vector3d::Zero();
  double sole_height = 0;
};

// The IMU: `imu_gyro`, `imu_accel` and `imu_quat` on the `imu` site (on the
// trunk, which is fixed to the pelvis: the pelvis's orientation).
struct ImuReading {
  bool present = false;
  double stamp = 0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();      // site frame [rad/s]
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();     // site frame, +g at rest
  Eigen::Vector4d quat = Eigen::Vector4d(1, 0, 0, 0);  // w x y z, site->world
};

// The joints' encoders and the drives' current sensors, per actuator (in
// actuator order): the `<actuator>_pos` / `<actuator>_vel` sensors of the
// actuator's joint (a linkage's: its hinge), the drive's motor current.
struct JointReadings {
  double stamp = 0;
  std::vector<char> present;      // the actuator's joint has both sensors
  std::vector<double> q;          // [rad] (or m: a slide)
  std::vector<double> qd;         // [rad/s]
  bool currents_modeled = false;  // false: `drives: ideal`, current is 0
  double current_stamp = 0;
  std::vector<double> current;  // motor current [A]
};

// The floating base as an ideal estimator would give it: the true state of
// this tick, no noise, no latency (a stand-in for a state estimator).
struct BaseEstimate {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();       // pelvis origin [m]
  Eigen::Vector4d quat = Eigen::Vector4d(1, 0, 0, 0);  // w x y z
  Eigen::Vector3d lin_vel = Eigen::Vector3d::Zero();   // world frame [m/s]
  Eigen::Vector3d ang_vel = Eigen::Vector3d::Zero();   // pelvis frame [rad/s]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       // whole-body COM [m]
};

struct SensorReadings {
  std::array<ForceTorqueReading, 2> foot;  // [0] left, [1] right ankle F/T
  ImuReading imu;
  JointReadings joints;
  BaseEstimate base;
};

// Read-only per-step information the runner provides.
class StepContext {
 public:
  virtual ~StepContext() = default;
  virtual double time() const = 0;        // sim time of this step [s]
  virtual std::int64_t step() const = 0;  // step index, 0 at the start
  virtual double timestep() const = 0;    // m->opt.timestep [s]
  // the controller's period: the scenario's `sensors.control_rate` (the
  // controller runs every control_period / timestep steps; its ctrl is held
  // between its ticks); timestep() by default [s]
  virtual double control_period() const = 0;
  // The robot's sensors at this tick (see SensorReadings). Free: read from
  // what mj_step computed, no pipeline stage is run for it.
  virtual const SensorReadings& sensors() const = 0;
  // The limits of actuator `actuator`'s drive at motor speed `motor_speed`
  // [rad/s] (the present winding temperature), or at its present speed (the
  // one-argument form: the speed of the state this step starts from).
  // modeled is false with `drives: ideal` or an actuator out of range.
  virtual DriveLimitsView drive_limits(int actuator) const {
    (void)actuator;
    return {};
  }
  virtual DriveLimitsView drive_limits(int actuator, double motor_speed) const {
    (void)actuator, (void)motor_speed;
    return {};
  }
};

class Controller {
 public:
  virtual ~Controller() = default;

  // Look up joints and actuators by name here (never by index), size every
  // buffer, read all parameters; throw kubir::Error on bad input.
  virtual void Reset(const ControllerSetup& setup) = 0;

  // Called once per control tick (every physics step at the default
  // control rate), after positions and velocities of the current state are
  // computed (mj_step1): write d->ctrl (motor torques, N m); the runner holds
  // it until the next tick. Should not allocate; an exception fails the run. A
  // ctrl of +-inf or beyond +-mjMAXVAL is clamped to the actuator's ctrlrange
  // by the runner with a warning in summary.json (NaN fails the run).
  virtual void Step(const mjModel* m, mjData* d, const StepContext& ctx) = 0;

  // Current phase for logs and video ("" if none). Return nullptr (the
  // default) to declare that this controller has no phases: the log then has
  // no phase column. Commas, quotes, '%' and control characters are written
  // to log.csv percent-encoded ("a,b" -> "a%2Cb").
  virtual const char* Phase() const { return nullptr; }

  // Optional figures of the controller's own for summary.json, added when a
  // run completes: (top-level key, JSON text) pairs, e.g. ("generator",
  // "\"preview\""). A key summary.json already has is overwritten, so use
  // names of your own.
  virtual void SummaryEntries(
      std::vector<std::pair<std::string, std::string>>* entries) const {
    (void)entries;
  }

  // Optional scene decorations for video (add geoms to scn->geoms).
  virtual void Decorate(const mjModel* m, const mjData* d,
                        mjvScene* scn) const {
    (void)m;
    (void)d;
    (void)scn;
  }
};

}  // namespace kubir

// The plugin's C entry points. The ABI-version query is unversioned so the
// runner can always ask; the toolchain query (ABI >= 2) names the compiler
// and standard library; the factory's name carries the version, so a plugin
// of another version cannot be created by mistake.
#define KUBIR_CONTROLLER_CAT2(a, b) a##b
#define KUBIR_CONTROLLER_CAT(a, b) KUBIR_CONTROLLER_CAT2(a, b)
#define KUBIR_CONTROLLER_FACTORY \
  KUBIR_CONTROLLER_CAT(kubir_controller_create_v, KUBIR_CONTROLLER_ABI_VERSION)
#define KUBIR_CONTROLLER_DESTROY \
  KUBIR_CONTROLLER_CAT(kubir_controller_destroy_v, KUBIR_CONTROLLER_ABI_VERSION)
#define KUBIR_CONTROLLER_FACTORY_NAME \
  "kubir_controller_create_v" KUBIR_CONTROLLER_STR(KUBIR_CONTROLLER_ABI_VERSION)
#define KUBIR_CONTROLLER_DESTROY_NAME                \
  "kubir_controller_destroy_v" KUBIR_CONTROLLER_STR( \
      KUBIR_CONTROLLER_ABI_VERSION)

// Registers `Class` (default-constructible, derived from kubir::Controller)
// as this plugin's controller. Use once per plugin, at global scope.
#define KUBIR_REGISTER_CONTROLLER(Class)                                 \
  extern "C" __attribute__((visibility("default"))) int                  \
  kubir_controller_abi_version() {                                       \
    return KUBIR_CONTROLLER_ABI_VERSION;                                 \
  }                                                                      \
  extern "C" __attribute__((visibility("default"))) int                  \
  kubir_controller_mujoco_version() {                                    \
    return mjVERSION_HEADER;                                             \
  }                                                                      \
  extern "C" __attribute__((visibility("default"))) const char*          \
  kubir_controller_toolchain() {                                         \
    return KUBIR_CONTROLLER_TOOLCHAIN;                                   \
  }                                                                      \
  extern "C" __attribute__((visibility("default"))) ::kubir::Controller* \
  KUBIR_CONTROLLER_FACTORY() {                                           \
    return new Class();                                                  \
  }                                                                      \
  extern "C" __attribute__((visibility("default"))) void                 \
  KUBIR_CONTROLLER_DESTROY(::kubir::Controller* c) {                     \
    delete c;                                                            \
  }

#endif  // KUBIR_CONTROLLERS_CONTROLLER_H_
