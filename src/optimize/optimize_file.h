// Optimisation files (scenarios/optimize/*.yaml): base scenario(s), design
// variables (dotted paths as in sweep files), an objective and constraints
// (summary.json keys), the algorithm and its budget. Everything is checked
// here, before any design runs (docs/OPTIMIZE.md).
#ifndef KUBIR_OPTIMIZE_OPTIMIZE_FILE_H_
#define KUBIR_OPTIMIZE_OPTIMIZE_FILE_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimize/evolve.h"

namespace kubir {

// one design variable: continuous in [min, max], a whole number in
// [min, max], or one of `choices` (each kept as YAML flow text)
struct DesignVariable {
  enum class Kind { kContinuous, kInteger, kChoice };
  // `path`: one dotted path, or a list of them set to the same value (e.g.
  // the lead of the thigh, knee and ankle-pitch screws); `path` is then
  // the paths joined by " & " (its name in history.csv)
  std::string path;
  std::vector<std::string> paths;
  int line = 0;  // 1-based, in the optimisation file
  Kind kind = Kind::kContinuous;
  double min = 0, max = 0;
  std::vector<std::string> choices;
  // a choice of one value per path: each choice a list, element i for
  // paths[i] (e.g. a motor with its supply and current limit)
  bool per_path = false;
  // the value for paths[i] of the value text `value` (Value's)
  std::string PathValue(const std::string& value, size_t i) const;
  // the algorithm's box for this variable (integers and choices are
  // rounded from it: [min - 0.5, max + 0.5], [-0.5, n - 0.5])
  std::pair<double, double> Box() const;
  // the value a decision coordinate stands for, as YAML text
  std::string Value(double x) const;
};

// a key into summary.json: dotted, `*` matching every key at its level
// (e.g. drives.joints.*.winding_temp_margin_c)
struct SummaryKey {
  std::string text;
  int line = 0;
  std::vector<std::string> segments;
};

struct Constraint {
  SummaryKey key;
  bool has_min = false, has_max = false, has_equals = false;
  double min = 0, max = 0;
  std::string equals;         // JSON text of the value (true, false, 3, "x")
  std::string Label() const;  // "fell == false", "k >= 0", "0 <= k <= 1"
};

struct OptimizeFile {
  std::string path;                // the file
  std::string name;                // `name`, default the file stem
  std::vector<std::string> bases;  // resolved scenario files
  int bases_line = 0;
  std::string set_yaml;  // `set` lines ("  path: value\n"), may be empty
  int set_line = 0;
  std::vector<DesignVariable> variables;
  SummaryKey objective;
  bool maximize = false;
  std::vector<Constraint> constraints;
  EvolveSpec algorithm;  // bounds from the variables
  int algorithm_line = 0;
  bool model_mjb = false;        // the evaluations keep model.mjb
  double probe_duration = 0.05;  // [s] of the key probe run
};

// Parses and checks the file: keys, the bases, the variables' bounds, the
// objective and constraint keys' form, the algorithm and its options; then
// every variable's extreme values (each choice) in a sweep on every base
// (paths, types, model and drive overrides), each variable alone. Throws
// kubir::Error naming the file, line and key.
OptimizeFile LoadOptimizeFile(const std::string& path);
OptimizeFile ParseOptimizeFile(const std::string& text,
                               const std::string& origin,
                               const std::string& dir);

// The sweep file of one generation's candidates (zip mode, one axis per
// variable, the file's `set`) on base `base`; `values[i][v]` is candidate
// i's value of variable v (YAML text).
std::string GenerationSweepText(
    const OptimizeFile& f, size_t base, const std::string& name,
    const std::vector<std::vector<std::string>>& values);

// The summary's keys are known only to a run: one short probe run of each
// base (the design at its variables' midpoints, first choices), for
// f.probe_duration simulated seconds in a temporary folder (removed
// afterwards), must write the objective and every constraint key; throws
// kubir::Error naming the file, line and key (and the keys there are)
// otherwise. `kubir_exe` runs the probe.
void ProbeSummaryKeys(const OptimizeFile& f, const std::string& kubir_exe);

// the values at `key` in a summary.json document (one per `*` match, in
// key order; a null value included); empty when the key is absent
std::vector<nlohmann::json> SummaryValues(const nlohmann::json& summary,
                                          const SummaryKey& key);

}  // namespace kubir

#endif  // KUBIR_OPTIMIZE_OPTIMIZE_FILE_H_
