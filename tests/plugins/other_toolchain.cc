// A plugin of the right ABI version that says it was built with another
// compiler and standard library: the runner must refuse it before creating
// anything (C++ types cross the plugin boundary).
#include "controller.h"

extern "C" __attribute__((visibility("default"))) int
kubir_controller_abi_version() {
  return KUBIR_CONTROLLER_ABI_VERSION;
}
extern "C" __attribute__((visibility("default"))) const char*
kubir_controller_toolchain() {
  return "gcc 4.8.5; libstdc++ 20150623; cxx11-abi 0";
}
extern "C" __attribute__((visibility("default"))) kubir::Controller*
KUBIR_CONTROLLER_FACTORY() {
  return nullptr;
}
extern "C" __attribute__((visibility("default"))) void KUBIR_CONTROLLER_DESTROY(
    kubir::Controller*) {}
