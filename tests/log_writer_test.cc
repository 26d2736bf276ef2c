// LogWriter's formatting thread: the bytes are those of formatting each row
// in order on the caller's thread, over many hand-overs, with rows of
// changing width and text; Drain makes the rows so far reach the file; a
// write failure becomes one kubir::Error naming the file.
#include "log/log_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "sim/error.h"
#include "test_util.h"

namespace kubir {
namespace {

std::string TempPath(const std::string& name) {
  return testing::ThisTestDir("log_writer_out") + "/" + name;
}

using testing::ReadFile;

// a deterministic spread of doubles: repeats (the cell cache), signs, scales
double Value(std::uint64_t* state) {
  *state = *state * 6364136223846793005ull + 1442695040888963407ull;
  const std::uint64_t r = *state >> 11;
  if (r % 7 == 0) return 0.25;  // repeats in the same column
  const double mantissa = static_cast<double>(r % 1000003) / 1000003.0;
  const int exponent = static_cast<int>(r % 41) - 20;
  return (r % 2 ? -1 : 1) * mantissa * std::pow(10.0, exponent);
}

TEST(LogWriter, ThreadWritesTheBytesOfRowsFormattedInOrder) {
  const std::string path = TempPath("rows.csv");
  const std::vector<std::string> cols = {"time", "a", "b", "c", "phase"};
  // many more rows than one hand-over holds (64), and more than the blocks
  // in flight (32 x 64), so the caller waits on the thread too
  constexpr int kRows = 5000;
  std::string expected = "time,a,b,c,phase\n";
  std::uint64_t state = 42;
  {
    LogWriter w;
    w.Open(path, cols);
    for (int r = 0; r < kRows; ++r) {
      // widths change: the formatter's column cache starts again
      const int n = r < 3000 ? 4 : 3;
      double row[4];
      for (int i = 0; i < n; ++i) row[i] = Value(&state);
      const std::string text = r % 3 ? "single support, left" : "";
      const bool has_text = r % 5 != 0;
      w.Row(row, n, has_text ? text.c_str() : nullptr);
      for (int i = 0; i < n; ++i) {
        if (i) expected += ',';
        expected += FormatDouble(row[i]);
      }
      if (has_text) expected += "," + text;
      expected += '\n';
    }
    w.Close();
  }
  EXPECT_EQ(ReadFile(path), expected);
}

TEST(LogWriter, DrainPutsEveryRowSoFarInTheFile) {
  const std::string path = TempPath("drain.csv");
  LogWriter w;
  w.Open(path, {"time", "x"});
  const double row[2] = {0.5, -1.25};
  w.Row(row, 2);
  w.Row(row, 2);
  w.Drain();
  EXPECT_GE(w.formatter_cpu_seconds(), 0.0);
  w.Close();
  EXPECT_EQ(ReadFile(path), "time,x\n0.5,-1.25\n0.5,-1.25\n");
  EXPECT_FALSE(w.is_open());
}

TEST(LogWriter, WriteFailureIsOneErrorNamingTheFile) {
  // /dev/full takes the open and refuses every write (ENOSPC)
  std::ifstream probe("/dev/full");
  if (!probe) GTEST_SKIP() << "no /dev/full here";
  LogWriter w;
  w.Open("/dev/full", {"time", "x"});
  std::vector<double> row(2, 1.0 / 3.0);
  std::string message;
  try {
    // enough rows to fill the writer's buffer, then the failure comes back
    // from a hand-over, Drain or Close, whichever is first
    for (int r = 0; r < 200000; ++r) w.Row(row.data(), 2);
    w.Close();
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("cannot write '/dev/full'"), std::string::npos)
      << message;
  // a writer that failed can still be destroyed, and opened anew
  const std::string path = TempPath("after.csv");
  w.Open(path, {"time"});
  const double t = 1;
  w.Row(&t, 1);
  w.Close();
  EXPECT_EQ(ReadFile(path), "time\n1\n");
}

}  // namespace
}  // namespace kubir
