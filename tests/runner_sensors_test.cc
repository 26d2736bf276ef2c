// The robot's sensors for the controller (StepContext::sensors, issue 27):
// the ankle F/T sensors' CoP against the contact CoP on a standing robot,
// MuJoCo's one-step timing, the scenario's noise, bias, latency and control
// rate (deterministic per seed, nothing changed when zero), and bad
// `sensors` settings as file:line:key errors.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <string>

#include "analytic/zmp.h"
#include "mujoco_fixture.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "runner/sensor_readout.h"
#include "sim/balance.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"
#include "test_util.h"

namespace kubir {
namespace {

using kubir::testing::Csv;
using kubir::testing::ReadCsv;
using kubir::testing::ReadFile;

// the F/T CoP against the contact CoP of the same state, standing still
// after 1 s: the compensation leaves out the foot's rotational inertia
// (0.013 mm measured); 0.1 mm is a hundredth of the walk's 1 cm ZMP margin
constexpr double kCopAgreement = 1e-4;
// the feet's normal forces alike: exact but for round-off (2e-13 N of
// ~450 N measured)
constexpr double kForceAgreement = 1e-6;
// the foot accelerometer at rest against g [m/s^2] (standing still)
constexpr double kRestAccel = 0.05;
// the standing robot's settling time [s]
constexpr double kSettle = 1.0;

std::string OutDir(const std::string& name) {
  return std::string(KUBIR_BINARY_DIR) + "/runner_test_out/sensors_" + name;
}

class RunnerSensors : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    setenv("KUBIR_PLUGIN_PATH", KUBIR_TEST_PLUGIN_DIR, 1);
  }
  // 0.05 s of test_hold reading its sensors from the stand keyframe, one log
  // row per step, with `extra` scenario text; the log
  static Csv Run(const std::string& name, const std::string& extra,
                 std::uint64_t seed = 1) {
    const Scenario sc = ParseScenario(
        "model: model/scene.xml\nduration: 0.05\nseed: " +
            std::to_string(seed) +
            "\ninitial: {keyframe: stand}\noutputs: {log_period: 0.001}\n"
            "controller:\n  name: test_hold\n  params: {joint: neck_pitch, "
            "sensors: true}\n" +
            extra,
        name + ".yaml", SourceDir());
    RunOptions opt;
    opt.out_dir = OutDir(name);
    Runner runner(sc, opt);
    runner.Run();
    return ReadCsv(OutDir(name) + "/log.csv");
  }
  static std::string Log(const std::string& name) {
    return ReadFile(OutDir(name) + "/log.csv");
  }
};

