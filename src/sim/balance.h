// Whole-body balance read-outs from mjData: model ZMP (eq 5.7), contact
// centre of pressure, foot contact state, support polygon, COM.
#ifndef KUBIR_SIM_BALANCE_H_
#define KUBIR_SIM_BALANCE_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

namespace kubir {

// per-foot contact summary
struct FootContact {
  bool in_contact = false;
  int contacts = 0;  // number of contact points
  Eigen::Vector3d force =
      Eigen::Vector3d::Zero();  // world frame, on the foot [N]
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();  // foot's own CoP (ground) [m]
};

struct BalanceState {
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  // model ZMP (eq 5.7)
  // the height of the plane zmp and the CoPs are taken on: 0 on the flat
  // scene; on terrain the contacts' normal-force-weighted height [m]
  double ground_z = 0;
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();  // both feet's contact CoP
  double fz_model = 0;                            // sum m(z''+g)
  double fz_contact = 0;                          // total normal contact force
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // whole-body COM
  std::array<FootContact, 2> feet;                // [0] left, [1] right
  bool non_foot_ground_contact = false;  // a non-foot geom touches the floor
  // support polygon: convex hull of the foot soles in contact (ground plane)
  int polygon_size = 0;
  std::array<Eigen::Vector2d, 16> polygon;
  // signed distance of the model ZMP inside the polygon (< 0 outside) [m]
  double zmp_margin = 0;
};

// Cached ids for fast per-step evaluation; build once per model.
class BalanceProbe {
 public:
  explicit BalanceProbe(const mjModel* m);
  // Needs mj_forward (or mj_step) done on d, and calls mj_rnePostConstraint
  // on d (fills cacc, cfrc_int, cfrc_ext). Does not allocate. The same as
  // EvaluateContacts then EvaluateZmp.
  void Evaluate(const mjModel* m, mjData* d, BalanceState* out);

  // The cheap part: feet (forces, CoPs), the contact CoP, the support
  // polygon and the COM from the constraint forces of the last forward pass
  // on d; no mj_rnePostConstraint. Sets zmp, fz_model and zmp_margin to 0.
  void EvaluateContacts(const mjModel* m, const mjData* d,
                        BalanceState* out) const;
  // The model ZMP (eq 5.7, from the robot's inertial wrench: the body
  // forces of mj_rnePostConstraint, which it calls on d) and its margin in
  // out->polygon. Needs EvaluateContacts of the same state.
  void EvaluateZmp(const mjModel* m, mjData* d, BalanceState* out);

  // Evaluate right after mj_step2 with the step's state put back (qpos,
  // qvel, act, time of the step's start; nothing else touched): when the
  // step's sensor stage has already run mj_rnePostConstraint on that state
  // (StepComputesBodyAccelerations), its cfrc_int and cfrc_ext are used as
  // they are, the same doubles a second call would compute; otherwise the
  // same as Evaluate.
  void EvaluateAfterStep(const mjModel* m, mjData* d, BalanceState* out);

  int foot_body(int side) const { return foot_body_[side]; }

 private:
  std::array<int, 2> foot_body_{-1, -1};
  int floor_geom_ = -1;
  bool terrain_ = false;  // the world has geoms besides the floor
  // the ground: the floor, and on terrain every geom of the world body
  bool IsGround(const mjModel* m, int g) const {
    return g == floor_geom_ || (terrain_ && m->geom_bodyid[g] == 0);
  }
  bool step_computes_cacc_ = false;  // StepComputesBodyAccelerations(m)
  // the model ZMP from the body forces (cfrc_int, cfrc_ext) now in d: what
  // EvaluateZmp computes after its mj_rnePostConstraint pass
  void ZmpFromBodyForces(const mjModel* m, const mjData* d, BalanceState* out);
  std::vector<int> roots_;  // bodies whose parent is the world
  int reference_root_ = 0;  // the heaviest tree's root
  // sole rectangle corners in each foot's frame (from the sole geom)
  std::array<std::array<Eigen::Vector3d, 4>, 2> sole_corners_;
};

// Whether mj_step2 (its sensor stage, mj_sensorAcc) calls
// mj_rnePostConstraint for this model, leaving cacc, cfrc_int and cfrc_ext of
// the state it stepped from in mjData: MuJoCo 2.2.2 does when sensors are not
// disabled and the model has an acceleration-stage sensor other than touch,
// actuatorfrc, jointlimitfrc and tendonlimitfrc (engine_sensor.c; the
// accelerometers and the ankles' force/torque sensors of model/kubir.xml).
bool StepComputesBodyAccelerations(const mjModel* m);

}  // namespace kubir

#endif  // KUBIR_SIM_BALANCE_H_
