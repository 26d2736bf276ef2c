// `kubir report`: plots and report.html for a finished run, the --compare
// page, and clear errors for folders that are not finished runs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct Result {
  int status;
  std::string out;
};

Result RunKubir(const std::string& args) {
  const std::string cmd =
      std::string(KUBIR_BINARY_DIR) + "/kubir " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  Result r{-1, ""};
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0)
    r.out.append(buf.data(), n);
  r.status = pclose(p);
  return r;
}

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int CountLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// two short walks, balance on and off (2 s: start hold and lowering)
class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one folder per process: ctest runs these tests in parallel processes
    const std::string base = std::string(KUBIR_BINARY_DIR) +
                             "/report_test_out/" + std::to_string(getpid()) +
                             "_";
    on_ = base + "on";
    off_ = base + "off";
    ok_ =
        RunKubir("run walk_forward --duration 2 --out " + on_).status == 0 &&
        RunKubir("run walk_no_balance --duration 2 --out " + off_).status == 0;
  }
  static std::string on_, off_;
  static bool ok_;
};
std::string ReportCli::on_, ReportCli::off_;
bool ReportCli::ok_ = false;

TEST_F(ReportCli, WritesPageAndPlots) {
  ASSERT_TRUE(ok_);
  const Result r = RunKubir("report " + on_);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string html = ReadFile(on_ + "/report.html");
  EXPECT_NE(html.find("walk_forward"), std::string::npos);
  EXPECT_NE(html.find("Motor demand against rating"), std::string::npos);
  for (const char* png :
       {"path.png", "balance_y.png", "zmp_margin.png", "rated_ratio.png"}) {
    EXPECT_TRUE(Exists(on_ + "/report/" + png)) << png;
    EXPECT_NE(html.find(std::string("report/") + png), std::string::npos)
        << png;
  }
  EXPECT_FALSE(Exists(on_ + "/report.html.partial"));
}

TEST_F(ReportCli, CompareSetsTheRunsSideBySide) {
  ASSERT_TRUE(ok_);
  const Result r = RunKubir("report " + on_ + " --compare " + off_);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string html = ReadFile(on_ + "/report.html");
  EXPECT_NE(html.find("Compared with walk_no_balance"), std::string::npos);
  EXPECT_TRUE(Exists(on_ + "/report/compare_zmp_margin.png"));
  EXPECT_NE(html.find("report/compare_zmp_margin.png"), std::string::npos);
}

TEST_F(ReportCli, NotARunIsOneClearError) {
  const Result r = RunKubir("report /nonexistent/run");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(CountLines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not a finished run"), std::string::npos) << r.out;
}

TEST_F(ReportCli, CompareWithNotARunIsOneClearError) {
  ASSERT_TRUE(ok_);
  const Result r = RunKubir("report " + on_ + " --compare /nonexistent/other");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(CountLines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("--compare '/nonexistent/other'"), std::string::npos)
      << r.out;
}

}  // namespace
