// Running an optimisation: each generation's candidates as one ordinary
// sweep per base scenario (DIR/gen/GGGG-B/, its points DIR/gen/GGGG-B/runs/
// NNNN/), locally or as one Slurm job array per base and generation; the
// fitness from each run's summary.json (constraints by a penalty,
// docs/OPTIMIZE.md); DIR/history.csv, DIR/optimize.json and DIR/best/.
// Resumable: re-running replays the algorithm from its seed and takes the
// finished evaluations from their run folders.
#ifndef KUBIR_OPTIMIZE_OPTIMIZE_RUN_H_
#define KUBIR_OPTIMIZE_OPTIMIZE_RUN_H_

#include <string>
#include <vector>

#include "optimize/optimize_file.h"
#include "sim/error.h"
#include "sweep/slurm.h"

namespace kubir {

struct OptimizeOptions {
  std::string out_dir;  // DIR, absolute
  int jobs = 1;
  std::string kubir_exe;
  bool slurm = false;
  SlurmOptions slurm_opt;
  std::string sbatch, squeue;  // found on PATH (--slurm)
  double poll_s = 0.25;  // [s] squeue polling (a generation waits for its job)
};

// one evaluation: a candidate on every base
struct Evaluation {
  int generation = 0, index = 0;
  std::vector<std::string> values;  // per variable (YAML text)
  std::string status;               // completed, or the first base's other
  bool has_objective = false;
  double objective = 0;  // the worst over the bases
  // per constraint: the smallest margin over its matches and the bases
  // (>= 0 passes); has_margin false when a value was null or missing
  std::vector<double> margins;
  std::vector<bool> has_margin;
  bool feasible = false;
  double fitness = 0;             // minimised
  std::vector<std::string> runs;  // run folders, relative to DIR, per base
};

// the penalty (docs/OPTIMIZE.md): a feasible design's fitness is its
// objective (negated to maximise); an infeasible one's kInfeasible plus its
// constraints' shortfalls; a failed run's, or one without its objective,
// kFailed. Rank-based algorithms see every feasible design before every
// infeasible one as long as |objective| < kInfeasible.
constexpr double kInfeasible = 1e12;
constexpr double kFailed = 2e12;

struct OptimizeResult {
  std::vector<Evaluation> history;
  int best = -1;  // index into history of the best feasible, -1: none
  int ran = 0, reused = 0, failed = 0;
};

// thrown when a signal stopped a generation (exit 128 + signal)
class OptimizeInterrupted : public Error {
 public:
  OptimizeInterrupted(int signal, const std::string& what)
      : Error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Runs the optimisation (the file checked, its keys probed, DIR locked by
// the caller); writes DIR/optimize.json, DIR/history.csv after every
// generation and DIR/best/ at the end; prints a progress line per
// generation on stderr.
OptimizeResult RunOptimize(const OptimizeFile& f, const OptimizeOptions& opt);

// history.csv's text (every evaluation, deterministic: no wall times)
std::string HistoryCsv(const OptimizeFile& f,
                       const std::vector<Evaluation>& history);

}  // namespace kubir

#endif  // KUBIR_OPTIMIZE_OPTIMIZE_RUN_H_
