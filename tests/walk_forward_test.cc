// The walk controller: leg IK against MuJoCo's forward kinematics of the
// model, and a short forward walk through the runner (the full scenario is
// `kubir run walk_forward`, docs/WALKING.md).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../controllers/walk/leg_ik.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"
#include "test_util.h"

namespace kubir {
namespace {

// IK round trip: closed form, so only rounding remains [m]
constexpr double kIkTolerance = 1e-9;
// the model's chain against the IK's: same dimensions, so rounding only [m]
constexpr double kFkTolerance = 1e-9;
// short run: start, two steps (ctest stays fast)
constexpr double kShortDuration = 6.0;
// loop-closure bound of the issue (0.1 mm)
constexpr double kMaxLoopGap = 1e-4;
// by 6 s the pelvis has moved over the second footprint: at least 0.1 m
constexpr double kMinForward = 0.10;
// the balance loop's capture-point feedback: from the walk's start (1.3 s)
// the measured COM stays this close to the stabilizer's COM target [m]
// (measured 11.3 mm along and 15.9 mm across; with the feedback's sign
// flipped 20.0 mm and 21.6 mm)
constexpr double kWalkStart = 1.3;  // [s]
constexpr double kComTargetAlong = 0.015, kComTargetAcross = 0.019;
// defaults check: start, lowering and the first step (3 s)
constexpr double kDefaultsDuration = 3.0;

TEST(WalkIk, InverseOfForward) {
  walk::LegDims g;
  for (walk::Side side : walk::kSides) {
    walk::LegAngles q;
    q.yaw = 0.2 * walk::LateralSign(side);
    q.roll = 0.05;
    q.thigh = -0.4;
    q.knee = 0.7;
    q.ankle_pitch = -(q.thigh + q.knee);
    q.ankle_roll = -q.roll;
    Eigen::Vector3d sole;
    Eigen::Matrix3d rot;
    walk::LegForward(g, side, q, &sole, &rot);
    walk::LegAngles r;
    ASSERT_TRUE(walk::LegInverse(g, side, sole, q.yaw, &r));
    EXPECT_NEAR(r.roll, q.roll, kIkTolerance);
    EXPECT_NEAR(r.thigh, q.thigh, kIkTolerance);
    EXPECT_NEAR(r.knee, q.knee, kIkTolerance);
    EXPECT_NEAR(r.ankle_pitch, q.ankle_pitch, kIkTolerance);
  }
}

TEST(WalkIk, MatchesMujocoForwardKinematics) {
  InstallMujocoHandlers();
  ModelPtr m = LoadModel(std::string(KUBIR_TEST_DIR) + "/../model/scene.xml");
  DataPtr d = MakeData(m.get());
  walk::LegDims g;
  const char* names[6] = {"waist_yaw", "waist_roll",  "thigh",
                          "knee",      "ankle_pitch", "ankle_roll"};
  for (walk::Side side : walk::kSides) {
    const std::string pre = std::string(walk::Name(side)) + "_";
    const Eigen::Vector3d target(0.08, walk::LateralSign(side) * 0.13, -0.82);
    walk::LegAngles q;
    ASSERT_TRUE(walk::LegInverse(g, side, target, 0.1, &q));
    const double v[6] = {q.yaw,  q.roll,        q.thigh,
                         q.knee, q.ankle_pitch, q.ankle_roll};
    mj_resetData(m.get(), d.get());
    for (int j = 0; j < 6; ++j) {
      const int id = mj_name2id(m.get(), mjOBJ_JOINT, (pre + names[j]).c_str());
      ASSERT_GE(id, 0);
      d->qpos[m->jnt_qposadr[id]] = v[j];
    }
    mj_kinematics(m.get(), d.get());
    const int site = mj_name2id(m.get(), mjOBJ_SITE, (pre + "sole").c_str());
    const int pelvis = mj_name2id(m.get(), mjOBJ_BODY, "pelvis");
    for (int k = 0; k < 3; ++k) {
      // pelvis is unrotated at qpos0: world offset = pelvis frame offset
      const double rel = d->site_xpos[3 * site + k] - d->xpos[3 * pelvis + k];
      EXPECT_NEAR(rel, target[k], kFkTolerance) << pre << " axis " << k;
    }
  }
}

TEST(WalkForward, ShortWalkThroughRunner) {
  InstallMujocoHandlers();
  ClearMujocoWarnings();
  Scenario sc = LoadScenario(ResolveScenarioPath("walk_forward_ideal"));
  RunOptions opt;
  // its own folder: walk_scenarios_test writes walk_test_out/walk_forward
  opt.out_dir = std::string(KUBIR_BINARY_DIR) +
                "/walk_test_out/walk_forward_short_runner";
  opt.duration = kShortDuration;
  Runner runner(sc, opt);
  RunSummary s = runner.Run();
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_LT(s.max_loop_gap, kMaxLoopGap);
  EXPECT_GT(s.distance_forward, kMinForward);
  const kubir::testing::Csv log =
      kubir::testing::ReadCsv(opt.out_dir + "/log.csv");
  double along = 0, across = 0;
  for (size_t r = 0; r < log.size(); ++r) {
    if (log.At(r, "time") < kWalkStart) continue;
    along = std::max(
        along, std::fabs(log.At(r, "com_x") - log.At(r, "sig_com_target_x")));
    across = std::max(
        across, std::fabs(log.At(r, "com_y") - log.At(r, "sig_com_target_y")));
  }
  EXPECT_LT(along, kComTargetAlong);
  EXPECT_LT(across, kComTargetAcross);
}

using kubir::testing::ReadFile;

// the published footstep plan's columns (sig_step<i>_*)
bool PlannedStepColumn(const std::string& name) {
  return name.rfind("sig_step", 0) == 0 && name.size() > 9 &&
         std::isdigit(static_cast<unsigned char>(name[8])) && name[9] == '_';
}

// a log.csv's text without the footstep plan's columns
std::string WithoutPlannedSteps(const std::string& text) {
  std::stringstream in(text), out;
  std::string line;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    bool first_line = keep.empty(), sep = false;
    for (size_t i = 0; std::getline(cells, cell, ','); ++i) {
      if (first_line) keep.push_back(!PlannedStepColumn(cell));
      if (i < keep.size() && !keep[i]) continue;
      out << (sep ? "," : "") << cell;
      sep = true;
    }
    out << "\n";
  }
  return out.str();
}

// A walk scenario that sets no parameter gets walk_forward: the plugin's
// defaults are the shipped scenario's values (bit-identical log).
TEST(WalkForward, DefaultsAreWalkForward) {
  InstallMujocoHandlers();
  ClearMujocoWarnings();
  const std::string base = std::string(KUBIR_BINARY_DIR) + "/walk_test_out/";
  Scenario shipped = LoadScenario(ResolveScenarioPath("walk_forward_ideal"));
  Scenario bare = shipped;
  bare.params = Params(shipped.params.origin());
  std::string logs[2];
  int i = 0;
  for (const Scenario* sc : {&shipped, &bare}) {
    RunOptions opt;
    opt.out_dir = base + (i == 0 ? "defaults_shipped" : "defaults_bare");
    opt.duration = kDefaultsDuration;
    Runner runner(*sc, opt);
    const RunSummary s = runner.Run();
    EXPECT_FALSE(s.fell) << s.fall_reason;
    logs[i++] = ReadFile(opt.out_dir + "/log.csv");
  }
  ASSERT_FALSE(logs[0].empty());
  EXPECT_TRUE(logs[0] == logs[1])
      << "the walk plugin's defaults differ from walk_forward_ideal.yaml";
}

// walk_forward's footsteps given as an explicit gait.footsteps list (in the
// start frame) walk the same walk: the list path of the scenario, the
// parser's list of maps and the plan's frame change, checked on the log.
TEST(WalkForward, ExplicitFootstepsAreTheParamsWalk) {
  InstallMujocoHandlers();
  ClearMujocoWarnings();
  const std::string base = std::string(KUBIR_BINARY_DIR) + "/walk_test_out/";
  std::ifstream in(ResolveScenarioPath("walk_forward_ideal"));
  std::stringstream yaml;
  std::string line;
  while (std::getline(in, line)) {
    // the regular walk's parameters give way to the list
    bool regular = false;
    for (const char* k : {"steps:", "step_length:", "step_width:", "turn_deg:"})
      regular |= line.find(std::string("      ") + k) == 0;
    if (regular) continue;
    yaml << line << "\n";
    if (line == "    gait:") {
      yaml << "      footsteps:\n";
      for (int i = 0; i < 11; ++i) {
        const bool right = i % 2 == 0;
        yaml << "        - {side: " << (right ? "right" : "left")
             << ", x: " << 0.2 * std::min(i + 1, 10)
             << ", y: " << (right ? -0.1 : 0.1) << "}\n";
      }
    }
  }
  const std::string file = base + "walk_footsteps.yaml";
  std::ofstream(file) << yaml.str();
  std::string logs[2];
  int i = 0;
  for (const std::string& path :
       {ResolveScenarioPath("walk_forward_ideal"), file}) {
    Scenario sc = LoadScenario(path);
    RunOptions opt;
    opt.out_dir = base + (i == 0 ? "footsteps_params" : "footsteps_list");
    opt.duration = kDefaultsDuration;
    Runner runner(sc, opt);
    const RunSummary s = runner.Run();
    EXPECT_FALSE(s.fell) << s.fall_reason;
    logs[i++] = ReadFile(opt.out_dir + "/log.csv");
  }
  ASSERT_FALSE(logs[0].empty());
  // the plan's own footsteps differ in the last bit (the list's 0.2 i
  // against the parameters' sums of 0.2 m steps) [m]
  constexpr double kPlanRounding = 1e-12;
  EXPECT_TRUE(WithoutPlannedSteps(logs[0]) == WithoutPlannedSteps(logs[1]))
      << "the footstep list walks differently from the step parameters";
  const kubir::testing::Csv a =
      kubir::testing::ReadCsv(base + "footsteps_params/log.csv");
  const kubir::testing::Csv b =
      kubir::testing::ReadCsv(base + "footsteps_list/log.csv");
  ASSERT_EQ(a.size(), b.size());
  for (size_t c = 0; c < a.header.size(); ++c) {
    if (!PlannedStepColumn(a.header[c])) continue;
    for (size_t r = 0; r < a.size(); ++r) {
      ASSERT_NEAR(a.Num(r, int(c)), b.Num(r, int(c)), kPlanRounding)
          << a.header[c] << " row " << r;
    }
  }
}

}  // namespace
}  // namespace kubir
