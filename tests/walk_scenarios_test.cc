// Short ctest versions of the walk scenarios turn_in_place and walk_push
// (the full runs are `kubir run <name>`, docs/WALKING.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"

namespace kubir {
namespace {

// turn: start (1.3 s) and three steps of the 15 deg turn (1.9 s each)
constexpr double kTurnDuration = 7.5;
// planned heading by then is about 20 deg; the full run measures 19 deg at
// 6 s. 10 deg leaves room for foot slip while still proving the turn
constexpr double kMinTurnDeg = 10.0;
// push at 12.0 s for 0.2 s; a push that destabilised the gait tipped it over
// at most 6.0 s later in the runs measured (docs/WALKING.md), so run 6.5 s on
constexpr double kPushDuration = 18.5;
// loop-closure bound of the issue (0.1 mm)
constexpr double kMaxLoopGap = 1e-4;

RunSummary RunShort(const std::string& name, double duration, std::string* out) {
  InstallMujocoHandlers();
  ClearMujocoWarnings();
  Scenario sc = LoadScenario(ResolveScenarioPath(name));
  RunOptions opt;
  opt.out_dir = std::string(KUBIR_BINARY_DIR) + "/walk_test_out/" + name;
  opt.duration = duration;
  *out = opt.out_dir;
  Runner runner(sc, opt);
  return runner.Run();
}

// pelvis heading [deg] from the quaternion qpos_3..qpos_6 of the last log row
double FinalYawDeg(const std::string& dir) {
  std::ifstream f(dir + "/log.csv");
  std::string header, line, last;
  std::getline(f, header);
  while (std::getline(f, line)) {
    if (!line.empty()) last = line;
  }
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    std::string c;
    while (std::getline(ss, c, ',')) v.push_back(c);
    return v;
  };
  const std::vector<std::string> h = split(header), r = split(last);
  size_t i = 0;
  while (i < h.size() && h[i] != "qpos_3") ++i;
  if (i + 3 >= h.size() || i + 3 >= r.size()) return NAN;
  const double w = std::stod(r[i]), x = std::stod(r[i + 1]);
  const double y = std::stod(r[i + 2]), z = std::stod(r[i + 3]);
  return std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) * 180.0 / M_PI;
}

TEST(WalkScenarios, TurnInPlaceTurns) {
  std::string dir;
  RunSummary s = RunShort("turn_in_place", kTurnDuration, &dir);
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_LT(s.max_loop_gap, kMaxLoopGap);
  EXPECT_GT(FinalYawDeg(dir), kMinTurnDeg);
}

TEST(WalkScenarios, PushRecovered) {
  std::string dir;
  RunSummary s = RunShort("walk_push", kPushDuration, &dir);
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_LT(s.max_loop_gap, kMaxLoopGap);
}

}  // namespace
}  // namespace kubir
