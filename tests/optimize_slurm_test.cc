// `kubir optimize --slurm` on a real Slurm: a private one-node cluster
// (tests/slurm_cluster.sh) runs each generation of the bowl
// (tests/optimize/bowl_opt.yaml) as a job array; it finds the same optimum
// with a history.csv identical byte for byte to the local backend's, and
// the cluster is gone at the end, pass or fail. Skips, saying why, only when
// Slurm cannot start.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "slurm_cluster.h"
#include "test_util.h"

namespace {

using kubir::testing::Exists;
using kubir::testing::ReadFile;
using kubir::testing::RunCommand;
using kubir::testing::RunKubir;
using Result = kubir::testing::CommandResult;

const std::string kBowl =
    std::string(KUBIR_TEST_DIR) + "/optimize/bowl_opt.yaml";

void OptimizeBothWays(const std::string& conf) {
  setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  const std::string base = std::string(KUBIR_BINARY_DIR) +
                           "/optimize_test_out/slurm_" +
                           std::to_string(getpid());
  const std::string local = base + "_local", slurm = base + "_slurm";
  const Result l =
      RunKubir("optimize " + kBowl + " --out " + local + " --jobs 2");
  ASSERT_EQ(l.status, 0) << l.out;
  // bounded: a stuck job fails the test instead of hanging it
  const Result s =
      RunCommand("SLURM_CONF=" + conf + " PATH=$PATH:/usr/sbin timeout 300 " +
                 std::string(KUBIR_BINARY_DIR) + "/kubir optimize " + kBowl +
                 " --out " + slurm + " --slurm");
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_NE(s.out.find("generation 7: submitted job"), std::string::npos)
      << s.out;
  // Slurm ran the tasks: each left its output file
  EXPECT_TRUE(Exists(slurm + "/gen/0007-0/slurm/task_7.out"));
  const std::string h = ReadFile(local + "/history.csv");
  EXPECT_FALSE(h.empty());
  EXPECT_TRUE(h == ReadFile(slurm + "/history.csv"));
  EXPECT_TRUE(ReadFile(local + "/best/best.json") ==
              ReadFile(slurm + "/best/best.json"));
  // the local backend resumes the Slurm one's folder: nothing left to run
  const Result again = RunKubir("optimize " + kBowl + " --out " + slurm);
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("(0 runs now"), std::string::npos) << again.out;
}

TEST(OptimizeSlurm, JobArraysGiveTheLocalBackendsHistory) {
  kubir::testing::WithSlurmCluster(OptimizeBothWays);
}

}  // namespace
