// Child processes without a shell: a program and its arguments as a vector,
// started with fork + exec, so no text from a scenario, a sweep file or a
// folder name is ever read as a command (docs/CONVENTIONS.md, Security).
#ifndef KUBIR_SIM_PROCESS_H_
#define KUBIR_SIM_PROCESS_H_

#include <sys/types.h>

#include <string>
#include <vector>

namespace kubir {

// The program's full path if `name` is on PATH (or, holding a '/', is an
// executable file itself), else "".
std::string FindOnPath(const std::string& name);

// where a child's standard streams go: a file name, "" for ours
struct ProcessIo {
  std::string stdin_path = "/dev/null";
  std::string stdout_path = "";
  std::string stderr_path = "";  // written (truncated)
  bool stderr_to_stdout = false;
  std::string cwd = "";  // the child's working folder ("" : ours)
  // the child gets SIGTERM when we die (it must not outlive us)
  bool die_with_parent = true;
};

// Starts argv[0] (looked up on PATH when it holds no '/') with argv as its
// arguments and the default signal dispositions; throws kubir::Error naming
// the program when it cannot be started (not found, not executable).
pid_t StartProcess(const std::vector<std::string>& argv, const ProcessIo& io);

// how a child ended
struct ProcessEnd {
  int exit_code = -1;  // >= 0 when it exited
  int signal = 0;      // > 0 when a signal killed it
  // > 0 when we received SIGINT, SIGTERM or SIGHUP while waiting (it was
  // handed on to the child, then the child was reaped)
  int interrupted_by = 0;
  bool ok() const { return exit_code == 0 && interrupted_by == 0; }
};

// Waits for `pid`; SIGINT, SIGTERM and SIGHUP received meanwhile are sent
// on to the child (our own handlers for them are restored afterwards).
ProcessEnd WaitProcess(pid_t pid);

// StartProcess + WaitProcess, the signals handed on from before the fork
// (WaitProcess alone misses one that comes before it is called).
ProcessEnd RunProcess(const std::vector<std::string>& argv,
                      const ProcessIo& io);

// Runs argv with stdin from /dev/null, its stdout and stderr together in
// *out, in the folder `cwd` ("" : ours).
ProcessEnd RunCapture(const std::vector<std::string>& argv, std::string* out,
                      const std::string& cwd = "");

// "SIGTERM" etc. for the signals we handle, else "signal N"
std::string SignalName(int sig);

}  // namespace kubir

#endif  // KUBIR_SIM_PROCESS_H_
