// Sweep files: axes expanded into points (grid, zip, range, random), dotted
// paths applied to the base scenario, and every bad input one error naming
// the file, the line and the key before anything runs.
#include "sweep/sweep_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "runner/scenario.h"
#include "sim/error.h"
#include "sweep/sweep_run.h"
#include "sweep_test_util.h"

namespace {

using kubir::ParseSweep;
using kubir::Sweep;

const std::string& kDir = kubir::testing::SweepDir();

// the shared parse helpers (sweep_test_util.h) under this suite's names
constexpr auto& Parse = kubir::testing::ParseSweepText;
constexpr auto& ErrorOf = kubir::testing::SweepErrorOf;

kubir::Scenario PointScenario(const Sweep& s, int i) {
  return kubir::ParseScenario(s.points.at(static_cast<size_t>(i)).scenario_yaml,
                              "point", kDir);
}

TEST(SweepFile, GridIsEveryCombinationFirstAxisSlowest) {
  const Sweep s = Parse(
      "base: walk_forward_ideal\n"
      "set: {duration: 2}\n"
      "axes:\n"
      "  - path: controller.params.gait.step_length\n"
      "    values: [0.1, 0.3]\n"
      "  - path: seed\n"
      "    values: [4, 5, 6]\n");
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.mode, "grid");
  EXPECT_EQ(s.axes.size(), 2u);
  for (int i = 0; i < 6; ++i) {
    const kubir::Scenario sc = PointScenario(s, i);
    EXPECT_EQ(sc.duration, 2);
    EXPECT_EQ(sc.name, "walk_forward_ideal");
    EXPECT_EQ(sc.seed, static_cast<std::uint64_t>(4 + i % 3)) << i;
    EXPECT_EQ(sc.params.Double("gait.step_length", 0, 0, 1), i < 3 ? 0.1 : 0.3)
        << i;
    EXPECT_EQ(s.points[static_cast<size_t>(i)].values[1],
              std::to_string(4 + i % 3));
  }
}

TEST(SweepFile, ZipWalksAxesSideBySide) {
  const Sweep s = Parse(
      "base: walk_forward_ideal\n"
      "mode: zip\n"
      "axes:\n"
      "  - path: controller.params.gait.step_length\n"
      "    values: [0.1, 0.3]\n"
      "  - path: seed\n"
      "    values: [7, 8]\n");
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(PointScenario(s, 1).seed, 8u);
  EXPECT_EQ(PointScenario(s, 1).params.Double("gait.step_length", 0, 0, 1),
            0.3);
  const std::string e = ErrorOf(
      "base: walk_forward_ideal\nmode: zip\naxes:\n"
      "  - path: seed\n    values: [1, 2]\n"
      "  - path: duration\n    values: [1, 2, 3]\n");
  EXPECT_NE(e.find("t.yaml:6: 'duration'"), std::string::npos) << e;
  EXPECT_NE(e.find("one length"), std::string::npos) << e;
}

TEST(SweepFile, RangeHitsBothEnds) {
  const Sweep s = Parse(
      "base: walk_forward_ideal\naxes:\n"
      "  - path: controller.params.gait.step_length\n"
      "    range: {start: 0.1, stop: 0.3, count: 5}\n");
  ASSERT_EQ(s.points.size(), 5u);
  EXPECT_EQ(s.points[0].values[0], "0.1");
  EXPECT_EQ(s.points[4].values[0], "0.3");
  EXPECT_EQ(s.points[2].values[0], "0.2");
}

TEST(SweepFile, RandomDrawsAreSeededAndInRange) {
  const std::string text =
      "base: walk_forward_ideal\naxes:\n"
      "  - path: controller.params.gait.step_length\n"
      "    random: {min: 0.1, max: 0.2, count: 20, seed: 3}\n"
      "  - path: seed\n"
      "    random: {min: 0, max: 4, count: 10}\n";
  const Sweep a = Parse(text), b = Parse(text);
  ASSERT_EQ(a.points.size(), 200u);
  std::set<std::string> lengths, seeds;
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].scenario_yaml, b.points[i].scenario_yaml);
    const double v = std::stod(a.points[i].values[0]);
    EXPECT_GE(v, 0.1);
    EXPECT_LE(v, 0.2);
    lengths.insert(a.points[i].values[0]);
    // `seed` is an integer in the base: whole-number draws
    const std::string& sd = a.points[i].values[1];
    EXPECT_EQ(sd.find_first_not_of("01234"), std::string::npos) << sd;
    seeds.insert(sd);
  }
  EXPECT_EQ(lengths.size(), 20u);  // distinct draws
  EXPECT_GE(seeds.size(), 3u);     // not one value repeated
  const Sweep c = Parse(
      "base: walk_forward_ideal\naxes:\n"
      "  - path: controller.params.gait.step_length\n"
      "    random: {min: 0.1, max: 0.2, count: 20, seed: 4}\n");
  EXPECT_NE(c.points[0].values[0], a.points[0].values[0]);
}

