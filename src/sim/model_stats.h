// Whole-model figures for `kubir model info` and the model tests.
#ifndef KUBIR_SIM_MODEL_STATS_H_
#define KUBIR_SIM_MODEL_STATS_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace kubir {

// group of an actuated robot joint: "leg", "arm", "head" ("" if none)
std::string JointGroup(const std::string& joint);

// names of the robot's actuated joints, in actuator order: for a linkage
// actuator the passive hinge it drives, else the actuator's joint
std::vector<std::string> ActuatedJoints(const mjModel* m);

// total mass of all bodies [kg]
double TotalMass(const mjModel* m);

// vertical extent of the robot's geoms (top of the highest minus bottom of
// the lowest, world bodies excluded) at the pose in d (needs mj_kinematics)
double RobotHeight(const mjModel* m, const mjData* d);
// lowest and highest z of any robot geom
void RobotZExtent(const mjModel* m, const mjData* d, double* zmin,
                  double* zmax);

// sets qpos to keyframe `name` (throws kubir::Error if absent), zero qvel,
// and runs mj_forward
void ResetToKeyframe(const mjModel* m, mjData* d, const std::string& name);

}  // namespace kubir

#endif  // KUBIR_SIM_MODEL_STATS_H_
