// The drive on a simulated joint (sim/drive_model.h): an RE 40 24 V through
// a 5.8:1 gear on a hinge with nothing but the rotor's reflected inertia
// (the armature SetUpDrives puts in), no load, full voltage: the joint's
// motor speed against the closed form n0 (1 - exp(-t / tau_mech)) with the
// catalogue's n0 = 7580 rpm and tau = 4.67 ms. Then the model's drive data:
// every actuator has a drive, overrides change what they name, bad ones are
// refused naming the line and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/drive_model.h"
#include "sim/model_data.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

// catalogue rounding (n0 7576 by §6 vs 7580 printed; tau 4.66 vs 4.67 ms)
// plus MuJoCo's explicit step of the back-EMF at dt / tau = 0.02 (the
// discrete time constant is ~1 % short)
constexpr double kInSim = 0.015;
// round-off of a product
constexpr double kRoundoff = 1e-12;
// a figure quoted to 3 digits, 43.6 mm/s [m/s]
constexpr double kThreeDigits = 0.00005;

constexpr double kN = 5.8;

std::string HingeXml(double current_limit) {
  // body inertia 1e-9 kg m^2 against the reflected rotor 4.8e-4 kg m^2
  return R"(<mujoco model="drive_rig">
  <option timestep="0.0001" integrator="Euler" gravity="0 0 0"/>
  <custom>
    <numeric name="motor/RE40_148867" data="0 24 0.0302 317 0.299 0.137 0.0000142 1.93 4.65 42.8 809 155 0.177 12000 0 0"/>
    <numeric name="motor/SERVO" data="1 0 0 0 0 0 0 0 0 0 0 0 0 0 1.274 5.236"/>
    <numeric name="drive/hinge" data="24 )" +
         std::to_string(current_limit) + R"( 25 1 1 5.8 0 0 0 0 0 0 0 0"/>
    <text name="drive_motor/hinge" data="RE40_148867"/>
  </custom>
  <worldbody>
    <body name="rotor">
      <joint name="hinge" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-9 1e-9 1e-9"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="hinge" joint="hinge" gear="5.8" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>)";
}

