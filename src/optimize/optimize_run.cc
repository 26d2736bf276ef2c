#include "optimize/optimize_run.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "log/log_writer.h"
#include "optimize/evolve.h"
#include "runner/scenario.h"
#include "sim/process.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_run.h"

namespace kubir {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// written under a temporary name, renamed when whole
void WriteWhole(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial." + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw Error("cannot write '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw Error("cannot rename '" + tmp + "' to '" + path + "'");
}

void MakeDirs(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create '" + dir + "': " + ec.message());
}

// a CSV cell: quoted when it holds a comma, quote or line break
std::string Cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// generation g's sweep folder on base b, relative to DIR
std::string GenFolder(int g, size_t b) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "gen/%04d-%zu", g, b);
  return buf;
}

// the margin of one value against a constraint (>= 0 passes); false when
// the value cannot be judged (null, or not a number for min/max)
bool Margin(const Constraint& c, const json& v, double* m) {
  if (c.has_equals) {
    const json want = json::parse(c.equals);
    bool equal;
    if (want.is_number() && v.is_number())
      equal = want.get<double>() == v.get<double>();
    else
      equal = want == v;
    *m = equal ? 0.0 : -1.0;
    return !v.is_null();
  }
  if (!v.is_number()) return false;
  const double x = v.get<double>();
  *m = std::numeric_limits<double>::infinity();
  if (c.has_min) *m = std::min(*m, x - c.min);
  if (c.has_max) *m = std::min(*m, c.max - x);
  return true;
}

class Optimizer {
 public:
  Optimizer(const OptimizeFile& f, const OptimizeOptions& opt)
      : f_(f), opt_(opt) {}

  OptimizeResult Run() {
    MakeDirs(opt_.out_dir + "/gen");
    WriteWhole(opt_.out_dir + "/optimize.json", Description());
    Evolve(f_.algorithm,
           [this](int g, const std::vector<std::vector<double>>& xs) {
             return Generation(g, xs);
           });
    WriteBest();
    return result_;
  }

 private:
  std::vector<double> Generation(int g,
                                 const std::vector<std::vector<double>>& xs) {
    // the candidates' values, and one sweep per base
    std::vector<std::vector<std::string>> values;
    for (const std::vector<double>& x : xs) {
      std::vector<std::string> v;
      for (size_t k = 0; k < f_.variables.size(); ++k)
        v.push_back(f_.variables[k].Value(x[k]));
      values.push_back(v);
    }
    std::vector<Sweep> sweeps;
    std::vector<std::vector<int>> todo(f_.bases.size());
    int run_now = 0;
    for (size_t b = 0; b < f_.bases.size(); ++b) {
      const std::string dir = opt_.out_dir + "/" + GenFolder(g, b);
      MakeDirs(dir);
      const std::string file = dir + "/sweep.yaml";
      WriteWhole(file,
                 GenerationSweepText(
                     f_, b, f_.name + "-" + GenFolder(g, b).substr(4), values));
      try {
        sweeps.push_back(LoadSweep(file));
      } catch (const Error& e) {
        throw Error("kubir optimize: generation " + std::to_string(g) +
                    " cannot run (a combination of the variables the file "
                    "check did not try): " +
                    e.what());
      }
      PrepareSweepDir(sweeps.back(), dir);
      for (const SweepPoint& p : sweeps.back().points)
        if (!PointComplete(sweeps.back(), p.index, dir))
          todo[b].push_back(p.index);
      run_now += static_cast<int>(todo[b].size());
    }
    if (opt_.slurm)
      RunOnSlurm(g, sweeps, todo);
    else
      RunHere(g, sweeps, todo);

    // the evaluations, from the run folders
    std::vector<double> fitness;
    int feasible = 0;
    for (size_t i = 0; i < xs.size(); ++i) {
      Evaluation e = Evaluate(g, static_cast<int>(i), values[i]);
      if (e.feasible) {
        ++feasible;
        if (result_.best < 0 ||
            e.fitness <
                result_.history[static_cast<size_t>(result_.best)].fitness)
          result_.best = static_cast<int>(result_.history.size());
      }
      if (e.status != "completed") ++result_.failed;
      fitness.push_back(e.fitness);
      result_.history.push_back(std::move(e));
    }
    result_.ran += run_now;
    result_.reused += static_cast<int>(xs.size() * f_.bases.size()) - run_now;
    WriteWhole(opt_.out_dir + "/history.csv", HistoryCsv(f_, result_.history));
    Progress(g, static_cast<int>(xs.size()), run_now, feasible);
    return fitness;
  }

