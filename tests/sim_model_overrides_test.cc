// Model overrides (sim/model_overrides.h): each one really changes the
// compiled model (ratings, ctrl ranges, screw gears and armature, masses),
// the screw gear stays eq 4.4's motor torque with the new lead, bad groups
// are refused naming the file and line, and no override leaves the model
// bit for bit as compiled.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "analytic/motor_load.h"
#include "sim/handlers.h"
#include "sim/model_data.h"
#include "sim/model_overrides.h"
#include "sim/model_stats.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

// a product of two doubles against the same product: round-off only
constexpr double kRoundoff = 1e-12;

double Rated(const mjModel* m, const std::string& name) {
  return RequireNumeric(m, "rated_torque/" + name, 1)[0];
}

class ModelOverridesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    base_ = LoadModel(DefaultModelPath());
    m_ = LoadModel(DefaultModelPath());
  }
  int Act(const std::string& name) const {
    return RequireId(base_.get(), mjOBJ_ACTUATOR, name);
  }
  int SlideDof(const std::string& name) const {
    return base_
        ->jnt_dofadr[RequireId(base_.get(), mjOBJ_JOINT, name + "_screw")];
  }
  ModelPtr base_, m_;
};

TEST_F(ModelOverridesTest, GroupsNameTheExpectedActuators) {
  EXPECT_EQ(GroupActuators(m_.get(), "knee").size(), 2u);
  EXPECT_EQ(GroupActuators(m_.get(), "left_knee").size(), 1u);
  EXPECT_EQ(GroupActuators(m_.get(), "leg").size(), 12u);
  EXPECT_EQ(GroupActuators(m_.get(), "head").size(), 3u);
  EXPECT_EQ(GroupActuators(m_.get(), "screw").size(), 6u);
  EXPECT_EQ(GroupActuators(m_.get(), "all").size(),
            static_cast<size_t>(m_->nu));
  EXPECT_TRUE(GroupActuators(m_.get(), "kne").empty());
}

TEST_F(ModelOverridesTest, RatingScaleChangesRatingAndCtrlRangeOfItsGroup) {
  ModelOverrides o;
  o.motors.push_back({"knee", 1.5, 2.0, 0, 3});
  const AppliedOverrides r = ApplyModelOverrides(m_.get(), o, "t.yaml");
  for (const char* n : {"left_knee", "right_knee"}) {
    const int a = Act(n);
    EXPECT_NEAR(Rated(m_.get(), n), 1.5 * Rated(base_.get(), n), kRoundoff);
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(m_->actuator_ctrlrange[2 * a + k],
                  3.0 * base_->actuator_ctrlrange[2 * a + k], kRoundoff);
    EXPECT_EQ(m_->actuator_gear[6 * a], base_->actuator_gear[6 * a]);
  }
  // the others untouched
  const int thigh = Act("left_thigh");
  EXPECT_EQ(Rated(m_.get(), "left_thigh"), Rated(base_.get(), "left_thigh"));
  EXPECT_EQ(m_->actuator_ctrlrange[2 * thigh + 1],
            base_->actuator_ctrlrange[2 * thigh + 1]);
  ASSERT_EQ(r.actuators.size(), 2u);
  EXPECT_NEAR(r.actuators[0].rated_torque, 1.5 * 0.181, kRoundoff);
}

TEST_F(ModelOverridesTest, ScrewLeadSetsGearAndArmatureByEq44) {
  constexpr double kLead = 0.001;  // half the model's 2 mm
  ModelOverrides o;
  o.motors.push_back({"leg", 1, 1, kLead, 2});
  ApplyModelOverrides(m_.get(), o, "t.yaml");
  const double eta = RequireNumeric(m_.get(), "screw_efficiency", 1)[0];
  const double head = RequireNumeric(m_.get(), "gearhead", 1)[0];
  motor_load::ScrewDrive drive;
  drive.lead = kLead;
  drive.efficiency = eta;
  drive.reduction = 1 / head;
  for (const char* n : {"left_thigh", "right_knee", "left_ankle_pitch"}) {
    const int a = Act(n);
    const double gear = m_->actuator_gear[6 * a];
    EXPECT_NEAR(gear, 2 * base_->actuator_gear[6 * a], kRoundoff * gear);
    // ctrl is eq 4.4's motor torque for the screw force gear * ctrl
    EXPECT_NEAR(motor_load::MotorTorque(drive, 1000.0), 1000.0 / gear,
                kRoundoff);
    const int dof = SlideDof(n);
    EXPECT_NEAR(m_->dof_armature[dof], 4 * base_->dof_armature[dof],
                kRoundoff * m_->dof_armature[dof]);
  }
  // direct-drive leg motors keep their gear
  const int yaw = Act("left_waist_yaw");
  EXPECT_EQ(m_->actuator_gear[6 * yaw], base_->actuator_gear[6 * yaw]);
  // mj_setConst ran: the reflected inertia is in the inverse weights
  const int dof = SlideDof("left_knee");
  EXPECT_LT(m_->dof_invweight0[dof], base_->dof_invweight0[dof]);
}

