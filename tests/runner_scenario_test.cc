// Scenario files: the shipped ones parse, and each kind of bad file is
// rejected with the file, the key path and the line.
#include <gtest/gtest.h>

#include <string>

#include "runner/scenario.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

// Expects ParseScenario(text) to throw an Error whose message holds every
// one of `parts`.
void ExpectRejected(const std::string& text,
                    std::initializer_list<const char*> parts) {
  try {
    ParseScenario(text, "bad.yaml", SourceDir());
    FAIL() << "accepted:\n" << text;
  } catch (const Error& e) {
    const std::string msg = e.what();
    for (const char* p : parts)
      EXPECT_NE(msg.find(p), std::string::npos)
          << "'" << p << "' not in: " << msg;
  }
}

const char* const kMinimal = "controller: {name: stand}\n";

TEST(RunnerScenario, ShippedStandParses) {
  Scenario s = LoadScenario(ResolveScenarioPath("stand"));
  EXPECT_EQ(s.name, "stand");
  EXPECT_EQ(s.controller, "stand");
  EXPECT_EQ(s.keyframe, "stand");
  EXPECT_EQ(s.model, SourceDir() + "/model/scene.xml");
  EXPECT_DOUBLE_EQ(s.duration, 5.0);
  EXPECT_DOUBLE_EQ(s.log_period, 0.005);
  EXPECT_EQ(s.params.String("keyframe", ""), "stand");
}

TEST(RunnerScenario, ShippedRollSwayParses) {
  Scenario s = LoadScenario(ResolveScenarioPath("roll_sway.yaml"));
  EXPECT_EQ(s.controller, "roll_sway");
  EXPECT_DOUBLE_EQ(s.params.Double("ankle_roll_deg"), 10);
  EXPECT_DOUBLE_EQ(s.params.Double("waist_roll_deg"), -10);
  EXPECT_EQ(s.params.String("support", ""), "left");
}

