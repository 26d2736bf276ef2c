// The sweep benchmark, printed only (no timing assertions: the machine is
// shared). Run by hand:
//   build/tests/sweep_bench_test --gtest_also_run_disabled_tests
// 16 short points of walk_forward with --jobs 1 and --jobs 2: the speed-up,
// and the sweep's own cost beyond its runs (parsing, expanding and checking
// the points, writing their scenarios, forking, the table), measured as the
// sweep's wall time minus its points' processes (one job).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "sim/handlers.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_run.h"
#include "test_util.h"

namespace {

using kubir::testing::RunCommand;

constexpr int kPoints = 16;

struct Timing {
  double total = 0;   // [s] load + run + table
  double points = 0;  // [s] the points' processes, summed
  // CPU time [s] of the sweep itself and of its points' processes: the
  // sweep's cost without the other users of a shared machine
  double self_cpu = 0, points_cpu = 0;
};

double CpuSeconds(int who) {
  rusage u;
  getrusage(who, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec +
         1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// the sweep as `kubir sweep` runs it: load and check, the folder, the
// points, the table
Timing TimeSweep(const std::string& file, const std::string& dir, int jobs) {
  RunCommand("rm -rf " + dir);
  const double self0 = CpuSeconds(RUSAGE_SELF),
               kids0 = CpuSeconds(RUSAGE_CHILDREN);
  const auto t0 = std::chrono::steady_clock::now();
  const kubir::Sweep sw = kubir::LoadSweep(file);
  kubir::PrepareSweepDir(sw, dir);
  kubir::SweepRunOptions opt;
  opt.out_dir = dir;
  opt.jobs = jobs;
  opt.kubir_exe = std::string(KUBIR_BINARY_DIR) + "/kubir";
  const kubir::SweepRunResult r = kubir::RunSweep(sw, opt);
  kubir::CollectSweep(dir);
  Timing t;
  t.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                .count();
  t.points = r.point_wall_time;
  t.self_cpu = CpuSeconds(RUSAGE_SELF) - self0;
  t.points_cpu = CpuSeconds(RUSAGE_CHILDREN) - kids0;
  EXPECT_EQ(r.ran, static_cast<int>(sw.points.size()));
  EXPECT_EQ(r.failed, 0);
  return t;
}

// the tests' folders: <build>/sweep_bench_out/<Suite>.<Test>
constexpr char kOut[] = "sweep_bench_out";

std::string SweepFile(const std::string& dir, double duration, int points) {
  RunCommand("mkdir -p " + dir);
  const std::string f = dir + "/bench.yaml";
  FILE* out = std::fopen(f.c_str(), "w");
  std::fprintf(out,
               "name: bench\nbase: walk_forward_ideal\nset: {duration: %g}\n"
               "axes:\n  - path: seed\n    range: {start: 0, stop: %d, "
               "count: %d}\n",
               duration, points - 1, points);
  std::fclose(out);
  return f;
}

// the accounting the benchmark relies on, on a 2-point sweep (not timed)
TEST(SweepBench, PointTimesAreCountedWithinTheSweep) {
  kubir::InstallMujocoHandlers();
  const std::string dir = kubir::testing::ThisTestDir(kOut);
  const Timing t = TimeSweep(SweepFile(dir, 0.05, 2), dir + "/out", 1);
  EXPECT_GT(t.points, 0);
  EXPECT_LE(t.points, t.total);
}

TEST(SweepBench, DISABLED_JobsSpeedupAndOverhead) {
  kubir::InstallMujocoHandlers();
  const std::string dir = kubir::testing::ThisTestDir(kOut);
  const std::string file = SweepFile(dir, 2.0, kPoints);
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) > 0)
    std::printf("  load average before: %.2f %.2f %.2f\n", load[0], load[1],
                load[2]);
  const Timing one = TimeSweep(file, dir + "/jobs1", 1);
  const Timing two = TimeSweep(file, dir + "/jobs2", 2);
  std::printf(
      "sweep bench: %d points of walk_forward, 2 s each, on %ld "
      "online cores\n",
      kPoints, sysconf(_SC_NPROCESSORS_ONLN));
  std::printf(
      "  --jobs 1: %.2f s (points' processes %.2f s: sweep's own "
      "cost %.2f s = %.1f %%)\n",
      one.total, one.points, one.total - one.points,
      100 * (one.total - one.points) / one.points);
  std::printf("  --jobs 1 CPU: sweep %.2f s, points %.2f s: %.1f %%\n",
              one.self_cpu, one.points_cpu,
              100 * one.self_cpu / one.points_cpu);
  std::printf(
      "  --jobs 2: %.2f s; speed-up %.2fx (points running at once on "
      "average: %.2f; CPU per point %.3f s, with one job %.3f s)\n",
      two.total, one.total / two.total, two.points / two.total,
      two.points_cpu / kPoints, one.points_cpu / kPoints);
  if (getloadavg(load, 3) > 0)
    std::printf("  load average after: %.2f %.2f %.2f\n", load[0], load[1],
                load[2]);
  RunCommand("rm -rf " + dir);
}

}  // namespace
