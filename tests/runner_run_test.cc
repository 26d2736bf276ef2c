// The runner on the KUBIR model and on the test pendulum: stand stays up,
// roll_sway follows its cubic, logs are deterministic and well formed, and a
// failed run leaves nothing that looks complete.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "log/log_writer.h"
#include "mujoco_fixture.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "test_util.h"

namespace kubir {
namespace {

// 1 um: the loop-closure target for the linkage (MUJOCO_NOTES: 1.6 um under
// load)
constexpr double kMaxLoopGap = 2e-6;
// roll_sway tracking: the roll joints carry the shifted weight through PD
// only (no feed-forward): 0.7 deg measured, 1 deg allowed
constexpr double kRollTrackingRad = 1.0 * M_PI / 180.0;
// the two-foot polygon must hold the model ZMP throughout the sweep (1.1 cm
// measured at the sweep's ends; 0 would be the edge)
constexpr double kMinSwayZmpMargin = 0.0;
// the sway must carry the COM at least this far toward the support foot [m]
constexpr double kMinComShift = 0.05;

std::string OutDir(const std::string& name) {
  return std::string(KUBIR_BINARY_DIR) + "/runner_test_out/" + name;
}

using kubir::testing::Csv;
using kubir::testing::Exists;
using kubir::testing::ReadCsv;
using kubir::testing::ReadFile;

class RunnerRun : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
  static RunSummary RunIn(const Scenario& s, const std::string& out,
                          double duration = -1) {
    RunOptions opt;
    opt.out_dir = out;
    opt.duration = duration;
    Runner runner(s, opt);
    return runner.Run();
  }
};

Scenario Pendulum(const std::string& params, const std::string& extra = "") {
  return ParseScenario(
      std::string("model: ") + KUBIR_TEST_DIR + "/plugins/pendulum.xml\n" +
          "duration: 0.2\n" + extra +
          "controller:\n  name: test_hold\n  params:\n" + params,
      "pendulum.yaml", KUBIR_TEST_DIR);
}

TEST_F(RunnerRun, StandStaysUpFiveSecondsWithoutWarnings) {
  const std::string out = OutDir("stand");
  RunSummary s = RunIn(LoadScenario(ResolveScenarioPath("stand")), out);
  EXPECT_FALSE(s.fell) << s.fall_reason << " at " << s.fall_time;
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(s.steps, 5000);
  EXPECT_NEAR(s.sim_time, 5.0, 1e-9);
  EXPECT_LT(s.max_loop_gap, kMaxLoopGap);
  EXPECT_EQ(s.joints.size(), 25u);
  for (const JointPeak& j : s.joints) {
    EXPECT_LE(j.peak_rated_ratio, 4.0)
        << j.joint;  // ctrl is clamped at rated x peak_factor
  }
}

TEST_F(RunnerRun, SameSeedGivesBitIdenticalLog) {
  Scenario s = LoadScenario(ResolveScenarioPath("stand"));
  s.qpos_noise = 0.003;
  s.seed = 7;
  RunIn(s, OutDir("det_a"), 0.3);
  RunIn(s, OutDir("det_b"), 0.3);
  s.seed = 8;
  RunIn(s, OutDir("det_c"), 0.3);
  const std::string a = ReadFile(OutDir("det_a") + "/log.csv");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == ReadFile(OutDir("det_b") + "/log.csv"));
  EXPECT_FALSE(a ==
               ReadFile(OutDir("det_c") + "/log.csv"));  // the seed matters
}

