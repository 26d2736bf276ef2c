#include "log/log_writer.h"

#include <pthread.h>
#include <signal.h>
#include <time.h>

#include <cerrno>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>

#include "log/shortest_double.h"
#include "sim/error.h"

namespace kubir {

namespace {

constexpr size_t kBufferBytes = 1 << 20;  // one write per MiB of log
constexpr size_t kMaxCell = 40;  // longest shortest-form double + comma
// rows per hand-over to the formatting thread: at the log's 200 Hz, a
// hand-over every 0.32 s simulated, so the lock is taken a few times per
// second of wall time
constexpr size_t kRowsPerBlock = 64;
// blocks handed over and not yet formatted before Row waits: bounds the
// memory (a block of 400 columns is 200 kB: 6.4 MB) and keeps the caller at
// most this far ahead of the file, 10 s simulated at 200 Hz. Room enough
// that the stepping thread rides out a stall of the formatting thread's
// core (a VM's second vCPU held by the host, another process) without
// waiting: with 4, a stall of 70 ms of stepping did
constexpr size_t kBlocksInFlight = 32;

static_assert(kShortestDoubleRoom <= static_cast<int>(kMaxCell),
              "a cell has the room WriteShortest needs");

// the bytes std::to_chars writes (log/shortest_double.h)
char* PutDouble(char* p, double v) { return WriteShortest(p, v); }

double ThisThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) +
         1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

std::string FormatDouble(double v) {
  char buf[kMaxCell];
  char* e = PutDouble(buf, v);
  return std::string(buf, e);
}

struct LogWriter::Impl {
  // rows as the caller gave them, before formatting
  struct Block {
    struct Shape {
      int n;         // numbers in the row
      int text_len;  // bytes of its text cell; -1: none
    };
    std::vector<double> values;
    std::vector<Shape> rows;
    std::string text;
    void Clear() {
      values.clear();
      rows.clear();
      text.clear();
    }
  };

  // a column's last number and its text: a cell whose double is bit-equal
  // to the previous row's (a constant, a held signal, a flag) copies the
  // bytes instead of formatting again; bit-equal, so -0 and +0 stay apart
  struct Cell {
    std::uint64_t bits = 0;
    std::uint8_t len = 0;  // 0: nothing cached yet
    char text[31];         // the longest shortest-form double is 24 chars
  };

  std::string path;
  std::FILE* file = nullptr;

  // the caller's side
  Block current;

  // shared, under `mu`
  std::mutex mu;
  std::condition_variable work;  // a block was handed over, or stop
  std::condition_variable done;  // a block was finished
  std::deque<Block> queue;       // handed over, oldest first
  std::vector<Block> spare;      // finished blocks, for reuse
  bool busy = false;             // the thread is formatting a block
  bool stop = false;
  std::string error;  // the first write failure
  double cpu_seconds = 0;

  // the formatting thread's own
  std::thread thread;
  std::vector<Cell> cells;
  std::vector<char> buf;
  size_t used = 0;
  double cpu0 = 0;

  void Start() {
    stop = false;
    busy = false;
    error.clear();
    cpu_seconds = 0;
    thread = std::thread([this] { Loop(); });
  }

  void Loop() {
    // signals are for the caller's thread (the runner's SIGINT handling)
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, nullptr);
    cpu0 = ThisThreadCpuSeconds();
    std::unique_lock<std::mutex> lock(mu);
    for (;;) {
      work.wait(lock, [this] { return stop || !queue.empty(); });
      if (queue.empty()) break;  // stop, and nothing left
      Block b = std::move(queue.front());
      queue.pop_front();
      busy = true;
      const bool failed = !error.empty();
      lock.unlock();
      std::string failure;
      if (!failed) failure = Format(b);
      b.Clear();
      const double cpu = ThisThreadCpuSeconds() - cpu0;
      lock.lock();
      if (error.empty()) error = failure;
      spare.push_back(std::move(b));
      cpu_seconds = cpu;
      busy = false;
      done.notify_all();
    }
  }

  // formats a block's rows into buf, writing buf out when full; returns the
  // failure message, empty when all went well
  std::string Format(const Block& b) {
    const double* v = b.values.data();
    const char* text = b.text.data();
    for (const Block::Shape& r : b.rows) {
      const size_t text_len =
          r.text_len < 0 ? 0 : static_cast<size_t>(r.text_len);
      const size_t need = static_cast<size_t>(r.n) * kMaxCell + text_len + 2;
      if (used + need > buf.size()) {
        std::string failure = WriteOut();
        if (!failure.empty()) return failure;
        if (need > buf.size()) buf.resize(need);
      }
      FormatRow(v, r.n, r.text_len < 0 ? nullptr : text, text_len);
      v += r.n;
      text += text_len;
    }
    return std::string();
  }

