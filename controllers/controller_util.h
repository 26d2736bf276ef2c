// Helpers for controller plugins: joint / actuator look-up by name with clear
// errors, actuated coordinates (direct joints and four-bar screws) and PD.
// Header-only except the four-bar relation (link kubir_analytic, which
// kubir_add_controller() does).
#ifndef KUBIR_CONTROLLERS_CONTROLLER_UTIL_H_
#define KUBIR_CONTROLLERS_CONTROLLER_UTIL_H_

#include <mujoco/mujoco.h>

#include <algorithm>
#include <string>
#include <vector>

#include "analytic/fourbar.h"
#include "controller.h"

namespace kubir::ctl {

inline int IdOf(const mjModel* m, mjtObj type, const std::string& name,
                const char* what) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw Error(std::string("model has no ") + what + " '" + name + "'");
  return id;
}
inline int JointId(const mjModel* m, const std::string& name) {
  return IdOf(m, mjOBJ_JOINT, name, "joint");
}
inline int ActuatorId(const mjModel* m, const std::string& name) {
  return IdOf(m, mjOBJ_ACTUATOR, name, "actuator");
}
inline int BodyId(const mjModel* m, const std::string& name) {
  return IdOf(m, mjOBJ_BODY, name, "body");
}
inline int KeyId(const mjModel* m, const std::string& name) {
  return IdOf(m, mjOBJ_KEY, name, "keyframe");
}

// custom <numeric> data by name; throws if absent or shorter than `size`
inline const mjtNum* Numeric(const mjModel* m, const std::string& name,
                             int size) {
  int id = IdOf(m, mjOBJ_NUMERIC, name, "custom numeric");
  if (m->numeric_size[id] < size) {
    throw Error("custom numeric '" + name + "' has " +
                std::to_string(m->numeric_size[id]) + " values, expected " +
                std::to_string(size));
  }
  return m->numeric_data + m->numeric_adr[id];
}
inline bool HasNumeric(const mjModel* m, const std::string& name) {
  return mj_name2id(m, mjOBJ_NUMERIC, name.c_str()) >= 0;
}

// One actuated coordinate of the robot, named after its actuator. For a
// direct joint the servoed coordinate x is the joint angle; for a linkage
// joint (docs/CONVENTIONS.md) it is the screw length d, and the hinge angle q
// maps to d through the four-bar relation `fourbar/<joint>`.
struct Coordinate {
  std::string name;
  int actuator = -1;
  int joint = -1;            // the robot joint (hinge), direct or passive
  int qadr = -1, dadr = -1;  // joint's qpos / dof address
  bool linkage = false;
  int xadr = -1, vadr = -1;  // servoed coordinate's qpos / dof address
  fourbar::Geometry geom;    // linkage only
  fourbar::Linkage link;     // geom's constants (fourbar::Prepare)
  double beta0 = 0, sign = 1;
  double ctrl_lo = -mjMAXVAL, ctrl_hi = mjMAXVAL;
  double rated = 0;  // rated motor torque [N m] (0 if unknown)

  double q(const mjData* d) const { return d->qpos[qadr]; }
  double qd(const mjData* d) const { return d->qvel[dadr]; }
  double x(const mjData* d) const { return d->qpos[xadr]; }
  double xd(const mjData* d) const { return d->qvel[vadr]; }
  double Clamp(double u) const {
    return std::min(ctrl_hi, std::max(ctrl_lo, u));
  }

  // servoed coordinate for a joint angle: q itself, or the screw length
  double XFromQ(double qj) const {
    return linkage ? fourbar::ScrewLength(link, beta0 + sign * qj) : qj;
  }
  // dx/dq: 1, or the moment arm sign * dd/dbeta
  double DxDq(double qj) const {
    return linkage ? sign * fourbar::MomentArm(link, beta0 + sign * qj) : 1.0;
  }
};

inline Coordinate FindCoordinate(const mjModel* m, const std::string& name) {
  Coordinate c;
  c.name = name;
  c.actuator = ActuatorId(m, name);
  if (m->actuator_trntype[c.actuator] != mjTRN_JOINT) {
    throw Error("actuator '" + name + "' does not drive a joint");
  }
  const int target = m->actuator_trnid[2 * c.actuator];
  c.joint = JointId(m, name);
  c.qadr = m->jnt_qposadr[c.joint];
  c.dadr = m->jnt_dofadr[c.joint];
  c.xadr = m->jnt_qposadr[target];
  c.vadr = m->jnt_dofadr[target];
  c.linkage = target != c.joint;
  if (c.linkage) {
    if (m->jnt_type[target] != mjJNT_SLIDE) {
      throw Error("actuator '" + name + "' drives neither joint '" + name +
                  "' nor a screw slide");
    }
    const mjtNum* fb = Numeric(m, "fourbar/" + name, 6);
    c.geom = {fb[0], fb[1], fb[2], fb[3]};
    c.link = fourbar::Prepare(c.geom);
    c.beta0 = fb[4];
    c.sign = fb[5];
  }
  if (m->actuator_ctrllimited[c.actuator]) {
    c.ctrl_lo = m->actuator_ctrlrange[2 * c.actuator];
    c.ctrl_hi = m->actuator_ctrlrange[2 * c.actuator + 1];
  }
  if (HasNumeric(m, "rated_torque/" + name)) {
    c.rated = Numeric(m, "rated_torque/" + name, 1)[0];
  }
  return c;
}

// every actuator of the model, in actuator order
inline std::vector<Coordinate> AllCoordinates(const mjModel* m) {
  std::vector<Coordinate> out;
  for (int a = 0; a < m->nu; ++a) {
    const char* n = mj_id2name(m, mjOBJ_ACTUATOR, a);
    if (!n) throw Error("actuator " + std::to_string(a) + " has no name");
    out.push_back(FindCoordinate(m, n));
  }
  return out;
}

// PD on the servoed coordinate, in motor units (ctrl = kp e + kd e' + ff):
// kp in motor N m per rad (direct) or per metre of screw (linkage).
struct Gains {
  double kp = 0, kd = 0;
};
inline double Pd(const Coordinate& c, const mjData* d, const Gains& g,
                 double x_ref, double xd_ref = 0, double ff = 0) {
  return c.Clamp(g.kp * (x_ref - c.x(d)) + g.kd * (xd_ref - c.xd(d)) + ff);
}
// PD toward a joint angle / rate; for a linkage the targets are converted to
// screw length and rate through the four-bar relation
inline double PdJoint(const Coordinate& c, const mjData* d, const Gains& g,
                      double q_ref, double qd_ref = 0, double ff = 0) {
  if (!c.linkage) return Pd(c, d, g, q_ref, qd_ref, ff);
  // XFromQ and DxDq at q_ref, the screw length computed once
  double x, arm;
  fourbar::LengthAndArm(c.link, c.beta0 + c.sign * q_ref, &x, &arm);
  return Pd(c, d, g, x, c.sign * arm * qd_ref, ff);
}

}  // namespace kubir::ctl

#endif  // KUBIR_CONTROLLERS_CONTROLLER_UTIL_H_
