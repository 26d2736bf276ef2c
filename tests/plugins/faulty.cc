// A controller plugin that misbehaves on request, for the runner's
// reliability tests: it throws (std::runtime_error, its own std::exception,
// a type not derived from std::exception, kubir::Error) from Reset or Step,
// raises SIGINT/SIGTERM, ends the process (exit(0), quick_exit(0)), writes
// +-inf or 1e300 as ctrl, a NaN applied force (MuJoCo then resets the data
// on the bad acceleration), or reports a phase with commas and newlines.
// Otherwise a PD hold of one joint.
#include <csignal>
#include <cstdlib>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>

#include "controller.h"
#include "held_joint.h"

namespace {

// an exception whose what() text lives in this library's read-only data
class PluginError : public std::exception {
 public:
  const char* what() const noexcept override {
    return "faulty plugin: PluginError text kept in the plugin";
  }
};

// not derived from std::exception
struct PluginFault {
  int code = 7;
};

class Faulty : public kubir::Controller {
 public:
  void Reset(const kubir::ControllerSetup& s) override {
    fault_ = s.params->String("fault", "none");
    in_reset_ = s.params->String("in", "step") == "reset";
    at_ = s.params->Double("at", 0);
    phase_ = s.params->String("phase", "ok");
    ctrl_ = s.params->String("ctrl", "pd");
    held_.Find(s);
    if (in_reset_) Fault();
  }
  void Step(const mjModel* m, mjData* d,
            const kubir::StepContext& ctx) override {
    double u = held_.Pd(m, d, 30, 2);
    if (ctx.time() >= at_) {
      if (!in_reset_ && !done_) {
        done_ = true;
        Fault();
      }
      if (ctrl_ == "inf") u = std::numeric_limits<double>::infinity();
      if (ctrl_ == "-inf") u = -std::numeric_limits<double>::infinity();
      if (ctrl_ == "huge") u = 1e300;
      if (ctrl_ == "nan_force")
        d->qfrc_applied[0] = std::numeric_limits<double>::quiet_NaN();
    }
    d->ctrl[held_.actuator()] = u;
  }
  const char* Phase() const override { return phase_.c_str(); }

 private:
  void Fault() {
    if (fault_ == "runtime_error") throw std::runtime_error("faulty: boom");
    if (fault_ == "custom_std") throw PluginError();
    if (fault_ == "custom") throw PluginFault();
    if (fault_ == "kubir_error") throw kubir::Error("faulty: kubir::Error");
    if (fault_ == "sigint") std::raise(SIGINT);
    if (fault_ == "sigterm") std::raise(SIGTERM);
    if (fault_ == "sighup") std::raise(SIGHUP);
    if (fault_ == "exit") std::exit(0);
    if (fault_ == "quick_exit") std::quick_exit(0);
  }

  std::string fault_, phase_, ctrl_;
  bool in_reset_ = false, done_ = false;
  kubir::test::HeldJoint held_;
  double at_ = 0;
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(Faulty)