  void RunHere(int g, const std::vector<Sweep>& sweeps,
               const std::vector<std::vector<int>>& todo) {
    for (size_t b = 0; b < sweeps.size(); ++b) {
      if (todo[b].empty()) continue;
      SweepRunOptions so;
      so.out_dir = opt_.out_dir + "/" + GenFolder(g, b);
      so.jobs = opt_.jobs;
      so.kubir_exe = opt_.kubir_exe;
      const SweepRunResult r = RunSweep(sweeps[b], so);
      if (r.interrupted)
        throw OptimizeInterrupted(
            r.signal, "kubir optimize: interrupted by " + SignalName(r.signal) +
                          " in generation " + std::to_string(g) +
                          " (re-run to resume)");
      if (!r.error.empty())
        throw Error("kubir optimize: generation " + std::to_string(g) + ": " +
                    r.error);
    }
  }

  void RunOnSlurm(int g, const std::vector<Sweep>& sweeps,
                  const std::vector<std::vector<int>>& todo) {
    std::vector<std::string> jobs;
    for (size_t b = 0; b < sweeps.size(); ++b) {
      if (todo[b].empty()) continue;
      const std::string dir = opt_.out_dir + "/" + GenFolder(g, b);
      CheckDiskSpace(sweeps[b], todo[b], dir);
      MakeDirs(dir + "/slurm");
      const std::string script = dir + "/sweep.sbatch";
      WriteWhole(script, SlurmScript(sweeps[b].name, opt_.kubir_exe,
                                     dir + "/sweep.yaml", dir, todo[b],
                                     opt_.slurm_opt));
      jobs.push_back(SubmitSlurm(opt_.sbatch, script, dir));
      std::fprintf(stderr,
                   "kubir optimize: generation %d: submitted job %s (%zu "
                   "tasks)\n",
                   g, jobs.back().c_str(), todo[b].size());
    }
    for (const std::string& j : jobs)
      WaitForSlurmJob(opt_.squeue, j, opt_.poll_s);
  }

