// The KUBIR model: it loads cleanly and has the joints, loops, masses and
// drive data of model/README.md.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "model_test_util.h"
#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/model_data.h"
#include "sim/model_stats.h"

namespace kubir {
namespace {

// thesis §2.1: 92 kg; each part within ±0.5 kg (model/README.md), the total
// within the same
constexpr double kMassTolerance = 0.5;
// thesis §2.1: 1.73 m; model/README.md: ± 0.02 m standing
constexpr double kHeightTolerance = 0.02;
// model/README.md per-part masses: kg, the split fixed by the §4.1 joint loads
constexpr double kPartTolerance = 0.5;

class ModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    m_ = LoadModel(testing::ScenePath());
    d_ = MakeData(m_.get());
  }
  ModelPtr m_;
  DataPtr d_;
};

TEST(MujocoVersion, LibraryMatchesHeader) {
  EXPECT_EQ(mj_version(), mjVERSION_HEADER);
}

TEST_F(ModelTest, LoadsAndStepsWithoutWarnings) {
  ResetToKeyframe(m_.get(), d_.get(), "stand");
  for (int i = 0; i < 10; ++i) mj_step(m_.get(), d_.get());
  EXPECT_EQ(WarningCount(d_.get()), 0);
  EXPECT_TRUE(MujocoWarnings().empty());
}

TEST_F(ModelTest, Has25ActuatedJointsWithExpectedNamesAndGroups) {
  std::set<std::string> expected = {"neck_pitch", "left_eye_yaw",
                                    "right_eye_yaw"};
  for (const char* side : {"left", "right"}) {
    for (const char* j :
         {"waist_yaw", "waist_roll", "thigh", "knee", "ankle_pitch",
          "ankle_roll", "armpit", "shoulder", "elbow", "wrist", "hand"}) {
      expected.insert(std::string(side) + "_" + j);
    }
  }
  ASSERT_EQ(expected.size(), 25u);
  const std::vector<std::string> joints = ActuatedJoints(m_.get());
  EXPECT_EQ(joints.size(), 25u);
  EXPECT_EQ(m_->nu, 25);
  EXPECT_EQ(std::set<std::string>(joints.begin(), joints.end()), expected);
  int legs = 0, arms = 0, head = 0;
  for (const std::string& j : joints) {
    const std::string g = JointGroup(j);
    legs += g == "leg";
    arms += g == "arm";
    head += g == "head";
    // every actuated joint has an actuator of its own name
    EXPECT_GE(mj_name2id(m_.get(), mjOBJ_ACTUATOR, j.c_str()), 0) << j;
  }
  EXPECT_EQ(legs, 12);
  EXPECT_EQ(arms, 10);
  EXPECT_EQ(head, 3);
}

TEST_F(ModelTest, SixConnectLoopsOneForEachLegPitchJoint) {
  int connects = 0;
  for (int e = 0; e < m_->neq; ++e) connects += m_->eq_type[e] == mjEQ_CONNECT;
  EXPECT_EQ(connects, 6);
  const std::vector<LinkageLoop> loops = FindLinkageLoops(m_.get());
  ASSERT_EQ(loops.size(), 6u);
  for (const LinkageLoop& l : loops) {
    // the hinge is passive: no actuator acts on it directly
    for (int a = 0; a < m_->nu; ++a) {
      EXPECT_FALSE(m_->actuator_trntype[a] == mjTRN_JOINT &&
                   m_->actuator_trnid[2 * a] == l.hinge)
          << l.joint;
    }
    EXPECT_EQ(m_->actuator_trnid[2 * l.actuator], l.screw) << l.joint;
    EXPECT_GT(m_->dof_armature[m_->jnt_dofadr[l.screw]], 100.0) << l.joint;
  }
}

TEST_F(ModelTest, TotalMassAndPartSplit) {
  EXPECT_NEAR(TotalMass(m_.get()), 92.0, kMassTolerance);
  // subtree masses of the leg parts, each with its linkage (model/README.md)
  auto subtree = [&](const std::string& body) {
    return m_->body_subtreemass[RequireId(m_.get(), mjOBJ_BODY, body)];
  };
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    EXPECT_NEAR(subtree(s + "_foot"), 3.0, kPartTolerance);
    EXPECT_NEAR(subtree(s + "_ankle_link"), 3.0, kPartTolerance);
    EXPECT_NEAR(subtree(s + "_shank_link") - subtree(s + "_ankle_link"), 3.0,
                kPartTolerance);
    EXPECT_NEAR(subtree(s + "_thigh_link") - subtree(s + "_shank_link"), 5.0,
                kPartTolerance);
  }
  // support-leg joint loads of §4.1: 81 / 86 / 89 kgf above thigh/knee/ankle
  EXPECT_NEAR(92.0 - subtree("left_thigh_link"), 81.0, kPartTolerance);
  EXPECT_NEAR(92.0 - subtree("left_shank_link"), 86.0, kPartTolerance);
  EXPECT_NEAR(92.0 - subtree("left_ankle_link"), 89.0, kPartTolerance);
}

