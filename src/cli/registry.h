// Subcommand registry of the `kubir` command line. Each src/cli/<name>.cc
// adds its subcommands with one KUBIR_CLI_COMMAND(...) line; main.cc needs no
// edit when a subcommand is added.
#ifndef KUBIR_CLI_REGISTRY_H_
#define KUBIR_CLI_REGISTRY_H_

#include <CLI/CLI.hpp>
#include <functional>

namespace kubir::cli {

using Registrar = std::function<void(CLI::App& app)>;

// `order` sorts the subcommands in --help.
struct Registration {
  Registration(int order, Registrar fn);
};

void RegisterAll(CLI::App& app);

// Exit status a subcommand callback wants main() to return (default 0).
void SetExitCode(int code);
int ExitCode();

}  // namespace kubir::cli

#define KUBIR_CLI_CONCAT2(a, b) a##b
#define KUBIR_CLI_CONCAT(a, b) KUBIR_CLI_CONCAT2(a, b)
#define KUBIR_CLI_COMMAND(order, fn)                                          \
  static ::kubir::cli::Registration KUBIR_CLI_CONCAT(kubir_cli_registration_, \
                                                     __LINE__)(order, fn)

#endif  // KUBIR_CLI_REGISTRY_H_