TEST_F(RunnerRun, RollSwayFollowsTheCubic) {
  const std::string out = OutDir("roll_sway");
  Scenario sc = LoadScenario(ResolveScenarioPath("roll_sway"));
  RunSummary s = RunIn(sc, out, 3.0);
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_TRUE(s.warnings.empty());
  const Csv csv = ReadCsv(out + "/log.csv");
  ASSERT_EQ(csv.size(), 600u);  // 3 s at 5 ms
  // the thesis's sweep is relative to the pre-shifted pose at `start`
  const double t0 = sc.params.Double("start"), T = sc.params.Double("duration");
  const double da = sc.params.Double("ankle_roll_deg") * M_PI / 180;
  const double dw = sc.params.Double("waist_roll_deg") * M_PI / 180;
  ASSERT_DOUBLE_EQ(da, 10 * M_PI / 180);
  ASSERT_DOUBLE_EQ(dw, -10 * M_PI / 180);
  const size_t first = static_cast<size_t>(std::llround(t0 / sc.log_period));
  ASSERT_NEAR(csv.At(first, "time"), t0, 1e-9);
  const double a0 = csv.At(first, "left_ankle_roll_q"),
               w0 = csv.At(first, "left_waist_roll_q");
  double worst = 0;
  for (size_t r = first; r < csv.size(); ++r) {
    const double t = csv.At(r, "time");
    const double u = std::min(1.0, std::max(0.0, (t - t0) / T));
    const double cubic = 3 * u * u - 2 * u * u * u;  // eq 5.19 normalised
    const double ea = csv.At(r, "left_ankle_roll_q") - (a0 + da * cubic);
    const double ew = csv.At(r, "left_waist_roll_q") - (w0 + dw * cubic);
    worst = std::max({worst, std::fabs(ea), std::fabs(ew)});
    EXPECT_GT(csv.At(r, "zmp_margin"), kMinSwayZmpMargin) << t;
    EXPECT_EQ(csv.At(r, "left_contact"), 1) << t;
    EXPECT_NEAR(csv.At(r, "sig_ankle_roll_ref"), da * cubic, 1e-12) << t;
  }
  EXPECT_LT(worst, kRollTrackingRad);
  // the sway carries the COM over the support (left, +y) foot
  EXPECT_GT(csv.At(csv.size() - 1, "com_y") - csv.At(0, "com_y"), kMinComShift);
  EXPECT_EQ(csv.Phase(0), "settle");
  EXPECT_EQ(csv.Phase(100), "preshift");
  EXPECT_EQ(csv.Phase(400), "sway");
  EXPECT_EQ(csv.Phase(csv.size() - 1), "hold");
}

TEST_F(RunnerRun, OutputsArePresentAndWellFormed) {
  const std::string out = OutDir("outputs");
  Scenario sc = LoadScenario(ResolveScenarioPath("stand"));
  RunSummary s = RunIn(sc, out, 0.2);
  EXPECT_FALSE(Exists(out + "/log.csv.partial"));
  EXPECT_FALSE(Exists(out + "/summary.json.partial"));
  const Csv csv = ReadCsv(out + "/log.csv");
  ASSERT_EQ(csv.size(), 40u);
  for (const char* col : {"time",
                          "qpos_0",
                          "qvel_0",
                          "left_knee_q",
                          "left_knee_qd",
                          "left_knee_ctrl",
                          "left_knee_tau",
                          "left_knee_screw_d",
                          "left_knee_screw_f",
                          "left_knee_arm",
                          "left_knee_motor_tau",
                          "left_knee_rated_ratio",
                          "right_ankle_roll_tau",
                          "neck_pitch_q",
                          "zmp_x",
                          "zmp_y",
                          "cop_x",
                          "cop_y",
                          "com_x",
                          "com_y",
                          "com_z",
                          "left_contact",
                          "right_contact",
                          "max_loop_gap"}) {
    csv.Col(col);
  }
  EXPECT_EQ(csv.header.front(), "time");
  for (double v : csv.log.values) ASSERT_TRUE(std::isfinite(v)) << v;
  // every number in shortest round-trip form: the numbers read back and
  // written again give the same bytes
  {
    LogWriter again;
    again.Open(out + "/log_again.csv", csv.header);
    for (size_t r = 0; r < csv.size(); ++r) {
      again.Row(csv.log.row(r), static_cast<int>(csv.log.columns.size()),
                csv.log.has_phase ? csv.Phase(r).c_str() : nullptr);
    }
    again.Close();
  }
  EXPECT_TRUE(ReadFile(out + "/log_again.csv") == ReadFile(out + "/log.csv"));
  EXPECT_EQ(csv.At(0, "left_contact"), 1);
  EXPECT_EQ(csv.At(0, "right_contact"), 1);
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(out + "/summary.json"));
  for (const char* key :
       {"status", "scenario", "seed", "sim_time", "steps", "wall_time_s",
        "sim_steps_per_s", "realtime_factor", "fell", "fall_time",
        "distance_forward_m", "zmp_inside_fraction", "max_loop_gap_m", "joints",
        "warnings"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["fell"], false);
  EXPECT_TRUE(j["fall_time"].is_null());
  EXPECT_TRUE(j["warnings"].empty());
  EXPECT_EQ(j["steps"], s.steps);
  EXPECT_TRUE(j["joints"].contains("left_knee"));
  EXPECT_TRUE(j["joints"]["left_knee"].contains("peak_rated_ratio"));
}

