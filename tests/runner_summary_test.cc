// summary.json says what log.csv holds: every figure of a walking run is
// recomputed from the log (samples, single-support time, ZMP-inside
// fraction, loop gap, joint peaks, distance), and a fall by a non-foot
// contact is caught while foot contacts are not falls.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"
#include "test_util.h"

namespace kubir {
namespace {

namespace fs = std::filesystem;
using kubir::testing::Csv;
using kubir::testing::ReadCsv;
using kubir::testing::ReadFile;
using kubir::testing::TestOutDir;

// the tests' folders: <build>/runner_summary_out/<test>
constexpr char kOut[] = "runner_summary_out";

// the ZMP counts as inside at this margin (scenarios/README.md: 1 cm)
constexpr double kZmpInsideMargin = 0.01;
// a sum of a few thousand sample periods, against the runner's product
constexpr double kTimeRoundoff = 1e-9;
// |ctrl force| / rated through the gear, against the runner's own division
constexpr double kRatioRoundoff = 1e-12;
// the end state is one log period after the last row: the pelvis moves at
// most this fast while walking [m/s]
constexpr double kMaxPelvisSpeed = 2.0;
// a walking run long enough for several single-support phases [s]
constexpr double kWalkSeconds = 4.0;

// a run of the MJCF text `xml`, written as <name>.xml into a fresh folder,
// for `duration` seconds with the test_hold plugin and its `params` (YAML
// flow map); the run's folder is <folder>/run
struct TinyRun {
  std::string folder;
  RunSummary summary;
};
TinyRun RunTinyModel(const std::string& name, const char* xml,
                     const std::string& duration, const std::string& params) {
  TinyRun r;
  r.folder = TestOutDir(kOut, name);
  fs::create_directories(r.folder);
  std::ofstream(r.folder + "/" + name + ".xml") << xml;
  const Scenario sc = ParseScenario(
      "model: " + name + ".xml\nduration: " + duration +
          "\ncontroller:\n  name: test_hold\n  params: " + params + "\n",
      name + ".yaml", r.folder);
  RunOptions opt;
  opt.out_dir = r.folder + "/run";
  Runner runner(sc, opt);
  r.summary = runner.Run();
  return r;
}

class RunnerSummary : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
};

TEST_F(RunnerSummary, EveryFigureIsRecomputedFromTheLog) {
  const std::string out = TestOutDir(kOut, "walk_forward_4s");
  const Scenario sc = LoadScenario(ResolveScenarioPath("walk_forward_ideal"));
  RunOptions opt;
  opt.out_dir = out;
  opt.duration = kWalkSeconds;
  Runner runner(sc, opt);
  const RunSummary s = runner.Run();
  ASSERT_FALSE(s.fell) << s.fall_reason;
  const mjModel* m = runner.model();
  const Csv csv = ReadCsv(out + "/log.csv");
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(out + "/summary.json"));
  const double dt = j["timestep"];
  const std::int64_t log_every = std::llround(sc.log_period / dt);

  EXPECT_EQ(j["samples"], csv.size());
  EXPECT_EQ(j["steps"], std::llround(kWalkSeconds / dt));
  EXPECT_NEAR(j["sim_time"].get<double>(), kWalkSeconds, kTimeRoundoff);
  EXPECT_EQ(j["fell"], false);

  // balance statistics over the single-support samples
  std::int64_t single = 0, inside = 0, doubles = 0;
  double gap = 0;
  for (size_t r = 0; r < csv.size(); ++r) {
    const int feet = static_cast<int>(csv.At(r, "left_contact") +
                                      csv.At(r, "right_contact"));
    doubles += feet == 2;
    if (feet == 1) {
      ++single;
      inside += csv.At(r, "zmp_margin") >= kZmpInsideMargin;
    }
    gap = std::max(gap, csv.At(r, "max_loop_gap"));
  }
  ASSERT_GT(single, 0);   // the run walks: single support happens
  ASSERT_GT(doubles, 0);  // and double support, which must not count
  EXPECT_NEAR(j["single_support_time_s"].get<double>(), single * log_every * dt,
              kTimeRoundoff);
  EXPECT_EQ(j["zmp_inside_fraction"].get<double>(),
            static_cast<double>(inside) / single);
  EXPECT_EQ(j["max_loop_gap_m"].get<double>(), gap);

