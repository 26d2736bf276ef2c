// Loading controller plugins (controllers/controller.h) by name from the
// plugin search path: the build's plugin folder, then KUBIR_PLUGIN_PATH.
#ifndef KUBIR_RUNNER_PLUGIN_H_
#define KUBIR_RUNNER_PLUGIN_H_

#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"

namespace kubir {

// The folders searched, in order: BuiltinPluginDir(), then each entry of the
// colon-separated KUBIR_PLUGIN_PATH.
std::vector<std::string> PluginSearchPath();

struct PluginEntry {
  std::string name;  // file stem: the name scenarios use
  std::string path;  // the first <dir>/<name>.so on the search path
};
// Every <name>.so on the search path (first one wins), sorted by name.
std::vector<PluginEntry> ListPlugins();

// A controller created by a plugin; keeps the library loaded while it lives.
// Call the controller through Reset/Step/Phase here: they catch whatever the
// plugin throws while the plugin is still loaded and rethrow it as a
// kubir::Error holding the message (an exception object whose code lives in
// the plugin must not outlive the library: the owner's destructor may
// dlclose it during the unwinding).
class LoadedController {
 public:
  ~LoadedController();
  LoadedController(const LoadedController&) = delete;
  LoadedController& operator=(const LoadedController&) = delete;

  void Reset(const ControllerSetup& setup);
  void Step(const mjModel* m, mjData* d, const StepContext& ctx) {
    try {
      controller_->Step(m, d, ctx);
    } catch (...) {
      Rethrow("Step", ctx.time());
    }
  }
  const char* Phase() const;

  Controller* get() const { return controller_; }
  Controller* operator->() const { return controller_; }
  const std::string& name() const { return name_; }
  const std::string& path() const { return path_; }

 private:
  friend std::unique_ptr<LoadedController> LoadController(const std::string&);
  LoadedController() = default;
  // the exception in flight as a kubir::Error naming the controller
  [[noreturn]] void Rethrow(const char* call, double time) const;
  void* handle_ = nullptr;
  Controller* controller_ = nullptr;
  void (*destroy_)(Controller*) = nullptr;
  std::string name_, path_;
};

// Finds and loads controller `name`; throws kubir::Error when it is not
// found (listing the controllers found and the folders searched), is not a
// whole ELF shared library (checked before dlopen: mapping a truncated file
// would crash with SIGBUS), is not a KUBIR controller, or was built for
// another ABI or MuJoCo version or with another compiler or standard library.
std::unique_ptr<LoadedController> LoadController(const std::string& name);

}  // namespace kubir

#endif  // KUBIR_RUNNER_PLUGIN_H_
