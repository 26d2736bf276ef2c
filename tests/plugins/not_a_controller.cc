// A shared library that is not a KUBIR controller (no entry points).
extern "C" __attribute__((visibility("default"))) int
not_a_controller_marker() {
  return 42;
}
