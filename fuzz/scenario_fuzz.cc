// libFuzzer target for the scenario parser (runner/scenario.h).
//
// Any input must either parse or be rejected with kubir::Error (one clear
// message); every other outcome -- another exception type, a crash, a hang,
// an ASan/UBSan report -- is a bug. Built by -DKUBIR_FUZZ=ON with clang
// (scripts/run-sanitized-tests.sh); docs/FUZZING.md says how to run it longer.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "runner/scenario.h"
#include "sim/mujoco_handles.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    kubir::ParseScenario(text, "fuzz.yaml", "/nonexistent-fuzz-dir");
  } catch (const kubir::Error&) {
    // rejected with a message: the expected outcome for bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scenario_fuzz: escaped exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
