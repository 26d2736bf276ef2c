#include "render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/mujoco_handles.h"
#include "sim/process.h"
#include "sim/temp_files.h"

extern char** environ;

namespace kubir::render {

namespace {

constexpr size_t kLogTailChars = 1500;  // of ffmpeg's stderr in messages

// output path split into folder, file name and extension (with the dot)
struct PathParts {
  std::string dir;
  std::string base;
  std::string ext;
};

PathParts SplitPath(const std::string& path) {
  PathParts p;
  const size_t slash = path.rfind('/');
  p.dir = slash == std::string::npos ? "." : path.substr(0, slash);
  if (p.dir.empty()) p.dir = "/";
  p.base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = p.base.rfind('.');
  if (dot != std::string::npos && dot > 0) p.ext = p.base.substr(dot);
  return p;
}

bool IsWritableDir(const std::string& dir) {
  struct stat st;
  return stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode) &&
         access(dir.c_str(), W_OK | X_OK) == 0;
}

// the folder that will hold the output must exist and be writable
void CheckOutputFolder(const std::string& what, const std::string& path,
                       const std::string& dir) {
  if (!IsWritableDir(dir)) {
    throw Error(what + " '" + path + "': folder '" + dir +
                "' does not exist or is not writable");
  }
}

std::string RequireFfmpeg() {
  std::string exe = FindOnPath("ffmpeg");
  if (exe.empty()) {
    throw Error(
        "render: 'ffmpeg' not found on PATH (needed for video and PNG "
        "output; Debian package ffmpeg)");
  }
  return exe;
}

std::string FormatFps(double fps) {
  char buf[32];
  if (std::fabs(fps - std::round(fps)) < 1e-9) {
    std::snprintf(buf, sizeof(buf), "%d", static_cast<int>(std::round(fps)));
  } else {
    std::snprintf(buf, sizeof(buf), "%.6f", fps);
  }
  return buf;
}

std::string SizeArg(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// ffmpeg reading raw RGB frames from stdin
std::vector<std::string> RawInputArgs(const std::string& exe, int w, int h,
                                      double fps) {
  return {exe,  "-hide_banner", "-nostats", "-loglevel", "error", "-y",
          "-f", "rawvideo",     "-pix_fmt", "rgb24",     "-s",    SizeArg(w, h),
          "-r", FormatFps(fps), "-i",       "-"};
}

// an output file name for ffmpeg: "file:" in front, so no name is read as
// another protocol ("pipe:", "tcp:", ...); in an image2 pattern a '%' of
// the folder's name is written "%%"
std::string FfmpegFile(const std::string& path, bool pattern = false) {
  std::string o = "file:";
  for (const char c : path)
    o += pattern && c == '%' ? std::string("%%") : std::string(1, c);
  return o;
}

struct Child {
  pid_t pid = -1;
  int fd = -1;  // write end of its stdin
  std::string log_path;
};

// starts args[0] with stdin from a new pipe, stdout to /dev/null and stderr
// to a temporary log file; all our descriptors are close-on-exec
Child Spawn(const std::vector<std::string>& args) {
  Child c;
  std::string log_name = TempFolder() + "/kubir_ffmpeg_XXXXXX.log";
  int log_fd = mkostemps(log_name.data(), 4, O_CLOEXEC);
  if (log_fd < 0)
    throw Error("render: cannot create a log file in '" + TempFolder() +
                "' (TMPDIR)");
  c.log_path = log_name;
  int pipe_fd[2];
  if (pipe2(pipe_fd, O_CLOEXEC) != 0) {
    close(log_fd);
    throw Error("render: cannot create a pipe to ffmpeg: " +
                std::string(std::strerror(errno)));
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, pipe_fd[0], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, log_fd, 2);
  std::vector<char*> argv;
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int rc =
      posix_spawn(&c.pid, args[0].c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(pipe_fd[0]);
  close(log_fd);
  if (rc != 0) {
    close(pipe_fd[1]);
    std::remove(c.log_path.c_str());
    throw Error("render: cannot start '" + args[0] + "': " + std::strerror(rc));
  }
  c.fd = pipe_fd[1];
  return c;
}

// writes all bytes; a closed pipe gives false (EPIPE), never SIGPIPE
bool WriteAll(int fd, const unsigned char* data, size_t n) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  bool ok = true;
  while (n > 0) {
    ssize_t k = write(fd, data, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      ok = false;
      break;
    }
    data += k;
    n -= static_cast<size_t>(k);
  }
  if (!ok) {
    // drop the SIGPIPE raised for this thread before unblocking it
    const timespec zero = {0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) == SIGPIPE) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

// exit status as text: "" on success
std::string WaitChild(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return "waitpid failed";
  }
  if (WIFEXITED(status)) {
    if (WEXITSTATUS(status) == 0) return "";
    return "ffmpeg exited with status " + std::to_string(WEXITSTATUS(status));
  }
  if (WIFSIGNALED(status)) {
    return "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
  }
  return "ffmpeg ended abnormally";
}

std::string ReadTail(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  if (s.size() > kLogTailChars) s = "..." + s.substr(s.size() - kLogTailChars);
  return s;
}

std::string WithLog(const std::string& msg, const std::string& log) {
  return log.empty() ? msg : msg + ": " + log;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, int width, int height,
                           double fps, VideoFormat format, int queue_frames)
    : path_(path) {
  // check everything before starting ffmpeg
  if (width <= 0 || height <= 0) {
    throw Error("video '" + path + "': size " + SizeArg(width, height) +
                " is not positive");
  }
  if (!(fps > 0) || !std::isfinite(fps)) {
    throw Error("video '" + path + "': fps " + std::to_string(fps) +
                " is not positive");
  }
  if (queue_frames < 1) queue_frames = 1;
  const std::string exe = RequireFfmpeg();
  std::vector<std::string> args = RawInputArgs(exe, width, height, fps);
  args.push_back("-an");
  if (format == VideoFormat::kMp4) {
    const PathParts p = SplitPath(path);
    if (p.ext != ".mp4" && p.ext != ".mkv" && p.ext != ".mov") {
      throw Error("video '" + path + "': extension '" + p.ext +
                  "' not supported; use .mp4, .mkv or .mov");
    }
    if (width % 2 || height % 2) {
      throw Error("video '" + path + "': size " + SizeArg(width, height) +
                  " must be even for yuv420p H.264");
    }
    CheckOutputFolder("video", path, p.dir);
    struct stat st;
    if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
      throw Error("video '" + path + "': is a folder");
    }
    temp_path_ = p.dir + "/." + p.base + ".partial" + p.ext;
    for (const char* a : {"-c:v", "libx264", "-preset", "veryfast", "-pix_fmt",
                          "yuv420p", "-vf", "format=yuv420p"}) {
      args.push_back(a);
    }
    args.push_back(FfmpegFile(temp_path_));
  } else {
    CheckOutputFolder("frames folder", path, path);
    for (const char* a :
         {"-c:v", "png", "-start_number", "0", "-f", "image2"}) {
      args.push_back(a);
    }
    args.push_back(FfmpegFile(path, true) + "/frame_%06d.png");
  }

  frame_bytes_ = static_cast<size_t>(width) * height * 3;
  slots_.assign(queue_frames, std::vector<unsigned char>(frame_bytes_));
  Child c = Spawn(args);
  pid_ = c.pid;
  fd_ = c.fd;
  log_path_ = c.log_path;
  writer_ = std::thread(&VideoEncoder::WriterLoop, this);
}

VideoEncoder::~VideoEncoder() {
  if (!closed_) Abort();
  if (!log_path_.empty()) std::remove(log_path_.c_str());
}

void VideoEncoder::WriterLoop() {
  for (;;) {
    int slot;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return count_ > 0 || closing_ || abort_; });
      if (abort_ || count_ == 0) return;  // closing with an empty queue
      slot = head_;
    }
    const bool ok = WriteAll(fd_, slots_[slot].data(), frame_bytes_);
    std::lock_guard<std::mutex> lock(mu_);
    if (!ok) {
      failed_ = true;
      error_ = "ffmpeg stopped reading frames";
      cv_.notify_all();
      return;
    }
    head_ = (head_ + 1) % static_cast<int>(slots_.size());
    --count_;
    cv_.notify_all();
  }
}

