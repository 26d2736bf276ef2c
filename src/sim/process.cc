// child processes by fork + exec (see process.h)
#include "sim/process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "sim/error.h"

namespace kubir {

namespace {

// the child the handlers below hand signals on to, and the signal received
volatile sig_atomic_t g_child = 0;
volatile sig_atomic_t g_received = 0;

void Forward(int sig) {
  g_received = sig;
  if (g_child > 0) kill(static_cast<pid_t>(g_child), sig);
}

constexpr int kForwarded[] = {SIGINT, SIGTERM, SIGHUP};

// while alive: SIGINT, SIGTERM and SIGHUP go on to the child (installed
// before the fork, so none is lost in between; one received before
// Attach is sent on by it)
class ForwardSignals {
 public:
  explicit ForwardSignals(pid_t child = 0) {
    g_received = 0;
    g_child = child;
    struct sigaction sa {};
    sa.sa_handler = Forward;
    sigemptyset(&sa.sa_mask);
    for (size_t k = 0; k < 3; ++k) sigaction(kForwarded[k], &sa, &old_[k]);
  }
  ~ForwardSignals() {
    for (size_t k = 0; k < 3; ++k) sigaction(kForwarded[k], &old_[k], nullptr);
    g_child = 0;
  }
  ForwardSignals(const ForwardSignals&) = delete;
  ForwardSignals& operator=(const ForwardSignals&) = delete;
  int received() const { return g_received; }
  void Attach(pid_t child) {
    g_child = child;
    if (g_received) kill(child, g_received);
  }

 private:
  struct sigaction old_[3];
};

// in the child: `path` opened as descriptor `fd` (false on failure)
bool Redirect(const char* path, int flags, int fd) {
  const int f = open(path, flags | O_CLOEXEC, 0644);
  if (f < 0) return false;
  const bool ok = dup2(f, fd) == fd;  // dup2 clears close-on-exec
  close(f);
  return ok;
}

ProcessEnd Reap(pid_t pid, const ForwardSignals& fwd) {
  ProcessEnd end;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error(std::string("waitpid: ") + strerror(errno));
  }
  if (WIFEXITED(status)) end.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) end.signal = WTERMSIG(status);
  end.interrupted_by = fwd.received();
  return end;
}

// fork + exec; `out_fd` >= 0: the child's stdout and stderr
pid_t Start(const std::vector<std::string>& argv, const ProcessIo& io,
            int out_fd) {
  if (argv.empty() || argv[0].empty()) throw Error("no program to start");
  const std::string exe = FindOnPath(argv[0]);
  if (exe.empty())
    throw Error("cannot run '" + argv[0] + "': not found on PATH" +
                (argv[0].find('/') == std::string::npos
                     ? std::string()
                     : std::string(" or not executable")));
  // everything the child needs, made before fork
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // the child writes exec's errno here; end of file means exec succeeded
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0)
    throw Error(std::string("cannot create a pipe: ") + strerror(errno));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(report[0]);
    close(report[1]);
    throw Error(std::string("fork: ") + strerror(errno));
  }
  if (pid == 0) {
    // async-signal-safe calls only from here on
    if (io.die_with_parent) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(127);  // died before prctl
    }
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ, SIGQUIT})
      sigaction(sig, &dfl, nullptr);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    int err = 0;
    if (!io.cwd.empty() && chdir(io.cwd.c_str()) != 0) err = errno;
    if (!err && !Redirect(io.stdin_path.c_str(), O_RDONLY, 0)) err = errno;
    if (!err && out_fd >= 0) {
      if (dup2(out_fd, 1) != 1 || dup2(out_fd, 2) != 2) err = errno;
    } else if (!err) {
      if (!io.stdout_path.empty() &&
          !Redirect(io.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 1))
        err = errno;
      if (!err && io.stderr_to_stdout && dup2(1, 2) != 2) err = errno;
      if (!err && !io.stderr_to_stdout && !io.stderr_path.empty() &&
          !Redirect(io.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 2))
        err = errno;
    }
    if (!err) {
      execv(exe.c_str(), args.data());
      err = errno;
    }
    ssize_t w = write(report[1], &err, sizeof err);
    (void)w;
    _exit(127);
  }
  close(report[1]);
  int err = 0;
  ssize_t n;
  while ((n = read(report[0], &err, sizeof err)) < 0 && errno == EINTR) {
  }
  close(report[0]);
  if (n == static_cast<ssize_t>(sizeof err)) {
    int status;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    throw Error("cannot run '" + exe + "': " + strerror(err));
  }
  return pid;
}

}  // namespace

std::string FindOnPath(const std::string& name) {
  auto executable = [](const std::string& f) {
    struct stat st;
    return stat(f.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
           access(f.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) return executable(name) ? name : "";
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "";
  size_t at = 0;
  while (!path.empty() && at <= path.size()) {
    size_t end = path.find(':', at);
    if (end == std::string::npos) end = path.size();
    const std::string dir = path.substr(at, end - at);
    const std::string full = (dir.empty() ? "." : dir) + "/" + name;
    if (executable(full)) return full;
    at = end + 1;
  }
  return "";
}

pid_t StartProcess(const std::vector<std::string>& argv, const ProcessIo& io) {
  return Start(argv, io, -1);
}

ProcessEnd WaitProcess(pid_t pid) {
  ForwardSignals fwd(pid);
  return Reap(pid, fwd);
}

ProcessEnd RunProcess(const std::vector<std::string>& argv,
                      const ProcessIo& io) {
  ForwardSignals fwd;
  const pid_t pid = Start(argv, io, -1);
  fwd.Attach(pid);
  return Reap(pid, fwd);
}

ProcessEnd RunCapture(const std::vector<std::string>& argv, std::string* out,
                      const std::string& cwd) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw Error(std::string("cannot create a pipe: ") + strerror(errno));
  ForwardSignals fwd;
  pid_t pid;
  try {
    ProcessIo io;
    io.cwd = cwd;
    pid = Start(argv, io, fds[1]);
  } catch (...) {
    close(fds[0]);
    close(fds[1]);
    throw;
  }
  close(fds[1]);
  fwd.Attach(pid);
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out->append(buf, static_cast<size_t>(n));
  }
  close(fds[0]);
  return Reap(pid, fwd);
}

std::string SignalName(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    case SIGKILL:
      return "SIGKILL";
    default:
      return "signal " + std::to_string(sig);
  }
}

}  // namespace kubir
