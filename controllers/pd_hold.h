// PD hold of a keyframe for every actuator, shared by the in-tree
// controllers (stand, roll_sway). Gains by joint group, read from the
// controller's parameters:
//   screw_kp, screw_kd  linkage screws, motor N m per metre (per m/s)
//   leg_kp,   leg_kd    direct leg joints (waist yaw/roll, ankle roll)
//   arm_kp,   arm_kd    arm joints
//   head_kp,  head_kd   neck and eyes
// Direct-joint gains are JOINT stiffness / damping (N m per rad, per rad/s);
// they are divided by the actuator's gear to give motor torque.
#ifndef KUBIR_CONTROLLERS_PD_HOLD_H_
#define KUBIR_CONTROLLERS_PD_HOLD_H_

#include <string>
#include <vector>

#include "controller_util.h"

namespace kubir::ctl {

enum class Group { kScrew, kLeg, kArm, kHead };

inline Group GroupOf(const Coordinate& c) {
  if (c.linkage) return Group::kScrew;
  const std::string& n = c.name;
  auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
  if (has("neck") || has("eye")) return Group::kHead;
  if (has("armpit") || has("shoulder") || has("elbow") || has("wrist") ||
      has("hand")) {
    return Group::kArm;
  }
  return Group::kLeg;
}

class PdHold {
 public:
  // Reads the gains, finds every actuator and takes the targets from
  // keyframe `key` (the model's qpos0 if `key` is empty).
  void Reset(const mjModel* m, const Params& p, const std::string& key) {
    // defaults: stiff enough to hold 92 kg on bent knees, damped near
    // critically with the model's reflected rotor inertias, stable at 1 ms
    const Gains screw{p.Double("screw_kp", 400, 0, 1e5),
                      p.Double("screw_kd", 10, 0, 1e4)};
    const Gains leg{p.Double("leg_kp", 3000, 0, 1e6),
                    p.Double("leg_kd", 60, 0, 1e5)};
    const Gains arm{p.Double("arm_kp", 60, 0, 1e5),
                    p.Double("arm_kd", 2, 0, 1e4)};
    const Gains head{p.Double("head_kp", 5, 0, 1e4),
                     p.Double("head_kd", 0.2, 0, 1e3)};
    coords_ = AllCoordinates(m);
    const mjtNum* q0 = m->qpos0;
    if (!key.empty())
      q0 = m->key_qpos + static_cast<size_t>(KeyId(m, key)) * m->nq;
    gains_.clear();
    ref_.clear();
    qref_.clear();
    for (const Coordinate& c : coords_) {
      Gains g;
      const double gear = m->actuator_gear[6 * c.actuator];
      switch (GroupOf(c)) {
        case Group::kScrew:
          g = screw;
          break;
        case Group::kLeg:
          g = {leg.kp / gear, leg.kd / gear};
          break;
        case Group::kArm:
          g = {arm.kp / gear, arm.kd / gear};
          break;
        case Group::kHead:
          g = {head.kp / gear, head.kd / gear};
          break;
      }
      gains_.push_back(g);
      ref_.push_back(q0[c.xadr]);   // screw length or joint angle of the key
      qref_.push_back(q0[c.qadr]);  // joint angle of the key
    }
  }

  // holds every coordinate at its keyframe value
  void Step(mjData* d) const {
    for (size_t i = 0; i < coords_.size(); ++i) {
      d->ctrl[coords_[i].actuator] = Pd(coords_[i], d, gains_[i], ref_[i]);
    }
  }

  // index of the coordinate named `name`; throws naming it
  int Index(const std::string& name) const {
    for (size_t i = 0; i < coords_.size(); ++i) {
      if (coords_[i].name == name) return static_cast<int>(i);
    }
    throw Error("model has no actuated joint '" + name + "'");
  }
  const Coordinate& coord(int i) const { return coords_[i]; }
  const Gains& gains(int i) const { return gains_[i]; }
  double key_angle(int i) const { return qref_[i]; }
  int size() const { return static_cast<int>(coords_.size()); }

 private:
  std::vector<Coordinate> coords_;
  std::vector<Gains> gains_;
  std::vector<double> ref_, qref_;
};

}  // namespace kubir::ctl

#endif  // KUBIR_CONTROLLERS_PD_HOLD_H_
