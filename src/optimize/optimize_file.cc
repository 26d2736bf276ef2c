#include "optimize/optimize_file.h"

#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "log/log_writer.h"
#include "runner/scenario.h"
#include "runner/yaml_document.h"
#include "sim/error.h"
#include "sim/process.h"
#include "sim/temp_files.h"
#include "sweep/sweep_file.h"

namespace kubir {

namespace {

// the largest population and number of generations: more is a typo, not a
// study (each evaluation is a run folder)
constexpr long kMaxPopulation = 10000;
constexpr long kMaxGenerations = 10000;
// the origin of the check sweeps, stripped from their messages
constexpr const char* kProbeOrigin = "kubir-optimize-check";

// a YAML value as one line of flow YAML ("0.2", "RE40_148867", "[0, 60, 0]")
std::string FlowText(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// `msg` of a check sweep without its origin and line ("X:12: " or "X: ")
std::string StripOrigin(const std::string& msg) {
  const std::string o = kProbeOrigin;
  if (msg.compare(0, o.size(), o) != 0) return msg;
  size_t i = o.size();
  if (i < msg.size() && msg[i] == ':') {
    ++i;
    while (i < msg.size() && std::isdigit(static_cast<unsigned char>(msg[i])))
      ++i;
    if (i < msg.size() && msg[i] == ':') ++i;
  }
  while (i < msg.size() && msg[i] == ' ') ++i;
  return msg.substr(i);
}

class Reader : public YamlFileReader {
 public:
  explicit Reader(std::string origin)
      : YamlFileReader(std::move(origin), FlowText) {}

  long Whole(const YAML::Node& n, const std::string& key, long lo,
             long hi) const {
    const double v = Number(n, key);
    if (v != std::floor(v) || v < static_cast<double>(lo) ||
        v > static_cast<double>(hi))
      Fail(n, key,
           "expected a whole number in [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "], got '" + n.Scalar() + "'");
    return static_cast<long>(v);
  }

  std::string Text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty())
      Fail(n, key, "expected a non-empty text value");
    for (const char c : n.Scalar())
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        Fail(n, key, "holds a control character (a line break, tab, ...)");
    return n.Scalar();
  }

  SummaryKey Key(const YAML::Node& n, const std::string& at,
                 bool wildcard) const {
    SummaryKey k;
    k.text = Text(n, at);
    k.line = n.Mark().line + 1;
    std::string seg;
    std::stringstream s(k.text);
    while (std::getline(s, seg, '.')) {
      if (seg.empty())
        Fail(n, at,
             "'" + k.text +
                 "': an empty part (two dots, or a dot "
                 "at an end)");
      for (const char c : seg)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
              c == '-' || c == '*'))
          Fail(n, at,
               "'" + k.text + "': character '" + std::string(1, c) +
                   "' (a summary key is dotted keys of summary.json)");
      if (seg.find('*') != std::string::npos && seg != "*")
        Fail(n, at, "'" + k.text + "': '*' stands for a whole part only");
      if (seg == "*" && !wildcard)
        Fail(n, at,
             "'" + k.text +
                 "': the objective is one figure ('*' is for "
                 "constraints)");
      k.segments.push_back(seg);
    }
    if (!k.text.empty() && k.text.back() == '.')
      Fail(n, at, "'" + k.text + "': ends with a dot");
    return k;
  }
};

std::string ResolveBase(const std::string& base, const std::string& dir) {
  if (!base.empty() && base[0] != '/' &&
      (base.find('/') != std::string::npos ||
       (base.size() > 5 && base.compare(base.size() - 5, 5, ".yaml") == 0))) {
    std::ifstream f(dir + "/" + base);
    if (f) return dir + "/" + base;
  }
  return ResolveScenarioPath(base);
}

std::string Absolute(const std::string& p) {
  if (p.empty() || p[0] == '/') return p;
  return (std::filesystem::current_path() / p).string();
}

