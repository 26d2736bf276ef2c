// The MuJoCo test fixture's controls (tests/mujoco_test_main.cc installs it
// for every test that links MuJoCo: a MuJoCo warning fails the test).
#ifndef KUBIR_TESTS_MUJOCO_FIXTURE_H_
#define KUBIR_TESTS_MUJOCO_FIXTURE_H_

#include <string>
#include <vector>

namespace kubir::test {

// texts of the MuJoCo warnings the current test declared expected
std::vector<std::string>& AllowedWarnings();

// Declares, for the rest of the current test, that MuJoCo warnings containing
// `text` are expected (a diverging run, a deliberately singular model); any
// other warning still fails the test. Use sparingly, with the reason.
inline void ExpectMujocoWarnings(const std::string& text) {
  AllowedWarnings().push_back(text);
}

}  // namespace kubir::test

#endif  // KUBIR_TESTS_MUJOCO_FIXTURE_H_
