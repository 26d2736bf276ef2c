// `kubir thesis`: the page has every figure's section and the conclusions;
// the plotted data (the CSV files it writes) agree within the tolerances of
// the compare_*_test suites; bad --out, bad --walk and a missing gnuplot are
// one clear error with no page left behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "compare/tolerances.h"
#include "test_util.h"

namespace {

using kubir::testing::CountLines;
using kubir::testing::Csv;
using kubir::testing::Exists;
using kubir::testing::ReadCsv;
using kubir::testing::ReadFile;
using kubir::testing::RunKubir;
using Result = kubir::testing::CommandResult;
namespace tol = kubir::tolerance;

// the two polynomial forms of eq 5.19 at t_f = 1 s: round-off on values up to
// 60 deg/s^2
constexpr double kCubicFormsTol = 1e-9;
// eq 4.4 (docs/ERRATA.md E10): motor torque per newton of screw force as E10
// gives it (0.0609789 N m per 1000 N) [N m / N]; half a unit of its last
// digit is 5e-11 N m per N
constexpr double kMotorPerNewton = 0.0609789e-3;
constexpr double kMotorPerNewtonTol = 5e-11;  // [N m / N]

std::string TestDir(const std::string& name) {
  // one folder per process: ctest runs the tests in parallel processes
  return std::string(KUBIR_BINARY_DIR) + "/thesis_test_out/" + name + "_" +
         std::to_string(getpid());
}

// largest |a - b| over the rows, a and b columns
double WorstDiff(const Csv& c, const std::string& a, const std::string& b) {
  double worst = 0;
  for (size_t r = 0; r < c.size(); ++r) {
    worst = std::max(worst, std::fabs(c.At(r, a) - c.At(r, b)));
  }
  return worst;
}

void CheckPageHasEverySectionAndItsPlots(const std::string& out) {
  const std::string html = ReadFile(out + "/thesis.html");
  for (const char* id : {"id='fig4_4'", "id='fig4_8'", "id='fig5_3'",
                         "id='fig5_6'", "id='fig5_8'", "id='conclusions'"}) {
    EXPECT_NE(html.find(id), std::string::npos) << id;
  }
  for (const char* fig : {"Fig 4.4", "Fig 4.5", "Fig 4.6", "Fig 4.8", "Fig 4.9",
                          "Fig 4.10", "Fig 4.11", "Fig 5.3", "Fig 5.4",
                          "Fig 5.5", "Fig 5.6", "Fig 5.7", "Fig 5.8"}) {
    EXPECT_NE(html.find(fig), std::string::npos) << fig;
  }
  // each section names its errata (docs/ERRATA.md)
  for (const char* erratum :
       {"docs/ERRATA.md E10", "docs/ERRATA.md E8", "docs/ERRATA.md E5",
        "E7 of docs/ERRATA.md", "E1 ", "docs/ERRATA.md E12", "(E6)"}) {
    EXPECT_NE(html.find(erratum), std::string::npos) << erratum;
  }
  // both conclusions with a plain verdict each, static and walk
  const auto verdicts = [](const std::string& part) {
    int n = 0;
    for (const char* v : {"<span class='ok'>holds</span>",
                          "<span class='bad'>does not hold</span>"}) {
      for (size_t at = part.find(v); at != std::string::npos;
           at = part.find(v, at + 1))
        ++n;
    }
    return n;
  };
  const size_t c41 = html.find("§4.1: "), c42 = html.find("§4.2: "),
               end = html.find("<h2", c42);
  ASSERT_NE(c41, std::string::npos);
  ASSERT_NE(c42, std::string::npos);
  ASSERT_LT(c41, c42);
  EXPECT_EQ(verdicts(html.substr(c41, c42 - c41)), 2);
  EXPECT_EQ(verdicts(html.substr(c42, end - c42)), 2);
  // the walk's table: peak, p95 and median per motor
  for (const char* m : {"support knee", "support thigh", "support ankle_pitch",
                        "support waist_roll", "swing ankle_roll"}) {
    EXPECT_NE(html.find(std::string("<td>") + m + "</td>"), std::string::npos)
        << m;
  }
  EXPECT_NE(html.find("run here: the first"), std::string::npos);
  // every image the page shows was drawn
  int images = 0;
  for (size_t at = html.find("<img src='"); at != std::string::npos;
       at = html.find("<img src='", at + 1)) {
    const size_t end = html.find('\'', at + 10);
    const std::string src = html.substr(at + 10, end - at - 10);
    EXPECT_TRUE(Exists(out + "/" + src)) << src;
    ++images;
  }
  EXPECT_EQ(images, 6 + 4 + 3 + 4 + 2);
  EXPECT_FALSE(Exists(out + "/thesis.html.partial"));
}

void CheckPitchLoadsAgreeWithTheSagittalComparison(const std::string& out) {
  for (const char* f :
       {"fig4_4_ankle.csv", "fig4_5_knee.csv", "fig4_6_thigh.csv"}) {
    const Csv c = ReadCsv(out + "/thesis/" + f, false);
    ASSERT_GT(c.size(), 10u) << f;
    double peak = 0, worst_rigid = 0, worst_lumped = 0;
    for (size_t r = 0; r < c.size(); ++r) {
      const double arm = c.At(r, "arm");
      peak = std::max(peak, std::fabs(c.At(r, "f_corrected") * arm));
      worst_rigid = std::max(
          worst_rigid,
          std::fabs((c.At(r, "f_rigid") - c.At(r, "f_corrected")) * arm));
      worst_lumped =
          std::max(worst_lumped,
                   std::fabs((c.At(r, "f_sim") - c.At(r, "f_lumped")) * arm));
      // eq 4.4 on the plotted screw force
      for (const char* k : {"printed", "corrected", "sim"}) {
        const double force = std::fabs(c.At(r, std::string("f_") + k));
        EXPECT_NEAR(c.At(r, std::string("motor_") + k), kMotorPerNewton * force,
                    kMotorPerNewtonTol * std::max(1.0, force))
            << f << " row " << r << " " << k;
      }
    }
    EXPECT_GT(peak, 0) << f;
    EXPECT_LT(worst_rigid / peak, tol::kSagittalRigidRel) << f;
    // the linkage model against the tree with its parts lumped (the plain
    // tree's difference, the parts' weight, is reported, not bounded: the
    // whole robot tilting gives them longer levers than compare_sagittal's)
    EXPECT_LT(worst_lumped, tol::kLumpedLinkageTorque) << f;
  }
}

void CheckRollLoadsAgreeWithTheTrueBalance(const std::string& out) {
  const Csv c = ReadCsv(out + "/thesis/fig4_8_roll.csv", false);
  ASSERT_GT(c.size(), 10u);
  // per pose, relative to its largest torque (as compare_roll_load_test)
  for (size_t r = 0; r < c.size(); ++r) {
    double scale = 1, worst = 0;
    for (int k = 1; k <= 4; ++k) {
      const std::string i = std::to_string(k);
      scale = std::max(scale, std::fabs(c.At(r, "true" + i)));
      worst =
          std::max(worst, std::fabs(c.At(r, "sim" + i) - c.At(r, "true" + i)));
    }
    EXPECT_LT(worst / scale, tol::kRollLoadTrueRel) << "row " << r;
  }
  // the printed form is reported, not bounded, but it must differ where the
  // angles do (it misses the outboard levers): at the far end of the path
  EXPECT_GT(WorstDiff(c, "printed1", "sim1"), 1.0);
}

void CheckTwoLinkBenchmarkAgreesWithTheRollComparison(const std::string& out) {
  for (const char* conv : {"H", "V"}) {
    const Csv c =
        ReadCsv(out + "/thesis/fig5_6_roll2link_" + conv + ".csv", false);
    ASSERT_EQ(c.size(), 201u) << conv;
    for (size_t r = 0; r < c.size(); ++r) {
      const double norm = std::hypot(c.At(r, "tau1"), c.At(r, "tau2"));
      const double norm_sim =
          std::hypot(c.At(r, "tau1_on_sim"), c.At(r, "tau2_on_sim"));
      for (const char* k : {"1", "2"}) {
        const std::string t = std::string("tau") + k;
        EXPECT_LT(std::fabs(c.At(r, t + "_id") - c.At(r, t)) / norm,
                  tol::kRoll2LinkInverseRel)
            << conv << " row " << r;
        EXPECT_LT(
            std::fabs(c.At(r, t + "_fwd") - c.At(r, t + "_on_sim")) / norm_sim,
            tol::kRoll2LinkForwardRel)
            << conv << " row " << r;
      }
      EXPECT_NEAR(c.At(r, "zmp_sim"), c.At(r, "zmp"), tol::kRoll2LinkZmp)
          << conv << " row " << r;
    }
  }
}

void CheckCubicPrintedAndGeneralFormsAgree(const std::string& out) {
  const Csv c = ReadCsv(out + "/thesis/fig5_3_cubic.csv", false);
  ASSERT_EQ(c.size(), 201u);
  for (const char* k : {"pos", "vel", "acc"}) {
    EXPECT_LT(WorstDiff(c, std::string(k) + "_printed", k), kCubicFormsTol)
        << k;
  }
  // 0 -> 10 deg in 1 s, at rest at both ends
  EXPECT_NEAR(c.At(0, "pos"), 0, kCubicFormsTol);
  EXPECT_NEAR(c.At(200, "pos"), 10, kCubicFormsTol);
  EXPECT_NEAR(c.At(200, "vel"), 0, kCubicFormsTol);
}

// one run (with its own short walk), every check on its output
TEST(ThesisCli, PageAndPlottedData) {
  const std::string out = TestDir("run");
  const Result r = RunKubir("thesis --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  {
    SCOPED_TRACE("page");
    CheckPageHasEverySectionAndItsPlots(out);
  }
  {
    SCOPED_TRACE("Fig 4.4-4.6");
    CheckPitchLoadsAgreeWithTheSagittalComparison(out);
  }
  {
    SCOPED_TRACE("Fig 4.8-4.11");
    CheckRollLoadsAgreeWithTheTrueBalance(out);
  }
  {
    SCOPED_TRACE("Fig 5.6-5.8");
    CheckTwoLinkBenchmarkAgreesWithTheRollComparison(out);
  }
  {
    SCOPED_TRACE("Fig 5.3-5.5");
    CheckCubicPrintedAndGeneralFormsAgree(out);
  }
}

TEST(ThesisCli, UnwritableOutIsOneClearError) {
  // a file where a folder must go
  const std::string file = TestDir("not_a_folder");
  ASSERT_EQ(
      kubir::testing::RunCommand("mkdir -p " + std::string(KUBIR_BINARY_DIR) +
                                 "/thesis_test_out && touch " + file)
          .status,
      0);
  const Result r = RunKubir("thesis --out " + file + "/sub");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(CountLines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("--out '" + file + "/sub'"), std::string::npos) << r.out;
}

TEST(ThesisCli, WalkThatIsNotARunIsOneClearError) {
  const std::string out = TestDir("bad_walk");
  const Result r = RunKubir("thesis --out " + out + " --walk /nonexistent/run");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(CountLines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("--walk '/nonexistent/run'"), std::string::npos)
      << r.out;
  EXPECT_FALSE(Exists(out + "/thesis.html"));
}

TEST(ThesisCli, MissingGnuplotIsOneClearErrorAndNoPage) {
  const std::string out = TestDir("no_gnuplot");
  // no gnuplot on the PATH: found out before any work
  const Result r = kubir::testing::RunCommand("PATH=/nonexistent " +
                                              std::string(KUBIR_BINARY_DIR) +
                                              "/kubir thesis --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(CountLines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("gnuplot"), std::string::npos) << r.out;
  EXPECT_FALSE(Exists(out + "/thesis.html"));
}

}  // namespace
