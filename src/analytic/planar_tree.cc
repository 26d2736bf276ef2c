#include "analytic/planar_tree.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace kubir::planar {

namespace {

// rotation of the plane by phi
Eigen::Vector2d Rotate(double phi, double x, double y) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * x - s * y, s * x + c * y};
}

// z x v for the plane normal z: the velocity direction of a point at v from a
// joint turning at unit rate
Eigen::Vector2d Perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

}  // namespace

Link AtTip(const std::vector<Link>& links, int parent, double length,
           double com, double mass, double inertia) {
  Link l;
  l.parent = parent;
  if (parent >= 0) {
    if (parent >= static_cast<int>(links.size())) {
      throw std::invalid_argument("planar::AtTip: no parent link " +
                                  std::to_string(parent));
    }
    l.attach_along = links[parent].length;
  }
  l.length = length;
  l.com = com;
  l.mass = mass;
  l.inertia = inertia;
  return l;
}

Link AtPoint(int parent, double along, double perp, double length, double com,
             double mass, double inertia) {
  Link l;
  l.parent = parent;
  l.attach_along = along;
  l.attach_perp = perp;
  l.length = length;
  l.com = com;
  l.mass = mass;
  l.inertia = inertia;
  return l;
}

Tree::Tree(std::vector<Link> links, double g)
    : links_(std::move(links)), g_(g) {
  const int nl = n();
  chain_ = Eigen::MatrixXi::Zero(nl, nl);
  for (int i = 0; i < nl; ++i) {
    const int p = links_[i].parent;
    if (p < -1 || p >= i) {
      throw std::invalid_argument("planar::Tree: link " + std::to_string(i) +
                                  " has parent " + std::to_string(p) +
                                  "; parents must come earlier (or be -1)");
    }
    // joint i moves link i and everything its parent's ancestors move
    chain_(i, i) = 1;
    if (p >= 0) {
      for (int j = 0; j < i; ++j) chain_(j, i) = chain_(j, p);
    }
  }
}

void Tree::CheckSize(const Eigen::VectorXd& v) const {
  if (v.size() != n()) {
    throw std::invalid_argument("planar::Tree: vector of size " +
                                std::to_string(v.size()) + ", expected " +
                                std::to_string(n()));
  }
}

Eigen::VectorXd Tree::Angles(const Eigen::VectorXd& q) const {
  CheckSize(q);
  Eigen::VectorXd phi(n());
  for (int i = 0; i < n(); ++i) {
    const int p = links_[i].parent;
    phi[i] = (p >= 0 ? phi[p] : 0.0) + q[i];
  }
  return phi;
}

Eigen::Vector2d Tree::JointPosition(const Eigen::VectorXd& q, int i) const {
  const Eigen::VectorXd phi = Angles(q);
  // walk up to the root, adding each attach point in its parent's frame
  Eigen::Vector2d o = Eigen::Vector2d::Zero();
  for (int k = i; k >= 0; k = links_[k].parent) {
    const int p = links_[k].parent;
    o += Rotate(p >= 0 ? phi[p] : 0.0, links_[k].attach_along,
                links_[k].attach_perp);
  }
  return o;
}

Eigen::Vector2d Tree::TipPosition(const Eigen::VectorXd& q, int i) const {
  return JointPosition(q, i) + Rotate(Angles(q)[i], links_[i].length, 0.0);
}

Eigen::Vector2d Tree::ComPosition(const Eigen::VectorXd& q, int i) const {
  return JointPosition(q, i) +
         Rotate(Angles(q)[i], links_[i].com, links_[i].com_perp);
}

Eigen::MatrixXd Tree::ComJacobian(const Eigen::VectorXd& q, int i) const {
  const Eigen::Vector2d c = ComPosition(q, i);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, n());
  // column j: z x (c_i - o_j) for each joint j that moves link i
  for (int j = 0; j < n(); ++j) {
    if (chain_(j, i)) J.col(j) = Perp(c - JointPosition(q, j));
  }
  return J;
}

Eigen::MatrixXd Tree::MassMatrix(const Eigen::VectorXd& q) const {
  CheckSize(q);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n(), n());
  for (int i = 0; i < n(); ++i) {
    // eq 3.6: translational part m Jv^T Jv ...
    const Eigen::MatrixXd Jv = ComJacobian(q, i);
    D += links_[i].mass * Jv.transpose() * Jv;
    // ... and rotational part I Jw^T Jw, Jw_j = 1 for the joints moving i
    const Eigen::VectorXd Jw = chain_.col(i).cast<double>();
    D += links_[i].inertia * Jw * Jw.transpose();
  }
  return D;
}

