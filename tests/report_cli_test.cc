// `kubir report`: plots and report.html for a finished run, the --compare
// page, and clear errors for folders that are not finished runs (failed,
// interrupted, a log cut inside a row, a log without samples), none of which
// leaves a report.html behind.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "test_util.h"

namespace {

using kubir::testing::CountLines;
using kubir::testing::Exists;
using kubir::testing::ReadFile;
using kubir::testing::RunKubir;
using kubir::testing::TestOutDir;
using Result = kubir::testing::CommandResult;

// two short walks, balance on and off (2 s: start hold and lowering)
class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one folder per process: ctest runs these tests in parallel processes
    const std::string base =
        TestOutDir("report_test_out", std::to_string(getpid()));
    std::filesystem::create_directories(base);
    on_ = base + "/on";
    off_ = base + "/off";
    ok_ = RunKubir("run walk_forward_ideal --duration 2 --out " + on_).status ==
              0 &&
          RunKubir("run walk_no_balance_ideal --duration 2 --out " + off_)
                  .status == 0;
  }
  // a copy of the balance-on run in a folder of this test's own, holding
  // an old report.html; `log` and `summary` replace the run's files if set
  static std::string CopyRun(const std::string& test, const std::string* log,
                             const std::string* summary) {
    const std::string dir = on_ + "_" + test;
    mkdir(dir.c_str(), 0755);
    Write(dir + "/log.csv", log ? *log : ReadFile(on_ + "/log.csv"));
    Write(dir + "/summary.json",
          summary ? *summary : ReadFile(on_ + "/summary.json"));
    Write(dir + "/report.html", "<html>an old report</html>\n");
    return dir;
  }
  static void Write(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }
  // a refused report: non-zero exit, one line naming the folder, no page
  static void ExpectRefused(const Result& r, const std::string& dir) {
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_EQ(CountLines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("'" + dir + "'"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("no report written"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("gnuplot"), std::string::npos) << r.out;
    EXPECT_FALSE(Exists(dir + "/report.html")) << "the old report survived";
    EXPECT_FALSE(Exists(dir + "/report.html.partial"));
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
  EXPECT_NE(html.find("walk_forward_ideal"), std::string::npos);
  EXPECT_NE(html.find("Motor demand against rating"), std::string::npos);
  // the contact-based and the planned single-support figures, both, and
  // the walk's generator
  for (const char* row :
       {"single-support time (one foot in contact) [s]",
        "planned single-support time [s]",
        "planned single support with model ZMP ≥ 1 cm inside",
        "mean forward speed, first lift-off to last touchdown [m/s]"}) {
    EXPECT_NE(html.find(row), std::string::npos) << row;
  }
  EXPECT_NE(html.find("<td>pattern generator</td><td>cubic</td>"),
            std::string::npos);
  for (const char* png :
       {"path.png", "balance_y.png", "zmp_margin.png", "rated_ratio.png"}) {
    EXPECT_TRUE(Exists(on_ + "/report/" + png)) << png;
    EXPECT_NE(html.find(std::string("report/") + png), std::string::npos)
        << png;
  }
  EXPECT_FALSE(Exists(on_ + "/report.html.partial"));
  // walk_forward runs on ideal drives: no torque-speed figure, and a line
  // saying why
  EXPECT_NE(html.find("No torque-speed figures: this run's drives are "),
            std::string::npos);
  EXPECT_NE(html.find("'ideal' (summary.json drives.model)"),
            std::string::npos);
  for (const char* g : {"thigh", "knee", "ankle_pitch"}) {
    EXPECT_FALSE(Exists(on_ + "/report/drive_envelope_" + g + ".png")) << g;
  }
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

TEST_F(ReportCli, FailedRunIsRefusedWithItsReason) {
  ASSERT_TRUE(ok_);
  const std::string reason =
      "scenario 'walk_forward': simulation diverged at t = 1.23 s (step "
      "1230): non-finite qacc[7]";
  const std::string sum =
      "{\"status\": \"failed\", \"scenario\": "
      "\"walk_forward\", \"error\": \"" +
      reason + "\"}\n";
  const std::string dir = CopyRun("failed", nullptr, &sum);
  const Result r = RunKubir("report " + dir);
  ExpectRefused(r, dir);
  EXPECT_NE(r.out.find("'status' is \"failed\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(reason), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("without a fall"), std::string::npos) << r.out;
}

TEST_F(ReportCli, InterruptedRunIsRefusedWithItsReason) {
  ASSERT_TRUE(ok_);
  const std::string sum =
      "{\"status\": \"interrupted\", \"scenario\": \"walk_forward\", "
      "\"error\": \"scenario 'walk_forward': interrupted by SIGINT\", "
      "\"signal\": 2}\n";
  const std::string dir = CopyRun("interrupted", nullptr, &sum);
  const Result r = RunKubir("report " + dir);
  ExpectRefused(r, dir);
  EXPECT_NE(r.out.find("'status' is \"interrupted\""), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("interrupted by SIGINT"), std::string::npos) << r.out;
}

TEST_F(ReportCli, SummaryWithoutStatusIsRefused) {
  ASSERT_TRUE(ok_);
  const std::string sum = "{\"scenario\": \"walk_forward\", \"fell\": false}\n";
  const std::string dir = CopyRun("no_status", nullptr, &sum);
  const Result r = RunKubir("report " + dir);
  ExpectRefused(r, dir);
  EXPECT_NE(r.out.find("'status' is null (no reason given)"), std::string::npos)
      << r.out;
}

TEST_F(ReportCli, LogCutInsideARowIsRefusedNamingTheRow) {
  ASSERT_TRUE(ok_);
  const std::string log = ReadFile(on_ + "/log.csv");
  const int lines = CountLines(log);
  ASSERT_GT(lines, 3);
  // the last row cut in its middle, as a run killed mid-write leaves it
  const size_t last = log.rfind('\n', log.size() - 2) + 1;
  const std::string cut = log.substr(0, last + (log.size() - last) / 2);
  const std::string dir = CopyRun("cut", &cut, nullptr);
  const Result r = RunKubir("report " + dir);
  ExpectRefused(r, dir);
  EXPECT_NE(r.out.find("log.csv is damaged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("log.csv':" + std::to_string(lines) +
                       ": the last row is cut short"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("without a fall"), std::string::npos) << r.out;
}

TEST_F(ReportCli, LogShorterThanTheSummaryIsRefused) {
  ASSERT_TRUE(ok_);
  const std::string log = ReadFile(on_ + "/log.csv");
  // whole rows, but the last one missing
  const std::string shorter =
      log.substr(0, log.rfind('\n', log.size() - 2) + 1);
  const std::string dir = CopyRun("short", &shorter, nullptr);
  const Result r = RunKubir("report " + dir);
  ExpectRefused(r, dir);
  EXPECT_NE(r.out.find("has " + std::to_string(CountLines(shorter) - 1) +
                       " rows, summary.json 'samples' says " +
                       std::to_string(CountLines(log) - 1)),
            std::string::npos)
      << r.out;
}

TEST_F(ReportCli, HeaderOnlyLogSaysThereAreNoSamples) {
  ASSERT_TRUE(ok_);
  const std::string log = ReadFile(on_ + "/log.csv");
  const std::string header = log.substr(0, log.find('\n') + 1);
  const std::string dir = CopyRun("header_only", &header, nullptr);
  const Result r = RunKubir("report " + dir);
  ExpectRefused(r, dir);
  EXPECT_NE(r.out.find("has a header and no samples"), std::string::npos)
      << r.out;
}

TEST_F(ReportCli, RerunReplacesTheOldReport) {
  ASSERT_TRUE(ok_);
  const std::string dir = CopyRun("rerun", nullptr, nullptr);
  const Result r = RunKubir("report " + dir);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string html = ReadFile(dir + "/report.html");
  EXPECT_EQ(html.find("an old report"), std::string::npos);
  EXPECT_NE(html.find("Completed without a fall"), std::string::npos);
}

// a run with model_overrides says so beside its motor table (the ratings
// there are the overridden ones)
TEST(ReportCliOverrides, ARunWithModelOverridesSaysSo) {
  const std::string dir =
      TestOutDir("report_test_out", std::to_string(getpid()) + "_overrides");
  mkdir(dir.c_str(), 0755);
  const std::string scenario = dir + "/design.yaml";
  std::ofstream(scenario) << "name: design\nduration: 0.2\ninitial:\n"
                             "  keyframe: stand\ncontroller:\n  name: stand\n"
                             "model_overrides:\n  motors:\n"
                             "    knee: {rating_scale: 1.5}\n";
  const Result run = RunKubir("run " + scenario + " --out " + dir + "/run");
  ASSERT_EQ(run.status, 0) << run.out;
  const Result rep = RunKubir("report " + dir + "/run");
  ASSERT_EQ(rep.status, 0) << rep.out;
  const std::string page = ReadFile(dir + "/run/report.html");
  EXPECT_NE(page.find("changed by the scenario's model_overrides"),
            std::string::npos);
  EXPECT_NE(page.find("rating_scale"), std::string::npos);
}

// a 0.5 s run of stand (whose default drives are the robot's, dc_motor)
// in its own folder, and its report: the folder, or "" after a test failure
std::string DcStandReport(const std::string& suffix, nlohmann::json* sum) {
  const std::string dir =
      TestOutDir("report_test_out", std::to_string(getpid()) + suffix);
  if (RunKubir("run stand --duration 0.5 --out " + dir).status != 0) {
    ADD_FAILURE() << "kubir run stand failed";
    return "";
  }
  *sum = nlohmann::json::parse(ReadFile(dir + "/summary.json"));
  EXPECT_EQ((*sum)["drives"]["model"], "dc_motor");
  const Result r = RunKubir("report " + dir);
  EXPECT_EQ(r.status, 0) << r.out;
  return r.status == 0 ? dir : "";
}

// a dc_motor run (stand, whose default drives are the robot's): the
// torque-speed plane's density has every cell, sums to the whole log, and
// sits where the log's samples are in motor torque kM I [N m] and speed [rpm]
TEST(ReportCliDrives, TorqueSpeedPlaneIsTheLogsDensity) {
  nlohmann::json sum;
  const std::string dir = DcStandReport("_dc", &sum);
  ASSERT_FALSE(dir.empty());
  const kubir::testing::Csv plane =
      kubir::testing::ReadCsv(dir + "/report/drive_plane_knee.csv", false);
  constexpr size_t kCells = 60 * 60;  // report_cmd.cc kPlaneBins squared
  ASSERT_EQ(plane.size(), kCells);
  const kubir::testing::Csv log = kubir::testing::ReadCsv(dir + "/log.csv");
  const nlohmann::json& knee = sum["drives"]["joints"]["left_knee"];
  const double kM = knee["kM_nm_per_a"];
  double total = 0, rpm = 0, torque = 0, log_rpm = 0, log_torque = 0;
  for (size_t c = 0; c < plane.size(); ++c) {
    const double w = plane.At(c, "share");
    total += w;
    rpm += w * plane.At(c, "rpm");
    torque += w * plane.At(c, "torque_nm");
  }
  for (size_t k = 0; k < log.size(); ++k) {
    log_rpm += log.At(k, "left_knee_motor_rpm") / log.size();
    log_torque += kM * log.At(k, "left_knee_current") / log.size();
  }
  // the shares are 1 / rows each, summed in doubles
  constexpr double kSumRoundoff = 1e-9;
  EXPECT_NEAR(total, 1, kSumRoundoff);
  // a sample moves at most half a cell to its cell's centre: the plane is
  // 2 x 1.3 x (n0, kM I_lim) wide over 60 cells
  const double half_x = 1.3 * knee["kn_rpm_per_v"].get<double>() *
                        knee["supply_voltage_v"].get<double>() / 60;
  const double half_y = 1.3 * kM * knee["current_limit_a"].get<double>() / 60;
  EXPECT_NEAR(rpm, log_rpm, half_x);
  EXPECT_NEAR(torque, log_torque, half_y);
  // the hold loads the knee enough that the plane in amperes (current for
  // torque) would miss by far more than a cell
  EXPECT_GT(std::fabs(log_torque / kM - log_torque), 2 * half_y);
}

// a dc_motor run (stand): per leg-pitch group one figure of both sides'
// motors on the torque-speed plane; each side's points are log samples in
// motor speed and torque kM I, and the most extreme sample of each side is
// drawn (within one grid cell of its own value)
TEST(ReportCliDrives, LegPitchEnvelopeHasBothSidesAndTheExtremes) {
  nlohmann::json sum;
  const std::string dir = DcStandReport("_envelope", &sum);
  ASSERT_FALSE(dir.empty());
  const std::string html = ReadFile(dir + "/report.html");
  EXPECT_EQ(html.find("No torque-speed figures"), std::string::npos);
  const kubir::testing::Csv log = kubir::testing::ReadCsv(dir + "/log.csv");
  for (const char* g : {"thigh", "knee", "ankle_pitch"}) {
    const std::string png = std::string("drive_envelope_") + g + ".png";
    EXPECT_TRUE(Exists(dir + "/report/" + png)) << png;
    EXPECT_NE(html.find("report/" + png), std::string::npos) << png;
    for (const char* side : {"left_", "right_"}) {
      const std::string n = side + std::string(g);
      const nlohmann::json& j = sum["drives"]["joints"][n];
      // the leg-pitch drives' GP 32 S: its input-speed limit in the summary
      EXPECT_GT(j.value("max_input_speed_rpm", 0.0), 0) << n;
      const double kM = j["kM_nm_per_a"];
      const kubir::testing::Csv pts = kubir::testing::ReadCsv(
          dir + "/report/drive_envelope_" + n + ".csv", false);
      ASSERT_GT(pts.size(), 0u) << n;
      ASSERT_LE(pts.size(), log.size()) << n;
      double top = 0, log_top = 0, fast = 0, log_fast = 0;
      for (size_t k = 0; k < pts.size(); ++k) {
        top = std::max(top, std::fabs(pts.At(k, "torque_nm")));
        fast = std::max(fast, std::fabs(pts.At(k, "rpm")));
      }
      for (size_t k = 0; k < log.size(); ++k) {
        log_top = std::max(log_top, std::fabs(kM * log.At(k, n + "_current")));
        log_fast = std::max(log_fast, std::fabs(log.At(k, n + "_motor_rpm")));
      }
      // one cell of the 500-cell grid over [-1.15 x, 1.15 x] (report_cmd.cc
      // kPointGrid, kMargin), x the largest of the limits and the samples
      const double cell_y =
          2 * 1.15 *
          std::max(log_top, kM * j["current_limit_a"].get<double>()) / 500;
      EXPECT_LE(top, log_top) << n;
      EXPECT_GE(top, log_top - cell_y) << n;
      EXPECT_LE(fast, log_fast) << n;
    }
  }
}

}  // namespace
