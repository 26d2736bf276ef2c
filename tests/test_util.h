// Shared helpers of the test suites that read run outputs or run the
// `kubir` program: files, log.csv, and a command's status and output.
#ifndef KUBIR_TESTS_TEST_UTIL_H_
#define KUBIR_TESTS_TEST_UTIL_H_

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "log/log_reader.h"
#include "log/log_writer.h"

namespace kubir::testing {

inline bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The one output folder helper of the suites: <build>/<area>/<name>
// (TestOutPath: the path alone, to read a run again), TestOutDir: emptied (the
// folder and a failed run's <name>.failed beside it removed) and its parent
// made. A run makes the folder itself; a test that writes there first makes it
// (std::filesystem::create_directories). Each test gives its own name: ctest
// runs the tests in parallel processes.
inline std::string TestOutPath(const std::string& area,
                               const std::string& name) {
  return std::string(KUBIR_BINARY_DIR) + "/" + area + "/" + name;
}
inline std::string TestOutDir(const std::string& area,
                              const std::string& name) {
  namespace fs = std::filesystem;
  const std::string d = TestOutPath(area, name);
  fs::remove_all(d);
  fs::remove_all(d + ".failed");
  fs::create_directories(fs::path(d).parent_path());
  return d;
}

// this test's own folder <build>/<area>/<Suite>.<Test>, made: emptied
// (TestOutDir) the first time the test asks, the same path after
inline std::string ThisTestDir(const std::string& area) {
  static std::string test, dir;
  const ::testing::TestInfo* info =
      ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string now =
      info ? std::string(info->test_suite_name()) + "." + info->name()
           : "suite";
  if (now != test) {
    test = now;
    dir = TestOutDir(area, now);
    std::filesystem::create_directories(dir);
  }
  return dir;
}

inline int CountLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// a log.csv read by the project's reader (log/log_reader.h), with column
// look-ups that report a missing column as a test failure
struct Csv {
  LogTable log;
  std::vector<std::string> header;  // every column, the phase included

  size_t size() const { return log.rows(); }
  // the column's index in header; a missing column is a test failure (-1)
  int Col(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << log.path << " has no column " << name;
    return -1;
  }
  // a numeric cell by header index (NaN for the phase or out of range)
  double Num(size_t row, int col) const {
    if (col < 0 || row >= size() ||
        static_cast<size_t>(col) >= log.columns.size()) {
      return NAN;
    }
    return log.row(row)[col];
  }
  double At(size_t row, const std::string& name) const {
    return Num(row, Col(name));
  }
  // the row's numbers
  std::vector<double> Row(size_t row) const {
    return std::vector<double>(log.row(row), log.row(row) + log.columns.size());
  }
  const std::string& Phase(size_t row) const { return log.phases.at(row); }
};

// a log.csv (or, with log = false, any numeric CSV of the same format); an
// unreadable or damaged file is a test failure (and empty)
inline Csv ReadCsv(const std::string& path, bool log = true) {
  Csv csv;
  try {
    csv.log = ReadNumericCsv(path, log);
    csv.header = csv.log.columns;
    if (csv.log.has_phase) csv.header.push_back(kPhaseColumn);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  return csv;
}

struct CommandResult {
  int status = -1;  // as from pclose: 0 on success
  std::string out;  // stdout and stderr
};

inline CommandResult RunCommand(const std::string& cmd) {
  CommandResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0)
    r.out.append(buf.data(), n);
  r.status = pclose(p);
  return r;
}

// the built `kubir` program with these arguments
inline CommandResult RunKubir(const std::string& args) {
  return RunCommand(std::string(KUBIR_BINARY_DIR) + "/kubir " + args);
}

}  // namespace kubir::testing

#endif  // KUBIR_TESTS_TEST_UTIL_H_
