// Reading a run log (log.csv, as log/log_writer.h writes it) back: the
// header, the numeric rows (exactly the logged doubles) and the text column
// (phase). The one parser of log.csv: replay, report and tests use it.
#ifndef KUBIR_LOG_LOG_READER_H_
#define KUBIR_LOG_LOG_READER_H_

#include <cstddef>
#include <string>
#include <vector>

namespace kubir {

// Index of the column `name`, -1 if there is none.
int FindColumn(const std::vector<std::string>& columns,
               const std::string& name);
// Index of the column `name`; throws kubir::Error "WHAT: log column 'NAME'
// is missing" if there is none.
int RequireColumn(const std::vector<std::string>& columns,
                  const std::string& name, const std::string& what);

// A log read back.
struct LogTable {
  std::string path;                  // the file read (for messages)
  std::vector<std::string> columns;  // numeric columns, "time" first
  bool has_phase = false;            // the file ends in a kPhaseColumn
  std::vector<double> values;        // rows() x columns.size(), row-major
  std::vector<std::string> phases;   // per row ("" without a phase column)

  size_t rows() const { return phases.size(); }
  const double* row(size_t i) const {
    return values.data() + i * columns.size();
  }
  // index of a numeric column, -1 if there is none of that name
  int Find(const std::string& name) const;
  // index of a numeric column; throws kubir::Error naming the file and the
  // column if there is none
  int Require(const std::string& name) const;
};

// The header's column names, the phase column included. Throws kubir::Error
// (naming the file) when it cannot be read, is empty or does not start with
// a "time" column.
std::vector<std::string> ReadLogHeader(const std::string& path);

// The whole log. Throws kubir::Error naming file:line and the column for a
// cell that is not a number, a row with too few or too many cells, or a last
// row cut short (no newline). A log with a header and no rows is valid.
LogTable ReadLog(const std::string& path);

// Any numeric CSV of the same format (e.g. the figure data `kubir thesis`
// writes), the same checks; `require_time` false drops the "time"-first rule.
LogTable ReadNumericCsv(const std::string& path, bool require_time = false);

}  // namespace kubir

#endif  // KUBIR_LOG_LOG_READER_H_
