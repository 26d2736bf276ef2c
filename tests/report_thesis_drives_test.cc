// `kubir thesis`'s speed and heat (issue 25): on small runs whose speeds and
// torques are known, the motor speed an ideal-drive run would need (screw
// feed / lead x gearhead, joint velocity x reduction), its RMS torque against
// rated, a dc_motor run's drive summary read back, and the sentences the page
// states generated from those numbers.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "report/thesis_page.h"
#include "sim/model_data.h"
#include "sim/mujoco_handles.h"
#include "test_util.h"

namespace {

using kubir::report::AnalyseDrives;
using kubir::report::DriveDemand;
using kubir::report::DriveDemands;
using kubir::report::DriveSentence;

// catalogue figures (model/motors.csv, MOTORS.md §1 and the RE 35 15 V row)
constexpr double kRe40Kn = 317, kRe40R = 0.299,
                 kRe40I0 = 0.137;     // rpm/V, ohm, A
constexpr double kRe40Rated = 0.177;  // [N m]
constexpr double kRe35Kn = 480, kRe35R = 0.268, kRe35I0 = 0.175;
constexpr double kRe35Rated = 0.077;
constexpr double kKneeVolts = 24, kRollVolts = 15;
// the GP 32 S unit of the screws: 5.8:1 and a 2 mm lead (MOTORS.md §5)
constexpr double kGearhead = 5.8, kLead = 0.002;
// the analysis works in doubles from the same samples: round-off only
constexpr double kRel = 1e-9;
constexpr int kRows = 100;

int Dof(const mjModel* m, const std::string& actuator) {
  const int a = mj_name2id(m, mjOBJ_ACTUATOR, actuator.c_str());
  EXPECT_GE(a, 0) << actuator;
  return m->jnt_dofadr[m->actuator_trnid[2 * a]];
}

void WriteSummary(const std::string& dir, const std::string& drives) {
  std::ofstream(dir + "/summary.json")
      << "{\"scenario\": \"known\", \"fell\": false, \"drives\": " << drives
      << "}\n";
}

// a run with ideal drives: the left knee's screw feeds at 1 mm/s x k (sign
// alternating) in row k, the left ankle roll turns at 0.01 rad/s x k; the
// knee's motor torque 0.1 N m, the ankle roll's joint torque 2 N m; all else
// still and unloaded
std::string IdealRun(const mjModel* m) {
  const std::string dir =
      kubir::testing::TestOutDir("report_thesis_drives", "ideal");
  std::filesystem::create_directories(dir);
  WriteSummary(dir, "{\"model\": \"ideal\"}");
  const char* motors[] = {"thigh", "knee", "ankle_pitch", "ankle_roll",
                          "waist_roll"};
  std::ofstream log(dir + "/log.csv");
  log << "time";
  for (int i = 0; i < m->nv; ++i) log << ",qvel_" << i;
  for (const char* side : {"left_", "right_"}) {
    for (const char* mo : motors) {
      log << "," << side << mo << "_tau";
      if (std::string(mo).find("roll") == std::string::npos)
        log << "," << side << mo << "_motor_tau";
    }
  }
  log << "\n";
  const int knee = Dof(m, "left_knee"), roll = Dof(m, "left_ankle_roll");
  for (int k = 0; k < kRows; ++k) {
    log << 0.01 * k;
    const double sign = k % 2 ? -1 : 1;
    for (int i = 0; i < m->nv; ++i) {
      const double v = i == knee ? sign * 1e-3 * k : i == roll ? 0.01 * k : 0;
      log << "," << v;
    }
    for (const char* side : {"left_", "right_"}) {
      for (const char* mo : motors) {
        const std::string n = std::string(side) + mo;
        log << "," << (n == "left_ankle_roll" ? 2.0 : 0.0);
        if (std::string(mo).find("roll") == std::string::npos)
          log << "," << (n == "left_knee" ? 0.1 : 0.0);
      }
    }
    log << "\n";
  }
  return dir;
}

const DriveDemand& Find(const DriveDemands& d, const std::string& motor) {
  for (const DriveDemand& x : d.motors) {
    if (x.motor == motor) return x;
  }
  ADD_FAILURE() << "no motor " << motor;
  return d.motors.front();
}

// the linear-interpolation quantile of 0, 1, ..., n - 1 (times a unit)
double QuantileOfRamp(int n, double q) { return q * (n - 1); }

TEST(ThesisDrives, IdealRunNeedsTheSpeedOfItsLoggedVelocities) {
  kubir::ModelPtr model = kubir::LoadModel(kubir::DefaultModelPath());
  const mjModel* m = model.get();
  const DriveDemands d = AnalyseDrives(IdealRun(m));
  EXPECT_FALSE(d.measured);
  ASSERT_EQ(d.motors.size(), 5u);

  // knee: motor rpm = feed / lead x gearhead x 60
  const DriveDemand& knee = Find(d, "knee");
  const double per_mps = 60.0 / kLead * kGearhead;  // rpm per m/s of feed
  EXPECT_EQ(knee.catalogue, "RE40_148867");
  EXPECT_NEAR(knee.peak_rpm, 1e-3 * (kRows - 1) * per_mps,
              kRel * knee.peak_rpm);
  EXPECT_NEAR(knee.p95_rpm, 1e-3 * QuantileOfRamp(kRows, 0.95) * per_mps,
              kRel * knee.p95_rpm);
  // no-load speed at the supply: kn (U - R I0)
  EXPECT_NEAR(knee.no_load_rpm, kRe40Kn * (kKneeVolts - kRe40R * kRe40I0),
              kRel * knee.no_load_rpm);
  EXPECT_DOUBLE_EQ(knee.supply_voltage, kKneeVolts);
  EXPECT_NEAR(knee.rms_rated, 0.1 / kRe40Rated, kRel);
  EXPECT_TRUE(std::isnan(knee.voltage_fraction));  // no drive ran

  // ankle roll: motor rpm = joint velocity x the model's reduction
  const DriveDemand& roll = Find(d, "ankle_roll");
  const std::vector<double> red =
      kubir::Numeric(m, "reduction/left_ankle_roll");
  ASSERT_EQ(red.size(), 1u);
  const double per_rads = red[0] * 30.0 / M_PI;  // motor rpm per joint rad/s
  EXPECT_NEAR(roll.peak_rpm, 0.01 * (kRows - 1) * per_rads,
              kRel * roll.peak_rpm);
  EXPECT_NEAR(roll.no_load_rpm, kRe35Kn * (kRollVolts - kRe35R * kRe35I0),
              kRel * roll.no_load_rpm);
  // joint torque / reduction = motor torque
  EXPECT_NEAR(roll.rms_rated, 2.0 / red[0] / kRe35Rated, kRel);

  // a still motor needs nothing
  EXPECT_EQ(Find(d, "thigh").peak_rpm, 0);
  EXPECT_EQ(Find(d, "waist_roll").rms_rated, 0);

  // the sentence states those numbers: 17 226 rpm -> "17 200", 2.27 x
  const std::string s = DriveSentence(knee, d.measured);
  EXPECT_NE(s.find("the knee motor (RE40_148867) would need 17 200 rpm"),
            std::string::npos)
      << s;
  const double ratio = knee.peak_rpm / knee.no_load_rpm;
  char want[64];
  std::snprintf(want, sizeof want, "%.2f× its 7 595 rpm at 24 V", ratio);
  EXPECT_NE(s.find(want), std::string::npos) << s << " / " << want;
  std::snprintf(want, sizeof want, "RMS torque is %.2f× its rated 0.177",
                0.1 / kRe40Rated);
  EXPECT_NE(s.find(want), std::string::npos) << s;
  EXPECT_EQ(s.find("voltage line"), std::string::npos) << s;
}

TEST(ThesisDrives, DcMotorRunReadsItsDriveSummaryWorseSideEach) {
  const std::string dir =
      kubir::testing::TestOutDir("report_thesis_drives", "dc");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/log.csv") << "time\n0\n";
  // each side worse in something: the analysis takes the worse each figure
  std::string joints;
  for (const char* side : {"left_", "right_"}) {
    const bool left = side[0] == 'l';
    for (const char* mo :
         {"thigh", "knee", "ankle_pitch", "ankle_roll", "waist_roll"}) {
      char j[600];
      std::snprintf(
          j, sizeof j,
          "\"%s%s\": {\"motor\": \"M\", \"no_load_speed_rpm\": 8000, "
          "\"peak_speed_rpm\": %g, \"p95_speed_ratio\": %g, "
          "\"voltage_limit_fraction\": %g, \"current_limit_fraction\": %g, "
          "\"rms_torque_rated_ratio\": %g, \"supply_voltage_v\": 24, "
          "\"rated_torque_nm\": 0.2, \"peak_winding_temp_c\": %g, "
          "\"winding_temp_margin_c\": %g}",
          side, mo, left ? 8020.0 : 6000.0, left ? 0.5 : 0.9,
          left ? 0.134 : 0.01, left ? 0.0 : 0.021, left ? 0.7 : 1.3,
          left ? 40.0 : 30.0, left ? 115.0 : 125.0);
      joints += std::string(joints.empty() ? "" : ", ") + j;
    }
  }
  WriteSummary(dir, "{\"model\": \"dc_motor\", \"joints\": {" + joints + "}}");
  const DriveDemands d = AnalyseDrives(dir);
  EXPECT_TRUE(d.measured);
  const DriveDemand& knee = Find(d, "knee");
  EXPECT_EQ(knee.peak_rpm, 8020);
  EXPECT_NEAR(knee.p95_rpm, 0.9 * 8000, kRel * 8000);
  EXPECT_EQ(knee.voltage_fraction, 0.134);
  EXPECT_EQ(knee.current_fraction, 0.021);
  EXPECT_EQ(knee.rms_rated, 1.3);
  EXPECT_EQ(knee.peak_winding_c, 40);
  EXPECT_EQ(knee.winding_margin_k, 115);
  const std::string s = DriveSentence(knee, d.measured);
  for (const char* part :
       {"the knee motor (M) reached 8 020 rpm (p95 7 200 rpm), 1.00× its "
        "8 000 rpm at 24 V",
        "at its voltage line 13.4 % of the time and at its current limit "
        "2.1 %",
        "RMS torque is 1.30× its rated 0.2 N·m",
        "winding peaked at 40.0 °C, 115 K below its 155 °C limit"}) {
    EXPECT_NE(s.find(part), std::string::npos) << s << "\n" << part;
  }
}

TEST(ThesisDrives, RunWithoutItsDriveFiguresIsAClearError) {
  const std::string dir =
      kubir::testing::TestOutDir("report_thesis_drives", "missing");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/log.csv") << "time\n0\n";
  WriteSummary(dir, "{\"model\": \"dc_motor\", \"joints\": {}}");
  try {
    AnalyseDrives(dir);
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("drives.joints.left_thigh"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
