// `kubir sweep` on this machine: quick.yaml's four points as run folders,
// each the very run `kubir run` makes alone; resume; collect; a failing
// point that ends only itself; and every bad input one error before any run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "runner/runner.h"
#include "sim/process.h"
#include "test_util.h"

namespace {

using kubir::testing::CountLines;
using kubir::testing::Exists;
using kubir::testing::ReadFile;
using kubir::testing::RunCommand;
using kubir::testing::RunKubir;
using Result = kubir::testing::CommandResult;

// a bin edge (b + 1) * kRatioBin against the ratio it holds: round-off
constexpr double kBinRoundoff = 1e-12;

const std::string kQuick =
    std::string(KUBIR_SOURCE_DIR) + "/scenarios/sweeps/quick.yaml";

// the tests' folders: <build>/sweep_test_out/<Suite>.<Test>
constexpr char kOut[] = "sweep_test_out";
std::string Base() { return kubir::testing::ThisTestDir(kOut) + "/"; }

// a CSV line's cells (the table has no quoted cells in these tests)
std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  size_t at = 0;
  for (size_t c = line.find(','); c != std::string::npos;
       at = c + 1, c = line.find(',', at))
    out.push_back(line.substr(at, c - at));
  out.push_back(line.substr(at));
  return out;
}

std::string WriteFile(const std::string& path, const std::string& text) {
  RunCommand("mkdir -p $(dirname " + path + ")");
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

// (one test: ctest runs each test in its own process, so a shared set-up
// would run the sweep once per test)
TEST(SweepCli, RunsEveryPointAsTheRunAloneAndWritesTheTable) {
  const std::string dir = Base() + "quick";
  const Result first =
      RunKubir("sweep " + kQuick + " --out " + dir + " --jobs 2");
  ASSERT_EQ(first.status, 0) << first.out;
  const std::string csv = ReadFile(dir + "/sweep.csv");
  ASSERT_EQ(CountLines(csv), 5) << csv;
  EXPECT_EQ(csv.rfind("index,controller.params.balance.enabled,"
                      "controller.params.gait.pelvis_drop,status,",
                      0),
            0u)
      << csv;
  for (const char* col :
       {"fell", "fall_time_s", "distance_m", "speed_mps", "zmp_inside_fraction",
        "max_loop_gap_m", "peak_ratio_left_knee", "wall_time_s"})
    EXPECT_NE(csv.find(col), std::string::npos) << col;
  // the grid's order: balance slowest
  EXPECT_NE(csv.find("\n0,true,0.03,completed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n3,false,0.04,completed,"), std::string::npos) << csv;
  EXPECT_TRUE(Exists(dir + "/sweep.json"));
  // no temporary file left behind
  EXPECT_EQ(RunCommand("ls -a " + dir + " " + dir + "/runs/0000")
                .out.find(".partial"),
            std::string::npos);
  for (const char* p : {"0000", "0001", "0002", "0003"}) {
    EXPECT_TRUE(Exists(dir + "/runs/" + p + "/log.csv")) << p;
    EXPECT_TRUE(Exists(dir + "/runs/" + p + "/scenario.yaml")) << p;
  }
  // a point is the run `kubir run` makes of the same scenario alone
  const std::string alone = Base() + "alone";
  const Result r =
      RunKubir("run walk_forward_ideal --duration 2 --out " + alone);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string a = ReadFile(alone + "/log.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == ReadFile(dir + "/runs/0000/log.csv"));
  // and the point's own scenario file runs it again
  const std::string again = Base() + "again";
  const Result r2 =
      RunKubir("run " + dir + "/runs/0002/scenario.yaml --out " + again);
  ASSERT_EQ(r2.status, 0) << r2.out;
  EXPECT_TRUE(ReadFile(again + "/log.csv") ==
              ReadFile(dir + "/runs/0002/log.csv"));
  // balance off differs from on: the axis reached the run
  EXPECT_FALSE(ReadFile(dir + "/runs/0002/log.csv") == a);
}

TEST(SweepCli, ResumeSkipsCompletePointsAndRerunsTheRest) {
  const std::string f = WriteFile(Base() + "resume/sweep.yaml",
                                  "base: walk_forward_ideal\n"
                                  "set: {duration: 0.2}\n"
                                  "axes:\n"
                                  "  - path: seed\n"
                                  "    values: [1, 2, 3, 4]\n");
  const std::string dir = Base() + "resume/out";
  Result r = RunKubir("sweep " + f + " --out " + dir + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("4 run now, 0 already done"), std::string::npos)
      << r.out;
  const std::string log1 = ReadFile(dir + "/runs/0001/log.csv");
  r = RunKubir("sweep " + f + " --out " + dir);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("0 run now, 4 already done"), std::string::npos)
      << r.out;
  // a failed point (its summary says so) and a missing one run again
  WriteFile(dir + "/runs/0001/summary.json", "{\"status\": \"failed\"}\n");
  std::remove((dir + "/runs/0003/summary.json").c_str());
  r = RunKubir("sweep " + f + " --out " + dir + " --jobs 1");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 run now, 2 already done"), std::string::npos)
      << r.out;
  EXPECT_TRUE(ReadFile(dir + "/runs/0001/log.csv") == log1);
  // a point whose scenario changed (an edited sweep file) runs again
  WriteFile(f,
            "base: walk_forward_ideal\nset: {duration: 0.2}\n"
            "axes:\n  - path: seed\n    values: [1, 2, 3, 5]\n");
  r = RunKubir("sweep " + f + " --out " + dir + " --jobs 1");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("1 run now, 3 already done"), std::string::npos)
      << r.out;
  EXPECT_NE(ReadFile(dir + "/runs/0003/scenario.yaml").find("seed: 5"),
            std::string::npos);
  // the table is rebuilt from the folders alone
  const std::string csv = ReadFile(dir + "/sweep.csv");
  std::remove((dir + "/sweep.csv").c_str());
  r = RunKubir("sweep collect " + dir);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(ReadFile(dir + "/sweep.csv"), csv);
}

