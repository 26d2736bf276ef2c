// The Slurm backend of `kubir sweep`: one job-array task per point that is
// not complete, each running `kubir sweep FILE --out DIR --task I`, so a
// task's run folder is the one a local sweep makes.
#ifndef KUBIR_SWEEP_SLURM_H_
#define KUBIR_SWEEP_SLURM_H_

#include <string>
#include <vector>

namespace kubir {

struct SlurmOptions {
  std::string partition;  // "" : the cluster's default
  std::string time;       // per task, Slurm's format ("10:00"); "" : default
  int array_max = 0;      // > 0: at most this many tasks at once (%K)
};

// Throws kubir::Error naming `what` when `value` holds a control character
// (line break, tab, NUL, ...): such a value would end or split a line of
// the job script. Every other character is written escaped.
void CheckSlurmText(const std::string& what, const std::string& value);

// Checks --partition and --time (no control character, Slurm's own
// characters only); throws kubir::Error naming the option.
void CheckSlurmOptions(const SlurmOptions& opt);

// The job script for the points `indices` (absolute paths throughout).
std::string SlurmScript(const std::string& sweep_name,
                        const std::string& kubir_exe,
                        const std::string& sweep_file, const std::string& dir,
                        const std::vector<int>& indices,
                        const SlurmOptions& opt);

// Runs `sbatch --parsable SCRIPT` in the sweep folder `dir` (the tasks'
// working folder); returns the job id, throws with sbatch's own message
// when it refuses.
std::string SubmitSlurm(const std::string& sbatch, const std::string& script,
                        const std::string& dir);

// Polls `squeue -h -j JOB` every `poll_s` seconds until the job has left
// the queue.
void WaitForSlurmJob(const std::string& squeue, const std::string& job,
                     double poll_s);

}  // namespace kubir

#endif  // KUBIR_SWEEP_SLURM_H_