  // joint peaks: |J_tau|, and |motor| / rated (logged for linkage joints,
  // through the gear for direct ones)
  ASSERT_EQ(j["joints"].size(), static_cast<size_t>(m->nu));
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = mj_id2name(m, mjOBJ_ACTUATOR, a);
    SCOPED_TRACE(name);
    const bool linkage = std::find(csv.header.begin(), csv.header.end(),
                                   name + "_rated_ratio") != csv.header.end();
    const int rid =
        mj_name2id(m, mjOBJ_NUMERIC, ("rated_torque/" + name).c_str());
    const double rated = rid >= 0 ? m->numeric_data[m->numeric_adr[rid]] : 0.0;
    double peak_tau = 0, peak_ratio = 0;
    for (size_t r = 0; r < csv.size(); ++r) {
      const double tau = csv.At(r, name + "_tau");
      peak_tau = std::max(peak_tau, std::fabs(tau));
      if (linkage) {
        peak_ratio = std::max(peak_ratio, csv.At(r, name + "_rated_ratio"));
      } else if (rated > 0) {
        peak_ratio = std::max(peak_ratio,
                              std::fabs(tau / m->actuator_gear[6 * a]) / rated);
      }
    }
    const nlohmann::json& jj = j["joints"][name];
    if (linkage) {
      // the 95th percentile (nearest rank; the runner's histogram gives its
      // bin's upper edge) and the share above rated, of the logged ratios
      std::vector<double> ratio;
      for (size_t r = 0; r < csv.size(); ++r)
        ratio.push_back(csv.At(r, name + "_rated_ratio"));
      std::sort(ratio.begin(), ratio.end());
      const double p95 = ratio[(95 * ratio.size() + 99) / 100 - 1];
      EXPECT_LE(p95, jj["p95_rated_ratio"].get<double>() + kRatioRoundoff);
      EXPECT_LE(jj["p95_rated_ratio"].get<double>(),
                p95 + kRatioBin + kRatioRoundoff);
      const double over =
          static_cast<double>(std::count_if(ratio.begin(), ratio.end(),
                                            [](double v) { return v > 1; })) /
          static_cast<double>(ratio.size());
      EXPECT_EQ(jj["over_rated_fraction"].get<double>(), over);
    }
    EXPECT_EQ(jj["peak_torque_nm"].get<double>(), peak_tau);
    EXPECT_NEAR(jj["peak_rated_ratio"].get<double>(), peak_ratio,
                kRatioRoundoff * std::max(1.0, peak_ratio));
  }

  // pelvis x, end minus start; the end state is one period past the last row
  const double logged = csv.At(csv.size() - 1, "qpos_0") - csv.At(0, "qpos_0");
  EXPECT_GT(logged, 0.1);  // it walked forward
  EXPECT_NEAR(j["distance_forward_m"].get<double>(), logged,
              kMaxPelvisSpeed * sc.log_period);
}

// A rig with feet resting on the floor from the start and a hand that drops
// onto it: the hand's contact is the fall, the feet's are not; the pelvis
// stays far above the fall height (it slides sideways only: a body welded to
// the world would not collide with the floor at all).
constexpr const char* kHandDrop = R"(<mujoco model="hand_drop">
  <option timestep="0.001"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="pelvis" pos="0 0 1">
      <joint name="sideways" type="slide" axis="1 0 0"/>
      <geom type="sphere" size="0.1" mass="5"/>
      <body name="left_foot" pos="0 0.1 -0.951">
        <geom name="left_sole" type="box" size="0.1 0.05 0.05" mass="1"/>
      </body>
      <body name="right_foot" pos="0 -0.1 -0.951">
        <geom name="right_sole" type="box" size="0.1 0.05 0.05" mass="1"/>
      </body>
      <body name="hand" pos="0.5 0 -0.7">
        <joint name="hand" type="slide" axis="0 0 1"/>
        <geom type="sphere" size="0.05" mass="0.5"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hand" joint="hand" gear="1"/>
  </actuator>
