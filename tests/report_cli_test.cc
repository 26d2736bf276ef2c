// `kubir report`: plots and report.html for a finished run, the --compare
// page, and clear errors for folders that are not finished runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "test_util.h"

namespace {

using kubir::testing::CountLines;
using kubir::testing::Exists;
using kubir::testing::ReadFile;
using kubir::testing::RunKubir;
using Result = kubir::testing::CommandResult;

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
  // every plot starts from the default y range: the ZMP-margin plot's
  // range once carried over and flattened the motor-demand plot after it
  const std::string gp = ReadFile(on_ + "/report/plots.gp");
  auto count = [&gp](const std::string& what) {
    int n = 0;
    for (size_t at = gp.find(what); at != std::string::npos;
         at = gp.find(what, at + 1))
      ++n;
    return n;
  };
  EXPECT_GT(count("set yrange"), 0);
  EXPECT_EQ(count("set autoscale y"), count("\nplot "));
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
