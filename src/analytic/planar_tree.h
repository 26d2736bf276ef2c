// Lagrangian dynamics of a planar kinematic tree (thesis §3.2–3.3, eq 3.7;
// docs/ANALYTIC.md). Pure math: no MuJoCo.
//
// The plane has axes X (horizontal) and Y (up); gravity is -g along Y. Every
// joint is a revolute joint about the plane normal. Link i has the absolute
// angle phi_i = phi_parent + q_i (measured from +X, counter-clockwise), so a
// chain's angles add up like the thesis's q1 + q2 + ... (C_q123 etc.).
//
// D(q), C(q, q') and Phi(q) are exact: D = sum m Jv^T Jv + I Jw^T Jw (eq 3.6),
// dD/dq is differentiated ANALYTICALLY (closed form of the Jacobian's
// derivative, no finite differences), C uses the Christoffel symbols
// c_ijk = 1/2 (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k), C_kj = sum_i c_ijk q'_i,
// and Phi_k = dV/dq_k with V = g sum m_i Y_ci.
#ifndef KUBIR_ANALYTIC_PLANAR_TREE_H_
#define KUBIR_ANALYTIC_PLANAR_TREE_H_

#include <Eigen/Core>
#include <vector>

namespace kubir::planar {

struct Link {
  // index of the parent link (< this link's index), or -1 for the base
  int parent = -1;
  // where this link's joint sits, in the parent link's frame (x along the
  // parent, y perpendicular, counter-clockwise). For a root link: the point in
  // the base frame. Use AtTip / AtPoint below to fill it.
  double attach_along = 0;
  double attach_perp = 0;
  double length = 0;    // l_i: joint to the link's tip [m]
  double com = 0;       // l_ci: COM offset along the link [m]
  double com_perp = 0;  // COM offset perpendicular to the link [m]
  double mass = 0;      // m_i [kg]
  double inertia = 0;   // I_i about the COM, plane normal [kg m^2]
};

// a link whose joint is at the tip of link `parent` (at attach_along =
// parent's length); for a root (parent = -1) the joint is at the base origin
Link AtTip(const std::vector<Link>& links, int parent, double length,
           double com, double mass, double inertia);
// a link whose joint is at the point (along, perp) of link `parent`
Link AtPoint(int parent, double along, double perp, double length, double com,
             double mass, double inertia);

class Tree {
 public:
  // throws std::invalid_argument when a parent index is not earlier
  explicit Tree(std::vector<Link> links, double g = 9.81);

  int n() const { return static_cast<int>(links_.size()); }
  const Link& link(int i) const { return links_[i]; }
  double g() const { return g_; }
  // true when joint j moves link i (j is i or an ancestor of i)
  bool Moves(int j, int i) const { return chain_(j, i) != 0; }

  // kinematics at q
  Eigen::VectorXd Angles(const Eigen::VectorXd& q) const;  // phi_i
  Eigen::Vector2d JointPosition(const Eigen::VectorXd& q, int i) const;
  Eigen::Vector2d TipPosition(const Eigen::VectorXd& q, int i) const;
  Eigen::Vector2d ComPosition(const Eigen::VectorXd& q, int i) const;
  // d(COM_i)/dq, 2 x n (eq 3.5 in the plane)
  Eigen::MatrixXd ComJacobian(const Eigen::VectorXd& q, int i) const;

  // eq 3.6: D = sum m Jv^T Jv + I Jw^T Jw
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q) const;
  // dD/dq_k, exact (analytic)
  Eigen::MatrixXd MassMatrixDerivative(const Eigen::VectorXd& q, int k) const;
  // Christoffel symbol c_ijk (eq 3.7)
  double Christoffel(const Eigen::VectorXd& q, int i, int j, int k) const;
  // C(q, q') with C_kj = sum_i c_ijk q'_i
  Eigen::MatrixXd Coriolis(const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd) const;
  // Phi = dV/dq (the generalized gravity forces; the thesis calls them
  // "potential energy", docs/ERRATA.md E11)
  Eigen::VectorXd Gravity(const Eigen::VectorXd& q) const;

  // eq 3.7: tau = D q'' + C q' + Phi
  Eigen::VectorXd InverseDynamics(const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd) const;
  // q'' = D^-1 (tau - C q' - Phi)
  Eigen::VectorXd ForwardDynamics(const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& tau) const;

  double KineticEnergy(const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qd) const;
  double PotentialEnergy(const Eigen::VectorXd& q) const;

 private:
  void CheckSize(const Eigen::VectorXd& v) const;
  std::vector<Link> links_;
  double g_;
  // chain_(j, i) = 1 when joint j is i or an ancestor of i
  Eigen::MatrixXi chain_;
};

// Parameters of the 7-link sagittal tree of thesis §3.2 (q1 support ankle, q2
// support knee, q3 support thigh, q4 swing thigh, q5 swing knee, q6 swing
// ankle, q7 upper body on the balance joint). Index 0 is link 1.
// Defaults are ASSUMED values (model/README.md), not thesis data: shank and
// thigh 0.44 m, hip-to-balance-joint 0.04 m, foot (ankle to sole) 0.10 m,
// upper body COM 0.30 m above the balance joint.
struct SagittalParams {
  double l[7] = {0.44, 0.44, 0.04, 0.44, 0.44, 0.10, 0.60};
  double lc[7] = {0.22, 0.22, 0.02, 0.22, 0.22, 0.05, 0.30};
  double m[7] = {3, 5, 12, 5, 3, 3, 58};
  double I[7] = {0.05, 0.08, 0.05, 0.08, 0.05, 0.01, 3.0};
  double g = 9.81;
};

// Variant (b), docs/ERRATA.md E11: the swing leg (link 4) is attached at the
// support hip O3 (= the tip of link 2 = the joint of link 3) with the angle
// q1+q2+q3+q4, i.e. at along = 0 of link 3; the upper body (link 7) at the
// tip of link 3 (M_X7 = l1 c1 + l2 c12 + l3 c123 + lc7 c1237).
Tree SagittalSevenLink(const SagittalParams& p = {});

}  // namespace kubir::planar

#endif  // KUBIR_ANALYTIC_PLANAR_TREE_H_
