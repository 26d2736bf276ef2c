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
// Only this header (plus MuJoCo's, Eigen's and sim/balance.h for the
// BalanceState type) is needed: a plugin links no KUBIR library.
// Bump kControllerAbiVersion whenever anything in this header changes layout
// or meaning; the runner refuses plugins built against another version.
#ifndef KUBIR_CONTROLLERS_CONTROLLER_H_
#define KUBIR_CONTROLLERS_CONTROLLER_H_

#include <mujoco/mujoco.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/balance.h"
#include "sim/mujoco_handles.h"  // kubir::Error

#define KUBIR_CONTROLLER_ABI_VERSION 1

namespace kubir {

constexpr int kControllerAbiVersion = KUBIR_CONTROLLER_ABI_VERSION;

// The scenario's `controller.params`, flattened: nested maps become dotted
// keys ("gains.kp"), sequences become lists of numbers. Each typed getter
// throws kubir::Error naming the scenario file, line and parameter. The
// runner rejects parameters the controller never asked for (typos), so read
// every parameter you accept in Reset(), even when you keep its default.
class Params {
 public:
  struct Value {
    std::vector<std::string> items;  // one item for a scalar
    bool is_list = false;
    int line = 0;  // 1-based line in the scenario file (0: not from a file)
  };

  Params() = default;
  explicit Params(std::string origin) : origin_(std::move(origin)) {}

  void Set(const std::string& key, Value v) { values_[key] = std::move(v); }
  bool Has(const std::string& key) const {
    used_.insert(key);
    return values_.count(key) > 0;
  }
  const std::map<std::string, Value>& values() const { return values_; }
  const std::string& origin() const { return origin_; }

  double Double(const std::string& key) const {
    return ToDouble(key, Scalar(key));
  }
  double Double(const std::string& key, double fallback) const {
    return Has(key) ? Double(key) : fallback;
  }
  // a number in [lo, hi]
  double Double(const std::string& key, double fallback, double lo,
                double hi) const {
    double v = Double(key, fallback);
    if (!(v >= lo && v <= hi)) {
      Fail(key, "value " + Format(v) + " is outside [" + Format(lo) + ", " +
                    Format(hi) + "]");
    }
    return v;
  }
  int Int(const std::string& key, int fallback) const {
    if (!Has(key)) return fallback;
    const std::string& s = Scalar(key);
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno != 0 || v < -2147483647L ||
        v > 2147483647L) {
      Fail(key, "expected an integer, got '" + s + "'");
    }
    return static_cast<int>(v);
  }
  bool Bool(const std::string& key, bool fallback) const {
    if (!Has(key)) return fallback;
    const std::string& s = Scalar(key);
    if (s == "true") return true;
    if (s == "false") return false;
    Fail(key, "expected true or false, got '" + s + "'");
    return false;
  }
  std::string String(const std::string& key,
                     const std::string& fallback) const {
    return Has(key) ? Scalar(key) : fallback;
  }
  // a list of numbers; `size` >= 0 demands that many
  std::vector<double> List(const std::string& key, int size = -1) const {
    const Value& v = Get(key);
    if (!v.is_list) Fail(key, "expected a list of numbers");
    if (size >= 0 && static_cast<int>(v.items.size()) != size) {
      Fail(key, "expected " + std::to_string(size) + " numbers, got " +
                    std::to_string(v.items.size()));
    }
    std::vector<double> out;
    for (const std::string& s : v.items) out.push_back(ToDouble(key, s));
    return out;
  }

  // parameters present in the scenario but never read
  std::vector<std::string> Unused() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : values_) {
      if (!used_.count(k)) out.push_back(k);
    }
    return out;
  }
  int LineOf(const std::string& key) const {
    auto it = values_.find(key);
    return it == values_.end() ? 0 : it->second.line;
  }

  [[noreturn]] void Fail(const std::string& key,
                         const std::string& what) const {
    std::string where = origin_.empty() ? std::string("controller") : origin_;
    int line = LineOf(key);
    if (line > 0) where += ":" + std::to_string(line);
    throw Error(where + ": controller parameter 'controller.params." + key +
                "': " + what);
  }

 private:
  const Value& Get(const std::string& key) const {
    used_.insert(key);
    auto it = values_.find(key);
    if (it == values_.end()) Fail(key, "missing (required)");
    return it->second;
  }
  const std::string& Scalar(const std::string& key) const {
    const Value& v = Get(key);
    if (v.is_list) Fail(key, "expected a single value, got a list");
    return v.items.front();
  }
  double ToDouble(const std::string& key, const std::string& s) const {
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || errno == ERANGE || !(v - v == 0)) {
      Fail(key, "expected a finite number, got '" + s + "'");
    }
    return v;
  }
  static std::string Format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v);
    return buf;
  }

  std::string origin_;
  std::map<std::string, Value> values_;
  mutable std::set<std::string> used_;
};

// Named scalar signals a controller exposes to the log ("sig_<name>" columns)
// and to video overlays: register pointers to your own members at Reset();
// the runner reads them at each logged sample, so updating them costs nothing.
class Signals {
 public:
  void Add(const std::string& name, const double* value) {
    entries_.emplace_back(name, value);
  }
  const std::vector<std::pair<std::string, const double*>>& entries() const {
    return entries_;
  }
  void Clear() { entries_.clear(); }

 private:
  std::vector<std::pair<std::string, const double*>> entries_;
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
};

class Controller {
 public:
  virtual ~Controller() = default;

  // Look up joints and actuators by name here (never by index), size every
  // buffer, read all parameters; throw kubir::Error on bad input.
  virtual void Reset(const ControllerSetup& setup) = 0;

  // Called once per physics step, after positions and velocities of the
  // current state are computed (mj_step1): write d->ctrl (motor torques,
  // N m). Must not allocate or throw.
  virtual void Step(const mjModel* m, mjData* d, const StepContext& ctx) = 0;

  // Current phase for logs and video ("" if none). Return nullptr (the
  // default) to declare that this controller has no phases: the log then has
  // no phase column. Must not contain commas or newlines.
  virtual const char* Phase() const { return nullptr; }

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
// runner can always ask; the factory's name carries the version, so a plugin
// of another version cannot be created by mistake.
#define KUBIR_CONTROLLER_CAT2(a, b) a##b
#define KUBIR_CONTROLLER_CAT(a, b) KUBIR_CONTROLLER_CAT2(a, b)
#define KUBIR_CONTROLLER_FACTORY \
  KUBIR_CONTROLLER_CAT(kubir_controller_create_v, KUBIR_CONTROLLER_ABI_VERSION)
#define KUBIR_CONTROLLER_DESTROY \
  KUBIR_CONTROLLER_CAT(kubir_controller_destroy_v, KUBIR_CONTROLLER_ABI_VERSION)
#define KUBIR_CONTROLLER_STR2(x) #x
#define KUBIR_CONTROLLER_STR(x) KUBIR_CONTROLLER_STR2(x)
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
  extern "C" __attribute__((visibility("default"))) ::kubir::Controller* \
  KUBIR_CONTROLLER_FACTORY() {                                           \
    return new Class();                                                  \
  }                                                                      \
  extern "C" __attribute__((visibility("default"))) void                 \
  KUBIR_CONTROLLER_DESTROY(::kubir::Controller* c) {                     \
    delete c;                                                            \
  }

#endif  // KUBIR_CONTROLLERS_CONTROLLER_H_