// a sweep of the file's `set` and the variables `vars` with `values[i][k]`
// (point i, variable vars[k])
std::string SweepText(const OptimizeFile& f, size_t base,
                      const std::string& name, const std::vector<size_t>& vars,
                      const std::vector<std::vector<std::string>>& values) {
  YAML::Node sw;
  sw["name"] = name;
  sw["base"] = Absolute(f.bases[base]);
  sw["mode"] = "zip";
  sw["model_mjb"] = f.model_mjb;
  if (!f.set_yaml.empty()) sw["set"] = YAML::Load(f.set_yaml);
  YAML::Node axes(YAML::NodeType::Sequence);
  for (size_t k = 0; k < vars.size(); ++k) {
    // one axis per path, each with the variable's values (a per-path
    // choice: each path its element)
    const DesignVariable& v = f.variables[vars[k]];
    for (size_t i = 0; i < v.paths.size(); ++i) {
      YAML::Node axis;
      axis["path"] = v.paths[i];
      YAML::Node vs(YAML::NodeType::Sequence);
      for (const std::vector<std::string>& point : values)
        vs.push_back(YAML::Load(v.PathValue(point[k], i)));
      axis["values"] = vs;
      axes.push_back(axis);
    }
  }
  sw["axes"] = axes;
  YAML::Emitter e;
  e << sw;
  return "# written by kubir optimize from " + f.path + "\n" + e.c_str() + "\n";
}

// the variable's extreme values (every choice), as sweep points
std::vector<std::vector<std::string>> Extremes(const DesignVariable& v) {
  std::vector<std::vector<std::string>> pts;
  if (v.kind == DesignVariable::Kind::kChoice) {
    for (const std::string& c : v.choices) pts.push_back({c});
  } else {
    pts.push_back({v.Value(v.min)});
    pts.push_back({v.Value(v.max)});
  }
  return pts;
}

// the design at its variables' midpoints (the first choice)
std::vector<std::string> Midpoint(const OptimizeFile& f) {
  std::vector<std::string> mid;
  for (const DesignVariable& v : f.variables)
    mid.push_back(v.kind == DesignVariable::Kind::kChoice
                      ? v.choices[0]
                      : v.Value(0.5 * (v.min + v.max)));
  return mid;
}

// every segment's keys at the deepest level `key` reaches in `j`
std::string KeysThere(const nlohmann::json& j, const SummaryKey& key,
                      std::string* reached) {
  const nlohmann::json* cur = &j;
  for (const std::string& s : key.segments) {
    if (!cur->is_object()) break;
    if (s == "*") {
      if (cur->empty()) break;
      cur = &cur->begin().value();
      *reached += (reached->empty() ? "" : ".") + std::string("*");
      continue;
    }
    const auto it = cur->find(s);
    if (it == cur->end()) break;
    cur = &*it;
    *reached += (reached->empty() ? "" : ".") + s;
  }
  if (!cur->is_object()) return "";
  std::string list;
  for (auto it = cur->begin(); it != cur->end(); ++it)
    list += (list.empty() ? "" : ", ") + it.key();
  return list;
}