TEST(SweepFile, ListsAndIndicesIntoDisturbances) {
  const Sweep s = Parse(
      "base: walk_push_ideal\naxes:\n"
      "  - path: disturbances[0].force\n"
      "    values: [[0, 40, 0], [0, -80, 0]]\n"
      "  - path: disturbances[0].start\n"
      "    values: [11.9]\n");
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1].values[0], "[0, -80, 0]");
  const kubir::Scenario sc = PointScenario(s, 1);
  ASSERT_EQ(sc.pushes.size(), 1u);
  EXPECT_EQ(sc.pushes[0].force.y(), -80);
  EXPECT_EQ(sc.pushes[0].start, 11.9);
  const Sweep one = Parse(
      "base: walk_push_ideal\naxes:\n"
      "  - path: disturbances[0].force[1]\n    values: [25]\n");
  EXPECT_EQ(PointScenario(one, 0).pushes[0].force.y(), 25);
}

struct BadCase {
  const char* what;
  const char* text;
  const char* expect;  // in the message
};

TEST(SweepFile, BadInputIsOneErrorWithFileAndLine) {
  const BadCase cases[] = {
      {"unknown top key", "base: walk_forward_ideal\naxis: []\n",
       "t.yaml:2: 'axis': unknown key"},
      {"unknown axis key",
       "base: walk_forward_ideal\naxes:\n  - path: seed\n    valuez: [1]\n",
       "t.yaml:4: 'axes[0].valuez': unknown key"},
      {"path not in the scenario",
       "base: walk_forward_ideal\naxes:\n"
       "  - path: controller.params.gait.step_lenght\n    values: [0.2]\n",
       "t.yaml:3: 'controller.params.gait.step_lenght': not in the base"},
      {"index beyond the list",
       "base: walk_push_ideal\naxes:\n"
       "  - path: disturbances[1].start\n    values: [1]\n",
       "t.yaml:3: 'disturbances[1].start'"},
      {"bad path syntax",
       "base: walk_forward_ideal\naxes:\n  - path: gait..x\n    values: [1]\n",
       "empty key"},
      {"number given text",
       "base: walk_forward_ideal\naxes:\n"
       "  - path: controller.params.gait.step_length\n"
       "    values: [0.2, long]\n",
       "t.yaml:4: 'controller.params.gait.step_length': value 'long' is text"},
      {"bool given a number",
       "base: walk_forward_ideal\naxes:\n"
       "  - path: controller.params.balance.enabled\n    values: [1]\n",
       "value '1' is a number, the base scenario has true/false"},
      {"list of the wrong length",
       "base: walk_push_ideal\naxes:\n"
       "  - path: disturbances[0].force\n    values: [[0, 60]]\n",
       "has 2 entries, the base scenario's has 3"},
      {"a map swept whole",
       "base: walk_forward_ideal\naxes:\n"
       "  - path: controller.params.gait\n    values: [1]\n",
       "is a map in the base scenario"},
      {"empty axis",
       "base: walk_forward_ideal\naxes:\n  - path: seed\n    values: []\n",
       "t.yaml:4: 'axes[0].values': empty"},
      {"zero count",
       "base: walk_forward_ideal\naxes:\n  - path: duration\n"
       "    range: {start: 1, stop: 2, count: 0}\n",
       "'axes[0].range.count': value 0 is outside"},
      {"no axes", "base: walk_forward_ideal\naxes: []\n", "'axes': required"},
      {"no base", "axes:\n  - path: seed\n    values: [1]\n", "'base'"},
      {"unknown base", "base: no_such_scenario\naxes: []\n",
       "no_such_scenario"},
      {"two sources",
       "base: walk_forward_ideal\naxes:\n  - path: seed\n    values: [1]\n"
       "    range: {start: 1, stop: 2, count: 2}\n",
       "exactly one of values, range, random"},
      {"a point the scenario refuses",
       "base: walk_forward_ideal\naxes:\n  - path: duration\n    values: [2, "
       "-1]\n",
       "point 1 (duration = -1)"},
      {"seed not whole",
       "base: walk_forward_ideal\naxes:\n  - path: seed\n    values: [1.5]\n",
       "'seed'"},
      {"a second document",
       "base: walk_forward_ideal\naxes:\n  - path: seed\n    values: [1]\n"
       "---\nbase: stand\n",
       "t.yaml:6: a second YAML document: a sweep file holds one"},
      {"not UTF-8", "base: walk_forward_ideal\nname: \xff\n",
       "t.yaml:2: not valid UTF-8"},
      // issue 26: text that would split a line of a job script or a table
      {"a line break in the name",
       "base: walk_forward_ideal\nname: \"a\\nb\"\naxes:\n  - path: seed\n"
       "    values: [1]\n",
       "t.yaml:2: 'name': holds a control character"},
      {"a tab in the name",
       "base: walk_forward_ideal\nname: \"a\\tb\"\naxes:\n  - path: seed\n"
       "    values: [1]\n",
       "t.yaml:2: 'name': holds a control character"},
      {"a NUL escape in the name",
       "base: walk_forward_ideal\nname: \"ab\\0cd\"\naxes:\n  - path: seed\n"
       "    values: [1]\n",
       "t.yaml:2: the value 'ab\\0...' holds a NUL character"},
      {"a NUL escape in a value",
       "base: walk_forward_ideal\naxes:\n  - path: name\n"
       "    values: [\"x\\x00y\"]\n",
       "t.yaml:4: the value 'x\\0...' holds a NUL character"},
      {"an axis inside another",
       "base: walk_push_ideal\naxes:\n  - path: disturbances[0].force\n"
       "    values: [[0, 60, 0]]\n  - path: disturbances[0].force[1]\n"
       "    values: [10, 20]\n",
       "t.yaml:5: 'disturbances[0].force[1]': overlaps the axis "
       "'disturbances[0].force' (line 3)"},
      {"an axis around another",
       "base: walk_push_ideal\naxes:\n  - path: disturbances[0].force[1]\n"
       "    values: [10, 20]\n  - path: disturbances[0].force\n"
       "    values: [[0, 60, 0]]\n",
       "t.yaml:5: 'disturbances[0].force': overlaps the axis "
       "'disturbances[0].force[1]' (line 3)"},
  };
  for (const BadCase& c : cases) {
    const std::string e = ErrorOf(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos)
        << c.what << ": got '" << e << "'";
    EXPECT_EQ(e.find('\n'), std::string::npos) << c.what << ": " << e;
  }
}

