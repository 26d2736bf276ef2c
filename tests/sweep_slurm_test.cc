// `kubir sweep --slurm` on a real Slurm: a private one-node cluster
// (tests/slurm_cluster.sh) runs quick.yaml as a job array; its sweep.csv
// holds the local backend's figures exactly, and the cluster is gone at the
// end, pass or fail. Skips, saying why, only when Slurm cannot start.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <sstream>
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

const std::string kQuick =
    std::string(KUBIR_SOURCE_DIR) + "/scenarios/sweeps/quick.yaml";

// the table without its wall_time_s column (the one figure that differs)
std::vector<std::string> Figures(const std::string& csv_path) {
  const std::string csv = ReadFile(csv_path);
  EXPECT_EQ(csv.find('"'), std::string::npos) << "no quoted fields expected";
  std::vector<std::string> rows;
  std::istringstream in(csv);
  std::string line;
  int wall = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (wall < 0) {
      for (size_t i = 0; i < f.size(); ++i)
        if (f[i] == "wall_time_s") wall = static_cast<int>(i);
      EXPECT_GE(wall, 0) << "no wall_time_s column";
    }
    if (wall >= 0 && wall < static_cast<int>(f.size()))
      f.erase(f.begin() + wall);
    std::string joined;
    for (const std::string& c : f) joined += c + ",";
    rows.push_back(joined);
  }
  return rows;
}

void SweepBothWays(const std::string& conf) {
  const std::string base = std::string(KUBIR_BINARY_DIR) +
                           "/sweep_test_out/slurm_" + std::to_string(getpid());
  const std::string local = base + "_local", slurm = base + "_slurm";
  const Result l =
      RunKubir("sweep " + kQuick + " --out " + local + " --jobs 2");
  ASSERT_EQ(l.status, 0) << l.out;
  // bounded: a stuck job fails the test instead of hanging it
  const Result s =
      RunCommand("SLURM_CONF=" + conf + " PATH=$PATH:/usr/sbin timeout 120 " +
                 std::string(KUBIR_BINARY_DIR) + "/kubir sweep " + kQuick +
                 " --out " + slurm + " --slurm --wait");
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_NE(s.out.find("submitted job"), std::string::npos) << s.out;
  EXPECT_TRUE(Exists(slurm + "/sweep.sbatch"));
  // Slurm ran the tasks: each left its output file
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(Exists(slurm + "/slurm/task_" + std::to_string(i) + ".out"))
        << i;
  const std::vector<std::string> a = Figures(local + "/sweep.csv");
  const std::vector<std::string> b = Figures(slurm + "/sweep.csv");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a, b);
  for (const char* p : {"0000", "0001", "0002", "0003"}) {
    const std::string la = ReadFile(local + "/runs/" + p + "/log.csv");
    EXPECT_FALSE(la.empty()) << p;
    EXPECT_TRUE(la == ReadFile(slurm + "/runs/" + p + "/log.csv")) << p;
  }
  // the local backend resumes the Slurm one's folder: nothing left to run
  const Result again = RunKubir("sweep " + kQuick + " --out " + slurm);
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("0 run now, 4 already done"), std::string::npos)
      << again.out;
}

TEST(SweepSlurm, JobArrayGivesTheLocalBackendsTable) {
  kubir::testing::WithSlurmCluster(SweepBothWays);
}

}  // namespace
