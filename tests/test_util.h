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
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

inline int CountLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

inline std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, ',')) cells.push_back(c);
  return cells;
}

// a log.csv as text cells: header, then one row per sample
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // the column's index; a missing column is a test failure (and -1)
  int Col(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "log.csv has no column " << name;
    return -1;
  }
  double Num(size_t row, int col) const {
    if (col < 0 || row >= rows.size() ||
        static_cast<size_t>(col) >= rows[row].size()) {
      return NAN;
    }
    return std::strtod(rows[row][col].c_str(), nullptr);
  }
  double At(size_t row, const std::string& name) const {
    return Num(row, Col(name));
  }
};

inline Csv ReadCsv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (std::getline(in, line)) csv.header = SplitCsvLine(line);
  while (std::getline(in, line)) {
    if (!line.empty()) csv.rows.push_back(SplitCsvLine(line));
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
