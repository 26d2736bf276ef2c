// kubir sweep: many runs from one sweep file, on this machine's cores or as
// a Slurm job array; kubir sweep collect: the table of a sweep folder.
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "cli/registry.h"
#include "sim/mujoco_handles.h"
#include "sim/process.h"
#include "sweep/slurm.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_run.h"

namespace {

struct SweepArgs {
  std::string file;
  std::string out;
  int jobs = 0;  // 0: the cores
  int task = -1;
  bool slurm = false;
  kubir::SlurmOptions slurm_opt;
  bool wait = false;
  std::string collect_dir;
};

std::string SelfExe() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw kubir::Error("sweep: cannot find the kubir program");
  return std::string(buf, static_cast<size_t>(n));
}

std::string Absolute(const std::string& p) {
  if (!p.empty() && p[0] == '/') return p;
  char buf[PATH_MAX];
  if (!getcwd(buf, sizeof buf)) throw kubir::Error("sweep: getcwd failed");
  return std::string(buf) + "/" + p;
}

int Summarize(const std::string& dir, const kubir::SweepRunResult* res) {
  const std::vector<kubir::SweepRow> rows = kubir::CollectSweep(dir);
  int done = 0, fell = 0, bad = 0;
  for (const kubir::SweepRow& r : rows) {
    if (r.status == "completed") {
      ++done;
      for (const auto& [k, v] : r.figures)
        if (k == "fell" && v == "true") ++fell;
    } else {
      ++bad;
    }
  }
  std::fprintf(stderr,
               "kubir sweep: %d points: %d completed (%d fell), %d not "
               "complete",
               static_cast<int>(rows.size()), done, fell, bad);
  if (res)
    std::fprintf(stderr, "; %d run now, %d already done, %.1f s", res->ran,
                 res->skipped, res->wall_time);
  std::fprintf(stderr, " -> %s/sweep.csv\n", dir.c_str());
  return bad == 0 ? 0 : 1;
}

