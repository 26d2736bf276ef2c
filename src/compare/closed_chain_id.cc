#include "compare/closed_chain_id.h"

#include <Eigen/Dense>
#include <algorithm>
#include <string>

namespace kubir {

namespace {

using RowMatrix =
    Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// world position of connect anchor `which` (0: body1, 1: body2)
void Anchor(const mjModel* m, const mjData* d, int eq, int which,
            mjtNum out[3]) {
  const int b = which == 0 ? m->eq_obj1id[eq] : m->eq_obj2id[eq];
  mju_rotVecMat(out, m->eq_data + mjNEQDATA * eq + 3 * which, d->xmat + 9 * b);
  mju_addTo3(out, d->xpos + 3 * b);
}

}  // namespace

ClosedChainId::ClosedChainId(const mjModel* m, std::vector<int> connects,
                             int fixed_body, std::vector<int> dependent)
    : connects_(std::move(connects)),
      fixed_body_(fixed_body),
      dependent_(std::move(dependent)),
      scratch_(MakeData(m)) {
  for (int eq : connects_) {
    if (eq < 0 || eq >= m->neq || m->eq_type[eq] != mjEQ_CONNECT) {
      throw Error("ClosedChainId: equality " + std::to_string(eq) +
                  " is not a connect");
    }
  }
  if (fixed_body_ >= m->nbody) throw Error("ClosedChainId: bad fixed body");
  std::vector<bool> dep(m->nv, false);
  for (int v : dependent_) {
    if (v < 0 || v >= m->nv) throw Error("ClosedChainId: bad dependent dof");
    dep[v] = true;
  }
  for (int v = 0; v < m->nv; ++v) {
    if (!dep[v]) independent_.push_back(v);
  }
}

Eigen::MatrixXd ClosedChainId::Jacobian(const mjModel* m,
                                        const mjData* d) const {
  const int nv = m->nv;
  Eigen::MatrixXd J(rows(), nv);
  RowMatrix a(3, nv), b(3, nv), r(3, nv);
  int row = 0;
  for (int eq : connects_) {
    mjtNum p1[3], p2[3];
    Anchor(m, d, eq, 0, p1);
    Anchor(m, d, eq, 1, p2);
    mj_jac(m, d, a.data(), nullptr, p1, m->eq_obj1id[eq]);
    mj_jac(m, d, b.data(), nullptr, p2, m->eq_obj2id[eq]);
    J.middleRows(row, 3) = b - a;
    row += 3;
  }
  if (fixed_body_ >= 0) {
    mj_jac(m, d, a.data(), r.data(), d->xpos + 3 * fixed_body_, fixed_body_);
    J.middleRows(row, 3) = a;
    J.middleRows(row + 3, 3) = r;
  }
  return J;
}

void ClosedChainId::CompleteVelocity(const mjModel* m, mjData* d) const {
  SolveDependent(m, d, Eigen::VectorXd::Zero(rows()), d->qvel);
}

void ClosedChainId::SolveDependent(const mjModel* m, mjData* d,
                                   const Eigen::VectorXd& bias,
                                   mjtNum* x) const {
  mj_kinematics(m, d);
  mj_comPos(m, d);
  const Eigen::MatrixXd J = Jacobian(m, d);
  Eigen::MatrixXd JD(J.rows(), dependent_.size());
  for (size_t k = 0; k < dependent_.size(); ++k)
    JD.col(k) = J.col(dependent_[k]);
  Eigen::VectorXd rhs = -bias;
  for (int v : independent_) rhs -= J.col(v) * x[v];
  const Eigen::VectorXd sol = JD.colPivHouseholderQr().solve(rhs);
  for (size_t k = 0; k < dependent_.size(); ++k) x[dependent_[k]] = sol[k];
}

void ClosedChainId::CompleteAcceleration(const mjModel* m, mjData* d) {
  const int nv = m->nv;
  Eigen::Map<const Eigen::VectorXd> qvel(d->qvel, nv);
  // J' qvel = d/dh [J(q + h qvel)] qvel, central difference
  mjData* s = scratch_.get();
  Eigen::VectorXd jdot_v = Eigen::VectorXd::Zero(rows());
  for (int sign : {1, -1}) {
    mju_copy(s->qpos, d->qpos, m->nq);
    mj_integratePos(m, s->qpos, d->qvel, sign * kJdotStep);
    mj_kinematics(m, s);
    mj_comPos(m, s);
    jdot_v += sign * Jacobian(m, s) * qvel;
  }
  jdot_v /= 2 * kJdotStep;

  SolveDependent(m, d, jdot_v, d->qacc);
}

Eigen::VectorXd ClosedChainId::Project(const mjModel* m, const mjData* d,
                                       const mjtNum* qfrc) const {
  // G^T f = f_I - J_I^T (J_D^+)^T f_D
  const Eigen::MatrixXd J = Jacobian(m, d);
  Eigen::MatrixXd JD(J.rows(), dependent_.size());
  Eigen::VectorXd fD(dependent_.size());
  for (size_t k = 0; k < dependent_.size(); ++k) {
    JD.col(k) = J.col(dependent_[k]);
    fD[k] = qfrc[dependent_[k]];
  }
  // y = (J_D^+)^T f_D: the constraint multipliers that balance f_D
  // (minimum-norm least squares of J_D^T y = f_D)
  const Eigen::VectorXd y =
      JD.transpose().completeOrthogonalDecomposition().solve(fD);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m->nv);
  for (int v : independent_) u[v] = qfrc[v] - J.col(v).dot(y);
  return u;
}

void PlaceRootForBody(const mjModel* m, mjData* d, int body,
                      const mjtNum pos[3], const mjtNum mat[9]) {
  if (m->njnt < 1 || m->jnt_type[0] != mjJNT_FREE || m->jnt_qposadr[0] != 0) {
    throw Error(
        "PlaceRootForBody: the model's first joint is not a free joint");
  }
  // root at the identity: body pose relative to the root
  const mjtNum identity[7] = {0, 0, 0, 1, 0, 0, 0};
  mju_copy(d->qpos, identity, 7);
  mj_kinematics(m, d);
  mjtNum rb[9], pb[3];
  mju_copy(rb, d->xmat + 9 * body, 9);
  mju_copy3(pb, d->xpos + 3 * body);
  // root rotation R = mat rb^T, position p = pos - R pb
  mjtNum R[9], Rpb[3], quat[4];
  mju_mulMatMatT(R, mat, rb, 3, 3, 3);
  mju_mulMatVec(Rpb, R, pb, 3, 3);
  mju_sub3(d->qpos, pos, Rpb);
  mju_mat2Quat(quat, R);
  mju_copy4(d->qpos + 3, quat);
  mj_kinematics(m, d);
}

}  // namespace kubir
