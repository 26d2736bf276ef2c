#include "sweep/sweep_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "log/progress.h"
#include "sim/error.h"

namespace kubir {

namespace {

using json = nlohmann::json;

std::string ReadText(const std::string& path, bool* ok = nullptr) {
  std::ifstream in(path, std::ios::binary);
  if (ok) *ok = static_cast<bool>(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// writes `text` to path.partial.PID, then renames it over path (the pid:
// Slurm tasks of one sweep may write the same file at once)
void WriteWhole(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial." + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw Error("cannot write '" + tmp + "': " + strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw Error("cannot rename '" + tmp + "' to '" + path +
                "': " + strerror(errno));
}

void MakeDir(const std::string& dir) {
  // the parents first, as `mkdir -p`
  for (size_t at = dir.find('/', 1); at != std::string::npos;
       at = dir.find('/', at + 1))
    mkdir(dir.substr(0, at).c_str(), 0755);
  if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw Error("cannot create the sweep folder '" + dir +
                "': " + strerror(errno));
  struct stat st;
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw Error("cannot use '" + dir + "' as the sweep folder: not a folder");
}

std::string FormatDouble(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// a summary value as table text: numbers in shortest round-trip form
std::string Cell(const json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return "";
  const json& v = j[key];
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number()) return FormatDouble(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

volatile sig_atomic_t g_stop_signal = 0;
void OnStop(int sig) { g_stop_signal = sig; }

}  // namespace

std::string PointDir(const std::string& dir, int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d", index);
  return dir + "/runs/" + buf;
}

SweepLock::SweepLock(const std::string& dir) {
  MakeDir(dir);
  const std::string path = dir + "/sweep.lock";
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error("cannot open the sweep folder's lock '" + path +
                "': " + strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {0};
    const ssize_t n = pread(fd_, buf, sizeof buf - 1, 0);
    close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw Error("cannot lock '" + path + "': " + strerror(err));
    std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' '))
      pid.pop_back();
    throw Error("the sweep folder '" + dir +
                "' is in use by another kubir sweep (pid " +
                (pid.empty() ? std::string("unknown") : pid) + ", holding '" +
                path + "'): wait for it to end or give another --out");
  }
  // the holder's pid, for the message above
  const std::string me = std::to_string(getpid()) + "\n";
  if (ftruncate(fd_, 0) != 0 ||
      pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
    throw Error("cannot write '" + path + "': " + strerror(errno));
}

SweepLock::~SweepLock() {
  if (fd_ < 0) return;
  // emptied first: a pid in the file always names a live holder
  if (ftruncate(fd_, 0) != 0) {
  }
  close(fd_);
}

void PrepareSweepDir(const Sweep& sweep, const std::string& dir) {
  MakeDir(dir);
  MakeDir(dir + "/runs");
  json pts = json::array();
  for (const SweepPoint& p : sweep.points)
    pts.push_back({{"index", p.index}, {"values", p.values}});
  const json j = {{"sweep", sweep.name},     {"file", sweep.path},
                  {"base", sweep.base_path}, {"mode", sweep.mode},
                  {"axes", sweep.axes},      {"points", pts}};
  const std::string text = j.dump(1) + "\n";
  bool ok = false;
  if (ReadText(dir + "/points.json", &ok) != text || !ok)
    WriteWhole(dir + "/points.json", text);
  // writable, even when nothing is to be written
  WriteWhole(dir + "/runs/.writable", "");
  std::remove((dir + "/runs/.writable").c_str());
}

bool PointComplete(const Sweep& sweep, int index, const std::string& dir) {
  const std::string pd = PointDir(dir, index);
  bool ok = false;
  if (ReadText(pd + "/scenario.yaml", &ok) !=
          sweep.points[static_cast<size_t>(index)].scenario_yaml ||
      !ok)
    return false;
  const std::string s = ReadText(pd + "/summary.json", &ok);
  if (!ok) return false;
  const json j = json::parse(s, nullptr, false);
  return !j.is_discarded() && j.is_object() && j.contains("status") &&
         j["status"] == "completed";
}

namespace {
// [bytes] a log.csv row: 231 columns of about 21 characters (measured on
// stand and walk_forward: 4.8 kB), rounded up
constexpr double kLogRowBytes = 5000;
// [bytes] model.xml, summary.json, scenario.yaml and run.log of a point
// (measured: 36 kB), rounded up
constexpr double kPointFixedBytes = 50000;
}  // namespace

double SweepBytesNeeded(const Sweep& sweep, const std::vector<int>& todo) {
  double bytes = 0;
  for (const int i : todo) {
    const SweepPoint& p = sweep.points[static_cast<size_t>(i)];
    bytes += kPointFixedBytes + p.log_rows * kLogRowBytes +
             (p.model_mjb ? static_cast<double>(sweep.model_bytes) : 0.0);
  }
  return bytes;
}

void CheckDiskSpace(const Sweep& sweep, const std::vector<int>& todo,
                    const std::string& dir) {
  struct statvfs fs;
  if (statvfs(dir.c_str(), &fs) != 0) return;  // unknown: the runs will tell
  const double free_bytes =
      static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  const double need = SweepBytesNeeded(sweep, todo);
  if (need <= free_bytes) return;
  char msg[320];
  std::snprintf(msg, sizeof msg,
                "sweep folder '%%s': %zu points need about %.3g GB, the disk "
                "has %.3g GB free%s",
                todo.size(), need / 1e9, free_bytes / 1e9,
                sweep.model_bytes > 0
                    ? " (model_mjb: false in the sweep file drops each "
                      "point's model.mjb, the largest file)"
                    : "");
  std::string m = msg;
  m.replace(m.find("%s"), 2, dir);
  throw Error(m);
}

SweepRunResult RunSweep(const Sweep& sweep, const SweepRunOptions& opt) {
  SweepRunResult res;
  res.points = static_cast<int>(sweep.points.size());
  std::vector<int> queue;
  for (const SweepPoint& p : sweep.points) {
    if (opt.task >= 0 && p.index != opt.task) continue;
    if (PointComplete(sweep, p.index, opt.out_dir))
      ++res.skipped;
    else
      queue.push_back(p.index);
  }
  CheckDiskSpace(sweep, queue, opt.out_dir);
  const int total = static_cast<int>(queue.size());
  // the sweep takes SIGINT/SIGTERM/SIGHUP and hands them on to the running
  // points (each in its own process group, so a terminal's ^C reaches them
  // once); a point whose sweep dies (even by SIGKILL) gets SIGTERM
  struct sigaction sa {
  }, old_int{}, old_term{}, old_hup{};
  sa.sa_handler = OnStop;
  sigemptyset(&sa.sa_mask);
  g_stop_signal = 0;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  sigaction(SIGHUP, &sa, &old_hup);
  const pid_t sweep_pid = getpid();
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
        .count();
  };
  auto draw = [&](int running) {
    if (!opt.progress) return;
    const int done = res.ran;
    char eta[32] = "--";
    if (done > 0) {
      const double left = elapsed() / done * (total - done);
      std::snprintf(eta, sizeof eta, "%d:%02d", static_cast<int>(left) / 60,
                    static_cast<int>(left) % 60);
    }
    DrawProgress("sweep", total ? static_cast<double>(done) / total : 1.0,
                 "%d/%d points, %d running, %d failed, ETA %s", done, total,
                 running, res.failed, eta);
  };
  std::map<pid_t, int> running;
  std::map<pid_t, std::chrono::steady_clock::time_point> started;
  size_t next = 0;
  bool forwarded = false;
  draw(0);
  while (next < queue.size() || !running.empty()) {
    while (!g_stop_signal && res.error.empty() && next < queue.size() &&
           static_cast<int>(running.size()) < std::max(1, opt.jobs)) {
      const int i = queue[next++];
      const std::string pd = PointDir(opt.out_dir, i);
      const std::string scen = pd + "/scenario.yaml", log = pd + "/run.log";
      pid_t pid = -1;
      // a point that cannot be started (a file where its folder goes, a
      // full disk) ends the dispatch; the running ones finish, the table
      // is written, and the error is the sweep's
      try {
        MakeDir(pd);
        // a fresh start: no earlier outputs left to pass for this run's
        for (const char* f : {"/summary.json", "/log.csv", "/log.csv.partial",
                              "/summary.json.partial", "/report.html"})
          std::remove((pd + f).c_str());
        WriteWhole(scen, sweep.points[static_cast<size_t>(i)].scenario_yaml);
        pid = fork();
        if (pid < 0)
          throw Error(std::string("sweep: fork: ") + strerror(errno));
      } catch (const Error& e) {
        res.error = "point " + std::to_string(i) + ": " + e.what();
        break;
      }
      if (pid == 0) {
        setpgid(0, 0);
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != sweep_pid) _exit(127);  // the sweep is gone already
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        signal(SIGHUP, SIG_DFL);
        const int in = open("/dev/null", O_RDONLY);
        const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in >= 0) dup2(in, 0);
        if (out >= 0) {
          dup2(out, 1);
          dup2(out, 2);
        }
        const char* argv[] = {opt.kubir_exe.c_str(),
                              "run",
                              scen.c_str(),
                              "--out",
                              pd.c_str(),
                              nullptr};
        execv(opt.kubir_exe.c_str(), const_cast<char* const*>(argv));
        std::fprintf(stderr, "sweep: cannot start %s: %s\n",
                     opt.kubir_exe.c_str(), strerror(errno));
        _exit(127);
      }
      running[pid] = i;
      started[pid] = std::chrono::steady_clock::now();
      draw(static_cast<int>(running.size()));
    }
    if (g_stop_signal && !forwarded) {
      for (const auto& [pid, i] : running) kill(pid, g_stop_signal);
      forwarded = true;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw Error(std::string("sweep: waitpid: ") + strerror(errno));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const int i = it->second;
    running.erase(it);
    res.point_wall_time += std::chrono::duration<double>(
                               std::chrono::steady_clock::now() - started[pid])
                               .count();
    started.erase(pid);
    ++res.ran;
    if (!PointComplete(sweep, i, opt.out_dir)) ++res.failed;
    draw(static_cast<int>(running.size()));
  }
  if (opt.progress) std::fputc('\n', stderr);
  res.interrupted = g_stop_signal != 0;
  res.signal = g_stop_signal;
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  sigaction(SIGHUP, &old_hup, nullptr);
  res.wall_time = elapsed();
  return res;
}

std::vector<SweepRow> CollectSweep(const std::string& dir) {
  bool ok = false;
  const std::string text = ReadText(dir + "/points.json", &ok);
  if (!ok)
    throw Error("'" + dir +
                "' is not a sweep folder (no points.json; run `kubir sweep "
                "FILE --out " +
                dir + "` first)");
  const json pts = json::parse(text, nullptr, false);
  const std::string damaged = "'" + dir + "/points.json' is damaged";
  if (pts.is_discarded())
    throw Error(damaged + " (not JSON): run the sweep again");
  // every field the table reads, with its type
  std::vector<std::string> axes;
  std::vector<std::pair<int, std::vector<std::string>>> listed;
  try {
    axes = pts.at("axes").get<std::vector<std::string>>();
    if (!pts.at("points").is_array()) throw Error("points is not a list");
    for (const json& p : pts.at("points")) {
      const int index = p.at("index").get<int>();
      if (index < 0 || index > 99999999)
        throw Error("a point's index " + std::to_string(index));
      listed.emplace_back(index,
                          p.at("values").get<std::vector<std::string>>());
      if (listed.back().second.size() != axes.size())
        throw Error("point " + std::to_string(index) + " has " +
                    std::to_string(listed.back().second.size()) +
                    " values for " + std::to_string(axes.size()) + " axes");
    }
  } catch (const json::exception& e) {
    throw Error(damaged + " (" + e.what() + "): run the sweep again");
  } catch (const Error& e) {
    throw Error(damaged + " (" + e.what() + "): run the sweep again");
  }
  std::vector<SweepRow> rows;
  std::vector<std::string> joints;  // first-seen order
  std::vector<json> sums;
  for (const auto& [index, values] : listed) {
    SweepRow r;
    r.index = index;
    r.values = values;
    const std::string pd = PointDir(dir, r.index);
    const std::string s = ReadText(pd + "/summary.json", &ok);
    json j = ok ? json::parse(s, nullptr, false) : json();
    if (!ok || j.is_discarded() || !j.is_object()) {
      j = json::object();
      bool started = false;
      ReadText(pd + "/run.log", &started);
      r.status = started ? "failed" : "not run";
      if (started) r.error = "no summary.json (see run.log)";
    } else {
      r.status = j.value("status", "failed");
      if (j.contains("error") && j["error"].is_string()) r.error = j["error"];
    }
    if (j.contains("joints") && j["joints"].is_object()) {
      for (auto it = j["joints"].begin(); it != j["joints"].end(); ++it)
        if (std::find(joints.begin(), joints.end(), it.key()) == joints.end())
          joints.push_back(it.key());
    }
    rows.push_back(r);
    sums.push_back(j);
  }
  // the figures, in one column order for every row
  for (size_t k = 0; k < rows.size(); ++k) {
    const json& j = sums[k];
    auto& f = rows[k].figures;
    f.emplace_back("fell", Cell(j, "fell"));
    f.emplace_back("fall_time_s", Cell(j, "fall_time"));
    f.emplace_back("sim_time_s", Cell(j, "sim_time"));
    f.emplace_back("distance_m", Cell(j, "distance_forward_m"));
    std::string speed;
    if (j.contains("distance_forward_m") && j.contains("sim_time") &&
        j["sim_time"].is_number() && j["sim_time"].get<double>() > 0 &&
        j["distance_forward_m"].is_number())
      speed = FormatDouble(j["distance_forward_m"].get<double>() /
                           j["sim_time"].get<double>());
    f.emplace_back("speed_mps", speed);
    f.emplace_back("single_support_time_s", Cell(j, "single_support_time_s"));
    f.emplace_back("zmp_inside_fraction", Cell(j, "zmp_inside_fraction"));
    f.emplace_back("max_loop_gap_m", Cell(j, "max_loop_gap_m"));
    for (const std::string& jn : joints) {
      std::string v;
      if (j.contains("joints") && j["joints"].contains(jn))
        v = Cell(j["joints"][jn], "peak_rated_ratio");
      f.emplace_back("peak_ratio_" + jn, v);
    }
    // the motors' demand over the run: 95th percentile, share above rated
    for (const char* stat : {"p95_rated_ratio", "over_rated_fraction"}) {
      const std::string col =
          stat[0] == 'p' ? "p95_ratio_" : "over_rated_fraction_";
      for (const std::string& jn : joints) {
        std::string v;
        if (j.contains("joints") && j["joints"].contains(jn))
          v = Cell(j["joints"][jn], stat);
        f.emplace_back(col + jn, v);
      }
    }
    f.emplace_back("wall_time_s", Cell(j, "wall_time_s"));
  }
  // sweep.csv
  std::string csv = "index";
  for (const std::string& a : axes) csv += "," + CsvField(a);
  csv += ",status";
  if (!rows.empty())
    for (const auto& [name, v] : rows[0].figures) csv += "," + name;
  csv += ",error\n";
  json out_rows = json::array();
  for (const SweepRow& r : rows) {
    csv += std::to_string(r.index);
    for (const std::string& v : r.values) csv += "," + CsvField(v);
    csv += "," + r.status;
    json jr = {{"index", r.index},
               {"dir", PointDir("", r.index).substr(1)},
               {"status", r.status}};
    json vals = json::object();
    for (size_t k = 0; k < axes.size() && k < r.values.size(); ++k)
      vals[axes[k]] = r.values[k];
    jr["values"] = vals;
    for (const auto& [name, v] : r.figures) {
      csv += "," + CsvField(v);
      if (v.empty())
        jr[name] = nullptr;
      else if (v == "true" || v == "false")
        jr[name] = v == "true";
      else
        jr[name] = std::strtod(v.c_str(), nullptr);
    }
    csv += "," + CsvField(r.error) + "\n";
    jr["error"] = r.error.empty() ? json() : json(r.error);
    out_rows.push_back(jr);
  }
  WriteWhole(dir + "/sweep.csv", csv);
  const json whole = {{"sweep", pts.value("sweep", "")},
                      {"file", pts.value("file", "")},
                      {"mode", pts.value("mode", "")},
                      {"axes", axes},
                      {"points", out_rows}};
  WriteWhole(dir + "/sweep.json", whole.dump(1) + "\n");
  return rows;
}

}  // namespace kubir
