#include "sweep/slurm.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/error.h"

namespace kubir {

namespace {

// 'text' for the shell
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// runs a command line, returns its status and what it printed (both
// streams)
int Capture(const std::string& cmd, std::string* out) {
  FILE* p = popen((cmd + " 2>&1 </dev/null").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out->append(buf, n);
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string all = path;
  size_t at = 0;
  while (at <= all.size()) {
    size_t end = all.find(':', at);
    if (end == std::string::npos) end = all.size();
    const std::string dir = all.substr(at, end - at);
    const std::string f = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st;
    if (stat(f.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        access(f.c_str(), X_OK) == 0)
      return f;
    at = end + 1;
  }
  return "";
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
  std::string s = "#!/bin/bash\n";
  s += "# kubir sweep: one task per point; each runs the point's `kubir run`\n";
  s += "#SBATCH --job-name=" + Quote("kubir-sweep-" + sweep_name) + "\n";
  s += "#SBATCH --array=" + array + "\n";
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  s += "#SBATCH --output=" + dir + "/slurm/task_%a.out\n";
  if (!opt.partition.empty())
    s += "#SBATCH --partition=" + opt.partition + "\n";
  if (!opt.time.empty()) s += "#SBATCH --time=" + opt.time + "\n";
  s += "exec " + Quote(kubir_exe) + " sweep " + Quote(sweep_file) + " --out " +
       Quote(dir) + " --task \"$SLURM_ARRAY_TASK_ID\"\n";
  return s;
}

std::string SubmitSlurm(const std::string& sbatch, const std::string& script) {
  std::string out;
  const int st = Capture(Quote(sbatch) + " --parsable " + Quote(script), &out);
  out = Trim(out);
  if (st != 0)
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
    const int st = Capture(Quote(squeue) + " -h -j " + job, &out);
    // squeue fails on a job id it no longer knows: the job has ended
    if (st != 0 || Trim(out).empty()) return;
    usleep(static_cast<useconds_t>(poll_s * 1e6));
  }
}

}  // namespace kubir
