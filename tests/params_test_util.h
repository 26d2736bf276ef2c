// Controller parameters for the walk's unit suites: the keys and their
// values as a scenario's controller.params would give them.
#ifndef KUBIR_TESTS_PARAMS_TEST_UTIL_H_
#define KUBIR_TESTS_PARAMS_TEST_UTIL_H_

#include <map>
#include <string>

#include "params.h"

namespace kubir::testing {

// each key with one scalar value, read as from the file `origin`
inline Params ParamsOf(const std::map<std::string, std::string>& kv,
                       const std::string& origin = "test") {
  Params p(origin);
  for (const auto& [key, value] : kv) {
    Params::Value v;
    v.items = {value};
    p.Set(key, v);
  }
  return p;
}

}  // namespace kubir::testing

#endif  // KUBIR_TESTS_PARAMS_TEST_UTIL_H_
