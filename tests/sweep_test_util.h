// The sweep suites' parse helpers: a sweep text parsed as the file t.yaml
// beside the shipped sweeps (scenarios/sweeps), or the one error it gives.
#ifndef KUBIR_TESTS_SWEEP_TEST_UTIL_H_
#define KUBIR_TESTS_SWEEP_TEST_UTIL_H_

#include <string>

#include "sim/error.h"
#include "sweep/sweep_file.h"

namespace kubir::testing {

inline const std::string& SweepDir() {
  static const std::string dir =
      std::string(KUBIR_SOURCE_DIR) + "/scenarios/sweeps";
  return dir;
}

inline Sweep ParseSweepText(const std::string& text) {
  return ParseSweep(text, "t.yaml", SweepDir());
}

// the error of a sweep text that must not parse ("" if it parsed)
inline std::string SweepErrorOf(const std::string& text) {
  try {
    ParseSweepText(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace kubir::testing

#endif  // KUBIR_TESTS_SWEEP_TEST_UTIL_H_
