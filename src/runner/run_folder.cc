#include "runner/run_folder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/error.h"

namespace kubir {

namespace {

bool Exists(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0;
}

// log.csv and a summary.json that says "completed"
bool HoldsCompleteRun(const std::string& dir) {
  if (!Exists(dir + "/" + kLog)) return false;
  std::ifstream in(dir + "/" + kSummary);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.contains("status") && j["status"] == "completed";
}

}  // namespace

void MakeDirs(const std::string& dir) {
  std::string p;
  for (size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || (dir[i] == '/' && i > 0)) {
      p = dir.substr(0, i);
      if (mkdir(p.c_str(), 0777) != 0 && errno != EEXIST) {
        throw Error("output folder '" + dir + "': cannot create '" + p +
                    "': " + std::strerror(errno));
      }
    }
  }
  struct stat st;
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw Error("output folder '" + dir + "': not a folder");
  }
}

void WriteFile(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw Error("cannot create '" + path + "': " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() &&
                  std::fflush(f) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) {
    throw Error("cannot write '" + path + "': " + std::strerror(err));
  }
}

void Commit(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    throw Error("cannot rename '" + from + "' to '" + to +
                "': " + std::strerror(errno));
  }
}

void TrimToLastRow(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR);
  if (fd < 0) return;
  off_t end = lseek(fd, 0, SEEK_END);
  char buf[4096];
  while (end > 0) {
    const off_t start = std::max<off_t>(0, end - sizeof(buf));
    const ssize_t n = pread(fd, buf, end - start, start);
    if (n <= 0) break;
    const char* nl = static_cast<const char*>(memrchr(buf, '\n', n));
    if (nl) {
      end = start + (nl - buf) + 1;
      break;
    }
    end = start;
  }
  if (end >= 0 && ftruncate(fd, end) != 0) {
    // nothing more to do: the summary says the run failed
  }
  close(fd);
}

RunFolder::RunFolder(const std::string& dir) : dir_(dir) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  if (dir_.empty()) throw Error("output folder: empty name");
  struct stat st;
  if (stat(dir_.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) {
    throw Error("output folder '" + dir_ + "': not a folder");
  }
  const size_t slash = dir_.find_last_of('/');
  const std::string parent = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : dir_.substr(0, slash);
  const std::string name =
      slash == std::string::npos ? dir_ : dir_.substr(slash + 1);
  if (name.empty()) throw Error("output folder '" + dir_ + "': not allowed");
  MakeDirs(parent);
  std::string tmpl = parent + "/." + name + ".run-XXXXXX";
  if (name == "." || name == ".." || !mkdtemp(&tmpl[0])) {
    MakeDirs(dir_);
    tmpl = dir_ + "/.run-XXXXXX";
    if (!mkdtemp(&tmpl[0])) {
      throw Error(
          "output folder '" + dir_ +
          "': cannot create a temporary folder: " + std::strerror(errno));
    }
  }
  tmp_ = tmpl;
  // mkdtemp makes it 0700; it may become DIR, so give it mkdir's mode
  const mode_t mask = umask(0);
  umask(mask);
  chmod(tmp_.c_str(), 0777 & ~mask);
}

RunFolder::~RunFolder() {
  if (tmp_.empty() || keep_) return;
  for (const char* f : kRunFiles) std::remove(In(tmp_, f).c_str());
  rmdir(tmp_.c_str());
}

// the complete run (log.csv, summary.json in the temporary folder) lands
// in DIR, replacing the previous run's files
namespace {
// removes the previous run's files in `dir` (kRunFiles) and the plots of a
// `kubir report` page made from them (report/, when report.html is there:
// a report/ folder without it is not the page's and stays)
void RemoveRunFiles(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir + "/report.html", ec)) {
    std::filesystem::remove_all(dir + "/report", ec);
  }
  for (const char* f : kRunFiles) std::remove((dir + "/" + f).c_str());
}
}  // namespace

void RunFolder::Complete() {
  if (!Exists(dir_) && std::rename(tmp_.c_str(), dir_.c_str()) == 0) {
    tmp_.clear();
    return;
  }
  MakeDirs(dir_);
  // the old summary first: DIR never pairs the new log with it
  RemoveRunFiles(dir_);
  Commit(Temp(kLog), In(dir_, kLog));
  for (const char* f : {kModelXml, kModelMjb})
    if (Exists(Temp(f))) Commit(Temp(f), In(dir_, f));
  Commit(Temp(kSummary), In(dir_, kSummary));
  rmdir(tmp_.c_str());
  tmp_.clear();
}

// moves the failed run (log.csv.partial, summary.json) to DIR, or to
// DIR.failed when DIR holds a complete run; returns the folder
std::string RunFolder::Fail() {
  const std::string dest = HoldsCompleteRun(dir_) ? dir_ + ".failed" : dir_;
  if (!Exists(dest) && std::rename(tmp_.c_str(), dest.c_str()) == 0) {
    tmp_.clear();
    return dest;
  }
  try {
    MakeDirs(dest);
    RemoveRunFiles(dest);
    for (const char* f : {kLogPartial, kModelXml, kModelMjb, kSummary}) {
      if (Exists(Temp(f))) Commit(Temp(f), In(dest, f));
    }
  } catch (const Error&) {
    keep_ = true;
    return tmp_;  // left where it is; the message names it
  }
  rmdir(tmp_.c_str());
  tmp_.clear();
  return dest;
}

}  // namespace kubir