TEST(RunnerScenario, FullSchemaParses) {
  const std::string text = R"(name: full
description: every key
model: model/scene.xml
timestep: 0.0005
duration: 2
initial: {keyframe: stand, qpos_noise: 0.01}
seed: 18446744073709551615
controller:
  name: stand
  params:
    gains: {kp: 3, kd: [1, 2, 3]}
    mode: fast
disturbances:
  - {type: push, body: trunk, force: [40, 0, 0], torque: [0, 0, 1], start: 1, duration: 0.1}
  - {body: pelvis, force: [0, -20, 0], start: 1.5, duration: 0.2}
terrain: flat
outputs:
  log_period: 0.01
  video: {file: out.mp4, width: 640, height: 480, fps: 25, camera: side, overlay: false}
fall: {pelvis_min_height: 0.4, stop: false}
)";
  Scenario s = ParseScenario(text, "full.yaml", SourceDir() + "/scenarios");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.model, SourceDir() + "/model/scene.xml");  // via the source dir
  EXPECT_DOUBLE_EQ(s.timestep, 0.0005);
  EXPECT_DOUBLE_EQ(s.qpos_noise, 0.01);
  EXPECT_EQ(s.seed, 18446744073709551615ULL);
  EXPECT_DOUBLE_EQ(s.params.Double("gains.kp"), 3);
  EXPECT_EQ(s.params.List("gains.kd", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(s.params.String("mode", ""), "fast");
  ASSERT_EQ(s.pushes.size(), 2u);
  EXPECT_EQ(s.pushes[0].body, "trunk");
  EXPECT_DOUBLE_EQ(s.pushes[0].force[0], 40);
  EXPECT_DOUBLE_EQ(s.pushes[0].torque[2], 1);
  EXPECT_DOUBLE_EQ(s.pushes[1].start, 1.5);
  EXPECT_DOUBLE_EQ(s.log_period, 0.01);
  EXPECT_EQ(s.video.file, "out.mp4");
  EXPECT_EQ(s.video.width, 640);
  EXPECT_FALSE(s.video.overlay);
  EXPECT_DOUBLE_EQ(s.fall_height, 0.4);
  EXPECT_FALSE(s.stop_on_fall);
}

// `impulse` [N s] over `duration` is the force impulse / duration; `point`
// is a body-frame offset from the body's COM
TEST(RunnerScenario, ImpulseAndPointPushes) {
  Scenario s = ParseScenario(
      "controller: {name: stand}\ndisturbances:\n"
      "  - {body: trunk, impulse: [40, -30, 0], point: [0, 0, 0.2], start: 1, "
      "duration: 0.2}\n"
      "  - {body: trunk, force: [0, 10, 0], start: 2, duration: 0.1}\n",
      "imp.yaml", SourceDir());
  ASSERT_EQ(s.pushes.size(), 2u);
  EXPECT_DOUBLE_EQ(s.pushes[0].force[0], 200);
  EXPECT_DOUBLE_EQ(s.pushes[0].force[1], -150);
  EXPECT_DOUBLE_EQ(s.pushes[0].force[2], 0);
  EXPECT_DOUBLE_EQ(s.pushes[0].point[2], 0.2);
  EXPECT_TRUE(s.pushes[1].point.isZero(0));
}

TEST(RunnerScenario, BadImpulsesAndPoints) {
  // both a force and an impulse
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, force: "
      "[1,0,0], impulse: [1,0,0], start: 0, duration: 1}\n",
      {"bad.yaml:3", "'disturbances[0].impulse'", "not both"});
  // neither
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, start: 0, "
      "duration: 1}\n",
      {"bad.yaml:3", "'disturbances[0].force'", "'impulse'"});
  // an impulse whose force over the duration exceeds the force bound
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, impulse: "
      "[0,100,0], start: 0, duration: 0.001}\n",
      {"bad.yaml:3", "'disturbances[0].impulse'", "above 5000 N"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n\n  - {body: trunk, "
      "impulse: [0,2000,0], start: 0, duration: 1}\n",
      {"bad.yaml:4", "'disturbances[0].impulse[1]'", "outside"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, impulse: "
      "[0,1,0], start: 0, duration: 0}\n",
      {"bad.yaml:3", "'disturbances[0].duration'", "outside"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, impulse: "
      "[0,1,0], start: 0}\n",
      {"bad.yaml:3", "'disturbances[0].duration'", "missing"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, impulse: "
      "[0,1,0], point: [0, 3, 0], start: 0, duration: 1}\n",
      {"bad.yaml:3", "'disturbances[0].point[1]'", "outside"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, impulse: "
      "[0,1,0], point: [0, 0], start: 0, duration: 1}\n",
      {"bad.yaml:3", "'disturbances[0].point'", "3 numbers"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, impulse: "
      "[0,x,0], start: 0, duration: 1}\n",
      {"bad.yaml:3", "'disturbances[0].impulse[1]'", "finite number"});
}

TEST(RunnerScenario, DefaultsFromAMinimalFile) {
  Scenario s = ParseScenario(kMinimal, "min.yaml", SourceDir());
  EXPECT_EQ(s.name, "min");
  EXPECT_EQ(s.model, DefaultModelPath());
  EXPECT_EQ(s.timestep, 0);  // the model's
  EXPECT_DOUBLE_EQ(s.log_period, 0.005);
  EXPECT_TRUE(s.pushes.empty());
  EXPECT_TRUE(s.terrain.Flat());
}

TEST(RunnerScenario, UnknownKeysNameFileKeyAndLine) {
  ExpectRejected("controller: {name: stand}\ndurration: 3\n",
                 {"bad.yaml:2", "'durration'", "unknown key"});
  ExpectRejected("controller: {name: stand}\noutputs:\n  video:\n    fsp: 3\n",
                 {"bad.yaml:4", "'outputs.video.fsp'", "unknown key"});
  ExpectRejected("controller: {name: stand, parms: {}}\n",
                 {"bad.yaml:1", "'controller.parms'"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, force: "
      "[1,0,0], start: 0, duration: 1, at: 2}\n",
      {"bad.yaml:3", "'disturbances[0].at'"});
}

TEST(RunnerScenario, ValuesAreRangeChecked) {
  ExpectRejected("controller: {name: stand}\ntimestep: 0.5\n",
                 {"bad.yaml:2", "'timestep'", "outside"});
  ExpectRejected("controller: {name: stand}\nduration: -1\n",
                 {"'duration'", "outside"});
  ExpectRejected("controller: {name: stand}\nduration: 0\n",
                 {"'duration'", "outside"});
  ExpectRejected("controller: {name: stand}\ninitial: {qpos_noise: 1}\n",
                 {"'initial.qpos_noise'"});
  ExpectRejected("controller: {name: stand}\noutputs: {video: {fps: 1000}}\n",
                 {"'outputs.video.fps'"});
  ExpectRejected("controller: {name: stand}\noutputs: {video: {width: 10.5}}\n",
                 {"'outputs.video.width'"});
  ExpectRejected(
      "controller: {name: stand}\nduration: 1\noutputs: {log_period: 2}\n",
      {"bad.yaml:3", "'outputs.log_period'", "longer than the duration"});
  ExpectRejected("controller: {name: stand}\nfall: {pelvis_min_height: 5}\n",
                 {"'fall.pelvis_min_height'"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, force: "
      "[9000,0,0], start: 0, duration: 1}\n",
      {"bad.yaml:3", "'disturbances[0].force[0]'"});
}

TEST(RunnerScenario, BadTypesAndMissingKeys) {
  ExpectRejected("controller: {name: stand}\nduration: abc\n",
                 {"bad.yaml:2", "'duration'", "expected a finite number"});
  ExpectRejected("controller: {name: stand}\nseed: -3\n",
                 {"'seed'", "non-negative integer"});
  ExpectRejected("controller: {name: stand}\nfall: {stop: maybe}\n",
                 {"'fall.stop'", "true or false"});
  ExpectRejected("duration: 1\n", {"'controller'", "missing"});
  ExpectRejected("controller: {params: {}}\n",
                 {"'controller.name'", "missing"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, force: [1, "
      "0], start: 0, duration: 1}\n",
      {"'disturbances[0].force'", "3 numbers"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: trunk, start: 0, "
      "duration: 1}\n",
      {"'disturbances[0].force'", "missing"});
  ExpectRejected("controller: {name: stand}\ndisturbances: {body: trunk}\n",
                 {"'disturbances'", "list"});
  ExpectRejected("controller: {name: stand}\nterrain: stairs\n",
                 {"'terrain'", "expected 'flat' or a list of parts"});
  ExpectRejected("controller: {name: stand}\nmodel: no/such/model.xml\n",
                 {"'model'", "not found"});
  ExpectRejected("- a\n- b\n", {"expected a map"});
  ExpectRejected("controller: {name: stand\n", {"bad.yaml", "not valid YAML"});
}

TEST(RunnerScenario, HostileTextIsRejectedWithItsLine) {
  // a NUL byte would end the C string a value is read from ("5\0" -> 5)
  ExpectRejected(
      std::string("controller: {name: stand}\nduration: 5") + '\0' + "\n",
      {"bad.yaml:2", "NUL byte"});
  ExpectRejected("controller: {name: stand}\nname: caf\xe9\n",
                 {"bad.yaml:2", "not valid UTF-8"});
  ExpectRejected("controller: {name: stand}\nname: \xed\xa0\x80\n",
                 {"bad.yaml:2", "not valid UTF-8"});  // a surrogate
  // hex floats and other strtod extensions are not numbers of a scenario
  ExpectRejected("controller: {name: stand}\nduration: 0x1p1\n",
                 {"bad.yaml:2", "'duration'", "plain decimal"});
  ExpectRejected("controller: {name: stand}\nduration: 1e\n",
                 {"bad.yaml:2", "'duration'"});
  ExpectRejected("controller: {name: stand}\nduration: 1e400\n",
                 {"bad.yaml:2", "'duration'"});
  ExpectRejected("controller: {name: stand}\nduration: {}\n",
                 {"bad.yaml:2", "'duration'", "expected a number"});
  ExpectRejected("controller: {name: stand, params: {kp: {}}}\n",
                 {"bad.yaml:1", "'controller.params.kp'", "no value"});
  // duplicate keys: yaml-cpp keeps both and the first would win
  ExpectRejected(
      "controller: {name: stand}\nduration: 1\nduration: 2\n",
      {"bad.yaml:3", "'duration'", "duplicate key (first at line 2)"});
  ExpectRejected(
      "controller:\n  name: stand\n  params:\n    gains: {kp: 1, kp: 2}\n",
      {"bad.yaml:4", "'controller.params.gains.kp'", "duplicate key"});
  ExpectRejected(
      "controller: {name: stand}\ndisturbances:\n  - {body: a, body: b, "
      "force: [1, 0, 0], start: 0, duration: 1}\n",
      {"bad.yaml:3", "'disturbances[0].body'", "duplicate key"});
  ExpectRejected("controller: {name: stand}\n---\nduration: 2\n",
                 {"bad.yaml:3", "second YAML document"});
  // a stream starting with ',': yaml-cpp 0.7's LoadAll never returns on it
  // (found by fuzz/scenario_fuzz.cc); rejected, and at once
  ExpectRejected(",\n", {"bad.yaml:1", "expected a map of keys"});
  ExpectRejected(", b.name: x\nname: b\n", {"bad.yaml:1"});
  // an alias inside its own anchor: the tree would contain itself, and the
  // checks below would recurse until the stack ran out (found by the fuzzer)
  ExpectRejected("name: x\ncontroller: &c {name: stand, params: {p: *c}}\n",
                 {"bad.yaml:2", "contains itself"});
  ExpectRejected("&BB\n: &B\nB: *BB\n: &B\nB: *BB\n", {"contains itself"});
  // aliases of aliases: a few lines that would be a huge tree
  std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 7; ++i) {
    const std::string p = "a" + std::to_string(i - 1);
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*" + p +
              ", *" + p + ", *" + p + ", *" + p + ", *" + p + ", *" + p +
              ", *" + p + ", *" + p + ", *" + p + ", *" + p + "]\n";
  }
  ExpectRejected(laughs, {"more than 100000 values"});
  // nesting past any scenario's
  ExpectRejected(
      "name: x\nseed: " + std::string(100, '[') + std::string(100, ']') + "\n",
      {"bad.yaml:2", "nested deeper than 64 levels"});
  // controller parameters read through Params are as strict
  Scenario s = ParseScenario(
      "controller:\n  name: stand\n  params: {a: 0x10, b: inf, c: .5, d: "
      "-2e-3}\n",
      "p.yaml", SourceDir());
  EXPECT_THROW(s.params.Double("a"), Error);
  EXPECT_THROW(s.params.Double("b"), Error);
  EXPECT_DOUBLE_EQ(s.params.Double("c"), 0.5);
  EXPECT_DOUBLE_EQ(s.params.Double("d"), -2e-3);
}

TEST(RunnerScenario, ControllerParameterGettersNameTheParameter) {
  Scenario s = ParseScenario(
      "controller:\n  name: stand\n  params:\n    kp: abc\n    n: 2.5\n",
      "p.yaml", SourceDir());
  try {
    s.params.Double("kp");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "p.yaml:4: controller parameter 'controller.params.kp'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(s.params.Int("n", 0), Error);
  EXPECT_THROW(s.params.Double("missing"), Error);
  EXPECT_DOUBLE_EQ(s.params.Double("other", 4.0), 4.0);
  EXPECT_THROW(s.params.Double("n", 0, 0, 1), Error);  // out of range
  // "kp", "n", "missing", "other" were asked for: nothing is unused
  EXPECT_TRUE(s.params.Unused().empty());
}

TEST(RunnerScenario, BareNamesResolveAndUnknownNamesListTheKnownOnes) {
  EXPECT_EQ(ResolveScenarioPath("stand"),
            SourceDir() + "/scenarios/stand.yaml");
  try {
    ResolveScenarioPath("no_such_scenario");
    FAIL();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("known scenarios"), std::string::npos) << msg;
    EXPECT_NE(msg.find("roll_sway"), std::string::npos) << msg;
  }
  EXPECT_THROW(LoadScenario("/no/such/file.yaml"), Error);
}

}  // namespace
}  // namespace kubir
