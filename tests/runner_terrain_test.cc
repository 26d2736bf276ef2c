// Terrain in a run: the scenario's `terrain:` parts are parsed strictly
// (file:line, key, value), the run folder keeps the model that ran as one
// self-contained model.xml (terrain and model_overrides in it: a fresh
// mj_loadXML gives the same numbers), the robot starts standing on the
// ground under its soles, and summary.json's `terrain` says what it met.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "log/log_reader.h"
#include "render/replay.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "runner/terrain_monitor.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"
#include "sim/terrain_geoms.h"
#include "test_util.h"

namespace kubir {
namespace {

namespace fs = std::filesystem;
using kubir::testing::ReadFile;

// MuJoCo 2.2.2's XML writer prints 6 significant digits: model.xml's
// values read back within half a unit of the sixth digit (model.mjb is exact)
constexpr double kXmlRelTol = 5e-6;
// a stand hold on a platform: the feet settle into the contact
// (penetration ~1 mm under the robot's weight)
constexpr double kSettleTol = 0.005;
// eq 5.7 on MuJoCo's own accelerations is the ZMP of the contact forces on
// the plane it is taken on; the contact CoP is taken on each foot's contact
// height, so the two differ by the contacts' depth below that plane (sole on
// a box: ~1 mm, feet at slightly different depths in double support) times
// F_horizontal / F_z (< 0.3 in a walk) [m]
constexpr double kZmpCopOnTerrainTol = 3e-4;

// the monitor's slip is a difference of two sole positions as given [m]
constexpr double kSlipTolerance = 1e-12;

class RunnerTerrain : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
};

std::string Stand(const std::string& rest) {
  return "name: stand_terrain\nduration: 0.2\ninitial:\n  keyframe: stand\n"
         "controller:\n  name: stand\n" +
         rest;
}

std::string ParseError(const std::string& text) {
  try {
    ParseScenario(text, "t.yaml", SourceDir());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(RunnerTerrain, PartsParseAndBadValuesNameFileLineKey) {
  const Scenario s = ParseScenario(
      Stand("terrain:\n  - {type: stairs, start: 0.6, rise: 0.15, run: 0.3, "
            "count: 5, landing: 1.2}\n  - {type: slope, angle_deg: -10, "
            "start: 8}\n  - {type: rough, start: 12, length: 3, height: "
            "0.03}\n  - {type: platform, x: 20, height: 0.1}\n"),
      "t.yaml", SourceDir());
  ASSERT_EQ(s.terrain.parts.size(), 4u);
  EXPECT_EQ(s.terrain.parts[0].kind, TerrainKind::kStairs);
  EXPECT_EQ(s.terrain.parts[0].count, 5);
  EXPECT_EQ(s.terrain.parts[0].line, 8);
  EXPECT_EQ(s.terrain.parts[1].angle_deg, -10);
  EXPECT_EQ(s.terrain.parts[2].level, 0.03);  // defaults to the height
  EXPECT_EQ(s.terrain.parts[3].height, 0.1);
  EXPECT_TRUE(ParseScenario(Stand("terrain: flat\n"), "t.yaml", SourceDir())
                  .terrain.Flat());

  struct Bad {
    const char *yaml, *expect;
  };
  const Bad bad[] = {
      {"terrain: hills\n", "t.yaml:7: 'terrain': 'hills': expected 'flat'"},
      {"terrain: []\n", "'terrain': expected 'flat' or a non-empty list"},
      {"terrain:\n  - {rise: 0.1}\n", "t.yaml:8: 'terrain[0].type': missing"},
      {"terrain:\n  - {type: ramp}\n",
       "t.yaml:8: 'terrain[0].type': 'ramp': expected slope, stairs"},
      {"terrain:\n  - {type: stairs, rise: 0.6}\n",
       "t.yaml:8: 'terrain[0].rise': value 0.6 is outside (0, 0.5]"},
      {"terrain:\n  - {type: stairs, steps: 3}\n",
       "'terrain[0].steps': unknown key (allowed here: type, start, rise"},
      {"terrain:\n  - {type: stairs, count: 2.5}\n",
       "'terrain[0].count': expected an integer"},
      {"terrain:\n  - {type: stairs, up: false, down: true}\n",
       "'terrain[0].down': a descending stair"},
      {"terrain:\n  - {type: slope}\n", "'terrain[0].angle_deg': missing"},
      {"terrain:\n  - {type: slope, angle_deg: 0}\n",
       "'terrain[0].angle_deg': 0 is no slope"},
      {"terrain:\n  - {type: slope, angle_deg: 50}\n",
       "'terrain[0].angle_deg': value 50 is outside [-45, 45]"},
      {"terrain:\n  - {type: rough, height: 0.05, level: 0.01}\n",
       "'terrain[0].level': value 0.01 is below 'height'"},
      {"terrain:\n  - {type: rough, tile: 0.01, length: 100, width: 100}\n",
       "more than 20000 boxes"},
      {"terrain:\n  - {type: platform}\n", "'terrain[0].height': missing"},
      {"terrain:\n  - {type: platform, height: 0.1, width: 2}\n",
       "'terrain[0].width': unknown key"},
      {"terrain:\n  - {type: stairs}\n  - {type: slope, angle_deg: 5, "
       "length: -1}\n",
       "t.yaml:9: 'terrain[1].length': value -1 is outside"},
  };
  for (const Bad& b : bad) {
    const std::string e = ParseError(Stand(b.yaml));
    EXPECT_NE(e.find(b.expect), std::string::npos) << b.yaml << " -> " << e;
  }
}

// every array of `n` values of the two models agree
void ExpectSame(const char* what, const mjtNum* a, const mjtNum* b, int n) {
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(a[i], b[i], kXmlRelTol * std::fabs(a[i]))
        << what << "[" << i << "]";
  }
}

TEST_F(RunnerTerrain, RunFolderKeepsTheModelThatRan) {
  const std::string out = kubir::testing::TestOutDir("runner_terrain", "xml");
  const Scenario sc = ParseScenario(
      Stand("terrain:\n  - {type: platform, x: 0, size_x: 0.8, size_y: 0.8, "
            "height: 0.1}\n  - {type: stairs, start: 1.0}\n"
            "model_overrides:\n  motors:\n    knee: {rating_scale: 1.5, "
            "screw_lead: 0.001}\n    arm: {ctrlrange_scale: 2}\n  "
            "body_mass_scale: 0.9\n"),
      "t.yaml", SourceDir());
  RunOptions opt;
  opt.out_dir = out;
  Runner runner(sc, opt);
  const RunSummary sum = runner.Run();
  ASSERT_FALSE(sum.fell);
  const mjModel* a = runner.model();
  ModelPtr loaded = LoadModel(out + "/model.xml");
  const mjModel* b = loaded.get();
  // the same structure
  ASSERT_EQ(a->nq, b->nq);
  ASSERT_EQ(a->nv, b->nv);
  ASSERT_EQ(a->nu, b->nu);
  ASSERT_EQ(a->nbody, b->nbody);
  ASSERT_EQ(a->ngeom, b->ngeom);
  ASSERT_EQ(a->neq, b->neq);
  ASSERT_EQ(a->nnumericdata, b->nnumericdata);
  ASSERT_EQ(a->nkey, b->nkey);
  EXPECT_EQ(a->opt.timestep, b->opt.timestep);
  // the overridden numbers: masses, inertias, gears, ctrl ranges, the
  // screws' armature, the rated torques (custom numerics), and the terrain
  ExpectSame("body_mass", a->body_mass, b->body_mass, a->nbody);
  ExpectSame("body_inertia", a->body_inertia, b->body_inertia, 3 * a->nbody);
  ExpectSame("actuator_gear", a->actuator_gear, b->actuator_gear, 6 * a->nu);
  ExpectSame("actuator_ctrlrange", a->actuator_ctrlrange, b->actuator_ctrlrange,
             2 * a->nu);
  ExpectSame("dof_armature", a->dof_armature, b->dof_armature, a->nv);
  ExpectSame("numeric_data", a->numeric_data, b->numeric_data, a->nnumericdata);
  ExpectSame("geom_size", a->geom_size, b->geom_size, 3 * a->ngeom);
  ExpectSame("geom_pos", a->geom_pos, b->geom_pos, 3 * a->ngeom);
  ExpectSame("geom_friction", a->geom_friction, b->geom_friction, 3 * a->ngeom);
  ExpectSame("key_qpos", a->key_qpos, b->key_qpos, a->nkey * a->nq);
  ExpectSame("body_subtreemass", a->body_subtreemass, b->body_subtreemass,
             a->nbody);
  EXPECT_EQ(TerrainBoxesFromModel(b).size(), 6u);  // platform, 5 steps
  // model.mjb (mj_saveModel) is the compiled model bit for bit
  mjModel* mjb = mj_loadModel((out + "/model.mjb").c_str(), nullptr);
  ASSERT_NE(mjb, nullptr);
  ModelPtr exact(mjb);
  ASSERT_EQ(exact->nbody, a->nbody);
  for (int i = 0; i < a->nbody; ++i)
    EXPECT_EQ(exact->body_mass[i], a->body_mass[i]);
  for (int i = 0; i < a->nnumericdata; ++i)
    EXPECT_EQ(exact->numeric_data[i], a->numeric_data[i]);
  for (int i = 0; i < 6 * a->nu; ++i)
    EXPECT_EQ(exact->actuator_gear[i], a->actuator_gear[i]);
  // the model differs from the plain scene where the overrides act: the
  // test would catch a model.xml of the unchanged scene
  ModelPtr plain = LoadModel(DefaultModelPath());
  EXPECT_NE(plain->body_mass[1], b->body_mass[1]);

  // kubir render replays the folder with the model that ran
  EXPECT_EQ(render::ReadRunFolder(out).model_mjb, out + "/model.mjb");

  // the robot stood on the 0.1 m platform
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(out + "/summary.json"));
  const nlohmann::json& t = j["terrain"];
  EXPECT_EQ(t["parts"].size(), 2u);
  EXPECT_EQ(t["parts"][0]["type"], "platform");
  EXPECT_EQ(t["boxes"], 6);
  EXPECT_NEAR(t["sole_z_start_m"].get<double>(), 0.1, kSettleTol);
  EXPECT_NEAR(t["height_climbed_m"].get<double>(), 0, kSettleTol);
  EXPECT_EQ(t["non_sole_contact_samples"], 0);
  EXPECT_EQ(t["sole_side_contact_samples"], 0);
  EXPECT_TRUE(t["first_fault"].is_null());
}

// the model ZMP of a walk on a 0.5 m platform is taken on the platform's
// plane, not z = 0: it coincides with the contact CoP as on the floor (on
// z = 0 the walk's COM accelerations moved it by a median 2.3 cm, 17 cm at
// most, from the CoP)
TEST_F(RunnerTerrain, ModelZmpIsOnTheGroundUnderTheFeet) {
  const std::string out =
      kubir::testing::TestOutDir("runner_terrain", "zmp_platform");
  const std::string path = ResolveScenarioPath("walk_forward_ideal");
  const Scenario sc = ParseScenario(
      ReadFile(path) +
          "terrain:\n  - {type: platform, x: 1.0, size_x: 6, size_y: 2, "
          "height: 0.5}\n",
      path, fs::path(path).parent_path().string());
  RunOptions opt;
  opt.out_dir = out;
  opt.duration = 6;  // the start, two weight shifts and two steps
  Runner runner(sc, opt);
  runner.Run();
  const LogTable log = ReadLog(out + "/log.csv");
  const int zx = log.Require("zmp_x"), zy = log.Require("zmp_y");
  const int cx = log.Require("cop_x"), cy = log.Require("cop_y");
  ASSERT_GT(log.rows(), 1000u);
  double worst = 0;
  for (size_t i = 0; i < log.rows(); ++i) {
    const double* r = log.row(i);
    worst = std::max(worst, std::hypot(r[zx] - r[cx], r[zy] - r[cy]));
  }
  EXPECT_LT(worst, kZmpCopOnTerrainTol);
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(out + "/summary.json"));
  EXPECT_FALSE(j["fell"].get<bool>());
  EXPECT_NEAR(j["terrain"]["sole_z_start_m"].get<double>(), 0.5, kSettleTol);
}

