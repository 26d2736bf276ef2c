// Inverse dynamics of a prescribed motion of a model with closed loops
// (equality connects) and one body held fixed in the world, done exactly by
// projection onto independent coordinates (MUJOCO_NOTES "Inverse dynamics
// with closed loops"): with J the Jacobian of all the constraints (each
// connect's anchor gap, 3 rows; the fixed body's origin and orientation,
// 6 rows), split the dofs into dependent D and independent I so that J_D has
// full column rank; then G = [I; -J_D^+ J_I] spans the admissible velocities
// and the forces on the independent dofs that produce the motion are
//   u = G^T (M qacc + c - qfrc_passive)   (= G^T qfrc_inverse),
// free of the constraint forces. Used with mjDSBL_CONSTRAINT so that
// mj_inverse adds no (soft) constraint forces of its own.
#ifndef KUBIR_COMPARE_CLOSED_CHAIN_ID_H_
#define KUBIR_COMPARE_CLOSED_CHAIN_ID_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "sim/mujoco_handles.h"

namespace kubir {

// a body's world pose (position, rotation matrix), e.g. the pose a fixed
// body is held at while a motion is prescribed
struct BodyPose {
  mjtNum pos[3], mat[9];
};

inline BodyPose PoseOf(const mjData* d, int body) {
  BodyPose p;
  mju_copy3(p.pos, d->xpos + 3 * body);
  mju_copy(p.mat, d->xmat + 9 * body, 9);
  return p;
}

class ClosedChainId {
 public:
  // connects: equality ids (mjEQ_CONNECT); fixed_body: a body held at its
  // pose (-1: none); dependent: dof ids solved from the constraints (all
  // other dofs are independent). Throws kubir::Error on bad ids.
  ClosedChainId(const mjModel* m, std::vector<int> connects, int fixed_body,
                std::vector<int> dependent);

  // Constraint Jacobian at the pose in d (needs mj_kinematics, mj_comPos).
  Eigen::MatrixXd Jacobian(const mjModel* m, const mjData* d) const;

  // Fills the dependent entries of d->qvel from the independent ones, so that
  // J qvel = 0 (the pose must satisfy the constraints). Runs mj_kinematics
  // and mj_comPos.
  void CompleteVelocity(const mjModel* m, mjData* d) const;
  // Fills the dependent entries of d->qacc so that J qacc + J' qvel = 0;
  // J' qvel by central differences of J along qvel (step kJdotStep).
  void CompleteAcceleration(const mjModel* m, mjData* d);

  // u = G^T qfrc on the independent dofs (returned as an nv vector, zero on
  // the dependent dofs): pass d->qfrc_inverse after mj_inverse.
  Eigen::VectorXd Project(const mjModel* m, const mjData* d,
                          const mjtNum* qfrc) const;

  const std::vector<int>& independent() const { return independent_; }

  // central-difference step along qvel for J' qvel [s]: truncation ~h^2,
  // round-off ~1e-16/h, both below 1e-10 relative
  static constexpr double kJdotStep = 1e-6;

 private:
  // J x = -bias for the dependent entries of x (velocity or acceleration),
  // the independent entries given, J at d's configuration
  void SolveDependent(const mjModel* m, mjData* d, const Eigen::VectorXd& bias,
                      mjtNum* x) const;
  int rows() const {
    return 3 * static_cast<int>(connects_.size()) + (fixed_body_ >= 0 ? 6 : 0);
  }
  std::vector<int> connects_;
  int fixed_body_;
  std::vector<int> dependent_, independent_;
  DataPtr scratch_;
};

// Sets the root free joint (qpos[0..6]) so that `body` has the world pose
// (pos, mat: row-major 3x3); the root must be a free joint at qpos address
// 0 and `body` in its tree. Runs mj_kinematics.
void PlaceRootForBody(const mjModel* m, mjData* d, int body,
                      const mjtNum pos[3], const mjtNum mat[9]);

}  // namespace kubir

#endif  // KUBIR_COMPARE_CLOSED_CHAIN_ID_H_