void Collect(const nlohmann::json& j, const std::vector<std::string>& segs,
             size_t i, std::vector<nlohmann::json>* out) {
  if (i == segs.size()) {
    out->push_back(j);
    return;
  }
  if (!j.is_object()) return;
  if (segs[i] == "*") {
    for (auto it = j.begin(); it != j.end(); ++it)
      Collect(it.value(), segs, i + 1, out);
    return;
  }
  const auto it = j.find(segs[i]);
  if (it != j.end()) Collect(*it, segs, i + 1, out);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::pair<double, double> DesignVariable::Box() const {
  switch (kind) {
    case Kind::kContinuous:
      return {min, max};
    case Kind::kInteger:
      return {min - 0.5, max + 0.5};
    case Kind::kChoice:
      return {-0.5, static_cast<double>(choices.size()) - 0.5};
  }
  return {min, max};
}

std::string DesignVariable::Value(double x) const {
  const auto [lo, hi] = Box();
  x = std::clamp(x, lo, hi);
  if (kind == Kind::kContinuous) return FormatDouble(x);
  // rounded to the nearest whole number (the box's ends to its ends)
  double r = std::round(x);
  if (kind == Kind::kInteger) {
    r = std::clamp(r, min, max);
    return FormatDouble(r);
  }
  r = std::clamp(r, 0.0, static_cast<double>(choices.size() - 1));
  return choices[static_cast<size_t>(r)];
}

std::string DesignVariable::PathValue(const std::string& value,
                                      size_t i) const {
  if (!per_path) return value;
  YAML::Emitter e;
  e << YAML::Flow << YAML::Load(value)[i];
  return e.c_str();
}

std::string Constraint::Label() const {
  if (has_equals) return key.text + " == " + equals;
  if (has_min && has_max)
    return FormatDouble(min) + " <= " + key.text + " <= " + FormatDouble(max);
  if (has_min) return key.text + " >= " + FormatDouble(min);
  return key.text + " <= " + FormatDouble(max);
}

std::vector<nlohmann::json> SummaryValues(const nlohmann::json& summary,
                                          const SummaryKey& key) {
  std::vector<nlohmann::json> out;
  Collect(summary, key.segments, 0, &out);
  return out;
}

OptimizeFile ParseOptimizeFile(const std::string& text,
                               const std::string& origin,
                               const std::string& dir) {
  Reader rd(origin);
  const YAML::Node root =
      LoadYamlDocument(text, origin, "an optimisation file");
  if (!root.IsMap()) rd.Fail(root, "", "an optimisation file is a map of keys");
  rd.Keys(root, "",
          {"name", "description", "base", "set", "variables", "objective",
           "constraints", "algorithm", "model_mjb", "probe_duration"});
  OptimizeFile f;
  f.path = origin;
  f.name = PathStem(origin);
  if (root["name"]) f.name = rd.Text(root["name"], "name");
  if (root["description"] && !root["description"].IsScalar())
    rd.Fail(root["description"], "description", "expected a text value");

  // base: one scenario or a list, each a name or a file
  const YAML::Node base = root["base"];
  if (!base) rd.Fail(root, "base", "required: the base scenario(s)");
  f.bases_line = base.Mark().line + 1;
  std::vector<YAML::Node> names;
  if (base.IsSequence()) {
    if (base.size() == 0) rd.Fail(base, "base", "an empty list");
    for (const YAML::Node& b : base) names.push_back(b);
  } else {
    names.push_back(base);
  }
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string key =
        base.IsSequence() ? "base[" + std::to_string(i) + "]" : "base";
    const std::string b = rd.Text(names[i], key);
    std::string resolved;
    try {
      resolved = ResolveBase(b, dir);
    } catch (const Error& e) {
      rd.Fail(names[i], key, e.what());
    }
    if (std::find(f.bases.begin(), f.bases.end(), resolved) != f.bases.end())
      rd.Fail(names[i], key, "'" + b + "' is given twice");
    f.bases.push_back(resolved);
  }

  if (const YAML::Node set = root["set"]) {
    if (!set.IsMap()) rd.Fail(set, "set", "expected a map of path: value");
    f.set_line = set.Mark().line + 1;
    YAML::Emitter e;
    e << YAML::Block << set;
    f.set_yaml = std::string(e.c_str()) + "\n";
  }
  if (const YAML::Node mjb = root["model_mjb"]) {
    if (!mjb.IsScalar() || (mjb.Scalar() != "true" && mjb.Scalar() != "false"))
      rd.Fail(mjb, "model_mjb", "expected true or false");
    f.model_mjb = mjb.Scalar() == "true";
  }
  if (const YAML::Node pd = root["probe_duration"]) {
    f.probe_duration = rd.Number(pd, "probe_duration");
    if (f.probe_duration <= 0)
      rd.Fail(pd, "probe_duration", "must be > 0 (seconds simulated)");
  }

  // variables
  const YAML::Node vars = root["variables"];
  if (!vars || !vars.IsSequence() || vars.size() == 0)
    rd.Fail(vars ? vars : root, "variables",
            "required: a list of at least one design variable");
  for (size_t k = 0; k < vars.size(); ++k) {
    const YAML::Node& n = vars[k];
    const std::string at = "variables[" + std::to_string(k) + "]";
    rd.Keys(n, at, {"path", "min", "max", "integer", "choice"});
    DesignVariable v;
    v.line = n.Mark().line + 1;
    if (!n["path"])
      rd.Fail(n, at + ".path", "required: a dotted path (or a list of them)");
    std::vector<YAML::Node> ps;
    if (n["path"].IsSequence()) {
      if (n["path"].size() == 0) rd.Fail(n["path"], at + ".path", "empty list");
      for (const YAML::Node& p : n["path"]) ps.push_back(p);
    } else {
      ps.push_back(n["path"]);
    }
    for (const YAML::Node& pn : ps) {
      const std::string p = rd.Text(pn, at + ".path");
      try {
        ParsePath(p);
      } catch (const Error& e) {
        rd.Fail(pn, at + ".path", e.what());
      }
      for (const DesignVariable& o : f.variables)
        if (std::find(o.paths.begin(), o.paths.end(), p) != o.paths.end())
          rd.Fail(pn, at + ".path",
                  "'" + p + "' is already a variable (line " +
                      std::to_string(o.line) + ")");
      if (std::find(v.paths.begin(), v.paths.end(), p) != v.paths.end())
        rd.Fail(pn, at + ".path", "'" + p + "' is given twice");
      v.paths.push_back(p);
      v.path += (v.path.empty() ? "" : " & ") + p;
    }
    if (n["choice"]) {
      if (n["min"] || n["max"] || n["integer"])
        rd.Fail(n, at, "give either choice or min and max, not both");
      const YAML::Node& c = n["choice"];
      if (!c.IsSequence() || c.size() == 0)
        rd.Fail(c, at + ".choice", "expected a non-empty list of values");
      v.kind = DesignVariable::Kind::kChoice;
      // lists as choices: one value per path (all of them lists, each as
      // long as the path list)
      v.per_path = c[0].IsSequence();
      for (size_t i = 0; i < c.size(); ++i) {
        const YAML::Node& x = c[i];
        const std::string ci = at + ".choice[" + std::to_string(i) + "]";
        if (x.IsSequence() != v.per_path)
          rd.Fail(x, ci,
                  "mixes lists and single values: give every choice as a "
                  "list (one value per path) or none");
        if (v.per_path && x.size() != v.paths.size())
          rd.Fail(x, ci,
                  "has " + std::to_string(x.size()) + " values for " +
                      std::to_string(v.paths.size()) +
                      " paths (a list choice gives one value per path)");
        if (v.per_path) {
          for (const YAML::Node& e : x)
            if (!e.IsScalar())
              rd.Fail(e, ci, "expected one value per path, not a list or map");
        }
        v.choices.push_back(FlowText(x));
      }
    } else {
      if (!n["min"] || !n["max"])
        rd.Fail(n, at, "give min and max (or choice: a list)");
      v.min = rd.Number(n["min"], at + ".min");
      v.max = rd.Number(n["max"], at + ".max");
      if (!(v.min < v.max))
        rd.Fail(n["max"], at + ".max",
                "bounds [" + FormatDouble(v.min) + ", " + FormatDouble(v.max) +
                    "] are " + (v.min == v.max ? "empty" : "inverted") +
                    " (need min < max)");
      if (const YAML::Node in = n["integer"]) {
        if (!in.IsScalar() || (in.Scalar() != "true" && in.Scalar() != "false"))
          rd.Fail(in, at + ".integer", "expected true or false");
        if (in.Scalar() == "true") {
          v.kind = DesignVariable::Kind::kInteger;
          if (v.min != std::floor(v.min) || v.max != std::floor(v.max))
            rd.Fail(n, at,
                    "an integer variable's min and max are whole numbers");
        }
      }
    }
    f.variables.push_back(v);
  }

  // objective
  const YAML::Node obj = root["objective"];
  if (!obj) rd.Fail(root, "objective", "required: {key: K, goal: min|max}");
  rd.Keys(obj, "objective", {"key", "goal"});
  if (!obj["key"]) rd.Fail(obj, "objective.key", "required: a summary key");
  f.objective = rd.Key(obj["key"], "objective.key", false);
  if (!obj["goal"] || !obj["goal"].IsScalar() ||
      (obj["goal"].Scalar() != "min" && obj["goal"].Scalar() != "max"))
    rd.Fail(obj["goal"] ? obj["goal"] : obj, "objective.goal",
            "required: min or max");
  f.maximize = obj["goal"].Scalar() == "max";

  // constraints
  if (const YAML::Node cs = root["constraints"]) {
    if (!cs.IsSequence())
      rd.Fail(cs, "constraints", "expected a list of {key, min/max/equals}");
    for (size_t k = 0; k < cs.size(); ++k) {
      const YAML::Node& n = cs[k];
      const std::string at = "constraints[" + std::to_string(k) + "]";
      rd.Keys(n, at, {"key", "min", "max", "equals"});
      Constraint c;
      if (!n["key"]) rd.Fail(n, at + ".key", "required: a summary key");
      c.key = rd.Key(n["key"], at + ".key", true);
      if (n["equals"]) {
        if (n["min"] || n["max"])
          rd.Fail(n, at, "give equals, or min and/or max, not both");
        const YAML::Node& e = n["equals"];
        if (!e.IsScalar()) rd.Fail(e, at + ".equals", "expected one value");
        c.has_equals = true;
        double v;
        if (e.Tag() != "!" && (e.Scalar() == "true" || e.Scalar() == "false"))
          c.equals = e.Scalar();
        else if (e.Tag() != "!" && ParseFiniteNumber(e.Scalar(), &v))
          c.equals = nlohmann::json(v).dump();
        else
          c.equals = nlohmann::json(e.Scalar()).dump();
      } else {
        if (!n["min"] && !n["max"])
          rd.Fail(n, at, "give min and/or max, or equals");
        if (n["min"]) {
          c.has_min = true;
          c.min = rd.Number(n["min"], at + ".min");
        }
        if (n["max"]) {
          c.has_max = true;
          c.max = rd.Number(n["max"], at + ".max");
        }
        if (c.has_min && c.has_max && !(c.min <= c.max))
          rd.Fail(n["max"], at + ".max", "is below min (no value passes)");
      }
      f.constraints.push_back(c);
    }
  }

  // algorithm
  const YAML::Node al = root["algorithm"];
  if (!al) rd.Fail(root, "algorithm", "required: {name, population, ...}");
  f.algorithm_line = al.Mark().line + 1;
  rd.Keys(al, "algorithm",
          {"name", "population", "generations", "seed", "options"});
  std::string known;
  for (const AlgorithmInfo& a : Algorithms())
    known += (known.empty() ? "" : ", ") + a.name;
  if (!al["name"]) rd.Fail(al, "algorithm.name", "required: one of " + known);
  f.algorithm.algorithm = rd.Text(al["name"], "algorithm.name");
  const AlgorithmInfo* info = FindAlgorithm(f.algorithm.algorithm);
  if (!info)
    rd.Fail(al["name"], "algorithm.name",
            "unknown algorithm '" + f.algorithm.algorithm +
                "' (known: " + known + "; docs/OPTIMIZE.md says why these)");
  for (const char* k : {"population", "generations"})
    if (!al[k]) rd.Fail(al, std::string("algorithm.") + k, "required");
  f.algorithm.population =
      static_cast<int>(rd.Whole(al["population"], "algorithm.population",
                                info->min_population, kMaxPopulation));
  f.algorithm.generations = static_cast<int>(
      rd.Whole(al["generations"], "algorithm.generations", 0, kMaxGenerations));
  if (al["seed"])
    f.algorithm.seed = static_cast<unsigned>(
        rd.Whole(al["seed"], "algorithm.seed", 0, 4294967295L));
  if (const YAML::Node op = al["options"]) {
    if (!op.IsMap()) rd.Fail(op, "algorithm.options", "expected a map");
    for (auto it = op.begin(); it != op.end(); ++it) {
      const std::string k = it->first.Scalar();
      const auto known_opt =
          std::find_if(info->options.begin(), info->options.end(),
                       [&](const auto& o) { return o.first == k; });
      if (known_opt == info->options.end()) {
        std::string list;
        for (const auto& o : info->options)
          list += (list.empty() ? "" : ", ") + o.first;
        rd.Fail(
            it->first, "algorithm.options." + k,
            "not an option of " + info->name + " (its options: " + list + ")");
      }
      f.algorithm.options[k] = rd.Number(it->second, "algorithm.options." + k);
    }
  }
  if (f.algorithm.algorithm == "gaco") {
    const auto ker = f.algorithm.options.find("ker");
    if (ker != f.algorithm.options.end() &&
        (ker->second < 1 || ker->second > f.algorithm.population ||
         ker->second != std::floor(ker->second)))
      rd.Fail(al["options"]["ker"], "algorithm.options.ker",
              "must be a whole number in [1, population]");
  }
  for (const DesignVariable& v : f.variables)
    f.algorithm.bounds.push_back(v.Box());

  // the bases with `set`, then each variable's extremes on every base
  for (size_t b = 0; b < f.bases.size(); ++b) {
    if (!f.set_yaml.empty()) {
      try {
        ScenarioWithValues(f.bases[b], f.set_yaml, kProbeOrigin);
      } catch (const Error& e) {
        rd.Fail(f.set_line, "set",
                StripOrigin(e.what()) + " (base " + PathStem(f.bases[b]) + ")");
      }
    }
    for (size_t k = 0; k < f.variables.size(); ++k) {
      const DesignVariable& v = f.variables[k];
      try {
        ParseSweep(SweepText(f, b, f.name, {k}, Extremes(v)), kProbeOrigin,
                   PathFolder(f.bases[b]));
      } catch (const Error& e) {
        rd.Fail(v.line, "variables[" + std::to_string(k) + "].path",
                "'" + v.path + "' on base " + PathStem(f.bases[b]) + ": " +
                    StripOrigin(e.what()));
      }
    }
  }
  return f;
}