Eigen::MatrixXd Tree::MassMatrixDerivative(const Eigen::VectorXd& q,
                                           int k) const {
  CheckSize(q);
  std::vector<Eigen::Vector2d> o(n());
  for (int j = 0; j < n(); ++j) o[j] = JointPosition(q, j);
  Eigen::MatrixXd dD = Eigen::MatrixXd::Zero(n(), n());
  for (int i = 0; i < n(); ++i) {
    if (!chain_(k, i)) continue;  // q_k does not move link i: Jv_i constant
    const Eigen::Vector2d c = ComPosition(q, i);
    const Eigen::MatrixXd Jv = ComJacobian(q, i);
    // d/dq_k of column j = z x (c - o_j):
    //   k a strict ancestor of j: c and o_j both turn about o_k -> -(c - o_j)
    //   otherwise (k = j or k between j and i): only c turns -> -(c - o_k)
    Eigen::MatrixXd dJ = Eigen::MatrixXd::Zero(2, n());
    for (int j = 0; j < n(); ++j) {
      if (!chain_(j, i)) continue;
      const bool k_above_j = chain_(k, j) && k != j;
      dJ.col(j) = k_above_j ? Eigen::Vector2d(-(c - o[j]))
                            : Eigen::Vector2d(-(c - o[k]));
    }
    const Eigen::MatrixXd prod = Jv.transpose() * dJ;
    dD += links_[i].mass * (prod + prod.transpose());
  }
  return dD;  // the rotational part I Jw^T Jw is constant
}

double Tree::Christoffel(const Eigen::VectorXd& q, int i, int j, int k) const {
  // eq 3.7: c_ijk = 1/2 (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k)
  const Eigen::MatrixXd Di = MassMatrixDerivative(q, i);
  const Eigen::MatrixXd Dj = MassMatrixDerivative(q, j);
  const Eigen::MatrixXd Dk = MassMatrixDerivative(q, k);
  return 0.5 * (Di(k, j) + Dj(k, i) - Dk(i, j));
}

Eigen::MatrixXd Tree::Coriolis(const Eigen::VectorXd& q,
                               const Eigen::VectorXd& qd) const {
  CheckSize(q);
  CheckSize(qd);
  std::vector<Eigen::MatrixXd> dD(n());
  for (int k = 0; k < n(); ++k) dD[k] = MassMatrixDerivative(q, k);
  // C_kj = sum_i c_ijk q'_i
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n(), n());
  for (int k = 0; k < n(); ++k) {
    for (int j = 0; j < n(); ++j) {
      for (int i = 0; i < n(); ++i) {
        C(k, j) += 0.5 * (dD[i](k, j) + dD[j](k, i) - dD[k](i, j)) * qd[i];
      }
    }
  }
  return C;
}

Eigen::VectorXd Tree::Gravity(const Eigen::VectorXd& q) const {
  CheckSize(q);
  // Phi_k = dV/dq_k, V = g sum m_i Y_ci: the Y row of each COM Jacobian
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(n());
  for (int i = 0; i < n(); ++i) {
    phi += g_ * links_[i].mass * ComJacobian(q, i).row(1).transpose();
  }
  return phi;
}

Eigen::VectorXd Tree::InverseDynamics(const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd,
                                      const Eigen::VectorXd& qdd) const {
  CheckSize(qdd);
  // eq 3.7
  return MassMatrix(q) * qdd + Coriolis(q, qd) * qd + Gravity(q);
}

Eigen::VectorXd Tree::ForwardDynamics(const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd,
                                      const Eigen::VectorXd& tau) const {
  CheckSize(tau);
  const Eigen::VectorXd rhs = tau - Coriolis(q, qd) * qd - Gravity(q);
  return MassMatrix(q).llt().solve(rhs);
}

double Tree::KineticEnergy(const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd) const {
  return 0.5 * qd.dot(MassMatrix(q) * qd);
}

double Tree::PotentialEnergy(const Eigen::VectorXd& q) const {
  double v = 0;
  for (int i = 0; i < n(); ++i)
    v += g_ * links_[i].mass * ComPosition(q, i).y();
  return v;
}

Tree SagittalSevenLink(const SagittalParams& p) {
  std::vector<Link> L;
  auto add_at_tip = [&](int parent, int i) {
    L.push_back(AtTip(L, parent, p.l[i], p.lc[i], p.m[i], p.I[i]));
  };
  add_at_tip(-1, 0);  // 1 support shank, q1 at the support ankle
  add_at_tip(0, 1);   // 2 support thigh, q2 at the knee
  add_at_tip(1, 2);   // 3 hip to balance joint, q3 at the support hip O3
  // 4 swing thigh: joint at O3 (along = 0 of link 3), angle q1+q2+q3+q4
  L.push_back(AtPoint(2, 0.0, 0.0, p.l[3], p.lc[3], p.m[3], p.I[3]));
  add_at_tip(3, 4);  // 5 swing shank
  add_at_tip(4, 5);  // 6 swing foot
  add_at_tip(2, 6);  // 7 upper body at the tip of link 3, angle q1237
  return Tree(std::move(L), p.g);
}

}  // namespace kubir::planar