TEST_F(RunnerTerrain, ShinOnAStepIsAFault) {
  // a bar through the robot's shins (x 0.06 .. 0.12 m, up to 0.45 m; the
  // shank runs from the ankle at x = 0 to the knee at x = 0.09 m, z = 0.53 m):
  // a non-sole contact with the terrain from the first step
  const std::string out = kubir::testing::TestOutDir("runner_terrain", "shin");
  const Scenario sc = ParseScenario(
      Stand("fall: {stop: false}\nterrain:\n  - {type: platform, x: 0.09, "
            "size_x: 0.06, size_y: 0.8, height: 0.45}\n"),
      "t.yaml", SourceDir());
  RunOptions opt;
  opt.out_dir = out;
  Runner runner(sc, opt);
  runner.Run();
  const nlohmann::json t =
      nlohmann::json::parse(ReadFile(out + "/summary.json"))["terrain"];
  EXPECT_GT(t["non_sole_contact_samples"].get<int>(), 0);
  EXPECT_NE(t["first_fault"].get<std::string>().find("terrain_platform0_0"),
            std::string::npos);
}

// The stance slip is measured from where the sole was when its load came
// on, through the whole stance: a sole sliding 9.8 mm (slope_up's measured
// slip) reads 9.8 mm, and the next stance is measured on its own.
TEST_F(RunnerTerrain, MonitorMeasuresAKnownSlide) {
  ModelPtr m = LoadModel(DefaultModelPath());
  DataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  TerrainMonitor monitor(m.get());
  ASSERT_TRUE(monitor.ok());
  monitor.Start(m.get(), d.get());
  d->ncon = 0;  // no contacts: the faults are not looked at here
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "left_sole");
  ASSERT_GE(site, 0);
  const double x0 = d->site_xpos[3 * site];
  constexpr double kSlide = 0.0098, kBack = 0.003;  // [m]
  constexpr int kSamples = 100;
  BalanceState bal;
  bal.feet[0].force.z() = 2 * kStanceLoadForce;  // the left foot in stance
  bal.feet[1].force.z() = 0;
  double t = 0;
  for (int k = 0; k <= kSamples; ++k, t += 0.01) {
    d->site_xpos[3 * site] = x0 + kSlide * k / kSamples;
    monitor.Sample(m.get(), d.get(), bal, t);
  }
  EXPECT_NEAR(monitor.max_slip(), kSlide, kSlipTolerance);
  // lifted, then a second stance that slides back 3 mm
  bal.feet[0].force.z() = 0;
  monitor.Sample(m.get(), d.get(), bal, t);
  bal.feet[0].force.z() = 2 * kStanceLoadForce;
  const double x1 = d->site_xpos[3 * site];
  for (int k = 0; k <= kSamples; ++k, t += 0.01) {
    d->site_xpos[3 * site] = x1 - kBack * k / kSamples;
    monitor.Sample(m.get(), d.get(), bal, t);
  }
  const std::vector<double> slips = monitor.stance_slips();
  ASSERT_EQ(slips.size(), 2u);
  EXPECT_NEAR(slips[0], kSlide, kSlipTolerance);
  EXPECT_NEAR(slips[1], kBack, kSlipTolerance);
  EXPECT_NEAR(monitor.max_slip(), kSlide, kSlipTolerance);
}

}  // namespace
}  // namespace kubir
