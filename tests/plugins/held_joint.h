// The one joint a test plugin holds: found by the `joint` parameter (a joint
// and an actuator of that name), held at its initial angle by PD.
#ifndef KUBIR_TESTS_PLUGINS_HELD_JOINT_H_
#define KUBIR_TESTS_PLUGINS_HELD_JOINT_H_

#include <string>

#include "controller.h"

namespace kubir::test {

class HeldJoint {
 public:
  // looks the joint up; fails the `joint` parameter when it is not there
  void Find(const ControllerSetup& s) {
    const std::string joint = s.params->String("joint", "swing");
    joint_ = mj_name2id(s.m, mjOBJ_JOINT, joint.c_str());
    actuator_ = mj_name2id(s.m, mjOBJ_ACTUATOR, joint.c_str());
    if (joint_ < 0 || actuator_ < 0)
      s.params->Fail("joint", "no joint/actuator '" + joint + "'");
    q0_ = s.d->qpos[s.m->jnt_qposadr[joint_]];
  }
  // the PD control holding the initial angle
  double Pd(const mjModel* m, const mjData* d, double kp, double kd) const {
    const double q = d->qpos[m->jnt_qposadr[joint_]];
    const double qd = d->qvel[m->jnt_dofadr[joint_]];
    return kp * (q0_ - q) - kd * qd;
  }
  int actuator() const { return actuator_; }
  // the held angle (a logged signal points at it)
  double* target() { return &q0_; }

 private:
  int joint_ = -1, actuator_ = -1;
  double q0_ = 0;
};

}  // namespace kubir::test

#endif  // KUBIR_TESTS_PLUGINS_HELD_JOINT_H_
