// A run ends complete or failed, never in between: controller exceptions of
// any type, signals, write errors and a bad output folder leave a failed run
// (summary.json with the status and the error, the log up to its last whole
// row) and never destroy the previous complete run; damaged plugins, bad
// command-line values and controls of inf are refused or clamped clearly.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mujoco_fixture.h"
#include "runner/plugin.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "test_util.h"

namespace kubir {
namespace {

namespace fs = std::filesystem;
using kubir::testing::Csv;
using kubir::testing::Exists;
using kubir::testing::ReadCsv;
using kubir::testing::ReadFile;
using kubir::testing::TestOutDir;

// the tests' folders: <build>/runner_reliability_out/<test>
constexpr char kOut[] = "runner_reliability_out";
using kubir::testing::RunKubir;

// a pendulum scenario driven by tests/plugins/faulty.cc: 0.2 s, a log row
// every 10 ms
std::string FaultyText(const std::string& params,
                       const std::string& model = "pendulum.xml") {
  return std::string("name: faulty\nmodel: ") + KUBIR_TEST_DIR + "/plugins/" +
         model +
         "\nduration: 0.2\ninitial: {keyframe: tilted}\n"
         "controller:\n  name: faulty\n  params: {" +
         params + "}\noutputs: {log_period: 0.01}\n";
}
Scenario Faulty(const std::string& params,
                const std::string& model = "pendulum.xml") {
  return ParseScenario(FaultyText(params, model), "faulty.yaml",
                       KUBIR_TEST_DIR);
}

RunSummary RunIn(const Scenario& s, const std::string& out,
                 RunObserver* observer = nullptr) {
  RunOptions opt;
  opt.out_dir = out;
  opt.handle_signals = true;
  Runner runner(s, opt);
  return runner.Run(observer);
}

// the message of the Error the run throws ("" if none)
std::string RunError(const Scenario& s, const std::string& out) {
  try {
    RunIn(s, out);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadFile(dir + "/summary.json"));
}

// every row of a log has the header's cell count, and the file ends with a
// newline: no row was cut
void ExpectWholeRows(const std::string& path, size_t min_rows) {
  const std::string text = ReadFile(path);
  ASSERT_FALSE(text.empty()) << path;
  EXPECT_EQ(text.back(), '\n') << path;
  const Csv csv = ReadCsv(path);
  // the shared reader fails the test on a row with too few or too many cells
  EXPECT_GE(csv.size(), min_rows) << path;
}

// no temporary run folder left next to `dir`
void ExpectNoTemporaryFolders(const std::string& dir) {
  const std::string prefix = "." + fs::path(dir).filename().string() + ".run-";
  for (const auto& e : fs::directory_iterator(fs::path(dir).parent_path())) {
    EXPECT_NE(e.path().filename().string().rfind(prefix, 0), 0u) << e.path();
  }
}

class RunnerReliability : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
};

// ------------------------- controller exceptions ---------------------------

struct FaultCase {
  const char* fault;
  const char* expect;  // in the message
};
const FaultCase kFaults[] = {
    {"runtime_error", "threw std::runtime_error: faulty: boom"},
    {"custom_std", "PluginError: faulty plugin: PluginError text kept in"},
    {"custom", "PluginFault (not derived from std::exception)"},
    {"kubir_error", "faulty: kubir::Error"},
};

TEST_F(RunnerReliability, ExceptionsFromResetAreErrorsWithTheirMessage) {
  const std::string out = TestOutDir(kOut, "reset_throws");
  for (const FaultCase& f : kFaults) {
    SCOPED_TRACE(f.fault);
    const std::string msg =
        RunError(Faulty(std::string("fault: ") + f.fault + ", in: reset"), out);
    EXPECT_NE(msg.find(f.expect), std::string::npos) << msg;
    EXPECT_FALSE(Exists(out));  // a setup error writes nothing
  }
}

TEST_F(RunnerReliability, ExceptionsFromStepFailTheRunKeepingTheLog) {
  for (const FaultCase& f : kFaults) {
    SCOPED_TRACE(f.fault);
    const std::string out =
        TestOutDir(kOut, std::string("step_throws_") + f.fault);
    const std::string msg =
        RunError(Faulty(std::string("fault: ") + f.fault + ", at: 0.05"), out);
    EXPECT_NE(msg.find(f.expect), std::string::npos) << msg;
    EXPECT_NE(msg.find("failed run in '" + out + "'"), std::string::npos)
        << msg;
    const nlohmann::json j = Summary(out);
    EXPECT_EQ(j["status"], "failed");
    EXPECT_NE(j["error"].get<std::string>().find(f.expect), std::string::npos);
    EXPECT_FALSE(Exists(out + "/log.csv"));
    // rows at 0, 0.01 .. 0.04 s were logged before the throw at 0.05 s
    ExpectWholeRows(out + "/log.csv.partial", 5);
    ExpectNoTemporaryFolders(out);
  }
}

// The plugin is unloaded when the runner goes; the message must not live in
// it. Through the command line: exit 1 and the message, not a crash (139).
TEST_F(RunnerReliability, PluginExceptionsThroughTheCommandLine) {
  const std::string dir = TestOutDir(kOut, "cli_throws");
  fs::create_directories(dir);
  for (const char* in : {"reset", "step"}) {
    for (const FaultCase& f : kFaults) {
      SCOPED_TRACE(std::string(f.fault) + " in " + in);
      const std::string yaml = dir + "/s.yaml";
      std::ofstream(yaml) << FaultyText(std::string("fault: ") + f.fault +
                                        ", in: " + in + ", at: 0.05");
      const auto r = RunKubir("run " + yaml + " --out " + dir + "/run");
      EXPECT_TRUE(WIFEXITED(r.status)) << r.out;
      EXPECT_EQ(WEXITSTATUS(r.status), 1) << r.out;
      EXPECT_NE(r.out.find(f.expect), std::string::npos) << r.out;
    }
  }
}

// ---------------------------------- signals ---------------------------------

TEST_F(RunnerReliability, SignalsEndTheRunAsInterrupted) {
  for (int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const std::string out = TestOutDir(kOut, "signal_" + std::to_string(sig));
    const Scenario s = Faulty(sig == SIGINT ? "fault: sigint, at: 0.05"
                                            : "fault: sigterm, at: 0.05");
    try {
      RunIn(s, out);
      FAIL() << "the signal did not end the run";
    } catch (const RunInterrupted& e) {
      EXPECT_EQ(e.signal(), sig);
      EXPECT_NE(std::string(e.what()).find("interrupted by"),
                std::string::npos);
    }
    const nlohmann::json j = Summary(out);
    EXPECT_EQ(j["status"], "interrupted");
    EXPECT_EQ(j["signal"], sig);
    ExpectWholeRows(out + "/log.csv.partial", 5);
    EXPECT_FALSE(Exists(out + "/log.csv"));
  }
  // the handlers are gone after the run: the default action is back
  struct sigaction now;
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

TEST_F(RunnerReliability, SignalsGiveExit130And143OnTheCommandLine) {
  const std::string dir = TestOutDir(kOut, "cli_signal");
  fs::create_directories(dir);
  // SIGHUP (a closed terminal) is handled as SIGTERM is: 128 + 1
  for (const auto& [fault, code] : std::vector<std::pair<std::string, int>>{
           {"sigint", 130}, {"sigterm", 143}, {"sighup", 129}}) {
    const std::string yaml = dir + "/s.yaml";
    std::ofstream(yaml) << FaultyText("fault: " + fault + ", at: 0.05");
    const auto r = RunKubir("run " + yaml + " --out " + dir + "/" + fault);
    ASSERT_TRUE(WIFEXITED(r.status)) << r.out;
    EXPECT_EQ(WEXITSTATUS(r.status), code) << r.out;
    EXPECT_EQ(Summary(dir + "/" + fault)["status"], "interrupted");
  }
}

// a controller ending the process itself: never exit 0 without a summary
TEST_F(RunnerReliability, AControllerThatEndsTheProcessGivesANonZeroExit) {
  const std::string dir = TestOutDir(kOut, "cli_exit");
  fs::create_directories(dir);
  for (const std::string fault : {"exit", "quick_exit"}) {
    SCOPED_TRACE(fault);
    const std::string yaml = dir + "/" + fault + ".yaml";
    std::ofstream(yaml) << FaultyText("fault: " + fault + ", at: 0.05");
    // into a fresh folder, and over a complete run
    const std::string fresh = dir + "/" + fault + "_fresh";
    auto r = RunKubir("run " + yaml + " --out " + fresh);
    ASSERT_TRUE(WIFEXITED(r.status)) << r.out;
    EXPECT_EQ(WEXITSTATUS(r.status), 3) << r.out;
    EXPECT_NE(r.out.find("before the run finished"), std::string::npos)
        << r.out;
    EXPECT_FALSE(Exists(fresh + "/summary.json"));
    const std::string old = dir + "/" + fault + "_old";
    RunIn(Faulty(""), old);
    const std::string sum = ReadFile(old + "/summary.json");
    r = RunKubir("run " + yaml + " --out " + old);
    ASSERT_TRUE(WIFEXITED(r.status)) << r.out;
    EXPECT_EQ(WEXITSTATUS(r.status), 3) << r.out;
    EXPECT_EQ(ReadFile(old + "/summary.json"), sum);  // not passed off as new
  }
  // the check is for the run only: a finished run exits 0
  const std::string yaml = dir + "/ok.yaml";
  std::ofstream(yaml) << FaultyText("");
  const auto r = RunKubir("run " + yaml + " --out " + dir + "/ok");
  EXPECT_EQ(r.status, 0) << r.out;
}

// MuJoCo resets the data (time 0) on a bad acceleration: the failed run's
// sim_time is where it failed, not the reset's 0
TEST_F(RunnerReliability, SimTimeOfARunMujocoResetIsWhereItFailed) {
  const std::string out = TestOutDir(kOut, "badqacc");
  // the NaN force is the point of the test
  kubir::test::ExpectMujocoWarnings("Nan, Inf or huge value in QACC");
  const std::string msg = RunError(Faulty("ctrl: nan_force, at: 0.05"), out);
  EXPECT_NE(msg.find("diverged at t = 0.05"), std::string::npos) << msg;
  EXPECT_NE(msg.find("mjWARN_BADQACC"), std::string::npos) << msg;
  const nlohmann::json j = Summary(out);
  EXPECT_EQ(j["status"], "failed");
  // the failing step starts at 0.05 s (within one step of it)
  constexpr double kOneStep = 0.001;  // pendulum.xml's timestep
  EXPECT_GE(j["sim_time"].get<double>(), 0.05 - 1e-12);
  EXPECT_LE(j["sim_time"].get<double>(), 0.05 + kOneStep);
}

// ------------------------ the previous run survives ------------------------

class ThrowingBegin : public RunObserver {
 public:
  void Begin(const mjModel*, const mjData*, const std::vector<std::string>&,
             const Controller*) override {
    throw Error("observer: no such camera");
  }
  void Sample(const mjModel*, const mjData*, const double*, const BalanceState&,
              const char*) override {}
};

TEST_F(RunnerReliability, AFailedRunKeepsThePreviousCompleteRun) {
  const std::string out = TestOutDir(kOut, "keep_previous");
  RunIn(Faulty(""), out);
  const std::string log = ReadFile(out + "/log.csv");
  const std::string sum = ReadFile(out + "/summary.json");
  ASSERT_FALSE(log.empty());
  std::ofstream(out + "/report.html") << "old report\n";
  fs::create_directories(out + "/report");
  std::ofstream(out + "/report/plot.svg") << "old plot\n";

  // a controller exception mid-run
  const std::string msg =
      RunError(Faulty("fault: runtime_error, at: 0.05"), out);
  EXPECT_NE(msg.find("failed run in '" + out + ".failed'"), std::string::npos)
      << msg;
  EXPECT_EQ(ReadFile(out + "/log.csv"), log);
  EXPECT_EQ(ReadFile(out + "/summary.json"), sum);
  EXPECT_TRUE(Exists(out + "/report.html"));  // still the old run's
  EXPECT_TRUE(Exists(out + "/report/plot.svg"));
  EXPECT_EQ(Summary(out + ".failed")["status"], "failed");
  ExpectWholeRows(out + ".failed/log.csv.partial", 5);

  // an error after the outputs are opened (an observer's Begin)
  ThrowingBegin observer;
  EXPECT_THROW(RunIn(Faulty(""), out, &observer), Error);
  EXPECT_EQ(ReadFile(out + "/log.csv"), log);
  EXPECT_EQ(ReadFile(out + "/summary.json"), sum);

  // a complete run replaces the old one and its report
  RunIn(Faulty("phase: second"), out);
  EXPECT_NE(ReadFile(out + "/log.csv"), log);
  EXPECT_EQ(Summary(out)["status"], "completed");
  EXPECT_FALSE(Exists(out + "/report.html"));
  EXPECT_FALSE(Exists(out + "/report"));  // its plots with it
  ExpectNoTemporaryFolders(out);
}

// A report/ folder with no report.html beside it is not a `kubir report`
// page's: a run landing in the folder leaves it.
TEST_F(RunnerReliability, ACompleteRunKeepsAReportFolderWithoutItsPage) {
  const std::string out = TestOutDir(kOut, "foreign_report");
  RunIn(Faulty(""), out);
  fs::create_directories(out + "/report");
  std::ofstream(out + "/report/notes.txt") << "mine\n";
  RunIn(Faulty("phase: second"), out);
  EXPECT_EQ(ReadFile(out + "/report/notes.txt"), "mine\n");
}

// A folder holding only a failed run (or a stray log.csv beside a failed
// summary) holds no complete run: the next failure replaces it in place.
TEST_F(RunnerReliability, AFailedRunReplacesAFailedRun) {
  const std::string out = TestOutDir(kOut, "fail_twice");
  const Scenario bad = Faulty("fault: runtime_error, at: 0.05");
  RunError(bad, out);
  ASSERT_EQ(Summary(out)["status"], "failed");
  std::ofstream(out + "/log.csv") << "stray\n";
  const std::string msg = RunError(bad, out);
  EXPECT_NE(msg.find("failed run in '" + out + "')"), std::string::npos) << msg;
  EXPECT_FALSE(Exists(out + ".failed"));
  EXPECT_FALSE(Exists(out + "/log.csv"));
  EXPECT_EQ(Summary(out)["status"], "failed");
  ExpectWholeRows(out + "/log.csv.partial", 5);
}

// RLIMIT_FSIZE stands in for a full disk: the log fits, summary.json (padded
// by an observer) does not. The run must fail, not look complete.
class BigSummary : public RunObserver {
 public:
  void Sample(const mjModel*, const mjData*, const double*, const BalanceState&,
              const char*) override {}
  void Finish(RunSummary* s) override {
    s->extra.emplace_back("padding", "\"" + std::string(kPad, 'x') + "\"");
  }
  static constexpr size_t kPad = 64 * 1024;
};

TEST_F(RunnerReliability, AWriteErrorAtTheSummaryFailsTheRun) {
  const std::string out = TestOutDir(kOut, "file_too_large");
  // bytes per file: the 20-row log (~2 kB) and the failed summary fit, the
  // padded summary does not
  constexpr rlim_t kLimit = 16 * 1024;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{kLimit, kLimit};
    setrlimit(RLIMIT_FSIZE, &lim);
    int code = 0;
    try {
      BigSummary big;
      RunIn(Faulty(""), out, &big);
    } catch (const Error& e) {
      code = std::string(e.what()).find("cannot write") != std::string::npos
                 ? 3
                 : 4;
    }
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_FALSE(Exists(out + "/log.csv"));
  const nlohmann::json j = Summary(out);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["error"].get<std::string>().find("cannot write"),
            std::string::npos);
  ExpectWholeRows(out + "/log.csv.partial", 20);
}

TEST_F(RunnerReliability, BadOutputFoldersAreRefused) {
  const std::string base = TestOutDir(kOut, "bad_out");
  fs::create_directories(base);
  std::ofstream(base + "/file") << "x";
  std::string msg = RunError(Faulty(""), base + "/file");
  EXPECT_NE(msg.find("not a folder"), std::string::npos) << msg;
  msg = RunError(Faulty(""), base + "/file/below");
  EXPECT_NE(msg.find("output folder"), std::string::npos) << msg;
}

// --------------------------- plugins on the disk ---------------------------

std::string LoadMessage(const std::string& name) {
  try {
    LoadController(name);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(RunnerReliability, TruncatedOrForeignLibrariesAreRefusedBeforeDlopen) {
  const std::string dir = TestOutDir(kOut, "plugins");
  fs::create_directories(dir);
  const std::string good =
      ReadFile(std::string(KUBIR_TEST_PLUGIN_DIR) + "/test_hold.so");
  ASSERT_GT(good.size(), 4096u);
  std::ofstream(dir + "/half.so", std::ios::binary)
      << good.substr(0, good.size() / 2);
  std::ofstream(dir + "/head.so", std::ios::binary) << good.substr(0, 100);
  std::ofstream(dir + "/text.so") << "not a library\n";
  setenv("KUBIR_PLUGIN_PATH", dir.c_str(), 1);
  for (const char* name : {"half", "head"}) {
    const std::string msg = LoadMessage(name);
    EXPECT_NE(msg.find("truncated or damaged shared library"),
              std::string::npos)
        << msg;
  }
  EXPECT_NE(LoadMessage("text").find("not an ELF shared library"),
            std::string::npos);
}

TEST_F(RunnerReliability, PluginOfAnotherToolchainIsRefused) {
  const std::string msg = LoadMessage("other_toolchain");
  EXPECT_NE(msg.find("built with gcc 4.8.5; libstdc++ 20150623; cxx11-abi 0"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find(std::string("this simulator with ") +
                     KUBIR_CONTROLLER_TOOLCHAIN),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("rebuild"), std::string::npos) << msg;
}

// ------------------------------ log contents -------------------------------

TEST_F(RunnerReliability, PhaseTextCannotAddColumnsOrRows) {
  const std::string out = TestOutDir(kOut, "phase_escape");
  RunIn(Faulty("phase: \"a,b\\nc%d\\\"e\""), out);
  const Csv csv = ReadCsv(out + "/log.csv");
  ASSERT_EQ(csv.size(), 20u);
  for (size_t r = 0; r < csv.size(); ++r)
    EXPECT_EQ(csv.Phase(r), "a%2Cb%0Ac%25d%22e");
}

TEST_F(RunnerReliability, InfiniteAndHugeControlsAreClampedWithAWarning) {
  for (const char* ctrl : {"inf", "-inf", "huge"}) {
    SCOPED_TRACE(ctrl);
    const std::string out = TestOutDir(kOut, std::string("clamp_") + ctrl);
    const RunSummary s =
        RunIn(Faulty(std::string("ctrl: ") + ctrl + ", at: 0.1005",
                     "pendulum_limited.xml"),
              out);
    ASSERT_EQ(s.control_warnings.size(), 1u);
    EXPECT_NE(s.control_warnings[0].find("actuator 'swing'"),
              std::string::npos);
    EXPECT_NE(s.control_warnings[0].find("at t = 0.10"), std::string::npos)
        << s.control_warnings[0];
    // t = 0.101 .. 0.199 s at 1 ms
    EXPECT_NE(s.control_warnings[0].find("(99 steps clamped)"),
              std::string::npos)
        << s.control_warnings[0];
    EXPECT_EQ(Summary(out)["control_warnings"].size(), 1u);
    const Csv csv = ReadCsv(out + "/log.csv");
    const double limit = std::string(ctrl) == "-inf" ? -5 : 5;
    EXPECT_EQ(csv.At(csv.size() - 1, "swing_ctrl"), limit);
  }
  // no ctrlrange to clamp to: the run fails naming the actuator
  const std::string msg = RunError(Faulty("ctrl: inf, at: 0.1"),
                                   TestOutDir(kOut, "clamp_unlimited"));
  EXPECT_NE(msg.find("actuator 'swing', which has no ctrlrange"),
            std::string::npos)
      << msg;
}

TEST_F(RunnerReliability, SummaryJsonReplacesInvalidUtf8) {
  RunSummary s;
  s.scenario = "bad\xff name";
  s.fall_reason = "body '\xc3' touches the ground";
  s.fell = true;
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(s));
  EXPECT_EQ(j["scenario"], "bad\xef\xbf\xbd name");  // U+FFFD
}

// ----------------------------- the command line -----------------------------

TEST_F(RunnerReliability, CommandLineDurationAndOutAreChecked) {
  const std::string out = TestOutDir(kOut, "cli_args");
  // "=": CLI11 would read "-1" as an option
  for (const char* bad : {"=nan", "=inf", "=-inf", "=1e17", "=-1", "=0",
                          "=0x10", "=3600.5", "=5s", " ''"}) {
    SCOPED_TRACE(bad);
    const auto r =
        RunKubir(std::string("run stand --duration") + bad + " --out " + out);
    ASSERT_TRUE(WIFEXITED(r.status)) << r.out;
    EXPECT_EQ(WEXITSTATUS(r.status), 1) << r.out;
    EXPECT_NE(r.out.find("--duration"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(0, 3600]"), std::string::npos) << r.out;
  }
  const auto r = RunKubir("run stand --out ''");
  ASSERT_TRUE(WIFEXITED(r.status));
  EXPECT_EQ(WEXITSTATUS(r.status), 1) << r.out;
  EXPECT_NE(r.out.find("--out '': expected an output folder"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(Exists(out));
}

TEST_F(RunnerReliability, RunnerChecksTheDurationItself) {
  for (double bad : {1e17, -5.0, std::nan(""), HUGE_VAL, 3601.0}) {
    RunOptions opt;
    opt.duration = bad;
    EXPECT_THROW(Runner(Faulty(""), opt), Error) << bad;
  }
}

}  // namespace
}  // namespace kubir
