#include "sweep/sweep_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "runner/scenario.h"
#include "runner/yaml_document.h"
#include "sim/drive_model.h"
#include "sim/model_overrides.h"
#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

// more points than this is a typo in a range, not a study
constexpr long kMaxPoints = 100000;

// shortest text that reads back to the same double
std::string FormatDouble(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

bool ParseFiniteNumber(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(s.c_str(), &end);
  return *end == '\0' && errno != ERANGE && std::isfinite(*v) &&
         s.find_first_of("xXpP") == std::string::npos;
}

namespace {

bool IsInteger(const std::string& s) {
  if (s.empty()) return false;
  size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (i == s.size()) return false;
  return std::all_of(s.begin() + i, s.end(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

enum class Kind { kBool, kNumber, kText, kList, kMap, kNull };

Kind KindOf(const YAML::Node& n) {
  if (n.IsMap()) return Kind::kMap;
  if (n.IsSequence()) return Kind::kList;
  if (!n.IsScalar()) return Kind::kNull;
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return Kind::kText;  // quoted
  if (s == "true" || s == "false") return Kind::kBool;
  double v;
  if (ParseFiniteNumber(s, &v)) return Kind::kNumber;
  return Kind::kText;
}

const char* KindName(Kind k) {
  switch (k) {
    case Kind::kBool:
      return "true/false";
    case Kind::kNumber:
      return "a number";
    case Kind::kText:
      return "text";
    case Kind::kList:
      return "a list";
    case Kind::kMap:
      return "a map";
    case Kind::kNull:
      return "empty";
  }
  return "?";
}

// a value as one CSV/JSON-friendly line: "0.2", "[0, 60, 0]"
std::string InlineText(const YAML::Node& n) {
  if (n.IsSequence()) {
    std::string s = "[";
    for (size_t i = 0; i < n.size(); ++i)
      s += (i ? ", " : "") + InlineText(n[i]);
    return s + "]";
  }
  if (n.IsMap()) return "{...}";
  return n.IsScalar() ? n.Scalar() : "";
}

// what a point's drives depend on besides its model: `drives`, the motor
// overrides and every drive override's value (one check per distinct set)
std::string DriveKey(const Scenario& sc) {
  std::ostringstream k;
  k.precision(17);
  k << sc.model << '|' << static_cast<int>(sc.drives.mode) << sc.drives.given;
  for (const MotorOverride& mo : sc.overrides.motors)
    k << '|' << mo.group << ' ' << mo.rating_scale << ' ' << mo.ctrlrange_scale
      << ' ' << mo.screw_lead;
  for (const DriveOverride& d : sc.drives.overrides) {
    const MotorConstants& c = d.constants;
    k << '|' << d.group << ' ' << d.motor;
    for (double v : {d.supply_voltage, d.current_limit, d.gearhead,
                     d.screw_lead, d.efficiency, d.reducer_max_input_speed,
                     c.kM, c.kn, c.n0, c.R25, c.I0, c.J, c.Rth1, c.Rth2,
                     c.tau_w, c.tau_m, c.T_max, c.nominal_torque})
      k << ' ' << v;
  }
  return k.str();
}

// `c` with no line numbers (a point's lines are its generated text's)
DriveConfig WithoutLines(DriveConfig c) {
  c.line = 0;
  for (DriveOverride& d : c.overrides)
    d.line = d.motor_line = d.gearhead_line = d.screw_lead_line =
        d.constants_line = d.reducer_line = d.no_load_speed_line = 0;
  return c;
}

// `model_overrides.body_mass_scale`, `model_overrides.motors.G.F`,
// `drive_overrides.G.F` and `drive_overrides.G.motor_constants.F`: their
// defaults are documented (scale 1, the model's lead, the model's drive), so
// a sweep may set them without the base writing them (the scenario parser
// checks G and F, and the drive set-up the values)
bool IsOverridePath(const std::vector<PathSegment>& segs) {
  for (const PathSegment& s : segs)
    if (s.key.empty()) return false;
  if (segs.empty()) return false;
  if (segs[0].key == "drive_overrides")
    return segs.size() == 3 ||
           (segs.size() == 4 && segs[2].key == "motor_constants");
  if (segs[0].key != "model_overrides") return false;
  return (segs.size() == 2 && segs[1].key == "body_mass_scale") ||
         (segs.size() == 4 && segs[1].key == "motors");
}

// what an override path not in the base stands for: a number, but a
// drive's motor, a catalogue name (text)
YAML::Node OverridePlaceholder(const std::vector<PathSegment>& segs) {
  if (segs[0].key == "drive_overrides" && segs.back().key == "motor")
    return YAML::Node("motor");
  return YAML::Node("1");
}

struct Axis {
  std::string path;
  int line = 0;  // 0-based
  std::vector<PathSegment> segments;
  std::vector<YAML::Node> values;
};

class SweepReader : public YamlFileReader {
 public:
  SweepReader(std::string origin, std::string dir)
      : YamlFileReader(std::move(origin), InlineText), dir_(std::move(dir)) {}

  long Count(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || !IsInteger(n.Scalar()))
      Fail(n, key, "expected a whole number, got '" + InlineText(n) + "'");
    const long v = std::strtol(n.Scalar().c_str(), nullptr, 10);
    if (v < 1 || v > kMaxPoints)
      Fail(n, key,
           "value " + n.Scalar() + " is outside [1, " +
               std::to_string(kMaxPoints) + "] (an axis needs values)");
    return v;
  }

  // the node at `segs` in the base tree, or a message saying where the
  // path leaves it
  YAML::Node Find(const YAML::Node& root, const std::vector<PathSegment>& segs,
                  const YAML::Node& at, const std::string& path) const {
    YAML::Node cur = YAML::Clone(root);
    std::string walked;
    for (const PathSegment& s : segs) {
      if (s.key.empty()) {
        if (!cur.IsSequence())
          Fail(at, path, "'" + walked + "' is not a list in the base scenario");
        if (s.index >= static_cast<int>(cur.size()))
          Fail(at, path,
               "'" + walked + "' has " + std::to_string(cur.size()) +
                   " entries in the base scenario " + base_ + "; [" +
                   std::to_string(s.index) + "] is not one of them");
        cur = cur[s.index];
        walked += "[" + std::to_string(s.index) + "]";
      } else {
        walked += (walked.empty() ? "" : ".") + s.key;
        if ((!cur.IsMap() || !cur[s.key]) && IsOverridePath(segs))
          return OverridePlaceholder(segs);  // written by Assign
        if (!cur.IsMap() || !cur[s.key])
          Fail(at, path,
               "not in the base scenario " + base_ + " ('" + walked +
                   "' is missing; a swept key must be written in the base)");
        cur = cur[s.key];
      }
    }
    return cur;
  }

  // the value's type against the base's value at the same path
  void CheckType(const YAML::Node& base, const YAML::Node& v,
                 const std::string& path, const YAML::Node& at) const {
    const Kind kb = KindOf(base), kv = KindOf(v);
    if (kb == Kind::kMap)
      Fail(at, path, "is a map in the base scenario; sweep one of its keys");
    if (kb == Kind::kText && kv != Kind::kList && kv != Kind::kMap) return;
    if (kb != kv)
      Fail(v.IsDefined() ? v : at, path,
           "value '" + InlineText(v) + "' is " + KindName(kv) +
               ", the base scenario has " + KindName(kb) + " ('" +
               InlineText(base) + "')");
    if (kb == Kind::kList) {
      if (base.size() != v.size())
        Fail(v, path,
             "value '" + InlineText(v) + "' has " + std::to_string(v.size()) +
                 " entries, the base scenario's has " +
                 std::to_string(base.size()));
      for (size_t i = 0; i < v.size(); ++i)
        CheckType(base[i], v[i], path + "[" + std::to_string(i) + "]", at);
    }
  }

  Axis ReadAxis(const YAML::Node& n, size_t k, const YAML::Node& base) const {
    const std::string at = "axes[" + std::to_string(k) + "]";
    Keys(n, at, {"path", "values", "range", "random"});
    Axis a;
    a.line = n.Mark().line;
    if (!n["path"] || !n["path"].IsScalar() || n["path"].Scalar().empty())
      Fail(n, at + ".path", "required: a dotted path into the scenario");
    a.path = n["path"].Scalar();
    try {
      a.segments = ParsePath(a.path);
    } catch (const Error& e) {
      Fail(n["path"], at + ".path", e.what());
    }
    const YAML::Node target = Find(base, a.segments, n["path"], a.path);
    const int given = !!n["values"] + !!n["range"] + !!n["random"];
    if (given != 1) Fail(n, at, "give exactly one of values, range, random");
    const bool integer = target.IsScalar() && IsInteger(target.Scalar());
    if (n["values"]) {
      const YAML::Node& vs = n["values"];
      if (!vs.IsSequence())
        Fail(vs, at + ".values", "expected a list of values");
      if (vs.size() == 0)
        Fail(vs, at + ".values", "empty: an axis needs at least one value");
      for (size_t i = 0; i < vs.size(); ++i) {
        CheckType(target, vs[i], a.path, vs[i]);
        a.values.push_back(YAML::Clone(vs[i]));
      }
    } else if (n["range"]) {
      const YAML::Node& r = n["range"];
      Keys(r, at + ".range", {"start", "stop", "count"});
      for (const char* k2 : {"start", "stop", "count"})
        if (!r[k2]) Fail(r, at + ".range." + k2, "required");
      const double start = Number(r["start"], at + ".range.start");
      const double stop = Number(r["stop"], at + ".range.stop");
      const long count = Count(r["count"], at + ".range.count");
      for (long i = 0; i < count; ++i) {
        const double v = count == 1 ? start
                         : i == count - 1
                             ? stop
                             : start + (stop - start) * static_cast<double>(i) /
                                           static_cast<double>(count - 1);
        a.values.push_back(YAML::Node(FormatDouble(v)));
        CheckType(target, a.values.back(), a.path, r);
      }
    } else {
      const YAML::Node& r = n["random"];
      Keys(r, at + ".random", {"min", "max", "count", "seed"});
      for (const char* k2 : {"min", "max", "count"})
        if (!r[k2]) Fail(r, at + ".random." + k2, "required");
      const double lo = Number(r["min"], at + ".random.min");
      const double hi = Number(r["max"], at + ".random.max");
      if (hi < lo) Fail(r["max"], at + ".random.max", "is below min");
      const long count = Count(r["count"], at + ".random.count");
      std::uint64_t seed = 0;
      if (r["seed"]) {
        if (!r["seed"].IsScalar() || !IsInteger(r["seed"].Scalar()) ||
            r["seed"].Scalar()[0] == '-')
          Fail(r["seed"], at + ".random.seed",
               "expected a non-negative integer");
        seed = std::strtoull(r["seed"].Scalar().c_str(), nullptr, 10);
      }
      // mt19937_64's output is fixed by the standard; the mapping to
      // [lo, hi] is ours, so draws are the same with any library
      std::mt19937_64 rng(seed);
      for (long i = 0; i < count; ++i) {
        const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
        std::string text;
        if (integer) {
          const double ilo = std::ceil(lo), ihi = std::floor(hi);
          if (ihi < ilo)
            Fail(r, at + ".random", "no whole number in [min, max]");
          text = FormatDouble(
              std::min(ihi, ilo + std::floor(u * (ihi - ilo + 1))));
        } else {
          text = FormatDouble(lo + u * (hi - lo));
        }
        a.values.push_back(YAML::Node(text));
        CheckType(target, a.values.back(), a.path, r);
      }
    }
    return a;
  }

  // the base scenario's tree (a valid scenario on its own), its model and
  // name pinned: the point's scenario is written elsewhere
  YAML::Node Base(const std::string& base_path) {
    const Scenario base_sc = LoadScenario(base_path);
    YAML::Node base;
    {
      std::ifstream in(base_path);
      std::stringstream s;
      s << in.rdbuf();
      base = YAML::Load(s.str());
    }
    base_ = PathStem(base_path) + ".yaml";
    base["model"] = base_sc.model;
    base["name"] = base_sc.name;
    return base;
  }

  // `set` (path: value, each path in the base, each value of its type)
  // applied to the base
  void Set(YAML::Node base, const YAML::Node& set, const std::string& key);

  std::string dir_, base_;
};

void Assign(YAML::Node root, const std::vector<PathSegment>& segs,
            const YAML::Node& value);

void SweepReader::Set(YAML::Node base, const YAML::Node& set,
                      const std::string& key) {
  if (!set.IsMap()) Fail(set, key, "expected a map of path: value");
  for (auto it = set.begin(); it != set.end(); ++it) {
    const std::string p = it->first.Scalar();
    std::vector<PathSegment> segs;
    try {
      segs = ParsePath(p);
    } catch (const Error& e) {
      Fail(it->first, key + "." + p, e.what());
    }
    const YAML::Node target = Find(base, segs, it->first, p);
    CheckType(target, it->second, p, it->second);
    Assign(base, segs, it->second);
  }
}

void Assign(YAML::Node root, const std::vector<PathSegment>& segs,
            const YAML::Node& value) {
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < segs.size(); ++i) {
    const PathSegment& s = segs[i];
    chain.push_back(s.key.empty() ? chain.back()[s.index]
                                  : chain.back()[s.key]);
  }
  YAML::Node parent = chain.back();
  const PathSegment& last = segs.back();
  if (last.key.empty())
    parent[last.index] = YAML::Clone(value);
  else
    parent[last.key] = YAML::Clone(value);
}

// a scenario tree as the text a point's scenario.yaml holds
std::string ScenarioText(const YAML::Node& tree) {
  YAML::Emitter out;
  out << tree;
  return std::string(out.c_str()) + "\n";
}

std::string ResolveBase(const std::string& base, const std::string& dir) {
  if (!base.empty() && base[0] != '/' && base.find('/') != std::string::npos) {
    std::ifstream f(dir + "/" + base);
    if (f) return dir + "/" + base;
  }
  if (base.size() > 5 && base.compare(base.size() - 5, 5, ".yaml") == 0 &&
      base[0] != '/') {
    std::ifstream f(dir + "/" + base);
    if (f) return dir + "/" + base;
  }
  return ResolveScenarioPath(base);
}

}  // namespace

void CheckYamlKeys(const YAML::Node& n, const std::string& origin,
                   const std::string& at,
                   std::initializer_list<const char*> allowed) {
  const auto fail = [&](const YAML::Node& where, const std::string& key,
                        const std::string& what) {
    const int line0 = where.Mark().line;
    throw Error(origin + (line0 >= 0 ? ":" + std::to_string(line0 + 1) : "") +
                ": '" + key + "': " + what);
  };
  if (!n.IsMap()) fail(n, at, "expected a map of keys");
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::none_of(allowed.begin(), allowed.end(),
                     [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed)
        list += std::string(list.empty() ? "" : ", ") + a;
      fail(it->first, at.empty() ? key : at + "." + key,
           "unknown key (allowed here: " + list + ")");
    }
  }
}

void YamlFileReader::Fail(int line1, const std::string& key,
                          const std::string& what) const {
  std::string where = origin_;
  if (line1 > 0) where += ":" + std::to_string(line1);
  throw Error(where + ": '" + key + "': " + what);
}

void YamlFileReader::Fail(const YAML::Node& n, const std::string& key,
                          const std::string& what) const {
  Fail(n.Mark().line + 1, key, what);
}

void YamlFileReader::Keys(const YAML::Node& n, const std::string& at,
                          std::initializer_list<const char*> allowed) const {
  CheckYamlKeys(n, origin_, at, allowed);
}

double YamlFileReader::Number(const YAML::Node& n,
                              const std::string& key) const {
  double v;
  if (!n.IsScalar() || !ParseFiniteNumber(n.Scalar(), &v))
    Fail(n, key, "expected a finite number, got '" + text_(n) + "'");
  return v;
}

std::vector<PathSegment> ParsePath(const std::string& path) {
  std::vector<PathSegment> out;
  size_t i = 0;
  auto bad = [&](const std::string& why) -> Error {
    return Error("bad path '" + path + "': " + why);
  };
  if (path.empty()) throw bad("empty");
  while (i < path.size()) {
    if (path[i] == '[') {
      size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("'[' without ']'");
      const std::string num = path.substr(i + 1, close - i - 1);
      if (num.empty() ||
          !std::all_of(num.begin(), num.end(),
                       [](char c) { return c >= '0' && c <= '9'; }) ||
          num.size() > 6)
        throw bad("index '" + num + "' is not a whole number");
      if (out.empty()) throw bad("starts with an index");
      PathSegment s;
      s.index = std::atoi(num.c_str());
      out.push_back(s);
      i = close + 1;
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) throw bad("ends with '.'");
      } else if (i < path.size() && path[i] != '[') {
        throw bad("expected '.' or '[' after ']'");
      }
    } else {
      size_t end = path.find_first_of(".[", i);
      if (end == std::string::npos) end = path.size();
      PathSegment s;
      s.key = path.substr(i, end - i);
      if (s.key.empty()) throw bad("empty key");
      for (char c : s.key) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
              c == '-'))
          throw bad(std::string("character '") + c + "' in a key");
      }
      out.push_back(s);
      i = end;
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) throw bad("ends with '.'");
      }
    }
  }
  return out;
}

