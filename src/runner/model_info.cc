#include "runner/model_info.h"

#include <vector>

#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/model_data.h"
#include "sim/model_stats.h"
#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

nlohmann::json Describe(const std::string& path, const mjModel* m, mjData* d,
                        const std::string& pose) {
  using nlohmann::json;
  json j;
  j["model"] = path;
  j["pose"] = pose;
  j["nq"] = m->nq;
  j["nv"] = m->nv;
  j["nu"] = m->nu;
  j["timestep"] = m->opt.timestep;
  j["total_mass_kg"] = TotalMass(m);
  j["height_m"] = RobotHeight(m, d);

  // actuated joints by group
  json groups = json::object();
  const std::vector<std::string> joints = ActuatedJoints(m);
  for (const std::string& jn : joints) {
    std::string g = JointGroup(jn);
    groups[g.empty() ? "other" : g].push_back(jn);
  }
  j["actuated_joints"] = static_cast<int>(joints.size());
  j["groups"] = groups;

  // four-bar loops
  json loops = json::array();
  const std::vector<LinkageLoop> ll = FindLinkageLoops(m);
  for (const LinkageLoop& l : ll) {
    const double q = HingeAngle(m, d, l);
    loops.push_back({{"joint", l.joint},
                     {"angle_rad", q},
                     {"beta_rad", Beta(l, q)},
                     {"screw_length_m", ScrewLength(m, d, l)},
                     {"screw_length_analytic_m", ScrewLengthAt(l, q)},
                     {"moment_arm_m", MomentArmAt(l, q)},
                     {"loop_gap_m", LoopGap(m, d, l)}});
  }
  j["fourbar_loops"] = loops;
  j["max_loop_gap_m"] = MaxLoopGap(m, d, ll);

  // actuators
  json acts = json::array();
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = Name(m, mjOBJ_ACTUATOR, a);
    const std::vector<double> rated = Numeric(m, "rated_torque/" + name);
    const std::vector<double> red = Numeric(m, "reduction/" + name);
    json row = {{"name", name},
                {"joint", Name(m, mjOBJ_JOINT, m->actuator_trnid[2 * a])},
                {"gear", m->actuator_gear[6 * a]},
                {"ctrl_min", m->actuator_ctrlrange[2 * a]},
                {"ctrl_max", m->actuator_ctrlrange[2 * a + 1]}};
    if (!rated.empty()) row["rated_motor_torque_Nm"] = rated[0];
    if (!red.empty()) row["reduction"] = red[0];
    acts.push_back(row);
  }
  j["actuators"] = acts;
  return j;
}

}  // namespace

nlohmann::json ModelInfo(const std::string& path, const std::string& pose,
                         std::string* warning) {
  ModelPtr m = LoadModel(path);
  DataPtr d = MakeData(m.get());
  std::string key = pose;
  if (key == "qpos0" || (key == "stand" && m->nkey == 0)) {
    key = "qpos0";
    mj_forward(m.get(), d.get());
  } else {
    ResetToKeyframe(m.get(), d.get(), key);
  }
  nlohmann::json j = Describe(path, m.get(), d.get(), key);
  warning->clear();
  if (WarningCount(d.get()) > 0) *warning = DescribeWarnings(d.get())[0];
  return j;
}

}  // namespace kubir