OptimizeFile LoadOptimizeFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read optimisation file '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return ParseOptimizeFile(s.str(), path, PathFolder(path));
}

std::string GenerationSweepText(
    const OptimizeFile& f, size_t base, const std::string& name,
    const std::vector<std::vector<std::string>>& values) {
  std::vector<size_t> all;
  for (size_t k = 0; k < f.variables.size(); ++k) all.push_back(k);
  return SweepText(f, base, name, all, values);
}

void ProbeSummaryKeys(const OptimizeFile& f, const std::string& kubir_exe) {
  std::vector<const SummaryKey*> keys{&f.objective};
  for (const Constraint& c : f.constraints) keys.push_back(&c.key);
  for (size_t b = 0; b < f.bases.size(); ++b) {
    const TempDir probe("kubir_probe_", "kubir optimize: the probe run");
    const std::string& tmp = probe.path();
    Sweep sw;
    try {
      sw = ParseSweep(
          GenerationSweepText(f, b, f.name + "-probe", {Midpoint(f)}),
          kProbeOrigin, PathFolder(f.bases[b]));
    } catch (const Error& e) {
      throw Error(f.path + ":" + std::to_string(f.variables[0].line) +
                  ": 'variables': the design at their midpoints (first "
                  "choices) on base " +
                  PathStem(f.bases[b]) + ": " + StripOrigin(e.what()));
    }
    {
      std::ofstream out(tmp + "/scenario.yaml");
      out << sw.points[0].scenario_yaml;
    }
    ProcessIo io;
    io.stdout_path = tmp + "/run.log";
    io.stderr_to_stdout = true;
    const ProcessEnd end =
        RunProcess({kubir_exe, "run", tmp + "/scenario.yaml", "--out",
                    tmp + "/run", "--duration", FormatDouble(f.probe_duration)},
                   io);
    if (end.interrupted_by)
      throw Error("kubir optimize: interrupted during the probe run");
    const std::string summary_text = ReadText(tmp + "/run/summary.json");
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(summary_text);
    } catch (const nlohmann::json::exception&) {
      throw Error(f.path + ":" + std::to_string(f.bases_line) +
                  ": 'base': the probe run of " + PathStem(f.bases[b]) + " (" +
                  FormatDouble(f.probe_duration) +
                  " s, to learn its summary's keys) wrote no summary.json: " +
                  ReadText(tmp + "/run.log"));
    }
    for (const SummaryKey* k : keys) {
      if (!SummaryValues(summary, *k).empty()) continue;
      std::string reached;
      const std::string there = KeysThere(summary, *k, &reached);
      throw Error(f.path + ":" + std::to_string(k->line) + ": '" + k->text +
                  "': no such key in summary.json (a probe run of " +
                  PathStem(f.bases[b]) + " has " +
                  (reached.empty() ? std::string("at the top")
                                   : "under '" + reached + "'") +
                  ": " + there + ")");
    }
  }
}

}  // namespace kubir
