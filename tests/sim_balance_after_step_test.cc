// BalanceProbe::EvaluateAfterStep reuses the body accelerations (cacc) that
// mj_step2's sensor stage computed: on KUBIR standing and swaying under a PD
// hold, with the step's state put back the way the runner's log sample does
// it, every double of the read-out equals Evaluate's (which runs
// mj_rnePostConstraint again); and StepComputesBodyAccelerations is true
// exactly for the sensors that make MuJoCo 2.2.2 compute cacc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "model_test_util.h"
#include "sim/balance.h"
#include "sim/handlers.h"
#include "sim/model_stats.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

constexpr int kSteps = 600;           // 0.6 s at 1 ms: settling, then swaying
constexpr int kSampleEvery = 7;       // log-like samples, not on a round period
constexpr double kSwayTorque = 50.0;  // hip roll motor torque of the sway [N m]

// bit-equal doubles (== would take -0 for +0)
bool Same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameState(const BalanceState& a, const BalanceState& b, int k) {
  const double x[] = {a.zmp.x(),           a.zmp.y(),           a.zmp_margin,
                      a.fz_model,          a.cop.x(),           a.cop.y(),
                      a.com.x(),           a.com.y(),           a.com.z(),
                      a.feet[0].force.z(), a.feet[1].force.z(), a.ground_z,
                      a.fz_contact};
  const double y[] = {b.zmp.x(),           b.zmp.y(),           b.zmp_margin,
                      b.fz_model,          b.cop.x(),           b.cop.y(),
                      b.com.x(),           b.com.y(),           b.com.z(),
                      b.feet[0].force.z(), b.feet[1].force.z(), b.ground_z,
                      b.fz_contact};
  for (size_t i = 0; i < sizeof x / sizeof x[0]; ++i)
    EXPECT_TRUE(Same(x[i], y[i]))
        << "step " << k << " value " << i << ": " << x[i] << " vs " << y[i];
}

TEST(BalanceAfterStep, ReusesTheStepsCaccBitForBit) {
  InstallMujocoHandlers();
  testing::SwayingStand robot(kSwayTorque);
  ASSERT_TRUE(robot.found());
  const mjModel* m = robot.m();
  mjData* d = robot.d();
  ASSERT_TRUE(StepComputesBodyAccelerations(m));
  BalanceProbe probe(m);
  std::vector<double> qpos(m->nq), qvel(m->nv), act(m->na);
  std::vector<double> next_qpos(m->nq), next_qvel(m->nv), next_act(m->na);
  int samples = 0;
  for (int k = 0; k < kSteps; ++k) {
    mj_step1(m, d);
    robot.Control();  // the hold and the hips' sway
    const bool sample = k % kSampleEvery == 0;
    const double t = d->time;
    if (sample) {
      qpos.assign(d->qpos, d->qpos + m->nq);
      qvel.assign(d->qvel, d->qvel + m->nv);
      act.assign(d->act, d->act + m->na);
    }
    mj_step2(m, d);
    if (!sample) continue;
    // the state of the step put back, as the runner's log sample does
    next_qpos.assign(d->qpos, d->qpos + m->nq);
    next_qvel.assign(d->qvel, d->qvel + m->nv);
    next_act.assign(d->act, d->act + m->na);
    const double t_next = d->time;
    std::copy(qpos.begin(), qpos.end(), d->qpos);
    std::copy(qvel.begin(), qvel.end(), d->qvel);
    std::copy(act.begin(), act.end(), d->act);
    d->time = t;
    BalanceState reused, recomputed;
    probe.EvaluateAfterStep(m, d, &reused);
    const std::vector<double> cacc(d->cacc, d->cacc + 6 * m->nbody);
    probe.Evaluate(m, d, &recomputed);  // mj_rnePostConstraint again
    for (int i = 0; i < 6 * m->nbody; ++i)
      ASSERT_TRUE(Same(cacc[i], d->cacc[i])) << "step " << k << " cacc " << i;
    ExpectSameState(reused, recomputed, k);
    ++samples;
    std::copy(next_qpos.begin(), next_qpos.end(), d->qpos);
    std::copy(next_qvel.begin(), next_qvel.end(), d->qvel);
    std::copy(next_act.begin(), next_act.end(), d->act);
    d->time = t_next;
  }
  EXPECT_EQ(WarningCount(d), 0);
  std::printf("%d samples bit-identical\n", samples);
}

std::string WithSensors(const std::string& sensors,
                        const std::string& option = "") {
  return R"(<mujoco><option>)" + option + R"(</option><worldbody>
  <body name="b"><freejoint/><geom type="box" size="0.1 0.1 0.1"/>
    <site name="s"/></body></worldbody>
  <actuator><motor name="a" joint="j"/></actuator>
  <sensor>)" +
         sensors + R"(</sensor></mujoco>)";
}

bool Computes(const std::string& sensors, const std::string& option = "") {
  // the motor needs a hinge: a second body with one
  std::string xml = WithSensors(sensors, option);
  const std::string body = R"(<body name="c" pos="0 0 1"><joint name="j"/>
    <geom type="sphere" size="0.05"/></body></worldbody>)";
  xml.replace(xml.find("</worldbody>"), std::strlen("</worldbody>"), body);
  ModelPtr model = LoadModelFromString(xml, "sensor model");
  return StepComputesBodyAccelerations(model.get());
}

TEST(BalanceAfterStep, KnowsWhichSensorsMakeTheStepComputeCacc) {
  InstallMujocoHandlers();
  EXPECT_FALSE(Computes(""));
  EXPECT_FALSE(Computes(R"(<gyro site="s"/><jointpos joint="j"/>)"));
  EXPECT_FALSE(Computes(R"(<touch site="s"/><actuatorfrc actuator="a"/>)"));
  EXPECT_TRUE(Computes(R"(<accelerometer site="s"/>)"));
  EXPECT_TRUE(Computes(R"(<force site="s"/>)"));
  EXPECT_TRUE(Computes(R"(<touch site="s"/><torque site="s"/>)"));
  EXPECT_FALSE(
      Computes(R"(<accelerometer site="s"/>)", R"(<flag sensor="disable"/>)"));
}

}  // namespace
}  // namespace kubir
