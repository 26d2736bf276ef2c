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
#define KUBIR_CONTROLLER_ABI_VERSION 7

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

// What a controller receives once, before the first step. `d` holds the
// initial state (keyframe, perturbation) after mj_forward.
struct ControllerSetup {
  const mjModel* m = nullptr;
  const mjData* d = nullptr;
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

// Read-only per-step information the runner provides.
class StepContext {
 public:
  virtual ~StepContext() = default;
  virtual double time() const = 0;        // sim time of this step [s]
  virtual std::int64_t step() const = 0;  // step index, 0 at the start
  virtual double timestep() const = 0;    // m->opt.timestep [s]
  // Model ZMP, contact CoP, feet contacts, support polygon, COM for the
  // current state. Computed on first call within a step (at most once per
  // step; free when unused). It is evaluated with the ctrl currently in
  // d->ctrl, i.e. the previous step's command unless you already wrote new
  // values: call it before writing ctrl (a sensor's one-step latency).
  virtual const BalanceState& balance() const = 0;
  // The cheap part of balance(): feet contacts (forces, CoPs), the contact
  // CoP, the support polygon and the COM, without the model ZMP (zmp,
  // fz_model and zmp_margin are 0). Same state and ctrl as balance(), at
  // most once per step, shared with it: a later balance() in the same step
  // only adds the ZMP (mj_rnePostConstraint and eq 5.7 over every body).
  virtual const BalanceState& contacts() const = 0;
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

  // Called once per physics step, after positions and velocities of the
  // current state are computed (mj_step1): write d->ctrl (motor torques,
  // N m). Should not allocate; an exception fails the run. A ctrl of +-inf
  // or beyond +-mjMAXVAL is clamped to the actuator's ctrlrange by the
  // runner with a warning in summary.json (NaN fails the run).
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