TEST_F(ModelOverridesTest, BodyMassScaleScalesMassesInertiasAndSubtrees) {
  ModelOverrides o;
  o.body_mass_scale = 0.8;
  const AppliedOverrides r = ApplyModelOverrides(m_.get(), o, "t.yaml");
  EXPECT_NEAR(TotalMass(m_.get()), 0.8 * TotalMass(base_.get()), 1e-9);
  EXPECT_NEAR(r.total_mass, TotalMass(m_.get()), kRoundoff);
  const int trunk = RequireId(m_.get(), mjOBJ_BODY, "trunk");
  EXPECT_NEAR(m_->body_mass[trunk], 0.8 * base_->body_mass[trunk], kRoundoff);
  EXPECT_NEAR(m_->body_inertia[3 * trunk + 1],
              0.8 * base_->body_inertia[3 * trunk + 1], kRoundoff);
  const int pelvis = RequireId(m_.get(), mjOBJ_BODY, "pelvis");
  EXPECT_NEAR(m_->body_subtreemass[pelvis],
              0.8 * base_->body_subtreemass[pelvis], 1e-9);
}

TEST_F(ModelOverridesTest, NoOverrideLeavesTheModelAsCompiled) {
  ApplyModelOverrides(m_.get(), ModelOverrides{}, "t.yaml");
  ASSERT_EQ(m_->nbuffer, base_->nbuffer);
  EXPECT_EQ(std::memcmp(m_->buffer, base_->buffer, m_->nbuffer), 0);
}

TEST_F(ModelOverridesTest, NoslipIterationsSetTheOptionAndNothingElse) {
  ASSERT_EQ(base_->opt.noslip_iterations, 0);  // kubir.xml: MuJoCo's default
  ModelOverrides o;
  o.noslip_iterations = 20;
  EXPECT_FALSE(o.Empty());
  const AppliedOverrides r = ApplyModelOverrides(m_.get(), o, "t.yaml");
  EXPECT_EQ(m_->opt.noslip_iterations, 20);
  EXPECT_EQ(r.noslip_iterations, 20);
  // no model constant changes (no mj_setConst for an option)
  ASSERT_EQ(m_->nbuffer, base_->nbuffer);
  EXPECT_EQ(std::memcmp(m_->buffer, base_->buffer, m_->nbuffer), 0);
  mjOption opt = m_->opt;
  opt.noslip_iterations = base_->opt.noslip_iterations;
  EXPECT_EQ(std::memcmp(&opt, &base_->opt, sizeof(mjOption)), 0);
}

// the message for `o`, or "" when it was accepted
std::string ErrorOf(mjModel* m, const ModelOverrides& o) {
  try {
    ApplyModelOverrides(m, o, "design.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(ModelOverridesTest, BadGroupsAreRefusedNamingFileLineAndGroup) {
  ModelOverrides unknown;
  unknown.motors.push_back({"kne", 2, 1, 0, 7});
  const std::string e1 = ErrorOf(m_.get(), unknown);
  EXPECT_NE(e1.find("design.yaml:7: 'model_overrides.motors.kne'"),
            std::string::npos)
      << e1;
  EXPECT_NE(e1.find("knee"), std::string::npos) << e1;  // the known groups

  ModelOverrides twice;
  twice.motors.push_back({"leg", 2, 1, 0, 3});
  twice.motors.push_back({"left_knee", 2, 1, 0, 4});
  const std::string e2 = ErrorOf(m_.get(), twice);
  EXPECT_NE(e2.find("design.yaml:4:"), std::string::npos) << e2;
  EXPECT_NE(e2.find("also in group 'leg'"), std::string::npos) << e2;

  ModelOverrides no_screw;
  no_screw.motors.push_back({"arm", 1, 1, 0.004, 5});
  const std::string e3 = ErrorOf(m_.get(), no_screw);
  EXPECT_NE(e3.find("design.yaml:5:"), std::string::npos) << e3;
  EXPECT_NE(e3.find("no ball-screw actuator"), std::string::npos) << e3;
}

}  // namespace
}  // namespace kubir