Sweep ParseSweep(const std::string& text, const std::string& origin,
                 const std::string& dir) {
  SweepReader rd(origin, dir);
  const YAML::Node root = LoadYamlDocument(text, origin, "a sweep file");
  if (!root.IsMap()) rd.Fail(root, "", "a sweep file is a map of keys");
  rd.Keys(root, "",
          {"name", "description", "base", "mode", "set", "axes", "model_mjb"});
  Sweep sw;
  sw.path = origin;
  sw.name = PathStem(origin);
  if (root["name"]) {
    if (!root["name"].IsScalar() || root["name"].Scalar().empty())
      rd.Fail(root["name"], "name", "expected a non-empty name");
    sw.name = root["name"].Scalar();
    for (const char c : sw.name)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        rd.Fail(root["name"], "name",
                "holds a control character (a line break, tab, ...): the "
                "name is written into tables and Slurm job scripts");
  }
  if (root["description"] && !root["description"].IsScalar())
    rd.Fail(root["description"], "description", "expected a text value");
  if (!root["base"] || !root["base"].IsScalar())
    rd.Fail(root, "base", "required: the base scenario (a name or a file)");
  try {
    sw.base_path = ResolveBase(root["base"].Scalar(), dir);
  } catch (const Error& e) {
    rd.Fail(root["base"], "base", e.what());
  }
  YAML::Node base = rd.Base(sw.base_path);
  // `model_mjb: false`: the points keep model.xml only (model.mjb is some
  // 2 MB a point, the exact copy for `kubir render`)
  if (const YAML::Node mjb = root["model_mjb"]) {
    if (!mjb.IsScalar() || (mjb.Scalar() != "true" && mjb.Scalar() != "false"))
      rd.Fail(mjb, "model_mjb", "expected true or false");
    if (mjb.Scalar() == "false") base["outputs"]["model_mjb"] = false;
  }

  sw.mode = "grid";
  if (root["mode"]) {
    sw.mode = root["mode"].IsScalar() ? root["mode"].Scalar() : "";
    if (sw.mode != "grid" && sw.mode != "zip")
      rd.Fail(root["mode"], "mode",
              "expected grid (every combination) or zip (axes side by side)");
  }
  // `set`: one value for every point
  if (root["set"]) rd.Set(base, root["set"], "set");
  const YAML::Node& axes = root["axes"];
  if (!axes || !axes.IsSequence() || axes.size() == 0)
    rd.Fail(axes ? axes : root, "axes",
            "required: a list of at least one axis");
  std::vector<Axis> ax;
  for (size_t k = 0; k < axes.size(); ++k) {
    ax.push_back(rd.ReadAxis(axes[k], k, base));
    for (size_t j = 0; j + 1 < ax.size(); ++j) {
      if (ax[j].path == ax.back().path)
        rd.Fail(ax.back().line + 1, ax.back().path, "swept by two axes");
      // one path inside the other's value: the later axis would overwrite
      // part of the earlier one's, and the table show values never run
      const std::vector<PathSegment>& a = ax[j].segments;
      const std::vector<PathSegment>& b = ax.back().segments;
      const size_t n = std::min(a.size(), b.size());
      bool prefix = true;
      for (size_t i = 0; i < n && prefix; ++i)
        prefix = a[i].key == b[i].key && a[i].index == b[i].index;
      if (prefix)
        rd.Fail(ax.back().line + 1, ax.back().path,
                "overlaps the axis '" + ax[j].path + "' (line " +
                    std::to_string(ax[j].line + 1) +
                    "): one path lies inside the other's value; sweep the "
                    "whole value or its parts, not both");
    }
    sw.axes.push_back(ax.back().path);
  }
  // the points: zip walks the axes side by side, grid every combination
  // (the first axis slowest)
  long n = 1;
  if (sw.mode == "zip") {
    n = static_cast<long>(ax[0].values.size());
    for (const Axis& a : ax)
      if (static_cast<long>(a.values.size()) != n)
        rd.Fail(a.line + 1, a.path,
                "has " + std::to_string(a.values.size()) +
                    " values, the first axis " + std::to_string(n) +
                    " (zip needs axes of one length)");
  } else {
    for (const Axis& a : ax) {
      n *= static_cast<long>(a.values.size());
      if (n > kMaxPoints)
        rd.Fail(
            a.line + 1, a.path,
            "the grid has more than " + std::to_string(kMaxPoints) + " points");
    }
  }
  // model_overrides' groups are the model's to know: each distinct set of
  // them is applied to a copy of the model before anything runs
  std::map<std::string, ModelPtr> models;
  std::set<std::string> checked, drives_checked;
  for (long i = 0; i < n; ++i) {
    SweepPoint p;
    p.index = static_cast<int>(i);
    YAML::Node tree = YAML::Clone(base);
    long rest = i;
    std::vector<size_t> pick(ax.size());
    for (size_t k = ax.size(); k-- > 0;) {
      if (sw.mode == "zip") {
        pick[k] = static_cast<size_t>(i);
      } else {
        pick[k] = static_cast<size_t>(rest % ax[k].values.size());
        rest /= static_cast<long>(ax[k].values.size());
      }
    }
    for (size_t k = 0; k < ax.size(); ++k) {
      const YAML::Node& v = ax[k].values[pick[k]];
      Assign(tree, ax[k].segments, v);
      p.values.push_back(InlineText(v));
    }
    p.scenario_yaml = ScenarioText(tree);
    // each point must be a valid scenario before anything runs
    try {
      const Scenario sc =
          ParseScenario(p.scenario_yaml, origin + " point " + std::to_string(i),
                        PathFolder(sw.base_path));
      p.log_rows = sc.duration / sc.log_period + 1;
      p.model_mjb = sc.model_mjb;
      if (sc.model_mjb && sw.model_bytes == 0) {
        ModelPtr& loaded = models[sc.model];
        if (!loaded) loaded = LoadModel(sc.model);
        sw.model_bytes = mj_sizeModel(loaded.get());
      }
      // the model with the point's model_overrides (the lines are the
      // point's generated text's: not shown)
      ModelOverrides o = sc.overrides;
      for (MotorOverride& mo : o.motors) mo.line = 0;
      const auto overridden = [&] {
        ModelPtr& loaded = models[sc.model];
        if (!loaded) loaded = LoadModel(sc.model);
        ModelPtr copy(mj_copyModel(nullptr, loaded.get()));
        if (!copy) throw Error("cannot copy the model '" + sc.model + "'");
        ApplyModelOverrides(copy.get(), o, "its scenario");
        return copy;
      };
      if (!sc.overrides.Empty()) {
        std::string key = sc.model;
        for (const MotorOverride& mo : sc.overrides.motors)
          key += "|" + mo.group + (mo.rating_scale != 1 ? "r" : "") +
                 (mo.ctrlrange_scale != 1 ? "c" : "") +
                 (mo.screw_lead > 0 ? "l" : "");
        if (checked.insert(key).second) overridden();
      }
      // drive_overrides' groups, motors and values are set up on that
      // model as the run will (SetUpDrives), once per distinct set
      if (!sc.drives.overrides.empty() &&
          drives_checked.insert(DriveKey(sc)).second) {
        ModelPtr copy = overridden();
        if (DrivesModeled(copy.get(), sc.drives))
          SetUpDrives(copy.get(), WithoutLines(sc.drives), "its scenario",
                      ScrewLeadsSet(copy.get(), o));
      }
    } catch (const Error& e) {
      std::string vals;
      for (size_t k = 0; k < ax.size(); ++k)
        vals += (k ? ", " : "") + ax[k].path + " = " + p.values[k];
      throw Error(origin + ": point " + std::to_string(i) + " (" + vals +
                  "): " + e.what());
    }
    sw.points.push_back(std::move(p));
  }
  return sw;
}

std::string ScenarioWithValues(const std::string& base,
                               const std::string& values_yaml,
                               const std::string& origin) {
  SweepReader rd(origin, ".");
  std::string base_path;
  try {
    base_path = ResolveScenarioPath(base);
  } catch (const Error& e) {
    rd.Fail(0, "scenario", e.what());
  }
  YAML::Node tree = rd.Base(base_path);
  const YAML::Node values =
      LoadYamlDocument(values_yaml, origin, "a map of path: value");
  if (values.IsNull()) return ScenarioText(tree);
  rd.Set(tree, values, "overrides");
  const std::string text = ScenarioText(tree);
  ParseScenario(text, origin, PathFolder(base_path));  // checked whole
  return text;
}

Sweep LoadSweep(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read sweep file '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return ParseSweep(s.str(), path, PathFolder(path));
}

}  // namespace kubir
