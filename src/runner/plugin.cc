#include "runner/plugin.h"

#include <cxxabi.h>
#include <dirent.h>
#include <dlfcn.h>
#include <elf.h>
#include <link.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <typeinfo>
#include <vector>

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

std::string Demangled(const char* name) {
  int status = 0;
  char* d = abi::__cxa_demangle(name, nullptr, nullptr, &status);
  std::string out = status == 0 && d ? d : name;
  std::free(d);
  return out;
}

#if defined(__x86_64__)
constexpr int kElfMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr int kElfMachine = EM_AARCH64;
#else
constexpr int kElfMachine = -1;  // not checked
#endif

// Why `path` is not a whole shared library for this machine ("" if it is):
// every header and loadable segment must lie inside the file, since dlopen
// maps the segments and touching a page past the end raises SIGBUS.
std::string ElfProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0);
  ElfW(Ehdr) eh;
  if (!in || size < static_cast<std::streamoff>(sizeof(eh)) ||
      !in.read(reinterpret_cast<char*>(&eh), sizeof(eh)) ||
      std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) {
    return "not an ELF shared library";
  }
  if (eh.e_ident[EI_CLASS] != (sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32) ||
      (kElfMachine >= 0 && eh.e_machine != kElfMachine)) {
    return "an ELF file for another machine";
  }
  if (eh.e_type != ET_DYN) return "an ELF file but not a shared library";
  const std::string cut = "truncated or damaged shared library (file of " +
                          std::to_string(size) + " bytes; ";
  const auto inside = [size](std::uint64_t off, std::uint64_t len) {
    return off <= static_cast<std::uint64_t>(size) &&
           len <= static_cast<std::uint64_t>(size) - off;
  };
  if (eh.e_phentsize != sizeof(ElfW(Phdr)) ||
      !inside(eh.e_phoff, std::uint64_t{eh.e_phnum} * eh.e_phentsize)) {
    return cut + "program headers outside it)";
  }
  if (eh.e_shoff != 0 &&
      !inside(eh.e_shoff, std::uint64_t{eh.e_shnum} * eh.e_shentsize)) {
    return cut + "section headers at byte " + std::to_string(eh.e_shoff) + ")";
  }
  std::vector<ElfW(Phdr)> ph(eh.e_phnum);
  in.seekg(static_cast<std::streamoff>(eh.e_phoff));
  if (!in.read(reinterpret_cast<char*>(ph.data()),
               static_cast<std::streamsize>(ph.size() * sizeof(ElfW(Phdr))))) {
    return cut + "program headers unreadable)";
  }
  for (const ElfW(Phdr) & p : ph) {
    if (p.p_type == PT_LOAD && !inside(p.p_offset, p.p_filesz)) {
      return cut + "a segment ends at byte " +
             std::to_string(p.p_offset + p.p_filesz) + ")";
    }
  }
  return "";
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

void LoadedController::Reset(const ControllerSetup& setup) {
  try {
    controller_->Reset(setup);
  } catch (...) {
    Rethrow("Reset", -1);
  }
}

const char* LoadedController::Phase() const {
  try {
    return controller_->Phase();
  } catch (...) {
    Rethrow("Phase", -1);
  }
}

void LoadedController::Rethrow(const char* call, double time) const {
  // runs inside a catch block: the plugin (and the exception's code) is
  // still loaded; only host-owned text leaves this function
  std::string where = "controller '" + name_ + "' " + call;
  if (time >= 0) {
    char t[40];
    std::snprintf(t, sizeof(t), " at t = %.9g s", time);
    where += t;
  }
  try {
    throw;
  } catch (const Error& e) {
    // the plugin's own message (parameter errors name file, line and key)
    throw Error(std::string(e.what()));
  } catch (const std::exception& e) {
    throw Error(where + ": threw " + Demangled(typeid(e).name()) + ": " +
                e.what());
  } catch (...) {
    const std::type_info* t = abi::__cxa_current_exception_type();
    throw Error(where + ": threw an exception of type " +
                (t ? Demangled(t->name()) : std::string("unknown")) +
                " (not derived from std::exception)");
  }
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

  const std::string elf = ElfProblem(path);
  if (!elf.empty()) {
    throw Error("controller '" + name + "' (" + path +
                "): cannot load: " + elf + "; rebuild it");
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
  auto toolchain = reinterpret_cast<const char* (*)()>(
      dlsym(lc->handle_, "kubir_controller_toolchain"));
  const std::string ours = KUBIR_CONTROLLER_TOOLCHAIN;
  const std::string theirs = toolchain ? toolchain() : "unrecorded";
  if (theirs != ours) {
    throw Error("controller '" + name + "' (" + path + "): built with " +
                theirs + ", this simulator with " + ours +
                ": C++ types cross the plugin boundary, so rebuild the plugin "
                "with the simulator's compiler and standard library");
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
