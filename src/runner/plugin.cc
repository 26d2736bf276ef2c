#include "runner/plugin.h"

#include <dirent.h>
#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <map>

#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

bool IsFile(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string Joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& e : v) s += (s.empty() ? "" : ", ") + e;
  return s.empty() ? "none" : s;
}

}  // namespace

std::vector<std::string> PluginSearchPath() {
  std::vector<std::string> dirs = {BuiltinPluginDir()};
  if (const char* env = std::getenv("KUBIR_PLUGIN_PATH")) {
    std::string s = env;
    size_t start = 0;
    while (start <= s.size()) {
      size_t colon = s.find(':', start);
      if (colon == std::string::npos) colon = s.size();
      if (colon > start) dirs.push_back(s.substr(start, colon - start));
      start = colon + 1;
    }
  }
  return dirs;
}

std::vector<PluginEntry> ListPlugins() {
  std::map<std::string, std::string> found;
  for (const std::string& dir : PluginSearchPath()) {
    DIR* dp = opendir(dir.c_str());
    if (!dp) continue;
    while (dirent* e = readdir(dp)) {
      std::string n = e->d_name;
      if (n.size() <= 3 || n.compare(n.size() - 3, 3, ".so") != 0) continue;
      std::string path = dir + "/" + n;
      if (!IsFile(path)) continue;
      found.emplace(n.substr(0, n.size() - 3), path);  // first one wins
    }
    closedir(dp);
  }
  std::vector<PluginEntry> out;
  for (const auto& [name, path] : found) out.push_back({name, path});
  return out;
}

LoadedController::~LoadedController() {
  if (controller_ && destroy_) destroy_(controller_);
  if (handle_) dlclose(handle_);
}

std::unique_ptr<LoadedController> LoadController(const std::string& name) {
  const std::vector<std::string> dirs = PluginSearchPath();
  std::string path;
  if (name.find('/') == std::string::npos) {
    for (const std::string& dir : dirs) {
      if (IsFile(dir + "/" + name + ".so")) {
        path = dir + "/" + name + ".so";
        break;
      }
    }
  }
  if (path.empty()) {
    std::vector<std::string> names;
    for (const PluginEntry& p : ListPlugins()) names.push_back(p.name);
    throw Error("controller '" + name + "' not found (controllers found: " +
                Joined(names) + "; searched: " + Joined(dirs) +
                "; add folders with KUBIR_PLUGIN_PATH)");
  }

  std::unique_ptr<LoadedController> lc(new LoadedController());
  lc->name_ = name;
  lc->path_ = path;
  dlerror();
  lc->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lc->handle_) {
    const char* e = dlerror();
    throw Error("controller '" + name + "' (" + path +
                "): cannot load: " + (e ? e : "unknown error"));
  }
  auto abi = reinterpret_cast<int (*)()>(
      dlsym(lc->handle_, "kubir_controller_abi_version"));
  if (!abi) {
    throw Error(
        "controller '" + name + "' (" + path +
        "): not a KUBIR controller plugin (no kubir_controller_abi_version; "
        "use KUBIR_REGISTER_CONTROLLER)");
  }
  if (abi() != kControllerAbiVersion) {
    throw Error("controller '" + name + "' (" + path +
                "): built for controller ABI version " + std::to_string(abi()) +
                ", this simulator has version " +
                std::to_string(kControllerAbiVersion) +
                ": rebuild the plugin against "
                "this controllers/controller.h");
  }
  auto mjv = reinterpret_cast<int (*)()>(
      dlsym(lc->handle_, "kubir_controller_mujoco_version"));
  if (mjv && mjv() != mj_version()) {
    throw Error("controller '" + name + "' (" + path +
                "): built against MuJoCo " + std::to_string(mjv()) +
                ", this simulator runs MuJoCo " + std::to_string(mj_version()));
  }
  auto create = reinterpret_cast<Controller* (*)()>(
      dlsym(lc->handle_, KUBIR_CONTROLLER_FACTORY_NAME));
  lc->destroy_ = reinterpret_cast<void (*)(Controller*)>(
      dlsym(lc->handle_, KUBIR_CONTROLLER_DESTROY_NAME));
  if (!create || !lc->destroy_) {
    throw Error("controller '" + name + "' (" + path + "): missing " +
                KUBIR_CONTROLLER_FACTORY_NAME + " or " +
                KUBIR_CONTROLLER_DESTROY_NAME);
  }
  lc->controller_ = create();
  if (!lc->controller_) {
    throw Error("controller '" + name + "' (" + path +
                "): factory returned no controller");
  }
  return lc;
}

}  // namespace kubir
