// A controller's parameters: the scenario's `controller.params`, flattened,
// with typed getters that fail naming the scenario file, line and key.
// Header-only: plugins compile it into themselves (controllers/controller.h).
#ifndef KUBIR_CONTROLLERS_PARAMS_H_
#define KUBIR_CONTROLLERS_PARAMS_H_

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/error.h"

namespace kubir {

// Reads `s` as a plain decimal number ("12", "-0.5", "1e-3", ".5"): no hex
// floats, no inf/nan, no surrounding text; false also when it overflows.
inline bool ParseDecimal(const std::string& s, double* out) {
  size_t i = 0;
  const size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  size_t digits = 0;
  while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  if (i != n) return false;
  errno = 0;
  const double v = std::strtod(s.c_str(), nullptr);
  if (errno == ERANGE && std::fabs(v) > 1) return false;  // overflow
  if (!std::isfinite(v)) return false;
  *out = v;
  return true;
}

// The scenario's `controller.params`, flattened: nested maps become dotted
// keys ("gains.kp"), sequences become lists of numbers. Each typed getter
// throws kubir::Error naming the scenario file, line and parameter. The
// runner rejects parameters the controller never asked for (typos), so read
// every parameter you accept in Reset(), even when you keep its default.
class Params {
 public:
  struct Value {
    std::vector<std::string> items;  // one item for a scalar
    bool is_list = false;
    int line = 0;  // 1-based line in the scenario file (0: not from a file)
  };

  Params() = default;
  explicit Params(std::string origin) : origin_(std::move(origin)) {}

  void Set(const std::string& key, Value v) { values_[key] = std::move(v); }
  bool Has(const std::string& key) const {
    used_.insert(key);
    return values_.count(key) > 0;
  }
  const std::map<std::string, Value>& values() const { return values_; }
  const std::string& origin() const { return origin_; }

  double Double(const std::string& key) const {
    return ToDouble(key, Scalar(key));
  }
  double Double(const std::string& key, double fallback) const {
    return Has(key) ? Double(key) : fallback;
  }
  // a number in [lo, hi]
  double Double(const std::string& key, double fallback, double lo,
                double hi) const {
    double v = Double(key, fallback);
    if (!(v >= lo && v <= hi)) {
      Fail(key, "value " + Format(v) + " is outside [" + Format(lo) + ", " +
                    Format(hi) + "]");
    }
    return v;
  }
  int Int(const std::string& key, int fallback) const {
    if (!Has(key)) return fallback;
    const std::string& s = Scalar(key);
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno != 0 || v < -2147483647L ||
        v > 2147483647L) {
      Fail(key, "expected an integer, got '" + s + "'");
    }
    return static_cast<int>(v);
  }
  bool Bool(const std::string& key, bool fallback) const {
    if (!Has(key)) return fallback;
    const std::string& s = Scalar(key);
    if (s == "true") return true;
    if (s == "false") return false;
    Fail(key, "expected true or false, got '" + s + "'");
    return false;
  }
  std::string String(const std::string& key,
                     const std::string& fallback) const {
    return Has(key) ? Scalar(key) : fallback;
  }
  // a list of numbers; `size` >= 0 demands that many
  std::vector<double> List(const std::string& key, int size = -1) const {
    const Value& v = Get(key);
    if (!v.is_list) Fail(key, "expected a list of numbers");
    if (size >= 0 && static_cast<int>(v.items.size()) != size) {
      Fail(key, "expected " + std::to_string(size) + " numbers, got " +
                    std::to_string(v.items.size()));
    }
    std::vector<double> out;
    for (const std::string& s : v.items) out.push_back(ToDouble(key, s));
    return out;
  }

  // parameters present in the scenario but never read
  std::vector<std::string> Unused() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : values_) {
      if (!used_.count(k)) out.push_back(k);
    }
    return out;
  }
  int LineOf(const std::string& key) const {
    auto it = values_.find(key);
    return it == values_.end() ? 0 : it->second.line;
  }

  [[noreturn]] void Fail(const std::string& key,
                         const std::string& what) const {
    std::string where = origin_.empty() ? std::string("controller") : origin_;
    int line = LineOf(key);
    if (line > 0) where += ":" + std::to_string(line);
    throw Error(where + ": controller parameter 'controller.params." + key +
                "': " + what);
  }

 private:
  const Value& Get(const std::string& key) const {
    used_.insert(key);
    auto it = values_.find(key);
    if (it == values_.end()) Fail(key, "missing (required)");
    return it->second;
  }
  const std::string& Scalar(const std::string& key) const {
    const Value& v = Get(key);
    if (v.is_list) Fail(key, "expected a single value, got a list");
    return v.items.front();
  }
  double ToDouble(const std::string& key, const std::string& s) const {
    double v = 0;
    if (!ParseDecimal(s, &v)) {
      Fail(key, "expected a finite number, got '" + s +
                    "' (plain decimal notation only)");
    }
    return v;
  }
  static std::string Format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v);
    return buf;
  }

  std::string origin_;
  std::map<std::string, Value> values_;
  mutable std::set<std::string> used_;
};

}  // namespace kubir

#endif  // KUBIR_CONTROLLERS_PARAMS_H_
