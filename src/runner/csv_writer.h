// Streaming CSV writer: numbers in shortest round-trip form (std::to_chars),
// large buffered writes, memory bounded by one buffer.
#ifndef KUBIR_RUNNER_CSV_WRITER_H_
#define KUBIR_RUNNER_CSV_WRITER_H_

#include <cstdio>
#include <string>
#include <vector>

namespace kubir {

class CsvWriter {
 public:
  CsvWriter() = default;
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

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

  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<char> buf_;
  size_t used_ = 0;
};

// shortest round-trip decimal form of v ("nan", "inf" for non-finite)
std::string FormatDouble(double v);

}  // namespace kubir

#endif  // KUBIR_RUNNER_CSV_WRITER_H_
