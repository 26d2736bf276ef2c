// kubir optimize: design optimisation with pagmo2's algorithms, each
// generation's candidates an ordinary sweep (local processes or one Slurm
// job array per generation); docs/OPTIMIZE.md.
#include <limits.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "cli/registry.h"
#include "optimize/optimize_file.h"
#include "optimize/optimize_run.h"
#include "sim/process.h"
#include "sweep/slurm.h"
#include "sweep/sweep_run.h"

namespace {

struct OptimizeArgs {
  std::string file, out;
  int jobs = 0;  // 0: the cores
  bool slurm = false;
  kubir::SlurmOptions slurm_opt;
};

std::string SelfExe() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw kubir::Error("optimize: cannot find the kubir program");
  return std::string(buf, static_cast<size_t>(n));
}

std::string Absolute(const std::string& p) {
  if (!p.empty() && p[0] == '/') return p;
  char buf[PATH_MAX];
  if (!getcwd(buf, sizeof buf)) throw kubir::Error("optimize: getcwd failed");
  return std::string(buf) + "/" + p;
}

void Optimize(const OptimizeArgs& a) {
  if (a.file.empty())
    throw kubir::Error("kubir optimize: give an optimisation file");
  if (a.out.empty())
    throw kubir::Error("kubir optimize: --out DIR is required");
  // everything is checked before anything runs: the file, the Slurm
  // options, then the summary keys (one short probe run per base)
  const kubir::OptimizeFile f = kubir::LoadOptimizeFile(a.file);
  kubir::OptimizeOptions opt;
  opt.out_dir = Absolute(a.out);
  opt.kubir_exe = SelfExe();
  opt.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  if (a.slurm) {
    kubir::CheckSlurmOptions(a.slurm_opt);
    kubir::CheckSlurmText("--out", opt.out_dir);
    opt.slurm = true;
    opt.slurm_opt = a.slurm_opt;
    opt.sbatch = kubir::FindOnPath("sbatch");
    opt.squeue = kubir::FindOnPath("squeue");
    if (opt.sbatch.empty() || opt.squeue.empty())
      throw kubir::Error(
          "kubir optimize --slurm: sbatch and squeue must be on PATH (is "
          "this a Slurm login node?)");
  }
  kubir::ProbeSummaryKeys(f, opt.kubir_exe);
  // one optimisation (or sweep) per folder
  const kubir::SweepLock lock(opt.out_dir);
  try {
    const kubir::OptimizeResult r = kubir::RunOptimize(f, opt);
    std::fprintf(stderr,
                 "kubir optimize: %zu evaluations (%d runs now, %d taken from "
                 "their folders, %d failed) -> %s/history.csv\n",
                 r.history.size(), r.ran, r.reused, r.failed,
                 opt.out_dir.c_str());
    kubir::cli::SetExitCode(r.best >= 0 ? 0 : 1);
  } catch (const kubir::OptimizeInterrupted& e) {
    std::fprintf(stderr, "%s\n", e.what());
    kubir::cli::SetExitCode(128 + e.signal());
  }
}

void Register(CLI::App& app) {
  auto args = std::make_shared<OptimizeArgs>();
  auto* o = app.add_subcommand(
      "optimize",
      "Optimise a design: each generation's candidates run as a sweep "
      "(locally or on Slurm); history.csv, best/");
  o->add_option("file", args->file,
                "optimisation file (scenarios/optimize/*.yaml)");
  o->add_option("--out", args->out, "optimisation folder DIR");
  o->add_option("--jobs", args->jobs, "worker processes (default: the cores)")
      ->check(CLI::Range(1, 1024));
  o->add_flag("--slurm", args->slurm,
              "run each generation as Slurm job arrays (and wait for them)");
  o->add_option("--partition", args->slurm_opt.partition, "Slurm partition");
  o->add_option("--time", args->slurm_opt.time, "Slurm time limit per task");
  o->add_option("--array-max", args->slurm_opt.array_max,
                "at most K Slurm tasks at once")
      ->check(CLI::Range(1, 100000));
  o->callback([args] { Optimize(*args); });
}

}  // namespace

KUBIR_CLI_COMMAND(16, Register);
