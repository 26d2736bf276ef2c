// kubir: the KUBIR-Sim command line.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <utility>
#include <vector>

#include "cli/registry.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir::cli {

namespace {

std::vector<std::pair<int, Registrar>>& Registry() {
  static std::vector<std::pair<int, Registrar>> r;
  return r;
}

int& ExitCodeStore() {
  static int code = 0;
  return code;
}

}  // namespace

Registration::Registration(int order, Registrar fn) {
  Registry().emplace_back(order, std::move(fn));
}

void RegisterAll(CLI::App& app) {
  auto& r = Registry();
  std::stable_sort(r.begin(), r.end(), [](const auto& a, const auto& b) {
    return a.first < b.first;
  });
  for (auto& [order, fn] : r) fn(app);
}

void SetExitCode(int code) { ExitCodeStore() = code; }
int ExitCode() { return ExitCodeStore(); }

}  // namespace kubir::cli

int main(int argc, char** argv) {
  kubir::InstallMujocoHandlers();
  // a file-size limit becomes a write error the run reports, not a core dump
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "KUBIR-Sim: a MuJoCo walking simulator for the 25-DOF KUBIR biped"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "kubir-sim 0.1.0 (MuJoCo " +
                                        std::to_string(mj_version()) + ")");
  kubir::cli::RegisterAll(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const kubir::Error& e) {
    std::fprintf(stderr, "kubir: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kubir: internal error: %s\n", e.what());
    return 2;
  } catch (...) {
    std::fprintf(stderr, "kubir: internal error: unknown exception\n");
    return 2;
  }
  return kubir::cli::ExitCode();
}
