#include "log/log_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "log/log_writer.h"
#include "sim/error.h"

namespace kubir {

namespace {

// the file's text; throws kubir::Error if it cannot be read
std::string ReadText(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    throw Error("cannot read '" + path + "': " + std::strerror(errno));
  }
  std::string text;
  char buf[1 << 16];
  size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, got);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw Error("cannot read '" + path + "'");
  return text;
}

// the header line's names; checks the header
std::vector<std::string> ParseHeader(const std::string& path,
                                     const std::string& line,
                                     bool require_time = true) {
  std::vector<std::string> cols;
  size_t at = 0;
  while (true) {
    const size_t comma = line.find(',', at);
    cols.push_back(line.substr(at, comma - at));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  if (require_time && cols.front() != "time") {
    throw Error("'" + path + "':1: the header does not start with 'time'");
  }
  for (size_t i = 0; i < cols.size(); ++i) {
    if (cols[i].empty()) {
      throw Error("'" + path + "':1: column " + std::to_string(i + 1) +
                  " has no name");
    }
  }
  return cols;
}

// the first line of text (no newline); throws if there is none
std::string HeaderLine(const std::string& path, const std::string& text) {
  const size_t end = text.find('\n');
  if (text.empty() || end == 0) throw Error("'" + path + "': no header");
  return text.substr(0, end);
}

}  // namespace

int FindColumn(const std::vector<std::string>& columns,
               const std::string& name) {
  auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

int RequireColumn(const std::vector<std::string>& columns,
                  const std::string& name, const std::string& what) {
  const int c = FindColumn(columns, name);
  if (c < 0) throw Error(what + ": log column '" + name + "' is missing");
  return c;
}

int LogTable::Find(const std::string& name) const {
  return FindColumn(columns, name);
}

int LogTable::Require(const std::string& name) const {
  return RequireColumn(columns, name, "'" + path + "'");
}

std::vector<std::string> ReadLogHeader(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    throw Error("cannot read '" + path + "': " + std::strerror(errno));
  }
  std::string line;
  int c;
  while ((c = std::fgetc(f)) != EOF && c != '\n') line += static_cast<char>(c);
  std::fclose(f);
  return ParseHeader(path, HeaderLine(path, line + "\n"));
}

LogTable ReadLog(const std::string& path) { return ReadNumericCsv(path, true); }

LogTable ReadNumericCsv(const std::string& path, bool require_time) {
  LogTable log;
  log.path = path;
  const std::string text = ReadText(path);
  const std::string header = HeaderLine(path, text);
  log.columns = ParseHeader(path, header, require_time);
  log.has_phase = log.columns.size() > 1 && log.columns.back() == kPhaseColumn;
  if (log.has_phase) log.columns.pop_back();
  const size_t nc = log.columns.size();

  const char* const end = text.data() + text.size();
  const char* p = text.data() + header.size() + 1;
  for (size_t line = 2; p < end; ++line) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', end - p));
    const std::string where = "'" + path + "':" + std::to_string(line) + ": ";
    if (!eol) throw Error(where + "the last row is cut short (no newline)");
    for (size_t i = 0; i < nc; ++i) {
      double v;
      const std::from_chars_result r = std::from_chars(p, eol, v);
      const char* q = r.ptr;
      const bool last = i + 1 == nc && !log.has_phase;
      if (r.ec != std::errc() || (q != eol && *q != ',')) {
        const char* cell_end =
            static_cast<const char*>(std::memchr(p, ',', eol - p));
        throw Error(where + "column '" + log.columns[i] + "': '" +
                    std::string(p, cell_end ? cell_end : eol) +
                    "' is not a number");
      }
      if (!last && q == eol) {
        throw Error(where + "the row ends after column '" + log.columns[i] +
                    "' (the header has " + std::to_string(nc + log.has_phase) +
                    " columns)");
      }
      if (last && q != eol) {
        throw Error(where + "more cells than the header's " +
                    std::to_string(nc) + " columns");
      }
      log.values.push_back(v);
      p = q == eol ? q : q + 1;
    }
    log.phases.emplace_back(log.has_phase ? std::string(p, eol) : "");
    p = eol + 1;
  }
  return log;
}

}  // namespace kubir