// neighbours that share a prefix of text but not of path are two axes
TEST(SweepFile, AxesWithACommonTextPrefixAreNotOverlapping) {
  const Sweep s = Parse(
      "base: walk_push_ideal\naxes:\n  - path: disturbances[0].force[1]\n"
      "    values: [10, 20]\n  - path: disturbances[0].force[0]\n"
      "    values: [0, 5]\n");
  EXPECT_EQ(s.points.size(), 4u);
}

// model_mjb: false keeps each point's model.mjb out of its folder, and
// out of the disk space a sweep is checked for
TEST(SweepFile, ModelMjbIsOptionalAndTheDiskIsChecked) {
  const std::string axes =
      "base: stand\nset: {duration: 0.5}\naxes:\n  - path: seed\n"
      "    values: [1, 2, 3]\n";
  const Sweep with = Parse(axes);
  const Sweep without = Parse("model_mjb: false\n" + axes);
  EXPECT_GT(with.model_bytes, 1000000);  // the 25-DOF scene: some 2 MB
  EXPECT_EQ(without.model_bytes, 0);
  EXPECT_EQ(kubir::ParseScenario(without.points[0].scenario_yaml, "p", kDir)
                .model_mjb,
            false);
  EXPECT_TRUE(PointScenario(with, 0).model_mjb);
  const std::vector<int> all = {0, 1, 2};
  EXPECT_DOUBLE_EQ(kubir::SweepBytesNeeded(with, all) -
                       kubir::SweepBytesNeeded(without, all),
                   3.0 * static_cast<double>(with.model_bytes));
  EXPECT_NE(ErrorOf("model_mjb: no\n" + axes)
                .find("t.yaml:1: 'model_mjb': expected true or false"),
            std::string::npos);
  // a sweep that cannot fit: refused with both numbers
  Sweep huge = with;
  for (kubir::SweepPoint& p : huge.points) p.log_rows = 1e15;
  try {
    kubir::CheckDiskSpace(huge, all, kDir);
    FAIL() << "a sweep of petabytes fitted";
  } catch (const kubir::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("3 points need about"), std::string::npos) << msg;
    EXPECT_NE(msg.find("GB free"), std::string::npos) << msg;
    EXPECT_NE(msg.find("model_mjb: false"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(kubir::CheckDiskSpace(without, all, kDir));
}

TEST(SweepFile, PathGrammar) {
  const auto segs = kubir::ParsePath("disturbances[0].force[2]");
  ASSERT_EQ(segs.size(), 4u);
  EXPECT_EQ(segs[0].key, "disturbances");
  EXPECT_EQ(segs[1].index, 0);
  EXPECT_EQ(segs[2].key, "force");
  EXPECT_EQ(segs[3].index, 2);
  for (const char* bad : {"", "a.", "[0]", "a[x]", "a[0]b", "a[", "a b"})
    EXPECT_THROW(kubir::ParsePath(bad), kubir::Error) << bad;
}

TEST(SweepFile, ShippedQuickSweepHasFourPoints) {
  const Sweep s = kubir::LoadSweep(kDir + "/quick.yaml");
  ASSERT_EQ(s.points.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(PointScenario(s, i).duration, 2);
}

// the point counts docs/SWEEPS.md gives for the shipped study sweeps
TEST(SweepFile, ShippedStudySweepsExpandToTheirDocumentedPoints) {
  const Sweep push = kubir::LoadSweep(kDir + "/push_map.yaml");
  EXPECT_EQ(push.points.size(), 20u);
  EXPECT_EQ(push.axes.size(), 2u);
  const kubir::Scenario p7 = PointScenario(push, 7);  // -60 N at 12.1 s
  ASSERT_EQ(p7.pushes.size(), 1u);
  EXPECT_EQ(p7.pushes[0].force[1], -60);
  EXPECT_EQ(p7.pushes[0].start, 12.1);

  const Sweep step = kubir::LoadSweep(kDir + "/design_step.yaml");
  EXPECT_EQ(step.points.size(), 16u);
  const kubir::Scenario s5 = PointScenario(step, 5);  // 0.2 m, 0.5 s
  EXPECT_EQ(s5.params.Double("gait.step_length", 0, 0, 1), 0.2);
  EXPECT_EQ(s5.params.Double("gait.single_support_time", 0, 0, 10), 0.5);
  EXPECT_EQ(s5.params.Int("gait.steps", 0), 6);

  const Sweep lead = kubir::LoadSweep(kDir + "/screw_lead.yaml");
  ASSERT_EQ(lead.points.size(), 3u);
  const double leads[] = {0.001, 0.002, 0.004};
  for (int i = 0; i < 3; ++i) {
    const kubir::Scenario sc = PointScenario(lead, i);
    ASSERT_EQ(sc.overrides.motors.size(), 1u);
    EXPECT_EQ(sc.overrides.motors[0].group, "screw");
    EXPECT_EQ(sc.overrides.motors[0].screw_lead, leads[i]);
  }
}

// the design study's sweeps over the leg-pitch drives (issue 28,
// docs/CAPABILITIES.md): each point's drives as the file says
TEST(SweepFile, ShippedDriveSweepsSetTheLegPitchDrives) {
  const Sweep lead = kubir::LoadSweep(kDir + "/drive_lead.yaml");
  ASSERT_EQ(lead.points.size(), 9u);
  const kubir::Scenario l8 = PointScenario(lead, 5);
  EXPECT_EQ(l8.drives.mode, kubir::DriveMode::kDcMotor);
  ASSERT_EQ(l8.drives.overrides.size(), 1u);
  EXPECT_EQ(l8.drives.overrides[0].group, "screw");
  EXPECT_EQ(l8.drives.overrides[0].screw_lead, 0.008);
  EXPECT_EQ(l8.params.Int("gait.steps", 0), 8);

  const Sweep gear = kubir::LoadSweep(kDir + "/drive_gearhead.yaml");
  ASSERT_EQ(gear.points.size(), 5u);
  EXPECT_EQ(PointScenario(gear, 2).drives.overrides[0].gearhead, 3.7);

  // zip: one supply factor a point, the three joint kinds together
  const Sweep volt = kubir::LoadSweep(kDir + "/drive_voltage.yaml");
  ASSERT_EQ(volt.points.size(), 4u);
  const kubir::Scenario v3 = PointScenario(volt, 3);
  ASSERT_EQ(v3.drives.overrides.size(), 3u);
  for (const kubir::DriveOverride& o : v3.drives.overrides)
    EXPECT_EQ(o.supply_voltage, o.group == "thigh" ? 30 : 48) << o.group;

  // zip: a catalogue motor a point, at its nominal voltage
  const Sweep motor = kubir::LoadSweep(kDir + "/drive_motor.yaml");
  ASSERT_EQ(motor.points.size(), 6u);
  const kubir::Scenario m2 = PointScenario(motor, 2);
  ASSERT_EQ(m2.drives.overrides.size(), 2u);
  for (const kubir::DriveOverride& o : m2.drives.overrides) {
    EXPECT_EQ(o.motor, "RE50_578296") << o.group;
    EXPECT_EQ(o.supply_voltage, 24) << o.group;
    EXPECT_EQ(o.current_limit, 42.1) << o.group;
  }

  // zip: a (motor, lead) a point, 4 motors x 5 leads, the lead on the six
  // screws (per group) and the motor on the knees and ankles
  const Sweep lm = kubir::LoadSweep(kDir + "/drive_lead_motor.yaml");
  ASSERT_EQ(lm.points.size(), 20u);
  const kubir::Scenario p13 = PointScenario(lm, 13);  // RE 50 24 V, 8 mm
  ASSERT_EQ(p13.drives.overrides.size(), 3u);
  for (const kubir::DriveOverride& o : p13.drives.overrides) {
    EXPECT_EQ(o.screw_lead, 0.008) << o.group;
    if (o.group == "thigh") continue;  // keeps its RE 35
    EXPECT_EQ(o.motor, "RE50_578296") << o.group;
    EXPECT_EQ(o.supply_voltage, 24) << o.group;
    EXPECT_EQ(o.current_limit, 42.1) << o.group;
  }
}

// model_overrides keys have documented defaults: a sweep reaches them
// without the base writing them; their groups are checked against the model
// before anything runs
TEST(SweepFile, ModelOverridesNeedNotBeInTheBase) {
  const Sweep s = Parse(
      "base: walk_forward_ideal\n"
      "set: {model_overrides.body_mass_scale: 0.9}\n"
      "axes:\n"
      "  - path: model_overrides.motors.knee.rating_scale\n"
      "    values: [1, 2]\n");
  ASSERT_EQ(s.points.size(), 2u);
  const kubir::Scenario sc = PointScenario(s, 1);
  EXPECT_EQ(sc.overrides.body_mass_scale, 0.9);
  ASSERT_EQ(sc.overrides.motors.size(), 1u);
  EXPECT_EQ(sc.overrides.motors[0].rating_scale, 2);

  const std::string group = ErrorOf(
      "base: walk_forward_ideal\naxes:\n"
      "  - path: model_overrides.motors.kne.rating_scale\n"
      "    values: [2]\n");
  EXPECT_NE(group.find("point 0"), std::string::npos) << group;
  EXPECT_NE(group.find("no actuator group 'kne'"), std::string::npos) << group;
  const std::string field = ErrorOf(
      "base: walk_forward_ideal\naxes:\n"
      "  - path: model_overrides.motors.knee.lead\n"
      "    values: [0.001]\n");
  EXPECT_NE(field.find("'model_overrides.motors.knee.lead': unknown key"),
            std::string::npos)
      << field;
  const std::string type = ErrorOf(
      "base: walk_forward_ideal\naxes:\n"
      "  - path: model_overrides.body_mass_scale\n"
      "    values: [heavy]\n");
  EXPECT_NE(type.find("t.yaml:4: 'model_overrides.body_mass_scale': value "
                      "'heavy' is text"),
            std::string::npos)
      << type;
  // not a leaf of model_overrides: the ordinary rule (written in the base)
  const std::string map = ErrorOf(
      "base: walk_forward_ideal\naxes:\n"
      "  - path: model_overrides.motors\n    values: [1]\n");
  EXPECT_NE(map.find("not in the base"), std::string::npos) << map;
}

// drive_overrides keys have the model's drive as their default: a design
// study sweeps them from a base that writes none (walk_forward, ideal
// drives), the drives set to dc_motor; a motor is a name, the rest numbers
TEST(SweepFile, DriveOverridesNeedNotBeInTheBase) {
  const Sweep s = Parse(
      "base: walk_forward_ideal\n"
      "set: {drives: dc_motor, drive_overrides.knee.supply_voltage: 36}\n"
      "axes:\n"
      "  - path: drive_overrides.knee.motor\n"
      "    values: [RE40_148867, RE40_148877]\n"
      "  - path: drive_overrides.knee.screw_lead\n"
      "    values: [0.002, 0.004]\n"
      "  - path: drive_overrides.knee.motor_constants.nominal_torque\n"
      "    values: [0.2]\n");
  ASSERT_EQ(s.points.size(), 4u);
  const kubir::Scenario sc = PointScenario(s, 3);
  EXPECT_EQ(sc.drives.mode, kubir::DriveMode::kDcMotor);
  ASSERT_EQ(sc.drives.overrides.size(), 1u);
  const kubir::DriveOverride& o = sc.drives.overrides[0];
  EXPECT_EQ(o.group, "knee");
  EXPECT_EQ(o.motor, "RE40_148877");
  EXPECT_EQ(o.screw_lead, 0.004);
  EXPECT_EQ(o.supply_voltage, 36);
  EXPECT_EQ(o.constants.nominal_torque, 0.2);

  // the base's ideal drives kept: the scenario parser refuses the point
  const std::string ideal = ErrorOf(
      "base: walk_forward_ideal\naxes:\n"
      "  - path: drive_overrides.knee.screw_lead\n    values: [0.004]\n");
  EXPECT_NE(ideal.find("point 0"), std::string::npos) << ideal;
  EXPECT_NE(ideal.find("'drive_overrides': the ideal drives have no motor"),
            std::string::npos)
      << ideal;
  // a key no drive has: the scenario parser's error
  const std::string key = ErrorOf(
      "base: walk_forward_ideal\nset: {drives: dc_motor}\naxes:\n"
      "  - path: drive_overrides.knee.lead\n    values: [0.004]\n");
  EXPECT_NE(key.find("'drive_overrides.knee.lead': unknown key"),
            std::string::npos)
      << key;
  // a number where the motor's name goes
  const std::string motor = ErrorOf(
      "base: walk_forward_ideal\nset: {drives: dc_motor}\naxes:\n"
      "  - path: drive_overrides.knee.motor\n    values: [[1, 2]]\n");
  EXPECT_NE(motor.find("t.yaml:5: 'drive_overrides.knee.motor': value '[1, "
                       "2]' is a list, the base scenario has text"),
            std::string::npos)
      << motor;
}

// drive_overrides a sweep sets are set up on the model before anything
// runs: an unknown motor, or a no-load speed that disagrees with the speed
// constant, is the sweep's error naming the point and its value
TEST(SweepFile, DriveOverridesAreCheckedBeforeAnythingRuns) {
  const std::string dir =
      std::string(KUBIR_BINARY_DIR) + "/sweep_file_test_drives";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/base.yaml")
      << "name: base\nmodel: model/scene.xml\nduration: 0.1\n"
         "initial: {keyframe: stand}\ncontroller: {name: stand}\n"
         "drive_overrides:\n  knee: {motor: RE40_148867}\n"
         "  thigh:\n    motor_constants: {speed_constant: 480, "
         "no_load_speed: 7180}\n";
  const auto parse = [&](const std::string& path, const std::string& values) {
    return ParseSweep("base: base.yaml\naxes:\n  - path: " + path +
                          "\n    values: " + values + "\n",
                      "t.yaml", dir);
  };
  // agreeing values parse: one point each
  EXPECT_EQ(parse("drive_overrides.knee.motor", "[RE40_148877, RE40_148867]")
                .points.size(),
            2u);
  const auto error = [&](const std::string& path, const std::string& values) {
    try {
      parse(path, values);
    } catch (const kubir::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string motor =
      error("drive_overrides.knee.motor", "[RE40_148877, RE99]");
  EXPECT_NE(motor.find("point 1 (drive_overrides.knee.motor = RE99)"),
            std::string::npos)
      << motor;
  EXPECT_NE(motor.find("'drive_overrides.knee.motor': unknown motor 'RE99'"),
            std::string::npos)
      << motor;
  // kn 480 rpm/V at the nominal 15 V gives ~7180 rpm, not 9000
  const std::string n0 =
      error("drive_overrides.thigh.motor_constants.no_load_speed", "[9000]");
  EXPECT_NE(n0.find("'drive_overrides.thigh.motor_constants.no_load_speed': "
                    "9000 rpm for actuator 'left_thigh' disagrees"),
            std::string::npos)
      << n0;
}

}  // namespace