  Evaluation Evaluate(int g, int i, const std::vector<std::string>& values) {
    Evaluation e;
    e.generation = g;
    e.index = i;
    e.values = values;
    e.status = "completed";
    e.margins.assign(f_.constraints.size(),
                     std::numeric_limits<double>::infinity());
    e.has_margin.assign(f_.constraints.size(), true);
    bool objective = true;
    for (size_t b = 0; b < f_.bases.size(); ++b) {
      const std::string run = PointDir(GenFolder(g, b), i);  // relative to DIR
      e.runs.push_back(run);
      json s;
      try {
        s = json::parse(ReadText(opt_.out_dir + "/" + run + "/summary.json"));
      } catch (const json::exception&) {
        if (e.status == "completed") e.status = "failed";
        continue;
      }
      const std::string status = s.value("status", std::string("failed"));
      if (status != "completed") {
        if (e.status == "completed") e.status = status;
        continue;
      }
      const std::vector<json> obj = SummaryValues(s, f_.objective);
      if (obj.size() != 1 || !obj[0].is_number()) {
        objective = false;
      } else {
        const double v = obj[0].get<double>();
        // the worst over the bases
        if (!e.has_objective ||
            (f_.maximize ? v < e.objective : v > e.objective))
          e.objective = v;
        e.has_objective = true;
      }
      for (size_t c = 0; c < f_.constraints.size(); ++c) {
        const std::vector<json> vs = SummaryValues(s, f_.constraints[c].key);
        if (vs.empty()) e.has_margin[c] = false;
        for (const json& v : vs) {
          double m;
          if (!Margin(f_.constraints[c], v, &m))
            e.has_margin[c] = false;
          else
            e.margins[c] = std::min(e.margins[c], m);
        }
      }
    }
    if (e.status != "completed") {
      e.has_objective = false;
      e.fitness = kFailed;
      std::fill(e.has_margin.begin(), e.has_margin.end(), false);
      return e;
    }
    if (!objective) e.has_objective = false;
    double shortfall = e.has_objective ? 0.0 : 1.0;
    for (size_t c = 0; c < f_.constraints.size(); ++c)
      shortfall += e.has_margin[c] ? std::max(0.0, -e.margins[c]) : 1.0;
    e.feasible = shortfall == 0;
    e.fitness = e.feasible ? (f_.maximize ? -e.objective : e.objective)
                           : kInfeasible + shortfall;
    return e;
  }

  // the design for a progress line (numbers to 6 digits)
  std::string DesignText(const Evaluation& e) const {
    std::string s;
    for (size_t k = 0; k < f_.variables.size(); ++k) {
      double v;
      char* end = nullptr;
      v = std::strtod(e.values[k].c_str(), &end);
      const bool number = !e.values[k].empty() && *end == '\0';
      s += (k ? ", " : "") + f_.variables[k].path + " = " +
           (number ? Short(v) : e.values[k]);
    }
    return s;
  }

  static std::string Short(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }

  void Progress(int g, int n, int run_now, int feasible) const {
    std::string best = "no feasible design yet";
    if (result_.best >= 0) {
      const Evaluation& e = result_.history[static_cast<size_t>(result_.best)];
      best = "best " + f_.objective.text + " = " + Short(e.objective) +
             " (generation " + std::to_string(e.generation) + " #" +
             std::to_string(e.index) + ": " + DesignText(e) + ")";
    }
    std::fprintf(stderr,
                 "kubir optimize: generation %d/%d: %d evaluations (%d run "
                 "now), %d feasible; %s\n",
                 g, f_.algorithm.generations, n, run_now, feasible,
                 best.c_str());
  }

  std::string Description() const {
    json vars = json::array();
    for (const DesignVariable& v : f_.variables) {
      json j{{"path", v.path}, {"paths", v.paths}};
      if (v.kind == DesignVariable::Kind::kChoice) {
        j["kind"] = "choice";
        j["choices"] = v.choices;
      } else {
        j["kind"] =
            v.kind == DesignVariable::Kind::kInteger ? "integer" : "continuous";
        j["min"] = v.min;
        j["max"] = v.max;
      }
      vars.push_back(j);
    }
    json cons = json::array();
    for (const Constraint& c : f_.constraints) {
      json j{{"key", c.key.text}, {"label", c.Label()}};
      if (c.has_min) j["min"] = c.min;
      if (c.has_max) j["max"] = c.max;
      if (c.has_equals) j["equals"] = json::parse(c.equals);
      cons.push_back(j);
    }
    json bases = json::array();
    for (const std::string& b : f_.bases) bases.push_back(b);
    json options = json::object();
    for (const auto& [k, v] : f_.algorithm.options) options[k] = v;
    const json d{
        {"name", f_.name},
        {"file", f_.path},
        {"bases", bases},
        {"variables", vars},
        {"objective",
         {{"key", f_.objective.text}, {"goal", f_.maximize ? "max" : "min"}}},
        {"constraints", cons},
        {"algorithm",
         {{"name", f_.algorithm.algorithm},
          {"population", f_.algorithm.population},
          {"generations", f_.algorithm.generations},
          {"seed", f_.algorithm.seed},
          {"options", options}}},
        {"evaluations",
         f_.algorithm.population * (f_.algorithm.generations + 1)}};
    return d.dump(2) + "\n";
  }

