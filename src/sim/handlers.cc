#include "sim/handlers.h"

#include <cstdio>
#include <cstdlib>

namespace kubir {

namespace {

std::vector<std::string>& WarningStore() {
  static std::vector<std::string> store;
  return store;
}

// errors are unrecoverable inside MuJoCo: say so and exit, never wait on stdin
void OnError(const char* msg) {
  std::fprintf(stderr, "kubir: MuJoCo error: %s\n", msg);
  std::fflush(stderr);
  std::exit(3);
}

// warnings are kept for the caller, who decides to fail the run
void OnWarning(const char* msg) {
  if (WarningStore().size() < 1000) WarningStore().emplace_back(msg);
}

const char* const kWarningNames[mjNWARNING] = {
    "mjWARN_INERTIA",   "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL",
    "mjWARN_VGEOMFULL", "mjWARN_BADQPOS",     "mjWARN_BADQVEL",
    "mjWARN_BADQACC",   "mjWARN_BADCTRL"};

}  // namespace

void InstallMujocoHandlers() {
  mju_user_error = OnError;
  mju_user_warning = OnWarning;
}

const std::vector<std::string>& MujocoWarnings() { return WarningStore(); }
void ClearMujocoWarnings() { WarningStore().clear(); }

int WarningCount(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

std::vector<std::string> DescribeWarnings(const mjData* d) {
  std::vector<std::string> out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) {
      out.push_back(std::string(kWarningNames[i]) + " x" +
                    std::to_string(d->warning[i].number) + " (last at info " +
                    std::to_string(d->warning[i].lastinfo) + ")");
    }
  }
  return out;
}

}  // namespace kubir
