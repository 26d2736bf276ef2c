// Writing a run log (log.csv): a header of column names, then one row per
// sample of numbers in shortest round-trip form (std::to_chars, so they read
// back exactly, log/log_reader.h), optionally ending in one text cell (the
// controller's phase, column kPhaseColumn). Large buffered writes, memory
// bounded by one buffer.
#ifndef KUBIR_LOG_LOG_WRITER_H_
#define KUBIR_LOG_LOG_WRITER_H_

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace kubir {

// name of the optional last, text column
constexpr char kPhaseColumn[] = "phase";

class LogWriter {
 public:
  LogWriter() = default;
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // creates (truncates) `path` and writes the header; throws kubir::Error
  void Open(const std::string& path, const std::vector<std::string>& columns);
  // one row of `n` numbers, then an optional text cell (nullptr: none)
  void Row(const double* values, int n, const char* text = nullptr);
  // flushes and closes; throws kubir::Error on a write failure
  void Close();
  bool is_open() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }

 private:
  void Flush();

  // a column's last number and its text: a cell whose double is bit-equal
  // to the previous row's (a constant, a held signal, a flag) copies the
  // bytes instead of formatting again; bit-equal, so -0 and +0 stay apart
  struct Cell {
    std::uint64_t bits = 0;
    std::uint8_t len = 0;  // 0: nothing cached yet
    char text[31];         // the longest shortest-form double is 24 chars
  };

  std::FILE* file_ = nullptr;
  std::vector<Cell> cells_;
  std::string path_;
  std::vector<char> buf_;
  size_t used_ = 0;
};

// shortest round-trip decimal form of v ("nan", "inf" for non-finite)
std::string FormatDouble(double v);

}  // namespace kubir

#endif  // KUBIR_LOG_LOG_WRITER_H_
