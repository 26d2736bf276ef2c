// BalanceState::ground_z (eq 5.7 on raised ground, the plane of the ZMP and
// the CoPs on terrain) is the contacts' normal-force-weighted height, not
// their plain mean: two loose feet at rest, the heavy one on a step, the
// light one on the floor.
#include <gtest/gtest.h>

#include <string>

#include "sim/balance.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

constexpr double kStepTop = 0.10;    // the step's top face [m]
constexpr double kHeavyMass = 30.0;  // the foot on the step [kg]
constexpr double kLightMass = 10.0;  // the foot on the floor [kg]
// the contact points lie half the soft-contact penetration below the
// surfaces (a fraction of a mm at these loads): 1 mm, well under the 25 mm
// between the weighted height (75 mm) and the plain mean (50 mm) [m]
constexpr double kHeightTol = 1e-3;
// at rest each foot carries its weight; settling leaves < 1 % [-]
constexpr double kForceRelTol = 0.01;

std::string Scene() {
  const std::string heavy = std::to_string(kHeavyMass);
  const std::string light = std::to_string(kLightMass);
  const std::string z_step = std::to_string(kStepTop + 0.011);
  return R"(<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <geom name="step" type="box" pos="0 0.2 )" +
         std::to_string(kStepTop / 2) + R"(" size="0.3 0.1 )" +
         std::to_string(kStepTop / 2) + R"("/>
    <body name="left_foot" pos="0 0.2 )" +
         z_step + R"(">
      <freejoint/>
      <geom name="left_sole" type="box" size="0.1 0.05 0.01" mass=")" +
         heavy + R"("/>
    </body>
    <body name="right_foot" pos="0 -0.2 0.011">
      <freejoint/>
      <geom name="right_sole" type="box" size="0.1 0.05 0.01" mass=")" +
         light + R"("/>
    </body>
  </worldbody>
</mujoco>)";
}

TEST(GroundHeight, IsTheNormalForceWeightedContactHeight) {
  ModelPtr model = LoadModelFromString(Scene(), "two-height scene");
  const mjModel* m = model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  for (int k = 0; k < 1000; ++k) mj_step(m, d);  // 2 s: at rest
  mj_forward(m, d);
  BalanceProbe probe(m);
  BalanceState st;
  probe.EvaluateContacts(m, d, &st);

  const double g = -m->opt.gravity[2];
  const double fl = st.feet[0].force.z(), fr = st.feet[1].force.z();
  EXPECT_NEAR(fl, kHeavyMass * g, kForceRelTol * kHeavyMass * g);
  EXPECT_NEAR(fr, kLightMass * g, kForceRelTol * kLightMass * g);
  // 3:1 on the step: 75 mm weighted, 50 mm the mean of the contacts
  const double weighted =
      (kStepTop * kHeavyMass + 0 * kLightMass) / (kHeavyMass + kLightMass);
  EXPECT_NEAR(st.ground_z, weighted, kHeightTol);
  std::printf("ground_z %.5f m (weighted %.5f, mean %.5f); Fz %.2f / %.2f N\n",
              st.ground_z, weighted, kStepTop / 2, fl, fr);
}

}  // namespace
}  // namespace kubir