void VideoEncoder::AddFrame(const unsigned char* rgb) {
  if (closed_) throw Error("video '" + path_ + "': frame added after Close()");
  int slot;
  {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [this] {
      return count_ < static_cast<int>(slots_.size()) || failed_;
    });
    if (failed_) {
      lock.unlock();
      const std::string msg = error_;
      Abort();  // ffmpeg has stopped: its log is complete after this
      throw Error(WithLog("video '" + path_ + "': " + msg, FfmpegLog()));
    }
    slot = (head_ + count_) % static_cast<int>(slots_.size());
  }
  // the tail slot is not read by the writer until count_ covers it
  std::memcpy(slots_[slot].data(), rgb, frame_bytes_);
  std::lock_guard<std::mutex> lock(mu_);
  ++count_;
  ++frames_;
  cv_.notify_all();
}

void VideoEncoder::Close() {
  if (closed_) return;
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  cv_.notify_all();
  writer_.join();
  close(fd_);
  fd_ = -1;
  std::string status = WaitChild(pid_);
  pid_ = -1;
  closed_ = true;
  if (status.empty() && failed_) status = error_;
  if (status.empty() && frames_ == 0) status = "no frames were written";
  const std::string log = FfmpegLog();
  std::remove(log_path_.c_str());
  log_path_.clear();
  if (!status.empty()) {
    if (!temp_path_.empty()) std::remove(temp_path_.c_str());
    throw Error(WithLog("video '" + path_ + "': " + status, log));
  }
  if (!temp_path_.empty() &&
      std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw Error("video '" + path_ + "': cannot rename '" + temp_path_ +
                "': " + err);
  }
}