// the message SetUpDrives throws for the one override `bad` on a fresh
// `model` ("no error" if it throws none)
std::string SetUpError(ModelPtr model, const DriveOverride& bad) {
  DriveConfig c;
  c.overrides.push_back(bad);
  try {
    SetUpDrives(model.get(), c, "s.yaml", std::vector<char>(model->nu, 0));
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(SimDrive, NoLoadRiseOnASimulatedHinge) {
  ModelPtr model = LoadModelFromString(HingeXml(1000), "drive_rig");
  mjModel* m = model.get();
  std::vector<ActuatorDrive> drives =
      SetUpDrives(m, DriveConfig{}, "test", std::vector<char>(m->nu, 0));
  ASSERT_EQ(drives.size(), 1u);
  // the reflected rotor inertia J N^2
  EXPECT_NEAR(m->dof_armature[0], 142e-7 * kN * kN, kRoundoff);
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  const double dt = m->opt.timestep;
  const double n0 = 7580 * kRpmToRadS, tau = 4.67e-3;
  double t63 = -1, w_step = 0;
  while (d->time < 10 * tau) {
    mj_step1(m, d);
    w_step = kN * d->qvel[0];  // the speed the drive sees this step
    d->ctrl[0] = 10;           // more than the voltage line gives: full voltage
    StepDrives(d, &drives, dt);
    mj_step2(m, d);
    const double w = kN * d->qvel[0];
    if (t63 < 0 && w >= (1 - std::exp(-1.0)) * n0) t63 = d->time;
  }
  EXPECT_NEAR(kN * d->qvel[0], n0, kInSim * n0);
  EXPECT_NEAR(t63, tau, kInSim * tau);
  EXPECT_EQ(drives[0].at_voltage, drives[0].steps);
  EXPECT_NEAR(drives[0].peak_speed, w_step, kRoundoff * n0);
}

TEST(SimDrive, StallOnTheSimulatedHingeIsTheCurrentLimit) {
  ModelPtr model = LoadModelFromString(HingeXml(20), "drive_rig");
  mjModel* m = model.get();
  std::vector<ActuatorDrive> drives =
      SetUpDrives(m, DriveConfig{}, "test", std::vector<char>(m->nu, 0));
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  mj_step1(m, d);
  d->ctrl[0] = 10;
  StepDrives(d, &drives, m->opt.timestep);
  EXPECT_NEAR(d->ctrl[0], 30.2e-3 * 20, kRoundoff);
  EXPECT_EQ(drives[0].at_current, 1);
  // the widened ctrlrange holds what the drive can give
  EXPECT_GE(m->actuator_ctrlrange[1], 30.2e-3 * 20);
}

TEST(SimDrive, OverridesAndTheirErrors) {
  ModelPtr model = LoadModelFromString(HingeXml(20), "drive_rig");
  mjModel* m = model.get();
  DriveConfig c;
  DriveOverride o;
  o.group = "hinge";
  o.gearhead = 11.6;
  o.supply_voltage = 48;
  o.line = 7;
  c.overrides.push_back(o);
  std::vector<ActuatorDrive> drives =
      SetUpDrives(m, c, "s.yaml", std::vector<char>(m->nu, 0));
  EXPECT_NEAR(m->actuator_gear[0], 11.6, kRoundoff);
  EXPECT_NEAR(m->dof_armature[0], 142e-7 * 11.6 * 11.6, kRoundoff);
  EXPECT_NEAR(drives[0].drive.spec().supply_voltage, 48, 0);
  EXPECT_NEAR(drives[0].ratio, 11.6, kRoundoff);

  const auto error = [](const DriveOverride& bad) {
    return SetUpError(LoadModelFromString(HingeXml(20), "drive_rig"), bad);
  };
  DriveOverride bad;
  bad.group = "hinge";
  bad.motor = "RE99";
  bad.line = 3;
  bad.motor_line = 4;
  std::string e = error(bad);
  EXPECT_NE(e.find("s.yaml:4: 'drive_overrides.hinge.motor': unknown motor "
                   "'RE99'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("RE40_148867"), std::string::npos) << e;
  bad = DriveOverride{};
  bad.group = "hinge";
  bad.screw_lead = 0.003;
  bad.screw_lead_line = 5;
  e = error(bad);
  EXPECT_NE(e.find("s.yaml:5: 'drive_overrides.hinge.screw_lead'"),
            std::string::npos)
      << e;
  bad = DriveOverride{};
  bad.group = "hinge";
  bad.motor = "SERVO";
  bad.motor_line = 6;
  e = error(bad);
  EXPECT_NE(e.find("s.yaml:6:"), std::string::npos) << e;
  bad = DriveOverride{};
  bad.group = "elbow";
  bad.line = 2;
  e = error(bad);
  EXPECT_NE(e.find("s.yaml:2: 'drive_overrides.elbow'"), std::string::npos)
      << e;
}

TEST(SimDrive, TheRobotHasADriveOnEveryActuator) {
  ModelPtr model = LoadModel(DefaultModelPath());
  mjModel* m = model.get();
  ASSERT_TRUE(HasDriveData(m));
  const int knee = RequireId(m, mjOBJ_ACTUATOR, "left_knee");
  const double gear0 = m->actuator_gear[6 * knee];
  std::vector<ActuatorDrive> drives =
      SetUpDrives(m, DriveConfig{}, "test", std::vector<char>(m->nu, 0));
  ASSERT_EQ(static_cast<int>(drives.size()), m->nu);
  const ActuatorDrive& k = drives[knee];
  EXPECT_EQ(k.motor, "RE40_148867");
  // motor rad per metre of screw: 2 pi 5.8 / 2 mm
  EXPECT_NEAR(k.ratio, 2 * M_PI * 5.8 / 0.002, kRoundoff * k.ratio);
  EXPECT_NEAR(m->actuator_gear[6 * knee], gear0, 0);
  // 7580 rpm at 2 mm and 5.8:1 is 43.6 mm/s of screw (MOTORS.md: 46 mm/s at
  // 8000 rpm)
  EXPECT_NEAR(k.no_load_speed / k.ratio, 0.0436, kThreeDigits);
  EXPECT_NEAR(k.drive.spec().current_limit, 24, 0);
}

// the unknown windings' constants, the reduction's efficiency and a reducer's
// input-speed limit, each changed by drive_overrides
TEST(SimDrive, MotorConstantsEfficiencyAndReducerLimit) {
  ModelPtr model = LoadModel(DefaultModelPath());
  mjModel* m = model.get();
  DriveConfig c;
  DriveOverride thigh;
  thigh.group = "thigh";
  thigh.constants.kM = 0.025;
  thigh.constants.kn = 400;
  thigh.constants.R25 = 0.3;
  thigh.constants.I0 = 0.1;
  thigh.constants_line = 9;
  c.overrides.push_back(thigh);
  DriveOverride roll;
  roll.group = "left_ankle_roll";
  roll.efficiency = 0.7;
  roll.reducer_max_input_speed = 100;  // [rpm]
  roll.reducer_line = 11;
  c.overrides.push_back(roll);
  std::vector<ActuatorDrive> drives =
      SetUpDrives(m, c, "s.yaml", std::vector<char>(m->nu, 0));
  ActuatorDrive& t = drives[RequireId(m, mjOBJ_ACTUATOR, "right_thigh")];
  const MotorSpec& mo = t.drive.spec().motor;
  EXPECT_EQ(mo.kM, 0.025);
  EXPECT_EQ(mo.kn, 400);
  EXPECT_EQ(mo.R25, 0.3);
  EXPECT_EQ(mo.I0, 0.1);
  // the rest stays the catalogue's RE 35 15 V (model/motors.csv)
  EXPECT_NEAR(mo.nominal_torque, 0.077, kRoundoff);
  EXPECT_NEAR(t.rated_torque, 0.077, kRoundoff);
  // no-load speed at 15 V: kn (U - R I0)
  EXPECT_NEAR(t.no_load_speed / (M_PI / 30), 400 * (15 - 0.3 * 0.1),
              kRoundoff * 1e4);
  // the current limit at the new kM: the ctrlrange follows
  EXPECT_NEAR(m->actuator_ctrlrange[2 * t.actuator + 1],
              0.025 * t.drive.spec().current_limit /
                  (t.drive.spec().efficiency * t.drive.spec().model_efficiency),
              kRoundoff);

  ActuatorDrive& r = drives[RequireId(m, mjOBJ_ACTUATOR, "left_ankle_roll")];
  EXPECT_EQ(r.drive.spec().efficiency, 0.7);
  EXPECT_NEAR(r.reducer_max_input_speed, 100 * M_PI / 30, kRoundoff);
  // the other side keeps the model's (RV-6E's 100 rpm out x 48.5)
  EXPECT_NEAR(drives[RequireId(m, mjOBJ_ACTUATOR, "right_ankle_roll")]
                  .reducer_max_input_speed,
              4850 * M_PI / 30, kRoundoff);
  // counted over the steps: the reducer's input is the motor / gearhead
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  ASSERT_GT(r.gearhead, 1);
  const double per_rpm = M_PI / 30 * r.gearhead / r.ratio;  // joint rad/s
  d->qvel[r.dof] = 150 * per_rpm;
  StepDrives(d, &drives, m->opt.timestep);
  EXPECT_EQ(r.over_reducer_input, 1);
  d->qvel[r.dof] = -50 * per_rpm;
  StepDrives(d, &drives, m->opt.timestep);
  EXPECT_EQ(r.over_reducer_input, 1);
  d->qvel[r.dof] = -101 * per_rpm;
  StepDrives(d, &drives, m->opt.timestep);
  EXPECT_EQ(r.over_reducer_input, 2);

  const auto error = [](const DriveOverride& bad) {
    return SetUpError(LoadModel(DefaultModelPath()), bad);
  };
  // a screw, and the elbow's gearhead alone, have no reducer (the model
  // gives them no reducer limit)
  for (const char* g : {"knee", "elbow"}) {
    DriveOverride bad;
    bad.group = g;
    bad.reducer_max_input_speed = 3000;
    bad.reducer_line = 4;
    const std::string e = error(bad);
    EXPECT_NE(e.find(std::string("s.yaml:4: 'drive_overrides.") + g +
                     ".reducer_max_input_speed': 3000 rpm for actuator "
                     "'left_" +
                     g + "', which has no RV or Harmonic Drive reducer"),
              std::string::npos)
        << e;
  }
  DriveOverride servo;
  servo.group = "wrist";
  servo.constants.R25 = 1;
  servo.constants_line = 5;
  std::string e = error(servo);
  EXPECT_NE(e.find("s.yaml:5: 'drive_overrides.wrist.motor_constants': "
                   "actuator 'left_wrist' has an RC servo"),
            std::string::npos)
      << e;
  // a constant the drive cannot run with: the entry's line and the value
  DriveOverride zero;
  zero.group = "thigh";
  zero.constants.kn = -1;
  zero.line = 8;
  zero.constants_line = 9;
  e = error(zero);
  EXPECT_NE(e.find("s.yaml:8: drive of actuator 'left_thigh'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("kn"), std::string::npos) << e;
}

// the catalogue's DC motors (model/motors.csv) against the no-load speeds
// MOTORS.md (and, for the design study's larger motors, their catalogue
// pages) give for them at their nominal voltage: a figure typed wrong in the
// table shows here
TEST(SimDrive, TheCatalogueGivesItsNoLoadSpeeds) {
  ModelPtr model = LoadModel(DefaultModelPath());
  const struct {
    const char* motor;
    double n0;  // [rpm]
  } sheet[] = {
      {"RE40_148867", 7580},  // §1 A [F]
      {"RE40_148877", 7590},  // §1, 48 V [F]
      {"RE35_273757", 5990},  // §2 [F3]
      {"RE35_30V", 7340},     // §2 [I]
      {"RE35_323890", 7820},  // §2 [I]
      // the larger motors of the design study (model/README.md "Drives")
      {"RE50_578296", 5950},     // maxon page [F]
      {"RE50_578298", 4900},     // maxon page [F]
      {"EC4P30_305013", 16700},  // maxon page [F]
      {"EC4P30_305015", 16500},  // maxon page [F]
  };
  for (const auto& e : sheet) {
    SCOPED_TRACE(e.motor);
    MotorSpec m;
    ASSERT_TRUE(FindMotor(model.get(), e.motor, &m));
    EXPECT_NEAR(NoLoadSpeedRpm(m, m.nominal_voltage), e.n0,
                kNoLoadSpeedAgreement * e.n0);
  }
}

// the reducers' input-speed limits the model gives (scripts/gen_model.py,
// model/README.md "Drives"): the RV-6E's 100 rpm out at the thesis's RV
// ratios after the gearhead, the Harmonic Drive CSF-14's 8500 rpm on the
// motor shaft; none on the screws, the elbow's gearhead and the servos
TEST(SimDrive, TheModelsReducerInputSpeedLimits) {
  ModelPtr model = LoadModel(DefaultModelPath());
  mjModel* m = model.get();
  const std::vector<ActuatorDrive> drives =
      SetUpDrives(m, DriveConfig{}, "test", std::vector<char>(m->nu, 0));
  const struct {
    const char* actuator;
    double rpm;
  } expect[] = {{"left_waist_yaw", 7100},  {"right_waist_roll", 5050},
                {"left_ankle_roll", 4850}, {"right_armpit", 8500},
                {"left_shoulder", 8500},   {"left_knee", 0},
                {"right_thigh", 0},        {"left_elbow", 0},
                {"neck_pitch", 0}};
  for (const auto& e : expect) {
    SCOPED_TRACE(e.actuator);
    const ActuatorDrive& a = drives[RequireId(m, mjOBJ_ACTUATOR, e.actuator)];
    EXPECT_NEAR(a.reducer_max_input_speed, e.rpm * kRpmToRadS,
                kRoundoff * e.rpm);
  }
  // counted, not clamped: the armpit's HD sees the motor speed itself
  std::vector<ActuatorDrive> run = drives;
  ActuatorDrive& arm = run[RequireId(m, mjOBJ_ACTUATOR, "right_armpit")];
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  d->qvel[arm.dof] = 8600 * kRpmToRadS / arm.ratio;
  d->ctrl[arm.actuator] = 0.01;
  StepDrives(d, &run, m->opt.timestep);
  EXPECT_EQ(arm.over_reducer_input, 1);
  EXPECT_NE(d->ctrl[arm.actuator], 0);  // the drive still brakes or drives
  d->qvel[arm.dof] = -8400 * kRpmToRadS / arm.ratio;
  StepDrives(d, &run, m->opt.timestep);
  EXPECT_EQ(arm.over_reducer_input, 1);
}

// the speed as the no-load speed n0 in place of kn: kn = n0 / (U - R I0) at
// the motor's nominal voltage; both given, they must agree
TEST(SimDrive, NoLoadSpeedInPlaceOfTheSpeedConstant) {
  const auto thigh = [](double kn, double n0) {
    DriveOverride o;
    o.group = "thigh";
    o.line = 8;
    o.constants.kn = kn;
    o.constants.n0 = n0;
    o.constants.R25 = 0.3;
    o.constants.I0 = 0.1;
    o.constants_line = 9;
    o.no_load_speed_line = 10;
    return o;
  };
  const auto set_up = [](const DriveOverride& o) {
    ModelPtr model = LoadModel(DefaultModelPath());
    DriveConfig c;
    c.overrides.push_back(o);
    const std::vector<ActuatorDrive> drives =
        SetUpDrives(model.get(), c, "s.yaml", std::vector<char>(model->nu, 0));
    return drives[RequireId(model.get(), mjOBJ_ACTUATOR, "left_thigh")];
  };
  // the RE 35 15 V row: nominal 15 V (model/motors.csv)
  const double drop = 15 - 0.3 * 0.1;
  const ActuatorDrive a = set_up(thigh(NAN, 6000));
  EXPECT_NEAR(a.drive.spec().motor.kn, 6000 / drop, kRoundoff);
  // the run's no-load speed (at the 15 V supply) is the given one
  EXPECT_NEAR(a.no_load_speed / kRpmToRadS, 6000, kRoundoff * 6000);
  // both, agreeing within kNoLoadSpeedAgreement: kn stays as given
  const double kn = 6000 / drop * (1 + 0.5 * kNoLoadSpeedAgreement);
  EXPECT_EQ(set_up(thigh(kn, 6000)).drive.spec().motor.kn, kn);
  // both, apart: the no-load speed's line and key, both values
  const double apart = 6000 / drop * (1 + 2 * kNoLoadSpeedAgreement);
  const std::string e =
      SetUpError(LoadModel(DefaultModelPath()), thigh(apart, 6000));
  EXPECT_NE(e.find("s.yaml:10: 'drive_overrides.thigh.motor_constants."
                   "no_load_speed': 6000 rpm for actuator 'left_thigh' "
                   "disagrees with speed_constant"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("give one of them"), std::string::npos) << e;
  // a no-load current whose drop R I0 eats the nominal voltage
  DriveOverride drop_all = thigh(NAN, 6000);
  drop_all.constants.I0 = 10;
  drop_all.constants.R25 = 2;
  EXPECT_NE(SetUpError(LoadModel(DefaultModelPath()), drop_all)
                .find("s.yaml:10: 'drive_overrides.thigh.motor_constants."
                      "no_load_speed'"),
            std::string::npos);
}

}  // namespace
}  // namespace kubir
