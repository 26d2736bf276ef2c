// The terrain scenarios with the criteria: stairs_up and
// stairs_down (no fall, no contact but the soles', the pelvis at the climbed
// height), slope_up (no fall, slip < 1 cm per stance, the ramp's 0.536 m
// climbed), slope_down (the same, the ramp's 0.536 m down) and rough (no
// fall, 2.8 m, no sole side face on a tile edge) in full, in ctest.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "run_scenario.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "test_util.h"

namespace kubir {
namespace {

// the bounds: pelvis at the expected height, stance slip per step
constexpr double kPelvisTol = 0.02;  // [m]
constexpr double kMaxSlip = 0.01;    // [m]
// stairs_up.yaml's and stairs_down.yaml's gait.pelvis_drop: the pelvis lowered
// from the start pose [m]
constexpr double kPelvisDrop = 0.06;
// slope_up.yaml: 2 m of ramp at 15 deg [m]
const double kSlopeRise = 2.0 * std::tan(15 * M_PI / 180);
// rough.yaml's bound on the distance walked [m]
constexpr double kRoughDistance = 2.8;

nlohmann::json RunTerrain(const std::string& name, double duration) {
  const std::string out =
      std::string(KUBIR_BINARY_DIR) + "/walk_terrain_out/" + name;
  kubir::testing::RunScenarioIn(LoadScenario(ResolveScenarioPath(name)), out,
                                duration);
  return nlohmann::json::parse(kubir::testing::ReadFile(out + "/summary.json"));
}

// no fall, only the soles on the ground, the pelvis at its start height
// minus the drop plus what the feet climbed
void ExpectClimbed(const nlohmann::json& j, double height) {
  EXPECT_FALSE(j["fell"].get<bool>());
  const nlohmann::json& t = j["terrain"];
  EXPECT_EQ(t["non_sole_contact_samples"], 0) << t["first_fault"];
  EXPECT_EQ(t["sole_side_contact_samples"], 0) << t["first_fault"];
  EXPECT_NEAR(t["height_climbed_m"].get<double>(), height, kPelvisTol);
  EXPECT_NEAR(t["pelvis_z_end_m"].get<double>(),
              t["pelvis_z_start_m"].get<double>() - kPelvisDrop + height,
              kPelvisTol);
}

// stairs_up in full (28 s simulated, ~5 s of wall time): 0.75 m climbed
TEST(WalkTerrain, StairsUp) {
  ExpectClimbed(RunTerrain("stairs_up_ideal", -1), 0.75);
}
// stairs_down in full (28 s simulated, ~4 s of wall time): 0.75 m down
TEST(WalkTerrain, StairsDown) {
  ExpectClimbed(RunTerrain("stairs_down_ideal", -1), -0.75);
}
// no fall, every stance's slip under the bound, the ramp's height climbed
// (the soles end on the top), only the soles on the ground
void ExpectSlope(const nlohmann::json& j, double height) {
  EXPECT_FALSE(j["fell"].get<bool>());
  const nlohmann::json& t = j["terrain"];
  EXPECT_LT(t["max_stance_slip_m"].get<double>(), kMaxSlip);
  EXPECT_NEAR(t["height_climbed_m"].get<double>(), height, kPelvisTol);
  EXPECT_EQ(t["non_sole_contact_samples"], 0) << t["first_fault"];
}
// slope_up in full (32 s simulated, ~3 s of wall time)
TEST(WalkTerrain, SlopeUp) {
  ExpectSlope(RunTerrain("slope_up_ideal", -1), kSlopeRise);
}
// slope_down in full (33 s simulated, ~4 s of wall time)
TEST(WalkTerrain, SlopeDown) {
  ExpectSlope(RunTerrain("slope_down_ideal", -1), -kSlopeRise);
}
// rough.yaml in full (25 s simulated, ~4 s of wall time): the issue's
// criteria, met, and no stub of a sole's side face on a tile edge
TEST(WalkTerrain, Rough) {
  const nlohmann::json j = RunTerrain("rough_ideal", -1);
  EXPECT_FALSE(j["fell"].get<bool>());
  EXPECT_GE(j["distance_forward_m"].get<double>(), kRoughDistance);
  const nlohmann::json& t = j["terrain"];
  EXPECT_EQ(t["non_sole_contact_samples"], 0) << t["first_fault"];
  EXPECT_EQ(t["sole_side_contact_samples"], 0) << t["first_fault"];
}

}  // namespace
}  // namespace kubir