TEST_F(ModelTest, StandingHeight) {
  ResetToKeyframe(m_.get(), d_.get(), "stand");
  EXPECT_NEAR(RobotHeight(m_.get(), d_.get()), 1.73, kHeightTolerance);
  double zmin, zmax;
  RobotZExtent(m_.get(), d_.get(), &zmin, &zmax);
  // the soles rest on the floor (the keyframe sinks them 0.5 mm)
  EXPECT_NEAR(zmin, -0.0005, 1e-6);
}

TEST_F(ModelTest, RatedDataForEveryActuator) {
  for (int a = 0; a < m_->nu; ++a) {
    const std::string name = Name(m_.get(), mjOBJ_ACTUATOR, a);
    const std::vector<double> rated = Numeric(m_.get(), "rated_torque/" + name);
    ASSERT_EQ(rated.size(), 1u) << name;
    EXPECT_GT(rated[0], 0.0) << name;
    EXPECT_EQ(Numeric(m_.get(), "reduction/" + name).size(), 1u) << name;
    // limits: rated x peak factor (servo figures are already their maximum)
    const bool servo = rated[0] > 1.0;
    const double factor =
        Numeric(m_.get(), servo ? "servo_peak_factor" : "peak_factor").at(0);
    EXPECT_NEAR(m_->actuator_ctrlrange[2 * a + 1], rated[0] * factor, 1e-9)
        << name;
    EXPECT_NEAR(m_->actuator_ctrlrange[2 * a], -rated[0] * factor, 1e-9)
        << name;
  }
  // Table 2.1: knee and ankle pitch 0.181 N m, thigh 0.077 N m
  EXPECT_DOUBLE_EQ(Numeric(m_.get(), "rated_torque/left_knee").at(0), 0.181);
  EXPECT_DOUBLE_EQ(Numeric(m_.get(), "rated_torque/right_ankle_pitch").at(0),
                   0.181);
  EXPECT_DOUBLE_EQ(Numeric(m_.get(), "rated_torque/left_thigh").at(0), 0.077);
}

TEST_F(ModelTest, LinkageGearIsScrewForcePerMotorTorque) {
  // gear = eta 2 pi 5.8 / lead (MUJOCO_NOTES "Drive model")
  const double expected = 0.9 * 2 * M_PI * 5.8 / 0.002;
  for (const LinkageLoop& l : FindLinkageLoops(m_.get())) {
    EXPECT_NEAR(m_->actuator_gear[6 * l.actuator], expected, 1e-6) << l.joint;
  }
}

TEST_F(ModelTest, SensorsAndCameras) {
  for (const char* s :
       {"left_ankle_force", "left_ankle_torque", "right_ankle_force",
        "right_ankle_torque", "left_foot_accel", "right_foot_accel", "imu_gyro",
        "imu_accel"}) {
    EXPECT_GE(mj_name2id(m_.get(), mjOBJ_SENSOR, s), 0) << s;
  }
  for (const char* c : {"left_eye", "right_eye", "track", "side", "front"}) {
    EXPECT_GE(mj_name2id(m_.get(), mjOBJ_CAMERA, c), 0) << c;
  }
  // the eye cameras ride on the eye-yaw joints
  const int cam = RequireId(m_.get(), mjOBJ_CAMERA, "left_eye");
  const int body = m_->cam_bodyid[cam];
  EXPECT_EQ(m_->body_jntadr[body],
            RequireId(m_.get(), mjOBJ_JOINT, "left_eye_yaw"));
  // one jointpos and one jointvel sensor per actuated joint
  for (const std::string& j : ActuatedJoints(m_.get())) {
    EXPECT_GE(mj_name2id(m_.get(), mjOBJ_SENSOR, (j + "_pos").c_str()), 0) << j;
    EXPECT_GE(mj_name2id(m_.get(), mjOBJ_SENSOR, (j + "_vel").c_str()), 0) << j;
  }
}

TEST_F(ModelTest, OnlyTheFeetTouchTheGroundWhenStanding) {
  ResetToKeyframe(m_.get(), d_.get(), "stand");
  const int floor = RequireId(m_.get(), mjOBJ_GEOM, "floor");
  const int lf = RequireId(m_.get(), mjOBJ_BODY, "left_foot");
  const int rf = RequireId(m_.get(), mjOBJ_BODY, "right_foot");
  ASSERT_GT(d_->ncon, 0);
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int other = c.geom1 == floor ? c.geom2 : c.geom1;
    const int b = m_->geom_bodyid[other];
    EXPECT_TRUE(b == lf || b == rf) << Name(m_.get(), mjOBJ_BODY, b);
  }
}

}  // namespace
}  // namespace kubir
