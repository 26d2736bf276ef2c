// libFuzzer target for the sweep-file parser (sweep/sweep_file.h).
//
// Any input must either expand into points or be rejected with kubir::Error;
// every other outcome -- another exception type, a crash, a hang, an
// ASan/UBSan report -- is a bug. Bases resolve against the shipped
// scenarios (scenarios/sweeps/), as a real sweep file's do.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "sim/mujoco_handles.h"
#include "sweep/sweep_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    kubir::ParseSweep(text, "fuzz_sweep.yaml",
                      KUBIR_SOURCE_DIR "/scenarios/sweeps");
  } catch (const kubir::Error&) {
    // rejected with a message: the expected outcome for bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep_fuzz: escaped exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
