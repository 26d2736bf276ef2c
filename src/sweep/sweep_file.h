// Sweep files (scenarios/sweeps/*.yaml): a base scenario and axes of dotted
// paths into it, expanded into one scenario text per point. The schema is in
// scenarios/README.md; every key, path and value is checked here, before
// anything runs.
#ifndef KUBIR_SWEEP_SWEEP_FILE_H_
#define KUBIR_SWEEP_SWEEP_FILE_H_

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}  // namespace YAML

namespace kubir {

// one point of a sweep: its axis values (as YAML text, one per axis) and the
// complete scenario it runs
struct SweepPoint {
  int index = 0;
  std::vector<std::string> values;  // per axis, e.g. "0.2" or "[0, 60, 0]"
  std::string scenario_yaml;        // the base with every path applied
  double log_rows = 0;              // rows its log.csv will have
  bool model_mjb = true;            // its run folder keeps model.mjb
};

struct Sweep {
  std::string path;               // the sweep file
  std::string name;               // `name`, default the file stem
  std::string base_path;          // the base scenario file, resolved
  std::string mode;               // "grid" or "zip"
  std::vector<std::string> axes;  // the axes' dotted paths, in file order
  std::vector<SweepPoint> points;
  long model_bytes = 0;  // the size of a point's model.mjb (when written)
};

// Parses a sweep file, applies every point's values to the base scenario's
// YAML tree and checks each resulting scenario with the scenario parser;
// throws kubir::Error naming the file, line and key on any fault.
Sweep LoadSweep(const std::string& path);
// Same, from text (`origin` names it in messages, `dir` resolves `base`).
Sweep ParseSweep(const std::string& text, const std::string& origin,
                 const std::string& dir);

// The scenario `base` (a name or a file) with `values_yaml` (a YAML map of
// dotted path: value) applied as a sweep file's `set` applies it: each path
// in the base scenario, each value of the base's type. Returns the
// scenario's text, checked by the scenario parser; throws kubir::Error
// naming `origin`, the line, the path and the value. (kubir.run's overrides)
std::string ScenarioWithValues(const std::string& base,
                               const std::string& values_yaml,
                               const std::string& origin);

// A finite number in decimal form ("0.2", "1e-3"; not hex, inf or nan);
// the sweep and optimisation files' number check.
bool ParseFiniteNumber(const std::string& s, double* v);

// The keys of the map `n` against `allowed`; throws kubir::Error
// "ORIGIN:LINE: 'AT.KEY': unknown key (allowed here: ...)" (or "expected a
// map of keys"). The sweep and optimisation files' key check.
void CheckYamlKeys(const YAML::Node& n, const std::string& origin,
                   const std::string& at,
                   std::initializer_list<const char*> allowed);

// The reader of a sweep or optimisation file: its errors are one
// kubir::Error "ORIGIN:LINE: 'KEY': WHAT" (no line when it is not known),
// its keys checked (CheckYamlKeys), its numbers finite (ParseFiniteNumber),
// a wrong value quoted as `text` writes it.
class YamlFileReader {
 public:
  using TextOf = std::string (*)(const YAML::Node&);
  YamlFileReader(std::string origin, TextOf text)
      : origin_(std::move(origin)), text_(text) {}

  // line1: the 1-based line, <= 0 for none
  [[noreturn]] void Fail(int line1, const std::string& key,
                         const std::string& what) const;
  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key,
                         const std::string& what) const;
  void Keys(const YAML::Node& n, const std::string& at,
            std::initializer_list<const char*> allowed) const;
  double Number(const YAML::Node& n, const std::string& key) const;

 protected:
  std::string origin_;

 private:
  TextOf text_;
};

// "controller.params.gait.step_length", "disturbances[0].force[1]", "seed":
// one segment per key or index; throws on a malformed path.
struct PathSegment {
  std::string key;  // empty for an index
  int index = -1;
};
std::vector<PathSegment> ParsePath(const std::string& path);

}  // namespace kubir

#endif  // KUBIR_SWEEP_SWEEP_FILE_H_