</mujoco>
)";

TEST_F(RunnerSummary, ANonFootContactIsAFallAndFootContactsAreNot) {
  const TinyRun run =
      RunTinyModel("hand_drop", kHandDrop, "1", "{joint: hand, kp: 0, kd: 0}");
  const RunSummary& s = run.summary;
  ASSERT_TRUE(s.fell);
  EXPECT_EQ(s.fall_reason, "body 'hand' touches the ground");
  // free fall of the sphere's 0.25 m to the floor: sqrt(2 h / g) = 0.226 s
  const double drop = std::sqrt(2 * 0.25 / 9.81);
  // contact starts within the geoms' margin before touching; one step late
  // at most
  constexpr double kContactWindow = 0.01;
  EXPECT_NEAR(s.fall_time, drop, kContactWindow);
  // the feet touched the floor from the first sample
  const Csv csv = ReadCsv(run.folder + "/run/log.csv");
  ASSERT_GT(csv.size(), 0u);
  EXPECT_EQ(csv.At(0, "left_contact"), 1);
  EXPECT_EQ(csv.At(0, "right_contact"), 1);
}

// One foot down, a heavy arm held far ahead of it: the model ZMP (the
// static COM here) lies outside the support polygon while the contact CoP
// cannot. The margin must be negative and the samples count as outside:
// a margin taken from the CoP, or without its sign, would count them inside.
constexpr const char* kArmAhead = R"(<mujoco model="arm_ahead">
  <option timestep="0.001"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="pelvis" pos="0 0 1">
      <joint name="sideways" type="slide" axis="1 0 0" damping="50"/>
      <geom type="sphere" size="0.1" mass="5"/>
      <body name="left_foot" pos="0 0.1 -0.951">
        <geom name="left_sole" type="box" size="0.1 0.05 0.05" mass="1"/>
      </body>
      <body name="right_foot" pos="0 -0.1 -0.9">
        <geom name="right_sole" type="box" size="0.1 0.05 0.05" mass="1"/>
      </body>
      <body name="arm" pos="0.6 0 0">
        <geom type="sphere" size="0.05" mass="10"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="sideways" joint="sideways" gear="1"/>
  </actuator>
</mujoco>
)";

TEST_F(RunnerSummary, AZmpOutsideTheSupportFootCountsAsOutside) {
  const TinyRun run = RunTinyModel("arm_ahead", kArmAhead, "0.2",
                                   "{joint: sideways, kp: 2000, kd: 100}");
  const RunSummary& s = run.summary;
  ASSERT_FALSE(s.fell) << s.fall_reason;
  const Csv csv = ReadCsv(run.folder + "/run/log.csv");
  ASSERT_EQ(csv.size(), 40u);
  // the static COM: 10 kg at 0.6 m of 17 kg
  const double com_x = 10 * 0.6 / 17;
  // the rig is held still: the ZMP is the COM's projection up to the
  // holding servo's small accelerations [m]
  constexpr double kStaticZmp = 0.01;
  // the sole reaches 0.1 m ahead of the foot: the ZMP is this far outside
  constexpr double kSoleFront = 0.1;
  for (size_t r = 0; r < csv.size(); ++r) {
    SCOPED_TRACE(csv.At(r, "time"));
    ASSERT_EQ(csv.At(r, "left_contact"), 1);
    ASSERT_EQ(csv.At(r, "right_contact"), 0);
    EXPECT_NEAR(csv.At(r, "com_x"), com_x, kStaticZmp);
    EXPECT_NEAR(csv.At(r, "zmp_x"), com_x, kStaticZmp);
    EXPECT_LT(csv.At(r, "zmp_margin"), -(com_x - kSoleFront - kStaticZmp));
    EXPECT_LE(std::fabs(csv.At(r, "cop_x")), kSoleFront + kStaticZmp);
  }
  EXPECT_NEAR(s.single_support_time, 0.2, kTimeRoundoff);
  EXPECT_EQ(s.zmp_inside_fraction, 0.0);
}

}  // namespace
}  // namespace kubir