  void WriteBest() const {
    const std::string best = opt_.out_dir + "/best";
    std::error_code ec;
    fs::remove_all(best, ec);
    if (result_.best < 0) {
      std::fprintf(stderr,
                   "kubir optimize: no feasible design in %zu evaluations: "
                   "no %s/best/\n",
                   result_.history.size(), opt_.out_dir.c_str());
      return;
    }
    const Evaluation& e = result_.history[static_cast<size_t>(result_.best)];
    const std::string tmp = best + ".partial." + std::to_string(getpid());
    fs::remove_all(tmp, ec);
    for (size_t b = 0; b < e.runs.size(); ++b) {
      const std::string to = b == 0 ? tmp : tmp + "/base_" + std::to_string(b);
      MakeDirs(to);
      for (const fs::directory_entry& d :
           fs::directory_iterator(opt_.out_dir + "/" + e.runs[b])) {
        if (!d.is_regular_file()) continue;
        fs::copy_file(d.path(), to + "/" + d.path().filename().string(),
                      fs::copy_options::overwrite_existing, ec);
        if (ec)
          throw Error("cannot copy '" + d.path().string() +
                      "': " + ec.message());
      }
    }
    json vars = json::object();
    for (size_t k = 0; k < f_.variables.size(); ++k)
      vars[f_.variables[k].path] = e.values[k];
    json margins = json::object();
    for (size_t c = 0; c < f_.constraints.size(); ++c)
      margins[f_.constraints[c].Label()] = e.margins[c];
    const json j{{"generation", e.generation},
                 {"index", e.index},
                 {"variables", vars},
                 {"objective", e.objective},
                 {"objective_key", f_.objective.text},
                 {"margins", margins},
                 {"runs", e.runs}};
    WriteWhole(tmp + "/best.json", j.dump(2) + "\n");
    fs::rename(tmp, best, ec);
    if (ec) throw Error("cannot rename '" + tmp + "': " + ec.message());
    std::fprintf(stderr, "kubir optimize: best %s = %s (%s) -> %s/\n",
                 f_.objective.text.c_str(), Short(e.objective).c_str(),
                 DesignText(e).c_str(), best.c_str());
  }

  const OptimizeFile& f_;
  const OptimizeOptions& opt_;
  OptimizeResult result_;
};

}  // namespace

std::string HistoryCsv(const OptimizeFile& f,
                       const std::vector<Evaluation>& history) {
  std::string s = "generation,index";
  for (const DesignVariable& v : f.variables) s += "," + Cell(v.path);
  s += "," + Cell(f.objective.text);
  for (const Constraint& c : f.constraints)
    s += "," + Cell("margin " + c.Label());
  s += ",feasible,fitness,status,run\n";
  for (const Evaluation& e : history) {
    s += std::to_string(e.generation) + "," + std::to_string(e.index);
    for (const std::string& v : e.values) s += "," + Cell(v);
    s += "," + (e.has_objective ? FormatDouble(e.objective) : std::string());
    for (size_t c = 0; c < e.margins.size(); ++c)
      s += "," + (e.has_margin[c] ? FormatDouble(e.margins[c]) : std::string());
    std::string runs;
    for (const std::string& r : e.runs) runs += (runs.empty() ? "" : " ") + r;
    s += std::string(",") + (e.feasible ? "true" : "false") + "," +
         FormatDouble(e.fitness) + "," + Cell(e.status) + "," + Cell(runs) +
         "\n";
  }
  return s;
}

OptimizeResult RunOptimize(const OptimizeFile& f, const OptimizeOptions& opt) {
  return Optimizer(f, opt).Run();
}

}  // namespace kubir
