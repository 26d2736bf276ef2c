// Model overrides for design studies (scenario key `model_overrides`,
// scenarios/README.md): motor rating and ctrl-range scale per actuator group,
// ball-screw lead of the screw actuators, body-mass scale, the contact
// solver's noslip iterations. Applied to the compiled mjModel after load,
// here and nowhere else.
#ifndef KUBIR_SIM_MODEL_OVERRIDES_H_
#define KUBIR_SIM_MODEL_OVERRIDES_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace kubir {

// one entry of `model_overrides.motors`: a group of actuators and what
// changes on each of them
struct MotorOverride {
  std::string group;           // "knee", "left_knee", "leg", "screw", ...
  double rating_scale = 1;     // rated torque and ctrlrange times this
  double ctrlrange_scale = 1;  // ctrlrange (the peak torque) times this
  double screw_lead = 0;       // ball-screw lead [m]; 0: the model's
  int line = 0;                // 1-based line in the scenario (0: unknown)
};

struct ModelOverrides {
  std::vector<MotorOverride> motors;
  double body_mass_scale = 1;  // every body's mass and inertia times this
  int body_mass_line = 0;
  // mjOption.noslip_iterations: MuJoCo's noslip pass after the main solver,
  // which removes the creep of its soft friction constraints (a stance sole
  // sliding below the friction limit: docs/TERRAIN.md); -1: the model's
  int noslip_iterations = -1;
  // nothing to change: the model stays bit for bit as compiled
  bool Empty() const {
    return motors.empty() && body_mass_scale == 1 && noslip_iterations < 0;
  }
};

// an actuator as an override left it (echoed in summary.json)
struct OverriddenActuator {
  std::string name;
  double rated_torque = 0;  // [N m]; 0: no rating
  double ctrl_min = 0, ctrl_max = 0;
  double gear = 0;
  double screw_lead = 0;      // [m]; 0: not a screw actuator
  double screw_armature = 0;  // the slide's reflected inertia [kg]
};

struct AppliedOverrides {
  std::vector<OverriddenActuator> actuators;  // those an entry named
  double body_mass_scale = 1;
  double total_mass = 0;      // [kg] after the scale
  int noslip_iterations = 0;  // m->opt.noslip_iterations as applied
};

// The actuators of `group`: "all"; "screw" (the ball-screw actuators of the
// four-bar loops); "leg", "arm", "head" (JointGroup of
// sim/model_stats.h); a joint kind on both sides ("knee" -> left_knee and
// right_knee, "eye_yaw"); or one actuator's name ("left_knee"). Empty when
// the model has none.
std::vector<int> GroupActuators(const mjModel* m, const std::string& group);

// The group names the model knows, for messages ("all, arm, ...").
std::string KnownGroups(const mjModel* m);

// Applies `o` to m and recomputes the model's derived constants
// (mj_setConst); does nothing when o.Empty(). For each actuator of an entry:
// the rated torque (custom numeric rated_torque/A) times rating_scale, the
// ctrlrange times rating_scale * ctrlrange_scale; a screw_lead l sets the
// screw actuator's gear to gear * l0 / l (gear = eta 2 pi 5.8 / lead, so
// ctrl stays the motor torque of eq 4.4 with the new lead) and the slide's
// armature to armature * (l0 / l)^2 (reflected rotor and screw inertia, both
// proportional to 1 / lead^2; model/README.md), l0 the model's
// `screw_lead`. body_mass_scale multiplies every body's mass and inertia.
// noslip_iterations >= 0 sets m->opt.noslip_iterations (and changes nothing
// else: an option, not a model constant).
// Throws kubir::Error naming `origin`, the line and the key for a group the
// model lacks, an actuator named by two entries, a lead on a group without
// screw actuators, or a scale of something the model lacks (no rating, no
// ctrlrange).
AppliedOverrides ApplyModelOverrides(mjModel* m, const ModelOverrides& o,
                                     const std::string& origin);

}  // namespace kubir

#endif  // KUBIR_SIM_MODEL_OVERRIDES_H_
