// `drives` and `drive_overrides` in a run (issue 25): strict parsing
// (file:line, key, value), a bad motor name writes nothing, `ideal` adds no
// column, dc_motor logs the drive's state within its supply and current
// limit and summarizes it.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"
#include "stand_scenario.h"
#include "test_util.h"

namespace kubir {
namespace {

namespace fs = std::filesystem;
using kubir::testing::Csv;
using kubir::testing::ReadCsv;
using kubir::testing::ReadFile;

// the logged doubles are shortest round-trip; the bounds are products [V, A]
constexpr double kRoundoff = 1e-9;
// the summary's and the log's speeds: the same double, relative round-off
constexpr double kRelRoundoff = 1e-12;
// a speed through rad/s -> rpm twice, near 10 000 rpm [rpm]
constexpr double kRpmRoundoff = 1e-6;
// the catalogue prints n0 to 3-4 digits and differs from the section 6
// formulas by 0.3 % (analytic_drive_test)
constexpr double kCatalogue = 0.005;
// long enough for the hold to load the knees, short for the suite [s]
constexpr double kHoldSeconds = 0.3;

std::string StandWith(const std::string& drives) {
  return kubir::testing::StandScenario("stand_drives", drives);
}

using RunnerDrives = kubir::testing::StandRunTest;
using kubir::testing::ScenarioParseError;

TEST_F(RunnerDrives, ParsingIsStrict) {
  const Scenario ok = ParseScenario(
      StandWith("drives: dc_motor\ndrive_overrides:\n  knee: {motor: "
                "RE40_148877, supply_voltage: 48, current_limit: 12}\n  "
                "thigh:\n    gearhead: 4.8\n    screw_lead: 0.003\n"),
      "design.yaml", SourceDir());
  EXPECT_TRUE(ok.drives.given);
  EXPECT_EQ(ok.drives.mode, DriveMode::kDcMotor);
  EXPECT_EQ(ok.drives.line, 7);
  ASSERT_EQ(ok.drives.overrides.size(), 2u);
  EXPECT_EQ(ok.drives.overrides[0].motor, "RE40_148877");
  EXPECT_EQ(ok.drives.overrides[0].supply_voltage, 48);
  EXPECT_EQ(ok.drives.overrides[0].current_limit, 12);
  EXPECT_EQ(ok.drives.overrides[0].line, 9);
  EXPECT_EQ(ok.drives.overrides[1].gearhead, 4.8);
  EXPECT_EQ(ok.drives.overrides[1].gearhead_line, 11);
  EXPECT_EQ(ok.drives.overrides[1].screw_lead_line, 12);

  // the unknown windings' constants and the reducers' figures
  const Scenario k = ParseScenario(
      StandWith("drive_overrides:\n  thigh:\n    motor_constants:\n      "
                "torque_constant: 0.025\n      speed_constant: 400\n      "
                "rotor_inertia: 7.2e-6\n      no_load_current: 0\n  "
                "ankle_roll: {efficiency: 0.7, reducer_max_input_speed: "
                "3000}\n"),
      "design.yaml", SourceDir());
  ASSERT_EQ(k.drives.overrides.size(), 2u);
  const MotorConstants& mc = k.drives.overrides[0].constants;
  EXPECT_EQ(mc.kM, 0.025);
  EXPECT_EQ(mc.kn, 400);
  EXPECT_EQ(mc.J, 7.2e-6);
  EXPECT_EQ(mc.I0, 0);
  EXPECT_TRUE(std::isnan(mc.R25));  // not given: the catalogue's
  EXPECT_EQ(k.drives.overrides[0].constants_line, 10);
  EXPECT_EQ(k.drives.overrides[1].efficiency, 0.7);
  EXPECT_EQ(k.drives.overrides[1].reducer_max_input_speed, 3000);
  EXPECT_EQ(k.drives.overrides[1].reducer_line, 14);
  // the speed as a no-load speed: its value and line
  const Scenario n = ParseScenario(
      StandWith("drive_overrides:\n  thigh:\n    motor_constants:\n      "
                "resistance: 0.3\n      no_load_speed: 6000\n"),
      "design.yaml", SourceDir());
  ASSERT_EQ(n.drives.overrides.size(), 1u);
  EXPECT_EQ(n.drives.overrides[0].constants.n0, 6000);
  EXPECT_TRUE(std::isnan(n.drives.overrides[0].constants.kn));
  EXPECT_EQ(n.drives.overrides[0].no_load_speed_line, 11);

  struct Bad {
    const char *yaml, *expect;
  };
  const Bad bad[] = {
      {"drives: servo\n",
       "design.yaml:7: 'drives': 'servo': expected dc_motor or ideal"},
      {"drive_overrides:\n  knee: {supply_voltage: 0}\n",
       "design.yaml:8: 'drive_overrides.knee.supply_voltage': value 0 is "
       "outside"},
      {"drive_overrides:\n  knee: {supply_voltage: -24}\n",
       "'drive_overrides.knee.supply_voltage': value -24 is outside"},
      {"drive_overrides:\n  knee: {current_limit: .nan}\n",
       "'drive_overrides.knee.current_limit': expected a finite number, got "
       "'.nan'"},
      {"drive_overrides:\n  knee: {screw_lead: 0}\n",
       "'drive_overrides.knee.screw_lead': value 0 is outside"},
      {"drive_overrides:\n  knee: {gearhead: -5.8}\n",
       "'drive_overrides.knee.gearhead': value -5.8 is outside"},
      {"drive_overrides:\n  knee: {resistance: 1}\n",
       "design.yaml:8: 'drive_overrides.knee.resistance': unknown key"},
      {"drive_overrides:\n  knee: {motor: ''}\n",
       "'drive_overrides.knee.motor': must not be empty"},
      {"drive_overrides:\n  Knee!: {supply_voltage: 24}\n",
       "design.yaml:8: 'drive_overrides.Knee!': expected a group name"},
      {"drives: ideal\ndrive_overrides:\n  knee: {supply_voltage: 24}\n",
       "'drive_overrides': the ideal drives have no motor"},
      {"drive_overrides: {}\n", "'drive_overrides'"},
      {"drive_overrides:\n  thigh:\n    motor_constants: {resistance: 0}\n",
       "design.yaml:9: 'drive_overrides.thigh.motor_constants.resistance': "
       "value 0 is outside"},
      {"drive_overrides:\n  thigh:\n    motor_constants: {kM: 0.02}\n",
       "design.yaml:9: 'drive_overrides.thigh.motor_constants.kM': unknown "
       "key"},
      {"drive_overrides:\n  thigh:\n    motor_constants: {speed_constant: "
       ".nan}\n",
       "'drive_overrides.thigh.motor_constants.speed_constant': expected a "
       "finite number"},
      {"drive_overrides:\n  thigh:\n    motor_constants: {}\n",
       "'drive_overrides.thigh.motor_constants': has no value"},
      {"drive_overrides:\n  ankle_roll: {efficiency: 1.2}\n",
       "'drive_overrides.ankle_roll.efficiency': value 1.2 is outside"},
      {"drive_overrides:\n  ankle_roll: {reducer_max_input_speed: 0}\n",
       "'drive_overrides.ankle_roll.reducer_max_input_speed': value 0 is "
       "outside"},
      {"drive_overrides:\n  thigh:\n    motor_constants: {no_load_speed: "
       "-6000}\n",
       "design.yaml:9: 'drive_overrides.thigh.motor_constants.no_load_speed': "
       "value -6000 is outside"},
      {"drive_overrides:\n  thigh:\n    motor_constants: {no_load_speed: "
       ".nan}\n",
       "'drive_overrides.thigh.motor_constants.no_load_speed': expected a "
       "finite number"},
  };
  for (const Bad& b : bad) {
    const std::string e = ScenarioParseError(StandWith(b.yaml));
    EXPECT_NE(e.find(b.expect), std::string::npos) << b.yaml << " -> " << e;
  }
}

// errors only the model can tell: the run stops before any file is written
TEST_F(RunnerDrives, AnUnknownMotorOrALeadOnADirectDriveWritesNothing) {
  const std::string out =
      std::string(KUBIR_BINARY_DIR) + "/runner_drives_out/bad";
  struct Bad {
    const char *yaml, *expect;
  };
  const Bad bad[] = {
      {"drives: dc_motor\ndrive_overrides:\n  knee:\n    motor: RE99\n",
       "design.yaml:10: 'drive_overrides.knee.motor': unknown motor 'RE99' "
       "(the catalogue, model/motors.csv: RE40_148867"},
      {"drives: dc_motor\ndrive_overrides:\n  elbow:\n    screw_lead: "
       "0.003\n",
       "design.yaml:10: 'drive_overrides.elbow.screw_lead': 0.003 m for "
       "actuator 'left_elbow', which has no ball screw"},
      {"drives: dc_motor\ndrive_overrides:\n  kne: {supply_voltage: 24}\n",
       "design.yaml:9: 'drive_overrides.kne': the model has no actuator "
       "group 'kne'"},
      {"drives: dc_motor\ndrive_overrides:\n  wrist: {motor: RE40_148867}\n",
       "'drive_overrides.wrist.motor': 'RE40_148867' for actuator "
       "'left_wrist', whose drive is an RC servo"},
      // kn 400 rpm/V at 15 V is ~5990 rpm, not 7000
      {"drives: dc_motor\ndrive_overrides:\n  thigh:\n    motor_constants:\n"
       "      speed_constant: 400\n      no_load_speed: 7000\n",
       "design.yaml:12: "
       "'drive_overrides.thigh.motor_constants.no_load_speed': 7000 rpm for "
       "actuator 'left_thigh' disagrees with speed_constant 400 rpm/V"},
  };
  for (const Bad& b : bad) {
    fs::remove_all(out);
    const Scenario sc =
        ParseScenario(StandWith(b.yaml), "design.yaml", SourceDir());
    RunOptions opt;
    opt.out_dir = out;
    try {
      Runner runner(sc, opt);
      ADD_FAILURE() << "accepted: " << b.yaml;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(b.expect), std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(fs::exists(out)) << b.yaml;
  }
}

TEST_F(RunnerDrives, DcMotorLogsTheDriveWithinItsLimits) {
  const std::string base = std::string(KUBIR_BINARY_DIR) + "/runner_drives_out";
  const std::string dc = base + "/dc", ideal = base + "/ideal";
  fs::remove_all(dc);
  fs::remove_all(ideal);
  RunOptions opt;
  opt.duration = kHoldSeconds;
  opt.out_dir = ideal;
  Runner(ParseScenario(StandWith("drives: ideal\n"), "i.yaml", SourceDir()),
         opt)
      .Run();
  opt.out_dir = dc;
  Runner(ParseScenario(StandWith("drives: dc_motor\ndrive_overrides:\n  "
                                 "ankle_pitch: {current_limit: 10}\n  "
                                 "left_ankle_roll: {reducer_max_input_speed: "
                                 "10}\n"),
                       "d.yaml", SourceDir()),
         opt)
      .Run();

  const Csv ci = ReadCsv(ideal + "/log.csv");
  for (const std::string& h : ci.header)
    EXPECT_EQ(h.find("_motor_rpm"), std::string::npos) << h;
  const nlohmann::json si =
      nlohmann::json::parse(ReadFile(ideal + "/summary.json"));
  EXPECT_EQ(si["drives"]["model"], "ideal");

  const Csv c = ReadCsv(dc + "/log.csv");
  ASSERT_GT(c.size(), 10u);
  const nlohmann::json s =
      nlohmann::json::parse(ReadFile(dc + "/summary.json"));
  EXPECT_EQ(s["drives"]["model"], "dc_motor");
  for (const char* n : {"left_knee", "left_ankle_pitch", "left_thigh",
                        "left_elbow", "neck_pitch"}) {
    SCOPED_TRACE(n);
    const std::string j = n;
    const nlohmann::json& sj = s["drives"]["joints"][j];
    ASSERT_TRUE(sj.is_object());
    const bool servo = j == "neck_pitch";
    const double supply = j.find("knee") != std::string::npos ||
                                  j.find("ankle") != std::string::npos
                              ? 24
                          : j.find("thigh") != std::string::npos ? 15
                                                                 : 12;
    const double limit = j == "left_ankle_pitch" ? 10
                         : j == "left_knee"      ? 24
                         : j == "left_thigh"     ? 15.5
                                                 : 14.2;
    double peak_rpm = 0, peak_t = 0;
    for (size_t r = 0; r < c.size(); ++r) {
      const double I = c.At(r, j + "_current");
      const double U = c.At(r, j + "_voltage");
      const double code = c.At(r, j + "_drive_limit");
      EXPECT_TRUE(code == 0 || code == 1 || code == 2);
      peak_rpm = std::max(peak_rpm, std::fabs(c.At(r, j + "_motor_rpm")));
      peak_t = std::max(peak_t, c.At(r, j + "_winding_temp"));
      if (servo) continue;
      EXPECT_LE(std::fabs(I), limit + kRoundoff);
      EXPECT_LE(std::fabs(U), supply + kRoundoff);
      EXPECT_GE(c.At(r, j + "_winding_temp"), 25 - kRoundoff);
    }
    // the summary's peaks are over the steps, the log's over the samples
    EXPECT_GE(sj["peak_speed_rpm"].get<double>(),
              peak_rpm * (1 - kRelRoundoff));
    if (!servo) {
      EXPECT_GE(sj["peak_winding_temp_c"].get<double>(), peak_t - kRoundoff);
      EXPECT_GT(sj["electrical_energy_j"].get<double>(), 0);
    }
  }
  // holding the robot up costs current in the knees: heat above ambient
  EXPECT_GT(
      s["drives"]["joints"]["left_knee"]["peak_winding_temp_c"].get<double>(),
      25);
  EXPECT_TRUE(s["drives"]["joints"]["left_knee"]["overloads"].contains(
      "feed_force_over_intermittent_s"));
  EXPECT_GT(s["drives"]["run"]["electrical_energy_j"].get<double>(), 0);
  EXPECT_TRUE(s["drives"]["run"]["cost_of_transport"].is_null());  // stands
  // the reducer's input-speed limit where given: counted when the motor /
  // gearhead (5.8, model/README.md "Drives") went past 10 rpm, else zero
  const nlohmann::json& roll = s["drives"]["joints"]["left_ankle_roll"];
  ASSERT_TRUE(roll["overloads"].contains("reducer_input_speed_over_max_s"));
  const double over = roll["overloads"]["reducer_input_speed_over_max_s"];
  if (roll["peak_speed_rpm"].get<double>() / 5.8 > 10)
    EXPECT_GT(over, 0);
  else
    EXPECT_EQ(over, 0);
  EXPECT_LE(over, kHoldSeconds + kRoundoff);
  // the other side: the model's limit (4850 rpm), far above a hold
  const nlohmann::json& right = s["drives"]["joints"]["right_ankle_roll"];
  ASSERT_TRUE(right["overloads"].contains("reducer_input_speed_over_max_s"));
  EXPECT_LT(right["peak_speed_rpm"].get<double>() / 5.8, 4850);
  EXPECT_EQ(right["overloads"]["reducer_input_speed_over_max_s"], 0);
  // no reducer, no count
  for (const char* j : {"left_knee", "left_elbow"})
    EXPECT_FALSE(s["drives"]["joints"][j]["overloads"].contains(
        "reducer_input_speed_over_max_s"))
        << j;
}

// the controller's read-only view of its drive (StepContext::drive_limits):
// modeled with dc_motor, at the present motor speed the range the drive
// passes, and no torque beyond the friction's left at the no-load speed;
// nothing with
// ideal drives
TEST_F(RunnerDrives, TheControllerSeesItsDriveLimits) {
  const std::string base = std::string(KUBIR_BINARY_DIR) + "/runner_drives_out";
  for (const char* mode : {"dc_motor", "ideal"}) {
    SCOPED_TRACE(mode);
    const std::string out = base + "/limits_" + mode;
    fs::remove_all(out);
    RunOptions opt;
    opt.out_dir = out;
    opt.duration = 0.05;
    Runner(ParseScenario("model: model/scene.xml\nduration: 0.05\n"
                         "initial: {keyframe: stand}\ndrives: " +
                             std::string(mode) +
                             "\ncontroller:\n  name: test_hold\n  params: "
                             "{joint: left_knee, drive_limits: true}\n",
                         "limits.yaml", SourceDir()),
           opt)
        .Run();
    const Csv c = ReadCsv(out + "/log.csv");
    ASSERT_GT(c.size(), 5u);
    const bool dc = std::string(mode) == "dc_motor";
    for (size_t r = 0; r < c.size(); ++r) {
      EXPECT_EQ(c.At(r, "sig_drive_modeled"), dc ? 1 : 0);
      if (!dc) {
        EXPECT_EQ(c.At(r, "sig_drive_ctrl_max"), 0);
        continue;
      }
      // the RE 40 at 24 V: 7580 rpm (rounded catalogue figure), 24 A
      EXPECT_NEAR(c.At(r, "sig_drive_no_load_speed") / kRpmToRadS, 7580,
                  7580 * kCatalogue);
      EXPECT_LE(c.At(r, "sig_drive_ctrl_max"), 30.2e-3 * 24 + kRoundoff);
      EXPECT_GE(c.At(r, "sig_drive_ctrl_min"), -30.2e-3 * 24 - kRoundoff);
      EXPECT_LT(c.At(r, "sig_drive_ctrl_min"), 0);
      EXPECT_GT(c.At(r, "sig_drive_ctrl_max"), 0);
      // at no load the drive passes just the current of its friction, I0
      EXPECT_NEAR(c.At(r, "sig_drive_ctrl_max_at_no_load"), 30.2e-3 * 0.137,
                  kRoundoff);
      // the speed the view is for is the knee motor's at this step
      EXPECT_NEAR(c.At(r, "sig_drive_speed") / kRpmToRadS,
                  c.At(r, "left_knee_motor_rpm"), kRpmRoundoff);
    }
  }
}

}  // namespace
}  // namespace kubir