TEST(SweepCliPoints, AFailingPointEndsOnlyItself) {
  const std::string f = WriteFile(Base() + "fail/sweep.yaml",
                                  "base: walk_forward_ideal\n"
                                  "set: {duration: 0.1}\n"
                                  "axes:\n"
                                  "  - path: controller.params.balance.com_kp\n"
                                  "    values: [2.4, 0.5, 3]\n");
  const std::string dir = Base() + "fail/out";
  const Result r = RunKubir("sweep " + f + " --out " + dir + " --jobs 2");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 completed"), std::string::npos) << r.out;
  const std::string csv = ReadFile(dir + "/sweep.csv");
  EXPECT_NE(csv.find("\n0,2.4,completed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n1,0.5,failed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,3,completed,"), std::string::npos) << csv;
  // the point's own message is kept beside it
  EXPECT_NE(ReadFile(dir + "/runs/0001/run.log").find("com_kp"),
            std::string::npos);
}

// SIGTERM: no new point starts, the running one is handed the signal, the
// table is written, exit 143 (128 + SIGTERM, as `kubir run`)
TEST(SweepCliPoints, InterruptStopsTheSweep) {
  const std::string f = WriteFile(Base() + "stop/sweep.yaml",
                                  "base: walk_forward_ideal\n"
                                  "set: {duration: 60}\n"
                                  "axes:\n"
                                  "  - path: seed\n"
                                  "    values: [1, 2]\n");
  const std::string dir = Base() + "stop/out";
  const Result r = RunCommand(std::string(KUBIR_BINARY_DIR) + "/kubir sweep " +
                              f + " --out " + dir +
                              " --jobs 1 & p=$!; sleep 3; kill -TERM $p; "
                              "wait $p; echo exit=$?");
  EXPECT_NE(r.out.find("exit=143"), std::string::npos) << r.out;
  const std::string csv = ReadFile(dir + "/sweep.csv");
  // 60 s of walk and stand cannot have completed in 3 s; the second
  // never started
  EXPECT_EQ(csv.find(",completed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n1,2,not run,"), std::string::npos) << csv;
}

// a long sweep started in the background, and its first point's folder
struct Background {
  pid_t pid = -1;
  std::string dir;
};
Background StartLongSweep(const std::string& name) {
  const std::string f = WriteFile(Base() + name + "/sweep.yaml",
                                  "base: walk_forward_ideal\n"
                                  "set: {duration: 60}\n"
                                  "axes:\n"
                                  "  - path: seed\n"
                                  "    values: [1, 2, 3]\n");
  Background b;
  b.dir = Base() + name + "/out";
  kubir::ProcessIo io;
  io.stdout_path = Base() + name + "/sweep.out";
  io.stderr_to_stdout = true;
  b.pid = kubir::StartProcess({std::string(KUBIR_BINARY_DIR) + "/kubir",
                               "sweep", f, "--out", b.dir, "--jobs", "2"},
                              io);
  return b;
}

// polls (10 ms) up to `limit` tries for `done`
template <class F>
bool WaitFor(F done, int limit = 6000) {
  for (int i = 0; i < limit; ++i) {
    if (done()) return true;
    usleep(10000);
  }
  return false;
}