TEST_F(RunnerRun, DivergenceFailsAndLeavesNothingThatLooksComplete) {
  const std::string out = OutDir("diverge");
  mkdir((std::string(KUBIR_BINARY_DIR) + "/runner_test_out").c_str(), 0777);
  mkdir(out.c_str(), 0777);
  std::ofstream(out + "/log.csv") << "stale\n";  // a previous run's output
  // the NaN control is the point of the test
  test::ExpectMujocoWarnings("Nan, Inf or huge value in CTRL");
  Scenario sc = Pendulum("    nan_at: 0.05\n");
  try {
    RunIn(sc, out);
    FAIL() << "a NaN ctrl did not stop the run";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diverged at t = 0.05"), std::string::npos) << msg;
    EXPECT_NE(msg.find("mjWARN_BADCTRL"), std::string::npos) << msg;
  }
  EXPECT_FALSE(Exists(out + "/log.csv"));
  EXPECT_TRUE(Exists(out + "/log.csv.partial"));
  const nlohmann::json j =
      nlohmann::json::parse(ReadFile(out + "/summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_FALSE(j.contains("fell"));
}

TEST_F(RunnerRun, BadInputWritesNoFiles) {
  const std::string out = OutDir("bad_input");
  std::filesystem::remove_all(out);
  Scenario sc = LoadScenario(ResolveScenarioPath("stand"));
  sc.keyframe = "no_such_key";
  try {
    RunIn(sc, out);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "has no keyframe 'no_such_key' (it has: stand"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(Exists(out));
  // a log period that is not a whole number of steps
  EXPECT_THROW(
      RunIn(Pendulum("    kp: 1\n", "outputs: {log_period: 0.0025}\n"), out),
      Error);
  // an unknown controller
  Scenario bad = Pendulum("    kp: 1\n");
  bad.controller = "nope";
  EXPECT_THROW(RunIn(bad, out), Error);
  // a push on a body the model lacks
  EXPECT_THROW(RunIn(Pendulum("    kp: 1\n",
                              "disturbances: [{body: trunk, force: [1, 0, 0], "
                              "start: 0, duration: 1}]\n"),
                     out),
               Error);
  EXPECT_FALSE(Exists(out));
}

// RunOptions::step_record holds all that mj_step2 starts from: a bare
// mj_step from step k's record lands on step k+1's recorded state (the
// bench's reference steps the run's own trajectory), with the controller
// reading its sensors and a push in the run
TEST_F(RunnerRun, StepRecordReproducesTheRun) {
  // mj_step and the runner's mj_step1 + mj_step2 from the same inputs agree
  // to the last bit or two (1 ulp seen, cause inside MuJoCo not found);
  // a missed input (the push's 30 N on xfrc_applied) is orders larger
  constexpr double kStepRoundOff = 1e-12;
  // the ideal drives, as this bound was measured: with dc_motor (the
  // catalogue rotors put 3.5x the armature on the knee screws) the same
  // comparison differs by 3.4e-12 in qvel, measured, cause inside MuJoCo
  Scenario sc = ParseScenario(
      "model: model/scene.xml\nduration: 0.05\ninitial: {keyframe: stand}\n"
      "drives: ideal\n"
      "controller:\n  name: test_hold\n  params: {joint: neck_pitch, "
      "sensors: true}\n"
      "disturbances: [{body: pelvis, force: [30, 0, 0], start: 0.01, "
      "duration: 0.02}]\n",
      "record.yaml", SourceDir());
  std::vector<double> rec;
  RunOptions opt;
  opt.step_record = &rec;
  Runner runner(sc, opt);
  const mjModel* m = runner.model();
  const RunSummary s = runner.Run();
  const size_t n = StepRecordSize(m);
  ASSERT_EQ(rec.size(), n * s.steps);
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  mj_copyData(d, m, runner.initial_data());
  for (std::int64_t k = 0; k + 1 < s.steps; ++k) {
    const double* p = rec.data() + k * n;
    d->time = *p++;
    std::copy(p, p + m->nq, d->qpos);
    std::copy(p + m->nq, p + m->nq + m->nv, d->qvel);
    p += m->nq + m->nv;
    std::copy(p, p + m->na, d->act);
    std::copy(p + m->na, p + m->na + m->nv, d->qacc_warmstart);
    p += m->na + m->nv;
    std::copy(p, p + m->nu, d->ctrl);
    std::copy(p + m->nu, p + m->nu + 6 * m->nbody, d->xfrc_applied);
    mj_step(m, d);
    // the record is taken after mj_step1, which normalizes the free joint's
    // quaternion in qpos
    mj_normalizeQuat(m, d->qpos);
    const double* next = rec.data() + (k + 1) * n;
    ASSERT_EQ(d->time, next[0]) << k;
    for (int i = 0; i < m->nq; ++i)
      ASSERT_NEAR(d->qpos[i], next[1 + i], kStepRoundOff) << k;
    for (int i = 0; i < m->nv; ++i)
      ASSERT_NEAR(d->qvel[i], next[1 + m->nq + i], kStepRoundOff) << k;
  }
}

// an impulse is its force over the duration (the same log); a push at a
// point adds the force's moment about the body's COM, (R point) x f, with R
// the body's orientation at that step
TEST_F(RunnerRun, ImpulseAndPointPushes) {
  // the recomputed moment against the runner's, both from the same state
  constexpr double kMomentRoundOff = 1e-12;
  const std::string head =
      "model: model/scene.xml\nduration: 0.05\ninitial: {keyframe: stand}\n"
      "controller:\n  name: test_hold\n  params: {joint: neck_pitch}\n";
  auto run = [&](const std::string& push, std::vector<double>* rec) {
    Scenario sc = ParseScenario(head + "disturbances: [" + push + "]\n",
                                "p.yaml", SourceDir());
    RunOptions opt;
    opt.step_record = rec;
    Runner runner(sc, opt);
    runner.Run();
    return ModelPtr(mj_copyModel(nullptr, runner.model()));
  };
  std::vector<double> by_force, by_impulse, at_point;
  // 1/32 s: the quotient is exact in binary
  run("{body: trunk, force: [32, -16, 0], start: 0.01, duration: 0.03125}",
      &by_force);
  run("{body: trunk, impulse: [1, -0.5, 0], start: 0.01, duration: 0.03125}",
      &by_impulse);
  ModelPtr model =
      run("{body: trunk, force: [30, -20, 0], point: [0.05, 0.1, 0.3], start: "
          "0.01, duration: 0.02}",
          &at_point);
  EXPECT_EQ(by_force, by_impulse);
  const mjModel* m = model.get();
  const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  ASSERT_GE(trunk, 0);
  const size_t n = StepRecordSize(m);
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  int pushed = 0;
  for (size_t k = 0; (k + 1) * n <= at_point.size(); ++k) {
    const double* p = at_point.data() + k * n;
    std::copy(p + 1, p + 1 + m->nq, d->qpos);
    mj_kinematics(m, d);
    const double* x = p + 1 + m->nq + m->nv + m->na + m->nv + m->nu + 6 * trunk;
    if (x[0] == 0) {
      for (int i = 0; i < 6; ++i) EXPECT_EQ(x[i], 0.0) << k;
      continue;
    }
    ++pushed;
    const double f[3] = {30, -20, 0}, point[3] = {0.05, 0.1, 0.3};
    double r[3], tau[3];
    mju_rotVecMat(r, point, d->xmat + 9 * trunk);
    mju_cross(tau, r, f);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(x[i], f[i]) << k;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(x[3 + i], tau[i], kMomentRoundOff) << k;
    // not the zero moment of a push at the COM
    EXPECT_GT(std::abs(tau[0]) + std::abs(tau[1]), 1.0) << k;
  }
  // 0.02 s at the model's step: a push in the record at all
  EXPECT_GT(pushed, 5);
}

TEST_F(RunnerRun, PushesAndTimestepOverride) {
  const std::string push =
      "disturbances: [{body: pelvis, force: [20, 0, 0], start: 0.05, duration: "
      "0.05}]\n";
  RunSummary quiet =
      RunIn(Pendulum("    kp: 0\n    kd: 0\n"), OutDir("push_none"));
  RunSummary pushed =
      RunIn(Pendulum("    kp: 0\n    kd: 0\n", push), OutDir("push"));
  const Csv a = ReadCsv(OutDir("push_none") + "/log.csv");
  const Csv b = ReadCsv(OutDir("push") + "/log.csv");
  // identical until the push starts (t = 0.05: sample 10 at 5 ms), different
  // after
  EXPECT_EQ(a.Row(10), b.Row(10));
  EXPECT_NE(a.Row(12), b.Row(12));
  EXPECT_EQ(quiet.steps, pushed.steps);
  RunSummary fine =
      RunIn(Pendulum("    kp: 1\n", "timestep: 0.0005\n"), OutDir("dt"));
  EXPECT_EQ(fine.steps, 400);
  EXPECT_DOUBLE_EQ(fine.timestep, 0.0005);
}

}  // namespace
}  // namespace kubir
