// kubir version: the simulator's and MuJoCo's versions.
#include <cstdio>

#include "cli/registry.h"
#include "sim/mujoco_handles.h"

namespace {

void Register(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("version", "Print the KUBIR-Sim and MuJoCo versions");
  cmd->callback([] {
    std::printf("kubir-sim 0.1.0\nMuJoCo library %d, header %d\n", mj_version(),
                mjVERSION_HEADER);
  });
}

}  // namespace

KUBIR_CLI_COMMAND(90, Register);
