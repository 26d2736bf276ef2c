// A private one-node Slurm cluster for one test scope
// (tests/slurm_cluster.sh, ../shared/spec/SLURM_NOTES.md): started in the
// constructor, stopped (daemons killed by their pids, folder removed) in the
// destructor, pass or fail.
#ifndef KUBIR_TESTS_SLURM_CLUSTER_H_
#define KUBIR_TESTS_SLURM_CLUSTER_H_

#include <signal.h>
#include <stdlib.h>
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "test_util.h"

namespace kubir::testing {

struct SlurmCluster {
  SlurmCluster() {
    char tmpl[] = "/tmp/kubir_slurm_XXXXXX";  // short: munge's socket path
    if (!mkdtemp(tmpl)) {
      reason = "cannot create a temporary folder";
      return;
    }
    dir = tmpl;
    const CommandResult r = RunCommand(Script() + " start " + dir);
    ok = r.status == 0;
    reason = r.out;
    for (const char* f : {"/munged.pid", "/slurmctld.pid", "/slurmd.pid"}) {
      const std::string s = ReadFile(dir + f);
      if (!s.empty()) pids.push_back(std::atoi(s.c_str()));
    }
  }
  ~SlurmCluster() {
    if (!dir.empty()) RunCommand(Script() + " stop " + dir);
  }
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;
  static std::string Script() {
    return std::string(KUBIR_TEST_DIR) + "/slurm_cluster.sh";
  }
  std::string dir, reason;
  bool ok = false;
  std::vector<pid_t> pids;
};

// Runs `body` with the cluster's slurm.conf; skips the test, saying why,
// when Slurm cannot start here; after the cluster's scope, no daemon of it
// may be left running.
inline void WithSlurmCluster(
    const std::function<void(const std::string& conf)>& body) {
  std::vector<pid_t> pids;
  {
    SlurmCluster c;
    pids = c.pids;
    if (!c.ok) GTEST_SKIP() << "Slurm cannot start here: " << c.reason;
    ASSERT_EQ(pids.size(), 3u);
    body(c.dir + "/slurm.conf");
  }
  for (pid_t p : pids) EXPECT_NE(kill(p, 0), 0) << "daemon " << p << " alive";
}

}  // namespace kubir::testing

#endif  // KUBIR_TESTS_SLURM_CLUSTER_H_
