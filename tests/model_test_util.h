// Shared helpers of the model tests: a PD hold of a keyframe on every
// actuator (screw length for the linkage joints), the way the `stand`
// controller does it, kept independent of the controller plugin.
#ifndef KUBIR_TESTS_MODEL_TEST_UTIL_H_
#define KUBIR_TESTS_MODEL_TEST_UTIL_H_

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "sim/model_stats.h"
#include "sim/mujoco_handles.h"

namespace kubir::testing {

inline std::string ScenePath() { return SourceDir() + "/model/scene.xml"; }

// PD on each actuator's own coordinate (joint angle or screw length), in
// motor N m: stiffness chosen per unit of the coordinate's gear so that the
// joint-side stiffness is about kJointStiffness.
class KeyframeHold {
 public:
  KeyframeHold(const mjModel* m, const mjData* d) {
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      Target t;
      t.qadr = m->jnt_qposadr[j];
      t.vadr = m->jnt_dofadr[j];
      t.ref = d->qpos[t.qadr];
      const double gear = m->actuator_gear[6 * a];
      const bool slide = m->jnt_type[j] == mjJNT_SLIDE;
      // screw: ~2000 N m/rad at the joint through a ~0.05 m moment arm
      const double k = slide ? 8.0e5 : 3000.0;  // [N/m] or [N m/rad]
      const double c = slide ? 6.0e4 : 60.0;    // [N s/m] or [N m s/rad]
      t.kp = k / gear;
      t.kd = c / gear;
      t.lo = m->actuator_ctrlrange[2 * a];
      t.hi = m->actuator_ctrlrange[2 * a + 1];
      targets_.push_back(t);
    }
  }
  void Apply(const mjModel*, mjData* d) const {
    for (size_t a = 0; a < targets_.size(); ++a) {
      const Target& t = targets_[a];
      const double u =
          t.kp * (t.ref - d->qpos[t.qadr]) - t.kd * d->qvel[t.vadr];
      d->ctrl[a] = std::clamp(u, t.lo, t.hi);
    }
  }

 private:
  struct Target {
    int qadr, vadr;
    double ref, kp, kd, lo, hi;
  };
  std::vector<Target> targets_;
};

// KUBIR on the scene from its `stand` keyframe under KeyframeHold, the hips
// swayed in roll by a motor torque of amplitude `sway` [N m], period 0.4 s:
// the bodies accelerate and the feet load and unload (the balance read-out
// tests). The hip-roll actuators are found or the test fails.
class SwayingStand {
 public:
  explicit SwayingStand(double sway)
      : model_(LoadModel(ScenePath())),
        data_(MakeData(model_.get())),
        sway_(sway) {
    ResetToKeyframe(m(), d(), "stand");
    mj_forward(m(), d());
    hold_.emplace(m(), d());
    hip_roll_[0] = mj_name2id(m(), mjOBJ_ACTUATOR, "left_waist_roll");
    hip_roll_[1] = mj_name2id(m(), mjOBJ_ACTUATOR, "right_waist_roll");
  }
  const mjModel* m() const { return model_.get(); }
  mjData* d() { return data_.get(); }
  bool found() const { return hip_roll_[0] >= 0 && hip_roll_[1] >= 0; }
  // the hold on every actuator, then the sway's torque at d's time
  void Control() {
    hold_->Apply(m(), d());
    const double s = std::sin(2 * M_PI * d()->time / 0.4);
    for (int i = 0; i < 2; ++i) d()->ctrl[hip_roll_[i]] += sway_ * s;
  }

 private:
  ModelPtr model_;
  DataPtr data_;
  double sway_;
  std::optional<KeyframeHold> hold_;  // made from the keyframe's state
  int hip_roll_[2] = {-1, -1};
};

}  // namespace kubir::testing

#endif  // KUBIR_TESTS_MODEL_TEST_UTIL_H_