void VideoEncoder::Abort() {
  if (closed_) return;
  closed_ = true;
  {
    std::lock_guard<std::mutex> lock(mu_);
    abort_ = true;
  }
  cv_.notify_all();
  // stop ffmpeg first: a writer blocked in write() then gets EPIPE
  if (pid_ > 0) kill(pid_, SIGKILL);
  if (writer_.joinable()) writer_.join();
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (pid_ > 0) WaitChild(pid_);
  pid_ = -1;
  if (!temp_path_.empty()) std::remove(temp_path_.c_str());
  // the log stays for the caller's message; the destructor removes it
}

std::string VideoEncoder::FfmpegLog() const {
  if (log_path_.empty()) return "";
  return ReadTail(log_path_);
}

void WritePng(const std::string& path, const unsigned char* rgb, int width,
              int height) {
  if (width <= 0 || height <= 0) {
    throw Error("png '" + path + "': size " + SizeArg(width, height) +
                " is not positive");
  }
  const PathParts p = SplitPath(path);
  if (p.ext != ".png") {
    throw Error("png '" + path + "': the file name must end in .png");
  }
  CheckOutputFolder("png", path, p.dir);
  const std::string exe = RequireFfmpeg();
  const std::string temp = p.dir + "/." + p.base + ".partial.png";
  std::vector<std::string> args = RawInputArgs(exe, width, height, 1);
  for (const char* a :
       {"-frames:v", "1", "-c:v", "png", "-f", "image2", "-update", "1"}) {
    args.push_back(a);
  }
  args.push_back(FfmpegFile(temp));

  Child c = Spawn(args);
  const bool ok = WriteAll(c.fd, rgb, static_cast<size_t>(width) * height * 3);
  close(c.fd);
  std::string status = WaitChild(c.pid);
  if (status.empty() && !ok) status = "ffmpeg stopped reading the frame";
  const std::string log = ReadTail(c.log_path);
  std::remove(c.log_path.c_str());
  if (!status.empty()) {
    std::remove(temp.c_str());
    throw Error(WithLog("png '" + path + "': " + status, log));
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(temp.c_str());
    throw Error("png '" + path + "': cannot rename '" + temp + "': " + err);
  }
}

}  // namespace kubir::render
