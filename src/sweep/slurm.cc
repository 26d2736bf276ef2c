#include "sweep/slurm.h"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstring>
#include <string>

#include "sim/error.h"
#include "sim/process.h"

namespace kubir {

namespace {

// 'text' for the shell
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// the job's name: a label only, its characters outside [A-Za-z0-9._-]
// written as '_' (sbatch reads #SBATCH lines itself, with its own quoting)
std::string JobName(const std::string& sweep_name) {
  std::string o = "kubir-sweep-";
  for (const char c : sweep_name)
    o += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                 c == '-'
             ? c
             : '_';
  return o;
}

}  // namespace

void CheckSlurmText(const std::string& what, const std::string& value) {
  for (const char c : value) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", u);
      throw Error(what + ": '" + value.substr(0, value.find(c)) +
                  "...' holds the control character " + code +
                  " (a line break, tab, NUL, ...), which cannot be written "
                  "into a Slurm job script");
    }
  }
}

void CheckSlurmOptions(const SlurmOptions& opt) {
  CheckSlurmText("--partition", opt.partition);
  CheckSlurmText("--time", opt.time);
  // Slurm's own forms: names (a comma list), and [D-]HH:MM:SS or minutes
  for (const char c : opt.partition)
    if (!std::isalnum(static_cast<unsigned char>(c)) &&
        std::strchr("-_.,", c) == nullptr)
      throw Error("--partition '" + opt.partition + "': character '" +
                  std::string(1, c) +
                  "' is not in a Slurm partition name (letters, digits, "
                  "'-', '_', '.'; ',' between names)");
  for (const char c : opt.time)
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != ':' && c != '-')
      throw Error("--time '" + opt.time + "': character '" + std::string(1, c) +
                  "' is not in a Slurm time limit (minutes, MM:SS, HH:MM:SS, "
                  "D-HH[:MM[:SS]])");
}

std::string SlurmScript(const std::string& sweep_name,
                        const std::string& kubir_exe,
                        const std::string& sweep_file, const std::string& dir,
                        const std::vector<int>& indices,
                        const SlurmOptions& opt) {
  std::string array;
  for (size_t k = 0; k < indices.size(); ++k)
    array += (k ? "," : "") + std::to_string(indices[k]);
  if (opt.array_max > 0) array += "%" + std::to_string(opt.array_max);
  // checked at parse time already (sweep file, options); again here, as
  // no value may reach a script line it could break
  CheckSlurmText("the sweep's name", sweep_name);
  CheckSlurmText("the kubir program's path", kubir_exe);
  CheckSlurmText("the sweep file's path", sweep_file);
  CheckSlurmText("--out", dir);
  CheckSlurmOptions(opt);
  std::string s = "#!/bin/bash\n";
  s += "# kubir sweep: one task per point; each runs the point's `kubir run`\n";
  s += "#SBATCH --job-name=" + JobName(sweep_name) + "\n";
  s += "#SBATCH --array=" + array + "\n";
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  // relative to the job's folder, DIR (sbatch runs there): no folder name
  // in an #SBATCH line, where '%', '\\', '"' and '#' mean something
  s += "#SBATCH --output=slurm/task_%a.out\n";
  if (!opt.partition.empty())
    s += "#SBATCH --partition=" + opt.partition + "\n";
  if (!opt.time.empty()) s += "#SBATCH --time=" + opt.time + "\n";
  s += "exec " + Quote(kubir_exe) + " sweep " + Quote(sweep_file) + " --out " +
       Quote(dir) + " --task \"$SLURM_ARRAY_TASK_ID\"\n";
  return s;
}

std::string SubmitSlurm(const std::string& sbatch, const std::string& script,
                        const std::string& dir) {
  std::string out;
  const ProcessEnd end = RunCapture({sbatch, "--parsable", script}, &out, dir);
  out = Trim(out);
  const int st = end.exit_code;
  if (!end.ok())
    throw Error("sbatch refused " + script + ": " +
                (out.empty() ? "exit " + std::to_string(st) : out));
  // "JOBID" or "JOBID;CLUSTER"
  const std::string id = out.substr(0, out.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw Error("sbatch printed no job id: '" + out + "'");
  return id;
}

void WaitForSlurmJob(const std::string& squeue, const std::string& job,
                     double poll_s) {
  for (;;) {
    std::string out;
    const ProcessEnd end = RunCapture({squeue, "-h", "-j", job}, &out);
    if (end.interrupted_by)
      throw Error("interrupted by " + SignalName(end.interrupted_by) +
                  " while waiting for Slurm job " + job +
                  " (the job goes on; `kubir sweep collect` gathers it)");
    // squeue fails on a job id it no longer knows: the job has ended
    if (!end.ok() || Trim(out).empty()) return;
    usleep(static_cast<useconds_t>(poll_s * 1e6));
  }
}

}  // namespace kubir