void Sweep(const SweepArgs& a) {
  if (a.file.empty())
    throw kubir::Error("kubir sweep: give a sweep file (or `collect DIR`)");
  if (a.out.empty()) throw kubir::Error("kubir sweep: --out DIR is required");
  // everything is checked before anything runs
  const kubir::Sweep sw = kubir::LoadSweep(a.file);
  if (a.task >= static_cast<int>(sw.points.size()))
    throw kubir::Error("kubir sweep: --task " + std::to_string(a.task) +
                       ": the sweep has " + std::to_string(sw.points.size()) +
                       " points");
  std::string sbatch, squeue;
  if (a.slurm) {
    // what goes into the job script is checked before anything is written
    kubir::CheckSlurmOptions(a.slurm_opt);
    kubir::CheckSlurmText("--out", a.out);
    kubir::CheckSlurmText("the sweep file's path", Absolute(a.file));
    sbatch = kubir::FindOnPath("sbatch");
    if (sbatch.empty())
      throw kubir::Error(
          "kubir sweep --slurm: sbatch is not on PATH (is this a Slurm "
          "login node?)");
    if (a.wait) {
      squeue = kubir::FindOnPath("squeue");
      if (squeue.empty())
        throw kubir::Error("kubir sweep --slurm --wait: squeue is not on PATH");
    }
  }
  const std::string dir = Absolute(a.out);
  // one sweep per folder (a Slurm job's tasks share theirs)
  std::unique_ptr<kubir::SweepLock> lock;
  if (a.task < 0) lock = std::make_unique<kubir::SweepLock>(dir);
  kubir::PrepareSweepDir(sw, dir);

  if (a.slurm) {
    std::vector<int> todo;
    for (const kubir::SweepPoint& p : sw.points)
      if (!kubir::PointComplete(sw, p.index, dir)) todo.push_back(p.index);
    if (todo.empty()) {
      std::fprintf(stderr, "kubir sweep: every point is complete already\n");
      kubir::cli::SetExitCode(Summarize(dir, nullptr));
      return;
    }
    kubir::CheckDiskSpace(sw, todo, dir);
    if (mkdir((dir + "/slurm").c_str(), 0755) != 0 && errno != EEXIST)
      throw kubir::Error("cannot create '" + dir + "/slurm'");
    const std::string script = dir + "/sweep.sbatch";
    {
      FILE* f = std::fopen(script.c_str(), "w");
      if (!f) throw kubir::Error("cannot write '" + script + "'");
      const std::string s = kubir::SlurmScript(
          sw.name, SelfExe(), Absolute(a.file), dir, todo, a.slurm_opt);
      std::fputs(s.c_str(), f);
      std::fclose(f);
    }
    const std::string job = kubir::SubmitSlurm(sbatch, script, dir);
    std::fprintf(stderr,
                 "kubir sweep: submitted job %s (%d tasks, %s); `kubir sweep "
                 "collect %s` gathers the table\n",
                 job.c_str(), static_cast<int>(todo.size()), script.c_str(),
                 dir.c_str());
    if (a.wait) {
      kubir::WaitForSlurmJob(squeue, job, 1.0);
      kubir::cli::SetExitCode(Summarize(dir, nullptr));
    }
    return;
  }

  kubir::SweepRunOptions opt;
  opt.out_dir = dir;
  opt.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  opt.kubir_exe = SelfExe();
  opt.progress = a.task < 0 && isatty(fileno(stderr));
  opt.task = a.task;
  const kubir::SweepRunResult res = kubir::RunSweep(sw, opt);
  if (!res.error.empty()) {
    // the table of what ran, then the error
    if (a.task < 0) Summarize(dir, &res);
    throw kubir::Error("kubir sweep: " + res.error +
                       (a.task < 0 ? " (no further point was started; "
                                     "sweep.csv holds the ones that ran)"
                                   : ""));
  }
  if (res.interrupted) {
    if (a.task < 0) Summarize(dir, &res);
    std::fprintf(stderr, "kubir sweep: interrupted by %s\n",
                 kubir::SignalName(res.signal).c_str());
    kubir::cli::SetExitCode(128 + res.signal);
    return;
  }
  if (a.task >= 0) {
    // a Slurm task: its point only; collect builds the table
    const bool ok = kubir::PointComplete(sw, a.task, dir);
    std::fprintf(stderr, "kubir sweep: point %d %s\n", a.task,
                 ok ? "complete" : "NOT complete (see its run.log)");
    kubir::cli::SetExitCode(ok ? 0 : 1);
    return;
  }
  kubir::cli::SetExitCode(Summarize(dir, &res));
}

void Register(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* sw = app.add_subcommand(
      "sweep",
      "Run a sweep file's points (locally or on Slurm); write sweep.csv");
  sw->add_option("file", args->file, "sweep file (scenarios/sweeps/*.yaml)");
  sw->add_option("--out", args->out, "sweep folder DIR (points in DIR/runs/)");
  sw->add_option("--jobs", args->jobs, "worker processes (default: the cores)")
      ->check(CLI::Range(1, 1024));
  sw->add_option("--task", args->task,
                 "run this point only (what a Slurm task does)")
      ->check(CLI::NonNegativeNumber);
  sw->add_flag("--slurm", args->slurm,
               "submit a Slurm job array instead of running here");
  sw->add_option("--partition", args->slurm_opt.partition, "Slurm partition");
  sw->add_option("--time", args->slurm_opt.time, "Slurm time limit per task");
  sw->add_option("--array-max", args->slurm_opt.array_max,
                 "at most K Slurm tasks at once")
      ->check(CLI::Range(1, 100000));
  sw->add_flag("--wait", args->wait,
               "wait for the Slurm job, then collect the table");
  auto* collect = sw->add_subcommand(
      "collect", "Build DIR/sweep.csv and sweep.json from a sweep folder");
  collect->add_option("dir", args->collect_dir, "sweep folder")->required();
  collect->callback([args] {
    kubir::cli::SetExitCode(Summarize(Absolute(args->collect_dir), nullptr));
  });
  sw->callback([args, collect] {
    if (collect->parsed()) return;
    Sweep(*args);
  });
}

}  // namespace

KUBIR_CLI_COMMAND(15, Register);
