// A scenario's model_overrides in a run: strict parsing (file:line, key,
// value), the runner applies them before anything reads the model, the logged
// motor torque and rated ratio follow eq 4.4 with the overridden lead and
// rating, summary.json echoes them, and a bad group writes nothing.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "analytic/motor_load.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/model_data.h"
#include "sim/mujoco_handles.h"
#include "stand_scenario.h"
#include "test_util.h"

namespace kubir {
namespace {

namespace fs = std::filesystem;
using kubir::testing::Csv;
using kubir::testing::ReadCsv;
using kubir::testing::ReadFile;

// eq 4.4 against F / gear, both from logged shortest-form doubles
constexpr double kEq44Roundoff = 1e-9;
// |motor| / rated against the runner's own division
constexpr double kRatioRoundoff = 1e-12;

std::string StandWith(const std::string& overrides) {
  return kubir::testing::StandScenario("stand_design", overrides);
}

using RunnerOverrides = kubir::testing::StandRunTest;
using kubir::testing::ScenarioParseError;

TEST_F(RunnerOverrides, ParsingIsStrict) {
  const Scenario ok = ParseScenario(
      StandWith("model_overrides:\n  motors:\n    knee: {rating_scale: 1.5, "
                "screw_lead: 0.001}\n    arm: {ctrlrange_scale: 2}\n  "
                "body_mass_scale: 0.9\n"),
      "design.yaml", SourceDir());
  ASSERT_EQ(ok.overrides.motors.size(), 2u);
  EXPECT_EQ(ok.overrides.motors[0].group, "knee");
  EXPECT_EQ(ok.overrides.motors[0].rating_scale, 1.5);
  EXPECT_EQ(ok.overrides.motors[0].screw_lead, 0.001);
  EXPECT_EQ(ok.overrides.motors[0].line, 9);
  EXPECT_EQ(ok.overrides.motors[1].ctrlrange_scale, 2);
  EXPECT_EQ(ok.overrides.body_mass_scale, 0.9);
  EXPECT_EQ(ok.overrides.noslip_iterations, -1);  // not given: the model's
  const Scenario noslip =
      ParseScenario(StandWith("model_overrides:\n  noslip_iterations: 20\n"),
                    "design.yaml", SourceDir());
  EXPECT_EQ(noslip.overrides.noslip_iterations, 20);
  EXPECT_FALSE(noslip.overrides.Empty());

  struct Bad {
    const char *yaml, *expect;
  };
  const Bad bad[] = {
      {"model_overrides:\n  motors:\n    knee: {rating_scale: -1}\n",
       "design.yaml:9: 'model_overrides.motors.knee.rating_scale': value -1 "
       "is outside"},
      {"model_overrides:\n  motors:\n    knee: {rating_scale: big}\n",
       "'model_overrides.motors.knee.rating_scale': expected a finite "
       "number, got 'big'"},
      {"model_overrides:\n  motors:\n    knee: {lead: 0.001}\n",
       "design.yaml:9: 'model_overrides.motors.knee.lead': unknown key"},
      {"model_overrides:\n  motors:\n    knee: {screw_lead: 2}\n",
       "'model_overrides.motors.knee.screw_lead': value 2 is outside"},
      {"model_overrides:\n  motors:\n    Knee!: {rating_scale: 2}\n",
       "design.yaml:9: 'model_overrides.motors.Knee!': expected a group name"},
      {"model_overrides:\n  body_mass_scale: 0\n",
       "design.yaml:8: 'model_overrides.body_mass_scale': value 0 is outside"},
      {"model_overrides:\n  mass: 2\n", "'model_overrides.mass': unknown key"},
      {"model_overrides:\n  noslip_iterations: 2.5\n",
       "design.yaml:8: 'model_overrides.noslip_iterations': expected an "
       "integer, got '2.5'"},
      {"model_overrides:\n  noslip_iterations: -1\n",
       "design.yaml:8: 'model_overrides.noslip_iterations': value -1 is "
       "outside"},
      {"model_overrides:\n  noslip_iterations: 5000\n",
       "'model_overrides.noslip_iterations': value 5000 is outside"},
      {"model_overrides:\n  motors: {}\n", "'model_overrides.motors'"},
  };
  for (const Bad& b : bad) {
    const std::string e = ScenarioParseError(StandWith(b.yaml));
    EXPECT_NE(e.find(b.expect), std::string::npos) << b.yaml << " -> " << e;
  }
}

TEST_F(RunnerOverrides, RunLogsEq44WithTheOverriddenLeadAndRating) {
  constexpr double kLead = 0.001, kScale = 1.5;
  const std::string out =
      kubir::testing::TestOutDir("runner_overrides_out", "knee");
  const Scenario sc = ParseScenario(
      StandWith("model_overrides:\n  motors:\n    knee: {rating_scale: 1.5, "
                "screw_lead: 0.001}\n"),
      "design.yaml", SourceDir());
  RunOptions opt;
  opt.out_dir = out;
  opt.duration = kubir::testing::kStandSeconds;
  Runner runner(sc, opt);
  const mjModel* m = runner.model();
  const double eta = RequireNumeric(m, "screw_efficiency", 1)[0];
  const double head = RequireNumeric(m, "gearhead", 1)[0];
  runner.Run();

  motor_load::ScrewDrive drive;
  drive.lead = kLead;
  drive.efficiency = eta;
  drive.reduction = 1 / head;
  const Csv csv = ReadCsv(out + "/log.csv");
  ASSERT_GT(csv.size(), 10u);
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(out + "/summary.json"));
  for (const char* n : {"left_knee", "right_knee"}) {
    SCOPED_TRACE(n);
    double peak = 0;
    for (size_t r = 0; r < csv.size(); ++r) {
      const double f = csv.At(r, std::string(n) + "_screw_f");
      const double motor = csv.At(r, std::string(n) + "_motor_tau");
      EXPECT_NEAR(motor, motor_load::MotorTorque(drive, f),
                  kEq44Roundoff * std::max(1.0, std::fabs(motor)));
      const double ratio = csv.At(r, std::string(n) + "_rated_ratio");
      EXPECT_NEAR(ratio, std::fabs(motor) / (kScale * 0.181), kRatioRoundoff);
      peak = std::max(peak, ratio);
    }
    EXPECT_GT(peak, 0);  // the knees carry the robot
    EXPECT_EQ(j["joints"][n]["peak_rated_ratio"].get<double>(), peak);
    // the echo: the entry, and what the actuator became
    const nlohmann::json& a = j["model_overrides"]["actuators"][n];
    EXPECT_NEAR(a["rated_torque_nm"].get<double>(), kScale * 0.181,
                kRatioRoundoff);
    EXPECT_EQ(a["screw_lead_m"].get<double>(), kLead);
    EXPECT_EQ(a["gear"].get<double>(),
              m->actuator_gear[6 * mj_name2id(m, mjOBJ_ACTUATOR, n)]);
  }
  EXPECT_EQ(j["model_overrides"]["motors"]["knee"]["rating_scale"], kScale);
  EXPECT_EQ(j["model_overrides"]["actuators"].size(), 2u);
}

TEST_F(RunnerOverrides, NoOverridesNoEchoAndABadGroupWritesNothing) {
  const std::string out =
      kubir::testing::TestOutDir("runner_overrides_out", "bad");
  const Scenario bad = ParseScenario(
      StandWith("model_overrides:\n  motors:\n    kne: {rating_scale: 2}\n"),
      "design.yaml", SourceDir());
  RunOptions opt;
  opt.out_dir = out;
  try {
    Runner runner(bad, opt);
    FAIL() << "a group the model lacks was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "design.yaml:9: 'model_overrides.motors.kne': the model has "
                  "no actuator group 'kne'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(out));

  // without overrides: no model_overrides key
  const std::string plain =
      kubir::testing::TestOutDir("runner_overrides_out", "plain");
  RunOptions po;
  po.out_dir = plain;
  po.duration = 0.05;
  Runner(ParseScenario(StandWith(""), "plain.yaml", SourceDir()), po).Run();
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(plain + "/summary.json"));
  EXPECT_FALSE(j.contains("model_overrides"));
}

}  // namespace
}  // namespace kubir