// point i's run is stepping: its temporary folder holds the partial log
// (written after the run's signal handlers are installed)
bool RunUnderWay(const std::string& dir, int i) {
  const std::string prefix = ".000" + std::to_string(i) + ".run-";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/runs", ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0 &&
        Exists(e.path().string() + "/log.csv.partial"))
      return true;
  return false;
}

// a point's summary.json says `status`
bool PointStatus(const std::string& dir, int i, const std::string& status) {
  const std::string s =
      ReadFile(dir + "/runs/000" + std::to_string(i) + "/summary.json");
  return s.find("\"status\": \"" + status + "\"") != std::string::npos;
}

// one sweep per folder: the second names the first's pid; and a sweep
// killed outright (SIGKILL) takes its running points with it
TEST(SweepCliPoints, OneSweepPerFolderAndNoOrphanedPoints) {
  const Background a = StartLongSweep("lock");
  ASSERT_GT(a.pid, 0);
  ASSERT_TRUE(
      WaitFor([&] { return RunUnderWay(a.dir, 0) && RunUnderWay(a.dir, 1); }));
  const Result second = RunKubir("sweep " + Base() + "lock/sweep.yaml --out " +
                                 a.dir + " --jobs 1");
  EXPECT_NE(second.status, 0) << second.out;
  EXPECT_EQ(CountLines(second.out), 1) << second.out;
  EXPECT_NE(second.out.find("in use by another kubir sweep (pid " +
                            std::to_string(a.pid) + ","),
            std::string::npos)
      << second.out;
  // SIGKILL: no handler runs, yet the two running points end (each gets
  // SIGTERM and ends as interrupted); the third never starts
  ASSERT_EQ(kill(a.pid, SIGKILL), 0);
  const kubir::ProcessEnd end = kubir::WaitProcess(a.pid);
  EXPECT_EQ(end.signal, SIGKILL);
  EXPECT_TRUE(WaitFor([&] {
    return PointStatus(a.dir, 0, "interrupted") &&
           PointStatus(a.dir, 1, "interrupted");
  })) << ReadFile(a.dir + "/runs/0000/run.log");
  EXPECT_FALSE(Exists(a.dir + "/runs/0002"));
  const Result collect = RunKubir("sweep collect " + a.dir);
  EXPECT_NE(collect.out.find("3 points: 0 completed"), std::string::npos)
      << collect.out;
}

// SIGHUP (the terminal closed) is SIGTERM: the points are handed it, the
// table is written, exit 129
TEST(SweepCliPoints, HangupIsHandledAsTerminate) {
  const Background a = StartLongSweep("hup");
  ASSERT_GT(a.pid, 0);
  ASSERT_TRUE(
      WaitFor([&] { return RunUnderWay(a.dir, 0) && RunUnderWay(a.dir, 1); }));
  ASSERT_EQ(kill(a.pid, SIGHUP), 0);
  const kubir::ProcessEnd end = kubir::WaitProcess(a.pid);
  EXPECT_EQ(end.exit_code, 129) << ReadFile(Base() + "hup/sweep.out");
  const std::string csv = ReadFile(a.dir + "/sweep.csv");
  EXPECT_NE(csv.find("\n2,3,not run,"), std::string::npos) << csv;
  EXPECT_EQ(csv.find(",completed,"), std::string::npos) << csv;
}

