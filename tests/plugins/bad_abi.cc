// A plugin that claims another controller ABI version: the runner must
// refuse it before creating anything.
#include "controller.h"

extern "C" __attribute__((visibility("default"))) int
kubir_controller_abi_version() {
  return kubir::kControllerAbiVersion + 1;
}
extern "C" __attribute__((visibility("default"))) kubir::Controller*
kubir_controller_create_v2() {
  return nullptr;
}