  void FormatRow(const double* values, int n, const char* text,
                 size_t text_len) {
    char* p = buf.data() + used;
    static_assert(sizeof(Cell::text) < kMaxCell,
                  "a cached cell is copied whole into a cell's room");
    if (cells.size() != static_cast<size_t>(n)) cells.assign(n, Cell());
    for (int i = 0; i < n; ++i) {
      if (i) *p++ = ',';
      std::uint64_t bits;
      std::memcpy(&bits, values + i, sizeof bits);
      Cell& c = cells[i];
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
    used = p - buf.data();
  }

  // buf to the file; the failure message, empty when all went well
  std::string WriteOut() {
    if (used == 0) return std::string();
    const size_t n = used;
    used = 0;
    if (std::fwrite(buf.data(), 1, n, file) != n) {
      return "cannot write '" + path + "': " + std::strerror(errno);
    }
    return std::string();
  }

  // hands the current block to the thread; waits while kBlocksInFlight are
  // queued. Throws the thread's write failure.
  void Submit() {
    std::unique_lock<std::mutex> lock(mu);
    done.wait(lock, [this] {
      return queue.size() < kBlocksInFlight || !error.empty();
    });
    if (!error.empty()) throw Error(error);
    queue.push_back(std::move(current));
    if (!spare.empty()) {
      current = std::move(spare.back());
      spare.pop_back();
    } else {
      current = Block();
    }
    work.notify_one();
  }

  void Drain() {
    if (!current.rows.empty()) Submit();
    std::unique_lock<std::mutex> lock(mu);
    done.wait(lock, [this] { return queue.empty() && !busy; });
    if (!error.empty()) throw Error(error);
  }

  // ends the thread (after it finished what was handed over)
  void Join() {
    if (!thread.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mu);
      stop = true;
    }
    work.notify_one();
    thread.join();
  }
};

LogWriter::LogWriter() : impl_(new Impl) {}

LogWriter::~LogWriter() {
  impl_->Join();
  if (impl_->file) std::fclose(impl_->file);
}

void LogWriter::Open(const std::string& path,
                     const std::vector<std::string>& columns) {
  Impl& s = *impl_;
  s.Join();
  if (s.file) std::fclose(s.file);
  s.path = path;
  s.file = std::fopen(path.c_str(), "wb");
  if (!s.file) {
    throw Error("cannot create '" + path + "': " + std::strerror(errno));
  }
  s.buf.assign(kBufferBytes, '\0');
  s.used = 0;
  s.cells.clear();
  s.current.Clear();
  s.queue.clear();
  PrepareShortest();
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i];
  }
  header += '\n';
  if (std::fwrite(header.data(), 1, header.size(), s.file) != header.size()) {
    throw Error("cannot write '" + path + "': " + std::strerror(errno));
  }
  s.Start();
}

void LogWriter::Row(const double* values, int n, const char* text) {
  Impl::Block& b = impl_->current;
  const int text_len = text ? static_cast<int>(std::strlen(text)) : -1;
  b.values.insert(b.values.end(), values, values + n);
  b.rows.push_back({n, text_len});
  if (text) b.text.append(text, static_cast<size_t>(text_len));
  if (b.rows.size() >= kRowsPerBlock) impl_->Submit();
}

void LogWriter::Drain() {
  if (impl_->file) impl_->Drain();
}

void LogWriter::Close() {
  Impl& s = *impl_;
  if (!s.file) return;
  std::string failure;
  try {
    s.Drain();
  } catch (const Error& e) {
    failure = e.what();
  }
  s.Join();
  if (failure.empty()) failure = s.WriteOut();
  const int rc = std::fclose(s.file);
  s.file = nullptr;
  if (failure.empty() && rc != 0)
    failure = "cannot write '" + s.path + "': " + std::strerror(errno);
  if (!failure.empty()) throw Error(failure);
}

bool LogWriter::is_open() const { return impl_->file != nullptr; }

const std::string& LogWriter::path() const { return impl_->path; }

double LogWriter::formatter_cpu_seconds() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->cpu_seconds;
}

}  // namespace kubir
