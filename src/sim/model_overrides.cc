#include "sim/model_overrides.h"

#include <algorithm>
#include <set>

#include "sim/linkage.h"
#include "sim/model_data.h"
#include "sim/model_stats.h"
#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

// an actuator's joint kind: its name without the side ("left_knee" -> knee)
std::string Kind(const std::string& name) {
  for (const char* side : {"left_", "right_"}) {
    const std::string s(side);
    if (name.size() > s.size() && name.compare(0, s.size(), s) == 0)
      return name.substr(s.size());
  }
  return name;
}

std::string Where(const std::string& origin, int line) {
  return origin + (line > 0 ? ":" + std::to_string(line) : std::string());
}

// the id of numeric `name` holding one value, -1 if none
int ScalarNumeric(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  return id >= 0 && m->numeric_size[id] >= 1 ? id : -1;
}

}  // namespace

std::vector<int> GroupActuators(const mjModel* m, const std::string& group) {
  std::vector<int> out;
  if (group == "screw") {
    for (const LinkageLoop& l : FindLinkageLoops(m)) out.push_back(l.actuator);
    std::sort(out.begin(), out.end());
    return out;
  }
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = Name(m, mjOBJ_ACTUATOR, a);
    if (group == "all" || group == name || group == Kind(name) ||
        (!name.empty() && group == JointGroup(name))) {
      out.push_back(a);
    }
  }
  return out;
}

std::string KnownGroups(const mjModel* m) {
  std::set<std::string> groups = {"all"};
  if (!FindLinkageLoops(m).empty()) groups.insert("screw");
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = Name(m, mjOBJ_ACTUATOR, a);
    if (name.empty()) continue;
    groups.insert(Kind(name));
    if (!JointGroup(name).empty()) groups.insert(JointGroup(name));
  }
  std::string s;
  for (const std::string& g : groups) s += (s.empty() ? "" : ", ") + g;
  return s + " or an actuator's name";
}

AppliedOverrides ApplyModelOverrides(mjModel* m, const ModelOverrides& o,
                                     const std::string& origin) {
  AppliedOverrides applied;
  applied.body_mass_scale = o.body_mass_scale;
  if (o.noslip_iterations >= 0) m->opt.noslip_iterations = o.noslip_iterations;
  applied.noslip_iterations = m->opt.noslip_iterations;
  if (o.motors.empty() && o.body_mass_scale == 1) {
    applied.total_mass = TotalMass(m);
    return applied;
  }
  // the screw actuators and the lead their gear was built for
  std::vector<int> screw_of(m->nu, -1);  // actuator -> its slide joint
  for (const LinkageLoop& l : FindLinkageLoops(m))
    screw_of[l.actuator] = l.screw;
  const int lead_id = ScalarNumeric(m, "screw_lead");

  // every entry's actuators, each named by one entry only (checked before
  // anything changes)
  std::vector<int> owner(m->nu, -1);
  std::vector<std::vector<int>> members;
  for (size_t e = 0; e < o.motors.size(); ++e) {
    const MotorOverride& mo = o.motors[e];
    const std::string key = "model_overrides.motors." + mo.group;
    const std::string at = Where(origin, mo.line) + ": '" + key + "': ";
    std::vector<int> acts = GroupActuators(m, mo.group);
    if (acts.empty())
      throw Error(at + "the model has no actuator group '" + mo.group +
                  "' (groups: " + KnownGroups(m) + ")");
    for (int a : acts) {
      if (owner[a] >= 0)
        throw Error(at + "actuator '" + Name(m, mjOBJ_ACTUATOR, a) +
                    "' is also in group '" + o.motors[owner[a]].group +
                    "' (line " + std::to_string(o.motors[owner[a]].line) +
                    "): name each actuator in one group only");
      owner[a] = static_cast<int>(e);
      if (mo.rating_scale != 1 &&
          ScalarNumeric(m, "rated_torque/" + Name(m, mjOBJ_ACTUATOR, a)) < 0)
        throw Error(at + "rating_scale: actuator '" +
                    Name(m, mjOBJ_ACTUATOR, a) +
                    "' has no rated torque (numeric rated_torque/" +
                    Name(m, mjOBJ_ACTUATOR, a) + ") to scale");
      if ((mo.rating_scale != 1 || mo.ctrlrange_scale != 1) &&
          !m->actuator_ctrllimited[a])
        throw Error(at + "actuator '" + Name(m, mjOBJ_ACTUATOR, a) +
                    "' has no ctrlrange to scale");
    }
    if (mo.screw_lead > 0) {
      // the lead applies to the group's screw actuators; a group with none
      // is a mistake
      if (std::none_of(acts.begin(), acts.end(),
                       [&](int a) { return screw_of[a] >= 0; }))
        throw Error(at + "screw_lead: group '" + mo.group +
                    "' has no ball-screw actuator (the screw joints: thigh, "
                    "knee, ankle_pitch)");
      if (lead_id < 0)
        throw Error(at +
                    "screw_lead: the model has no numeric 'screw_lead' (the "
                    "lead its screw gears were built for)");
    }
    members.push_back(std::move(acts));
  }

  // the motors
  const double lead0 =
      lead_id >= 0 ? m->numeric_data[m->numeric_adr[lead_id]] : 0.0;
  for (size_t e = 0; e < o.motors.size(); ++e) {
    const MotorOverride& mo = o.motors[e];
    for (int a : members[e]) {
      OverriddenActuator r;
      r.name = Name(m, mjOBJ_ACTUATOR, a);
      const int rid = ScalarNumeric(m, "rated_torque/" + r.name);
      if (rid >= 0) {
        m->numeric_data[m->numeric_adr[rid]] *= mo.rating_scale;
        r.rated_torque = m->numeric_data[m->numeric_adr[rid]];
      }
      const double range_scale = mo.rating_scale * mo.ctrlrange_scale;
      m->actuator_ctrlrange[2 * a] *= range_scale;
      m->actuator_ctrlrange[2 * a + 1] *= range_scale;
      r.ctrl_min = m->actuator_ctrlrange[2 * a];
      r.ctrl_max = m->actuator_ctrlrange[2 * a + 1];
      const int slide = screw_of[a];
      if (slide >= 0) {
        r.screw_lead = lead0;
        if (mo.screw_lead > 0) {
          const double k = lead0 / mo.screw_lead;
          m->actuator_gear[6 * a] *= k;
          m->dof_armature[m->jnt_dofadr[slide]] *= k * k;
          r.screw_lead = mo.screw_lead;
        }
        r.screw_armature = m->dof_armature[m->jnt_dofadr[slide]];
      }
      r.gear = m->actuator_gear[6 * a];
      applied.actuators.push_back(r);
    }
  }

  // the masses: the same shapes, a denser or lighter build
  if (o.body_mass_scale != 1) {
    for (int b = 1; b < m->nbody; ++b) {
      m->body_mass[b] *= o.body_mass_scale;
      for (int i = 0; i < 3; ++i)
        m->body_inertia[3 * b + i] *= o.body_mass_scale;
    }
  }
  // what the compiler derives from masses, armature and gears (subtree
  // masses, inverse weights, actuator_acc0, mean inertia)
  DataPtr scratch = MakeData(m);
  mj_setConst(m, scratch.get());
  applied.total_mass = TotalMass(m);
  return applied;
}

}  // namespace kubir