// the one the tests expect of a parse: its message ("" if none)
std::string ParseError(const std::string& sensors) {
  try {
    ParseScenario(
        "model: model/scene.xml\ncontroller: {name: stand}\nsensors:\n" +
            sensors,
        "s.yaml", SourceDir());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The sole-frame CoP of both ankle F/T sensors (analytic/zmp.h, from the
// runner's read-out) against the contact CoP (sim/balance.h), same state
TEST_F(RunnerSensors, ForceTorqueCopMatchesTheContactCopStanding) {
  const Scenario sc = ParseScenario(
      "model: model/scene.xml\nduration: 2\ninitial: {keyframe: stand}\n"
      "controller: {name: stand}\n",
      "stand.yaml", SourceDir());
  Runner runner(sc, RunOptions());
  const mjModel* m = runner.model();
  const double dt = m->opt.timestep;
  for (int k = 0; k < std::lround(kSettle / dt); ++k) runner.StepOnce();
  ASSERT_EQ(WarningCount(runner.data()), 0);
  // sensors and contact forces of one state: a forward pass on a copy
  DataPtr copy = MakeData(m);
  mjData* d = copy.get();
  mj_copyData(d, m, runner.data());
  mj_forward(m, d);
  BalanceState contact;
  BalanceProbe(m).EvaluateContacts(m, d, &contact);
  ASSERT_TRUE(contact.feet[0].in_contact && contact.feet[1].in_contact);

  SensorReadout readout(m, d, SensorConfig());
  SensorReadings r;
  readout.Size(&r);
  readout.Start(d, {}, 0);
  readout.Fill(d, &r);
  zmp::FootPressure feet[2];
  for (int s = 0; s < 2; ++s) {
    const ForceTorqueReading& ft = r.foot[s];
    ASSERT_TRUE(ft.present);
    EXPECT_NEAR(ft.sole_height, 0.1, 1e-12);  // model/kubir.xml: ankle to sole
    EXPECT_GT(ft.mass_below, 2.9);            // the foot, 3 kg
    ASSERT_TRUE(ft.accel_present);
    // standing still: the foot accelerometer reads +g up
    const Eigen::Vector3d up = ft.rot.transpose() * Eigen::Vector3d(0, 0, 9.81);
    EXPECT_NEAR((ft.accel - up).norm(), 0, kRestAccel);
    const zmp::SensorWrench w = zmp::GroundWrench(
        {ft.force, ft.torque}, ft.mass_below, ft.com_below, ft.accel);
    feet[s].force = ft.rot * w.force;
    feet[s].point = ft.pos + ft.rot * zmp::SoleCop(w, ft.sole_height);
    EXPECT_NEAR(feet[s].force.z(), contact.feet[s].force.z(), kForceAgreement)
        << s;
    std::printf("foot %d: F/T fz - contact fz %.3g N\n", s,
                feet[s].force.z() - contact.feet[s].force.z());
    // the contacts' CoP is on z = 0, the sole's a hair above it (the
    // contact's penetration): the same point for a foot flat on the floor
    EXPECT_NEAR(feet[s].point.x(), contact.feet[s].cop.x(), kCopAgreement) << s;
    EXPECT_NEAR(feet[s].point.y(), contact.feet[s].cop.y(), kCopAgreement) << s;
  }
  const Eigen::Vector2d cop =
      zmp::CombinedCop(feet, 2, 0.0, Eigen::Vector2d(1e9, 1e9));
  EXPECT_NEAR(cop.x(), contact.cop.x(), kCopAgreement);
  EXPECT_NEAR(cop.y(), contact.cop.y(), kCopAgreement);
  std::printf("F/T CoP - contact CoP: %.3g mm, %.3g mm\n",
              1e3 * (cop.x() - contact.cop.x()),
              1e3 * (cop.y() - contact.cop.y()));
}

// MuJoCo's timing: at step k the controller reads the sensors of the state
// of step k - 1 (the transition just taken), the base of the present state
TEST_F(RunnerSensors, DefaultTimingIsTheTransitionJustTaken) {
  const Csv c = Run("timing", "");
  ASSERT_EQ(c.size(), 50u);
  constexpr double kDt = 0.001;
  for (size_t r = 1; r < c.size(); ++r) {
    const double t = c.At(r, "time");
    EXPECT_NEAR(c.At(r, "sig_ft_stamp"), t - kDt, 1e-12) << r;
    EXPECT_NEAR(c.At(r, "sig_imu_stamp"), t - kDt, 1e-12) << r;
    EXPECT_NEAR(c.At(r, "sig_enc_stamp"), t - kDt, 1e-12) << r;
    // the encoder reads the held joint's angle of the previous state
    EXPECT_EQ(c.At(r, "sig_enc_q"), c.At(r - 1, "neck_pitch_q")) << r;
    // the ideal estimator: the present state
    EXPECT_EQ(c.At(r, "sig_com_z"), c.At(r, "com_z")) << r;
    EXPECT_EQ(c.At(r, "sig_period"), kDt);
    // the F/T sensor carries the foot's load (the parent pushes down on it)
    EXPECT_LT(c.At(r, "sig_left_fz"), -100) << r;
  }
  // the first step reads the initial state
  EXPECT_EQ(c.At(0, "sig_ft_stamp"), c.At(0, "time"));
}

// zero noise, zero bias, latency 1 and the physics rate are the defaults:
// the log is byte-identical to a run without a `sensors` block
TEST_F(RunnerSensors, ZeroSettingsChangeNothing) {
  Run("default", "");
  Run("zero",
      "sensors:\n  control_rate: 1000\n"
      "  force_torque: {force_noise: 0, force_bias: 0, torque_noise: 0, "
      "torque_bias: 0, latency_steps: 1}\n"
      "  imu: {gyro_noise: 0, accel_noise: 0, orientation_noise: 0, "
      "latency_steps: 1}\n"
      "  encoders: {position_noise: 0, velocity_bias: 0, latency_steps: 1}\n"
      "  currents: {current_noise: 0, latency_steps: 1}\n");
  EXPECT_EQ(Log("zero"), Log("default"));
}

// noise and latency: the same seed, the same log; another seed, other noise
TEST_F(RunnerSensors, NoiseAndLatencyAreDeterministicPerSeed) {
  const std::string block =
      "sensors:\n  force_torque: {force_noise: 5, force_bias: 2, "
      "latency_steps: 3}\n  imu: {gyro_noise: 0.1, orientation_noise: 0.01}\n"
      "  encoders: {position_noise: 0.001, latency_steps: 2}\n"
      "  currents: {current_noise: 0.1}\n";
  const Csv a = Run("noise_a", block, 7);
  const Csv b = Run("noise_b", block, 7);
  const Csv other = Run("noise_c", block, 8);
  const Csv clean = Run("noise_clean", "", 7);
  EXPECT_EQ(Log("noise_a"), Log("noise_b"));
  int differ = 0;
  for (size_t r = 3; r < a.size(); ++r) {
    const double t = a.At(r, "time");
    EXPECT_NEAR(a.At(r, "sig_ft_stamp"), t - 0.003, 1e-12) << r;
    EXPECT_NEAR(a.At(r, "sig_enc_stamp"), t - 0.002, 1e-12) << r;
    EXPECT_NEAR(a.At(r, "sig_imu_stamp"), t - 0.001, 1e-12) << r;
    differ += a.At(r, "sig_left_fz") != other.At(r, "sig_left_fz");
    // the noise is around the clean reading of 3 steps before: within 6
    // sigma (5 N) of it plus the bias
    EXPECT_NEAR(a.At(r, "sig_left_fz") - 2, clean.At(r - 2, "sig_left_fz"),
                6 * 5)
        << r;
    EXPECT_NE(a.At(r, "sig_imu_gyro_x"), clean.At(r, "sig_imu_gyro_x")) << r;
  }
  EXPECT_EQ(differ, static_cast<int>(a.size()) - 3);
  // the noise is the sensors' only: test_hold does not act on them
  for (size_t r = 0; r < a.size(); ++r)
    EXPECT_EQ(a.At(r, "qpos_2"), clean.At(r, "qpos_2")) << r;
}

// a control rate below the physics rate: the controller every n steps, its
// ctrl held between
TEST_F(RunnerSensors, ControlRateHoldsTheControllerBetweenTicks) {
  const Csv c = Run("rate", "drives: ideal\nsensors: {control_rate: 200}\n");
  ASSERT_EQ(c.size(), 50u);
  for (size_t r = 0; r < c.size(); ++r) {
    const size_t tick = r - r % 5;
    EXPECT_EQ(c.At(r, "sig_ticks"), static_cast<double>(tick / 5 + 1)) << r;
    EXPECT_EQ(c.At(r, "sig_steps"), static_cast<double>(tick)) << r;
    EXPECT_EQ(c.At(r, "neck_pitch_ctrl"), c.At(tick, "neck_pitch_ctrl")) << r;
    EXPECT_EQ(c.At(r, "sig_period"), 0.005);
  }
  EXPECT_NE(c.At(5, "neck_pitch_ctrl"), c.At(0, "neck_pitch_ctrl"));
}

TEST_F(RunnerSensors, BadSettingsAreFileLineKeyErrors) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"  force_torque: {force_noise: -1}\n",
       "s.yaml:4: 'sensors.force_torque.force_noise': value -1 is outside"},
      {"  force_torque: {latency_steps: 0}\n",
       "s.yaml:4: 'sensors.force_torque.latency_steps': value 0 is outside"},
      {"  imu: {latency_steps: 1.5}\n",
       "s.yaml:4: 'sensors.imu.latency_steps': expected an integer"},
      {"  imu: {gyro_nois: 1}\n",
       "s.yaml:4: 'sensors.imu.gyro_nois': unknown key (allowed here: "
       "gyro_noise"},
      {"  encoders: 3\n", "s.yaml:4: 'sensors.encoders': expected a map"},
      {"  control_rate: fast\n",
       "s.yaml:4: 'sensors.control_rate': expected a finite number"},
      {"  lidar: {}\n", "s.yaml:4: 'sensors.lidar': unknown key"},
  };
  for (const Case& c : cases) {
    const std::string msg = ParseError(c.text);
    EXPECT_NE(msg.find(c.message), std::string::npos) << msg;
  }
  // a rate that does not divide the physics rate: the runner, with the line
  const Scenario sc = ParseScenario(
      "model: model/scene.xml\ncontroller: {name: stand}\nsensors:\n"
      "  control_rate: 300\n",
      "s.yaml", SourceDir());
  try {
    Runner runner(sc, RunOptions());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "s.yaml:4: 'sensors.control_rate': 300 Hz does not divide"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace kubir