// a point that cannot be started (a file where its folder goes) ends the
// dispatch: the point before it ran and is in the table, the error names
// the point, the exit is non-zero
TEST(SweepCliPoints, ADispatchFailureStillWritesTheTable) {
  const std::string f = WriteFile(Base() + "dispatch/sweep.yaml",
                                  "base: stand\n"
                                  "set: {duration: 0.2}\n"
                                  "axes:\n"
                                  "  - path: seed\n"
                                  "    values: [1, 2, 3]\n");
  const std::string dir = Base() + "dispatch/out";
  WriteFile(dir + "/runs/0001", "a file, not a folder\n");
  const Result r = RunKubir("sweep " + f + " --out " + dir + " --jobs 1");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("point 1: cannot use '" + dir + "/runs/0001'"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  const std::string csv = ReadFile(dir + "/sweep.csv");
  EXPECT_NE(csv.find("\n0,1,completed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,3,not run,"), std::string::npos) << csv;
}

// a damaged points.json: its name and what is wrong, not "internal error"
TEST(SweepCliPoints, ADamagedPointsJsonIsNamed) {
  const std::string dir = Base() + "damaged";
  for (const std::string& text :
       {std::string("{\"axes\": [\"seed\"], \"points\": [{\"index\": "
                    "\"zero\", \"values\": [\"1\"]}]}"),
        std::string("{\"axes\": [\"seed\"], \"points\": {}}"),
        std::string("{\"axes\": [\"seed\"], \"points\": [{\"index\": 0, "
                    "\"values\": [\"1\", \"2\"]}]}"),
        std::string("{\"axes\": 3, \"points\": []}"), std::string("[1, 2"),
        std::string("{\"axes\": [\"seed\"], \"points\": [{\"index\": -5, "
                    "\"values\": [\"1\"]}]}")}) {
    SCOPED_TRACE(text);
    WriteFile(dir + "/points.json", text);
    const Result r = RunKubir("sweep collect " + dir);
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(CountLines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("'" + dir + "/points.json' is damaged"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  }
}

// each bad input: one line, non-zero, and no sweep folder
void ExpectRefused(const std::string& args, const std::string& dir,
                   const std::string& expect, const std::string& env = "") {
  const Result r =
      RunCommand(env + std::string(KUBIR_BINARY_DIR) + "/kubir sweep " + args);
  EXPECT_NE(r.status, 0) << args;
  EXPECT_EQ(CountLines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(expect), std::string::npos) << r.out;
  EXPECT_FALSE(Exists(dir + "/runs")) << args;
}

TEST(SweepCliBadInput, OneClearErrorBeforeAnyRun) {
  const std::string b = Base() + "bad";
  const std::string dir = b + "/out";
  ExpectRefused(WriteFile(b + "/path.yaml",
                          "base: walk_forward_ideal\naxes:\n"
                          "  - path: controller.params.gait.no_such\n"
                          "    values: [1]\n") +
                    " --out " + dir,
                dir, "path.yaml:3: 'controller.params.gait.no_such'");
  ExpectRefused(WriteFile(b + "/type.yaml",
                          "base: walk_forward_ideal\naxes:\n"
                          "  - path: duration\n    values: [2, [1, 2]]\n") +
                    " --out " + dir,
                dir, "type.yaml:4: 'duration': value '[1, 2]' is a list");
  ExpectRefused(WriteFile(b + "/empty.yaml",
                          "base: walk_forward_ideal\naxes:\n"
                          "  - path: seed\n    values: []\n") +
                    " --out " + dir,
                dir, "empty.yaml:4: 'axes[0].values': empty");
  // a folder below a plain file cannot be made (root ignores permissions)
  const std::string file = WriteFile(b + "/plain", "x\n");
  ExpectRefused(kQuick + " --out " + file + "/sub", file + "/sub",
                file + "/sub");
  ExpectRefused(kQuick + " --out " + dir + " --slurm", dir,
                "sbatch is not on PATH", "PATH=/nonexistent ");
  ExpectRefused(kQuick + " --out " + dir + " --task 4", dir,
                "the sweep has 4 points");
  // a model-override group the model lacks: refused with the point, before
  // any run (the groups are checked against the loaded model)
  ExpectRefused(WriteFile(b + "/group.yaml",
                          "base: walk_forward_ideal\naxes:\n"
                          "  - path: model_overrides.motors.kne.rating_scale\n"
                          "    values: [2]\n") +
                    " --out " + dir,
                dir, "no actuator group 'kne'");
  const Result r = RunKubir("sweep collect " + b + "/nothing");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("not a sweep folder"), std::string::npos) << r.out;
}

// `kubir report DIR` on a sweep folder: the page, the heat map over the two
// axes and the figures against the numeric axis, from a 4-point sweep whose
// fall threshold makes two points fall at once (1.5 m is above the pelvis)
TEST(SweepReport, HeatMapAndFiguresFromASmallSweep) {
  const std::string b = Base() + "report";
  const std::string f =
      WriteFile(b + "/sweep.yaml",
                "base: walk_forward_ideal\n"
                "set: {duration: 0.2}\n"
                "axes:\n"
                "  - path: fall.pelvis_min_height\n"
                "    values: [0.6, 1.5]\n"
                "  - path: controller.params.gait.pelvis_drop\n"
                "    values: [0.03, 0.04]\n");
  const std::string dir = b + "/out";
  const Result s = RunKubir("sweep " + f + " --out " + dir + " --jobs 2");
  ASSERT_EQ(s.status, 0) << s.out;
  const Result r = RunKubir("report " + dir);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string page = ReadFile(dir + "/report.html");
  ASSERT_FALSE(page.empty());
  EXPECT_NE(page.find("report/heat01.png"), std::string::npos);
  EXPECT_NE(page.find("report/axis1_knee.png"), std::string::npos);
  EXPECT_NE(page.find("4 points"), std::string::npos);
  // the table: a header cell for every cell of a row
  const size_t table = page.find("<table>");
  ASSERT_NE(table, std::string::npos);
  const std::string first_row = page.substr(
      table, page.find("</tr>", page.find("</tr>", table) + 5) - table);
  size_t th = 0, td = 0;
  for (size_t at = first_row.find("<th>"); at != std::string::npos;
       at = first_row.find("<th>", at + 1))
    ++th;
  for (size_t at = first_row.find("<td"); at != std::string::npos;
       at = first_row.find("<td", at + 1))
    ++td;
  EXPECT_EQ(th, 12u);  // point, 2 axes, status, fell, speed, 6 demands
  EXPECT_EQ(td, th);
  // every plot the page shows is a PNG
  for (const char* png : {"heat01.png", "axis0_knee.png", "axis1_knee.png",
                          "axis1_speed_mps.png"}) {
    const std::string img = ReadFile(dir + "/report/" + png);
    ASSERT_GT(img.size(), 1000u) << png;
    EXPECT_EQ(img.substr(1, 3), "PNG") << png;
  }
  // the heat map's cells are the table's outcomes: recovered where the
  // point did not fall (sweep.csv's fell column, row by row)
  const std::string csv = ReadFile(dir + "/sweep.csv");
  const std::string heat = ReadFile(dir + "/report/heat01.csv");
  EXPECT_EQ(CountLines(heat), 5) << heat;
  int fell = 0;
  for (int i = 0; i < 4; ++i) {
    const size_t row = csv.find("\n" + std::to_string(i) + ",");
    ASSERT_NE(row, std::string::npos) << csv;
    const bool f_i =
        csv.compare(csv.find("completed,", row) + 10, 4, "true") == 0;
    fell += f_i;
    // grid order: height (x) slowest, drop (y)
    const std::string cell = std::to_string(i / 2) + "," +
                             std::to_string(i % 2) + "," + (f_i ? "0" : "1") +
                             ",1\n";
    EXPECT_NE(heat.find(cell), std::string::npos) << cell << heat;
  }
  EXPECT_EQ(fell, 2);  // the 1.5 m threshold: both of its points
  // the motor demand columns are the run's: point 1's knee, recomputed
  // from its log
  const std::vector<std::string> head = Split(csv.substr(0, csv.find('\n')));
  const size_t row1 = csv.find("\n1,") + 1;
  const std::vector<std::string> cells =
      Split(csv.substr(row1, csv.find('\n', row1) - row1));
  ASSERT_EQ(head.size(), cells.size());
  const kubir::testing::Csv log =
      kubir::testing::ReadCsv(dir + "/runs/0001/log.csv");
  std::vector<double> ratio;
  for (size_t i = 0; i < log.size(); ++i)
    ratio.push_back(log.At(i, "left_knee_rated_ratio"));
  ASSERT_FALSE(ratio.empty());
  std::sort(ratio.begin(), ratio.end());
  // nearest rank, 1-based: ceil(0.95 n)
  const double p95 = ratio[(95 * ratio.size() + 99) / 100 - 1];
  const double over =
      static_cast<double>(std::count_if(ratio.begin(), ratio.end(),
                                        [](double v) { return v > 1; })) /
      static_cast<double>(ratio.size());
  for (size_t c = 0; c < head.size(); ++c) {
    if (head[c] == "p95_ratio_left_knee") {
      // the runner's histogram reports the bin's upper edge
      const double cell = std::strtod(cells[c].c_str(), nullptr);
      EXPECT_LE(p95, cell + kBinRoundoff);
      EXPECT_LE(cell, p95 + kubir::kRatioBin + kBinRoundoff);
    }
    if (head[c] == "over_rated_fraction_left_knee") {
      EXPECT_EQ(std::strtod(cells[c].c_str(), nullptr), over);
    }
  }
  EXPECT_NE(csv.find(",p95_ratio_left_knee,"), std::string::npos);
  EXPECT_NE(csv.find(",over_rated_fraction_right_thigh,"), std::string::npos);
  // sweep.json names each point's folder relative to DIR
  EXPECT_NE(ReadFile(dir + "/sweep.json").find("\"dir\": \"runs/0003\""),
            std::string::npos);
  // --compare makes no sense for a sweep
  const Result c = RunKubir("report " + dir + " --compare " + dir);
  EXPECT_NE(c.status, 0);
  EXPECT_NE(c.out.find("sweep folder"), std::string::npos) << c.out;
}

}  // namespace
