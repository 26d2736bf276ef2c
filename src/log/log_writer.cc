#include "log/log_writer.h"

#include <cerrno>
#include <cstring>

#include "log/shortest_double.h"
#include "sim/error.h"

namespace kubir {

namespace {

constexpr size_t kBufferBytes = 1 << 20;  // one write per MiB of log
constexpr size_t kMaxCell = 40;  // longest shortest-form double + comma

static_assert(kShortestDoubleRoom <= static_cast<int>(kMaxCell),
              "a cell has the room WriteShortest needs");

// the bytes std::to_chars writes (log/shortest_double.h)
char* PutDouble(char* p, double v) { return WriteShortest(p, v); }

}  // namespace

std::string FormatDouble(double v) {
  char buf[kMaxCell];
  char* e = PutDouble(buf, v);
  return std::string(buf, e);
}

LogWriter::~LogWriter() {
  if (file_) std::fclose(file_);
}

void LogWriter::Open(const std::string& path,
                     const std::vector<std::string>& columns) {
  if (file_) std::fclose(file_);
  path_ = path;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) {
    throw Error("cannot create '" + path + "': " + std::strerror(errno));
  }
  buf_.assign(kBufferBytes, '\0');
  used_ = 0;
  cells_.clear();
  PrepareShortest();
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i];
  }
  header += '\n';
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) {
    throw Error("cannot write '" + path + "': " + std::strerror(errno));
  }
}

void LogWriter::Row(const double* values, int n, const char* text) {
  const size_t text_len = text ? std::strlen(text) : 0;
  const size_t need = static_cast<size_t>(n) * kMaxCell + text_len + 2;
  if (used_ + need > buf_.size()) {
    Flush();
    if (need > buf_.size()) buf_.resize(need);
  }
  char* p = buf_.data() + used_;
  static_assert(sizeof(Cell::text) < kMaxCell,
                "a cached cell is copied whole into a cell's room");
  if (cells_.size() != static_cast<size_t>(n)) cells_.assign(n, Cell());
  for (int i = 0; i < n; ++i) {
    if (i) *p++ = ',';
    std::uint64_t bits;
    std::memcpy(&bits, values + i, sizeof bits);
    Cell& c = cells_[i];
    // the whole text array is copied (fixed size, no call): each cell has
    // kMaxCell bytes of room in the buffer
    if (c.len > 0 && c.bits == bits) {
      std::memcpy(p, c.text, sizeof c.text);
      p += c.len;
      continue;
    }
    char* e = PutDouble(p, values[i]);
    c.bits = bits;
    c.len = static_cast<std::uint8_t>(e - p);
    std::memcpy(c.text, p, sizeof c.text);
    p = e;
  }
  if (text) {
    *p++ = ',';
    std::memcpy(p, text, text_len);
    p += text_len;
  }
  *p++ = '\n';
  used_ = p - buf_.data();
}

void LogWriter::Flush() {
  if (!file_ || used_ == 0) return;
  if (std::fwrite(buf_.data(), 1, used_, file_) != used_) {
    throw Error("cannot write '" + path_ + "': " + std::strerror(errno));
  }
  used_ = 0;
}

void LogWriter::Close() {
  if (!file_) return;
  Flush();
  int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0)
    throw Error("cannot write '" + path_ + "': " + std::strerror(errno));
}

}  // namespace kubir
