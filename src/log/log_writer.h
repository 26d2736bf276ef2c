// Writing a run log (log.csv): a header of column names, then one row per
// sample of numbers in shortest round-trip form (std::to_chars, so they read
// back exactly, log/log_reader.h), optionally ending in one text cell (the
// controller's phase, column kPhaseColumn).
//
// The numbers are formatted and written by a thread of the writer's own:
// `Row` copies the row's doubles into a block of rows, and each full block
// goes to the formatting thread, which turns it into text in the order the
// rows came and writes large buffered chunks. So the bytes are those a
// formatter on the caller's thread would write, and the caller's thread
// spends a copy per row instead of the formatting. Memory is bounded: a
// caller that gets ahead by more than a few blocks waits. A write error is
// reported to the caller by the next `Row` that hands over a block, or by
// `Drain` / `Close`.
#ifndef KUBIR_LOG_LOG_WRITER_H_
#define KUBIR_LOG_LOG_WRITER_H_

#include <memory>
#include <string>
#include <vector>

namespace kubir {

// name of the optional last, text column
constexpr char kPhaseColumn[] = "phase";

class LogWriter {
 public:
  LogWriter();
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // creates (truncates) `path`, writes the header and starts the formatting
  // thread; throws kubir::Error
  void Open(const std::string& path, const std::vector<std::string>& columns);
  // one row of `n` numbers, then an optional text cell (nullptr: none);
  // throws kubir::Error when an earlier block could not be written
  void Row(const double* values, int n, const char* text = nullptr);
  // returns once every row so far is formatted and handed to the file;
  // throws kubir::Error on a write failure
  void Drain();
  // drains, flushes and closes; throws kubir::Error on a write failure
  void Close();
  bool is_open() const;
  const std::string& path() const;
  // CPU seconds the formatting thread has spent since Open, up to the last
  // block it finished (after Drain: all of it)
  double formatter_cpu_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// shortest round-trip decimal form of v ("nan", "inf" for non-finite)
std::string FormatDouble(double v);

}  // namespace kubir

#endif  // KUBIR_LOG_LOG_WRITER_H_
