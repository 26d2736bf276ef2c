// log.csv written by LogWriter and read back by ReadLog: exact numbers,
// the phase column, and clear errors for a damaged file.
#include "log/log_reader.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "log/log_writer.h"
#include "sim/error.h"
#include "test_util.h"

namespace kubir {
namespace {

// a file in the test's own folder (<build>/log_reader_out/<Suite>.<Test>)
std::string TempPath(const std::string& name) {
  return testing::ThisTestDir("log_reader_out") + "/" + name;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// the message of the kubir::Error ReadLog throws ("" if none)
std::string ReadError(const std::string& path) {
  try {
    ReadLog(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// doubles whose shortest text form is long, tiny, huge, signed or special
const std::vector<double> kValues = {0.0,
                                     -0.0,
                                     0.1,
                                     1.0 / 3.0,
                                     -2.5e-300,
                                     std::numeric_limits<double>::denorm_min(),
                                     std::numeric_limits<double>::max(),
                                     123456789.0123,
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     std::nan(""),
                                     1e22};

TEST(LogReader, ReadsBackTheWrittenBitsAndPhases) {
  const std::string path = TempPath("round_trip.csv");
  const std::vector<std::string> cols = {"time", "a", "b", "phase"};
  const char* phases[] = {"settle", "", "single support, left"};
  {
    LogWriter w;
    w.Open(path, cols);
    for (size_t r = 0; r < 4; ++r) {
      const double row[3] = {kValues[3 * r], kValues[3 * r + 1],
                             kValues[3 * r + 2]};
      w.Row(row, 3, phases[r % 3]);
    }
    w.Close();
  }
  const LogTable t = ReadLog(path);
  EXPECT_EQ(t.path, path);
  ASSERT_EQ(t.columns, (std::vector<std::string>{"time", "a", "b"}));
  EXPECT_TRUE(t.has_phase);
  ASSERT_EQ(t.rows(), 4u);
  ASSERT_EQ(t.values.size(), kValues.size());
  for (size_t i = 0; i < kValues.size(); ++i) {
    EXPECT_EQ(std::memcmp(&t.values[i], &kValues[i], sizeof(double)) == 0 ||
                  (std::isnan(kValues[i]) && std::isnan(t.values[i])),
              true)
        << i << ": " << t.values[i];
  }
  for (size_t r = 0; r < 4; ++r) EXPECT_EQ(t.phases[r], phases[r % 3]) << r;
  EXPECT_EQ(t.row(2)[1], kValues[7]);
  EXPECT_EQ(t.Find("b"), 2);
  EXPECT_EQ(t.Find("phase"), -1);  // text, not a numeric column
  EXPECT_THROW(t.Require("nope"), Error);
  EXPECT_EQ(ReadLogHeader(path), cols);

  // written again from what was read: the same bytes
  const std::string again = TempPath("round_trip_again.csv");
  {
    LogWriter w;
    w.Open(again, cols);
    for (size_t r = 0; r < t.rows(); ++r)
      w.Row(t.row(r), 3, t.phases[r].c_str());
    w.Close();
  }
  EXPECT_EQ(ReadText(again), ReadText(path));
}

TEST(LogReader, WithoutPhaseAndWithoutRows) {
  const std::string path = TempPath("plain.csv");
  WriteText(path, "time,x\n0,1.5\n0.005,-2\n");
  const LogTable t = ReadLog(path);
  EXPECT_FALSE(t.has_phase);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.row(1)[0], 0.005);
  EXPECT_EQ(t.row(1)[1], -2.0);
  EXPECT_EQ(t.phases[1], "");
  WriteText(path, "time,x\n");
  EXPECT_EQ(ReadLog(path).rows(), 0u);
}

TEST(LogReader, DamagedFilesAreClearErrors) {
  const std::string path = TempPath("bad.csv");
  const std::string where = "'" + path + "':3: ";
  WriteText(path, "time,zmp_x,phase\n0,1,a\n0.005,1x,b\n");
  EXPECT_EQ(ReadError(path), where + "column 'zmp_x': '1x' is not a number");
  WriteText(path, "time,zmp_x\n0,1\n0.005,\n");
  EXPECT_EQ(ReadError(path), where + "column 'zmp_x': '' is not a number");
  WriteText(path, "time,zmp_x,com_x\n0,1,2\n0.005,1\n");
  EXPECT_EQ(ReadError(path),
            where +
                "the row ends after column 'zmp_x' (the header has 3 "
                "columns)");
  WriteText(path, "time,zmp_x\n0,1\n0.005,1,7\n");
  EXPECT_EQ(ReadError(path), where + "more cells than the header's 2 columns");
  WriteText(path, "time,zmp_x\n0,1\n0.005,1");
  EXPECT_EQ(ReadError(path), where + "the last row is cut short (no newline)");
  WriteText(path, "zmp_x,time\n1,0\n");
  EXPECT_EQ(ReadError(path),
            "'" + path + "':1: the header does not start with 'time'");
  EXPECT_THROW(ReadLogHeader(path), Error);
  WriteText(path, "");
  EXPECT_EQ(ReadError(path), "'" + path + "': no header");
  const std::string missing = TempPath("no_such.csv");
  EXPECT_NE(ReadError(missing).find("cannot read '" + missing + "'"),
            std::string::npos);
  EXPECT_THROW(ReadLogHeader(missing), Error);
}

}  // namespace
}  // namespace kubir
