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
class LoadedController {
 public:
  ~LoadedController();
  LoadedController(const LoadedController&) = delete;
  LoadedController& operator=(const LoadedController&) = delete;

  Controller* get() const { return controller_; }
  Controller* operator->() const { return controller_; }
  const std::string& name() const { return name_; }
  const std::string& path() const { return path_; }

 private:
  friend std::unique_ptr<LoadedController> LoadController(const std::string&);
  LoadedController() = default;
  void* handle_ = nullptr;
  Controller* controller_ = nullptr;
  void (*destroy_)(Controller*) = nullptr;
  std::string name_, path_;
};

// Finds and loads controller `name`; throws kubir::Error when it is not
// found (listing the controllers found and the folders searched), is not a
// KUBIR controller, or was built for another ABI or MuJoCo version.
std::unique_ptr<LoadedController> LoadController(const std::string& name);

}  // namespace kubir

#endif  // KUBIR_RUNNER_PLUGIN_H_
