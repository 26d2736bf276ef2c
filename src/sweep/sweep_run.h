// Running a sweep's points: each one an ordinary run folder DIR/runs/NNNN/
// made by the `kubir run` process (its own scenario.yaml, log.csv,
// summary.json and run.log), so a point is the same run whether run alone,
// in a local sweep or as a Slurm task, and a crashing point ends only itself.
// Then the table of every point: DIR/sweep.csv and DIR/sweep.json.
#ifndef KUBIR_SWEEP_SWEEP_RUN_H_
#define KUBIR_SWEEP_SWEEP_RUN_H_

#include <string>
#include <vector>

#include "sweep/sweep_file.h"

namespace kubir {

struct SweepRunOptions {
  std::string out_dir;    // DIR
  int jobs = 1;           // worker processes
  std::string kubir_exe;  // the program that runs a point (`kubir run`)
  bool progress = false;  // progress bar with ETA on stderr
  int task = -1;          // >= 0: run this one point only (a Slurm task)
};

struct SweepRunResult {
  int points = 0;   // in the sweep
  int skipped = 0;  // already complete (resumed)
  int ran = 0;      // run now
  int failed = 0;   // of those run now: not complete
  bool interrupted = false;
  int signal = 0;  // the one that interrupted it
  // a point could not be started (e.g. a file where its folder goes): no
  // more were, the running ones finished
  std::string error;
  double wall_time = 0;  // [s]
  // [s] the points' processes, fork to exit, summed (with one job, the
  // sweep's own cost is wall_time minus this)
  double point_wall_time = 0;
};

// DIR/runs/NNNN
std::string PointDir(const std::string& dir, int index);

// One sweep at a time in a folder: creates DIR and takes an exclusive
// flock on DIR/sweep.lock (holding our pid) until destroyed; throws
// kubir::Error naming the holder's pid when another sweep has it. The
// tasks of one Slurm job share their folder and take no lock.
class SweepLock {
 public:
  explicit SweepLock(const std::string& dir);
  ~SweepLock();
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

 private:
  int fd_ = -1;
};

// Creates DIR and DIR/runs, checks that they can be written and writes
// DIR/points.json (the sweep's axes and every point's values, what
// `collect` reads); throws kubir::Error naming DIR otherwise.
void PrepareSweepDir(const Sweep& sweep, const std::string& dir);

// true when the point's folder holds a completed run of exactly its
// scenario (those are skipped on resume; failed, interrupted or changed
// points run again)
bool PointComplete(const Sweep& sweep, int index, const std::string& dir);

// The disk space the points `todo` will take in DIR (their log.csv,
// model.mjb when kept, model.xml, summary.json), estimated; throws
// kubir::Error giving both numbers when DIR's file system has less free.
double SweepBytesNeeded(const Sweep& sweep, const std::vector<int>& todo);
void CheckDiskSpace(const Sweep& sweep, const std::vector<int>& todo,
                    const std::string& dir);

// Runs the points that are not complete with `jobs` processes at a time;
// SIGINT/SIGTERM/SIGHUP stop starting new ones and are handed on to the
// running ones, which are waited for; a point gets SIGTERM when the sweep
// dies. A point that cannot be started ends the dispatch (result.error).
SweepRunResult RunSweep(const Sweep& sweep, const SweepRunOptions& opt);

// One row of the table.
struct SweepRow {
  int index = 0;
  std::vector<std::string> values;  // per axis
  std::string status;  // completed / failed / interrupted / not run
  std::string error;
  // the summary's figures ("" where it has none)
  std::vector<std::pair<std::string, std::string>> figures;
};

// Reads DIR/points.json and every point's summary.json; writes
// DIR/sweep.csv and DIR/sweep.json (under temporary names, renamed when
// whole). Returns the rows.
std::vector<SweepRow> CollectSweep(const std::string& dir);

}  // namespace kubir

#endif  // KUBIR_SWEEP_SWEEP_RUN_H_
