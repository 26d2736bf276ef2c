// Planar tree dynamics (eq 3.7) against independent numerical computations:
// the kinetic energy from finite-differenced COM motion, numerical dD/dq,
// passivity, energy conservation, and the corrected closed forms of
// docs/ERRATA.md E11 (variant b).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <vector>

#include "analytic/planar_tree.h"
#include "finite_difference.h"

namespace kubir::planar {
namespace {

using kubir::testing::CentralDifference;

// central-difference step for positions/D (angles O(1), lengths O(1) m)
constexpr double kStep = 1e-6;
// first derivatives by central differences with h = 1e-6 on O(10)-sized
// quantities: truncation ~1e-11, round-off ~1e-15 * 10 / 1e-6 = 1e-8
constexpr double kFiniteDiff = 1e-6;
// exact algebraic identities evaluated in double on O(100) entries
constexpr double kRoundoff = 1e-10;
// RK4 at dt = 2.5e-4 s for 1 s: global error ~dt^4 * (stiff ratios); relative
// energy drift observed 1.2e-10 and 1.9e-10 (4e-12 at dt = 1e-4, 5e-7 at
// dt = 1e-3), a margin of 50
constexpr double kEnergyDrift = 1e-8;

std::mt19937& Rng() {
  static std::mt19937 rng(20050101);
  return rng;
}
double Uniform(double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(Rng());
}
Eigen::VectorXd RandomVector(int n, double a) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = Uniform(-a, a);
  return v;
}

SagittalParams RandomSagittal() {
  SagittalParams p;
  for (int i = 0; i < 7; ++i) {
    p.l[i] = Uniform(0.05, 0.8);
    p.lc[i] = Uniform(0.0, p.l[i]);
    p.m[i] = Uniform(0.5, 20);
    p.I[i] = Uniform(0.001, 1.0);
  }
  return p;
}

// a random tree with general attach points and off-axis COMs
Tree RandomTree(int n) {
  std::vector<Link> links;
  for (int i = 0; i < n; ++i) {
    const int parent = i == 0 ? -1 : static_cast<int>(Uniform(0, i - 1e-9));
    Link l = AtPoint(parent, Uniform(-0.3, 0.6), Uniform(-0.2, 0.2),
                     Uniform(0.1, 0.7), Uniform(-0.1, 0.5), Uniform(0.5, 10),
                     Uniform(0.001, 0.5));
    l.com_perp = Uniform(-0.1, 0.1);
    links.push_back(l);
  }
  return Tree(links, 9.81);
}

std::vector<Tree> TestTrees() {
  std::vector<Tree> trees;
  trees.push_back(SagittalSevenLink());
  trees.push_back(SagittalSevenLink(RandomSagittal()));
  trees.push_back(RandomTree(5));
  trees.push_back(RandomTree(8));
  return trees;
}

// kinetic energy from the motion of the COMs and link angles, both
// differentiated numerically along q + s q' (independent of Jacobians)
double NumericalKineticEnergy(const Tree& t, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd) {
  const Eigen::VectorXd w = CentralDifference(
      [&](const Eigen::VectorXd& x) { return t.Angles(x); }, q, qd, kStep);
  double T = 0;
  for (int i = 0; i < t.n(); ++i) {
    const Eigen::Vector2d v = CentralDifference(
        [&](const Eigen::VectorXd& x) { return t.ComPosition(x, i); }, q, qd,
        kStep);
    T += 0.5 * t.link(i).mass * v.squaredNorm() +
         0.5 * t.link(i).inertia * w[i] * w[i];
  }
  return T;
}

TEST(AnalyticPlanarTree, MassMatrixSymmetricPositiveDefinite) {
  for (const Tree& t : TestTrees()) {
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd q = RandomVector(t.n(), M_PI);
      const Eigen::MatrixXd D = t.MassMatrix(q);
      EXPECT_LT((D - D.transpose()).norm(), kRoundoff);
      const Eigen::VectorXd ev =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(D).eigenvalues();
      EXPECT_GT(ev.minCoeff(), 0.0);
    }
  }
}

TEST(AnalyticPlanarTree, MassMatrixIsKineticEnergyHessian) {
  for (const Tree& t : TestTrees()) {
    const int n = t.n();
    const Eigen::VectorXd q = RandomVector(n, M_PI);
    const Eigen::MatrixXd D = t.MassMatrix(q);
    // T is quadratic in q': D_ab = T(e_a + e_b) - T(e_a) - T(e_b)
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const Eigen::VectorXd ea = Eigen::VectorXd::Unit(n, a);
        const Eigen::VectorXd eb = Eigen::VectorXd::Unit(n, b);
        const double Dab = NumericalKineticEnergy(t, q, ea + eb) -
                           NumericalKineticEnergy(t, q, ea) -
                           NumericalKineticEnergy(t, q, eb);
        EXPECT_NEAR(D(a, b),
                    a == b ? 2 * NumericalKineticEnergy(t, q, ea) : Dab,
                    kFiniteDiff)
            << "a=" << a << " b=" << b;
      }
    }
  }
}

TEST(AnalyticPlanarTree, MassMatrixDerivativeMatchesFiniteDifferences) {
  for (const Tree& t : TestTrees()) {
    auto mass = [&](const Eigen::VectorXd& x) { return t.MassMatrix(x); };
    const Eigen::VectorXd q = RandomVector(t.n(), M_PI);
    for (int k = 0; k < t.n(); ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(t.n(), k);
      const Eigen::MatrixXd num = CentralDifference(mass, q, e, kStep);
      EXPECT_LT((t.MassMatrixDerivative(q, k) - num).cwiseAbs().maxCoeff(),
                kFiniteDiff);
    }
  }
}

TEST(AnalyticPlanarTree, CoriolisMatchesChristoffelOfNumericalDerivatives) {
  for (const Tree& t : TestTrees()) {
    auto mass = [&](const Eigen::VectorXd& x) { return t.MassMatrix(x); };
    const int n = t.n();
    const Eigen::VectorXd q = RandomVector(n, M_PI);
    const Eigen::VectorXd qd = RandomVector(n, 2.0);
    std::vector<Eigen::MatrixXd> dD(n);
    for (int k = 0; k < n; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k);
      dD[k] = CentralDifference(mass, q, e, kStep);
    }
    const Eigen::MatrixXd C = t.Coriolis(q, qd);
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < n; ++j) {
        double ckj = 0;
        for (int i = 0; i < n; ++i) {
          ckj += 0.5 * (dD[i](k, j) + dD[j](k, i) - dD[k](i, j)) * qd[i];
        }
        EXPECT_NEAR(C(k, j), ckj, 10 * kFiniteDiff);  // sum of ~n^2 terms
      }
    }
    EXPECT_NEAR(t.Christoffel(q, 1, 2, 0),
                0.5 * (dD[1](0, 2) + dD[2](0, 1) - dD[0](1, 2)), kFiniteDiff);
  }
}

TEST(AnalyticPlanarTree, PassivityDdotMinus2CSkewSymmetric) {
  for (const Tree& t : TestTrees()) {
    const Eigen::VectorXd q = RandomVector(t.n(), M_PI);
    const Eigen::VectorXd qd = RandomVector(t.n(), 2.0);
    const Eigen::MatrixXd Ddot =
        (t.MassMatrix(q + kStep * qd) - t.MassMatrix(q - kStep * qd)) /
        (2 * kStep);
    const Eigen::MatrixXd N = Ddot - 2 * t.Coriolis(q, qd);
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 10 * kFiniteDiff);
    // and N is not trivially zero
    EXPECT_GT(N.cwiseAbs().maxCoeff(), 1e-3);
  }
}

TEST(AnalyticPlanarTree, GravityIsPotentialGradient) {
  for (const Tree& t : TestTrees()) {
    const Eigen::VectorXd q = RandomVector(t.n(), M_PI);
    const Eigen::VectorXd phi = t.Gravity(q);
    for (int k = 0; k < t.n(); ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(t.n(), k);
      const double num = (t.PotentialEnergy(q + kStep * e) -
                          t.PotentialEnergy(q - kStep * e)) /
                         (2 * kStep);
      EXPECT_NEAR(phi[k], num, 10 * kFiniteDiff);  // V is O(1000) J
    }
  }
}

// state derivative of the free (tau = 0) tree
Eigen::VectorXd Flow(const Tree& t, const Eigen::VectorXd& x) {
  const int n = t.n();
  Eigen::VectorXd dx(2 * n);
  dx.head(n) = x.tail(n);
  dx.tail(n) =
      t.ForwardDynamics(x.head(n), x.tail(n), Eigen::VectorXd::Zero(n));
  return dx;
}

TEST(AnalyticPlanarTree, FreeMotionConservesEnergy) {
  for (const Tree& t : {SagittalSevenLink(), RandomTree(4)}) {
    const int n = t.n();
    Eigen::VectorXd x(2 * n);
    x << RandomVector(n, 1.0), RandomVector(n, 1.0);
    auto energy = [&](const Eigen::VectorXd& s) {
      return t.KineticEnergy(s.head(n), s.tail(n)) +
             t.PotentialEnergy(s.head(n));
    };
    const double e0 = energy(x);
    double scale = std::abs(e0);
    constexpr double dt = 2.5e-4;     // 4x fewer steps than 1e-4: CI time
    for (int k = 0; k < 4000; ++k) {  // 1 s, classic RK4
      const Eigen::VectorXd k1 = Flow(t, x);
      const Eigen::VectorXd k2 = Flow(t, x + 0.5 * dt * k1);
      const Eigen::VectorXd k3 = Flow(t, x + 0.5 * dt * k2);
      const Eigen::VectorXd k4 = Flow(t, x + dt * k3);
      x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      scale = std::max(scale, t.KineticEnergy(x.head(n), x.tail(n)));
    }
    EXPECT_LT(std::abs(energy(x) - e0) / scale, kEnergyDrift);
    // the motion was not trivial
    EXPECT_GT(scale, 1.0);
  }
}

// the printed D11 with E11's four slips corrected (variant b), term by term
double PrintedCorrectD11(const SagittalParams& p, const Eigen::VectorXd& q) {
  const double l1 = p.l[0], l2 = p.l[1], l3 = p.l[2], l4 = p.l[3], l5 = p.l[4];
  const double lc1 = p.lc[0], lc2 = p.lc[1], lc3 = p.lc[2], lc4 = p.lc[3],
               lc5 = p.lc[4], lc6 = p.lc[5], lc7 = p.lc[6];
  const double m1 = p.m[0], m2 = p.m[1], m3 = p.m[2], m4 = p.m[3], m5 = p.m[4],
               m6 = p.m[5], m7 = p.m[6];
  auto C = [&](std::initializer_list<int> idx) {
    double s = 0;
    for (int i : idx) s += q[i - 1];
    return std::cos(s);
  };
  const double C2 = C({2}), C3 = C({3}), C5 = C({5}), C6 = C({6}), C7 = C({7});
  const double C23 = C({2, 3}), C34 = C({3, 4}), C56 = C({5, 6}),
               C37 = C({3, 7}), C234 = C({2, 3, 4}), C345 = C({3, 4, 5}),
               C237 = C({2, 3, 7}), C2345 = C({2, 3, 4, 5}),
               C3456 = C({3, 4, 5, 6}), C23456 = C({2, 3, 4, 5, 6});
  double I = 0;
  for (double v : p.I) I += v;
  return m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * C2) +
         m3 * (l1 * l1 + l2 * l2 + lc3 * lc3 + 2 * l1 * l2 * C2 +
               2 * l1 * lc3 * C23 + 2 * l2 * lc3 * C3) +
         m4 * (l1 * l1 + l2 * l2 + lc4 * lc4 + 2 * l1 * l2 * C2 +
               2 * l1 * lc4 * C234 + 2 * l2 * lc4 * C34) +
         m5 * (l1 * l1 + l2 * l2 + l4 * l4 + lc5 * lc5 + 2 * l1 * l2 * C2 +
               2 * l1 * l4 * C234 + 2 * l1 * lc5 * C2345 + 2 * l2 * l4 * C34 +
               2 * l2 * lc5 * C345 + 2 * l4 * lc5 * C5) +
         m6 * (l1 * l1 + l2 * l2 + l4 * l4 + l5 * l5 + lc6 * lc6 +
               2 * l1 * l2 * C2 + 2 * l1 * l4 * C234 + 2 * l1 * l5 * C2345 +
               2 * l1 * lc6 * C23456 + 2 * l2 * l4 * C34 + 2 * l2 * l5 * C345 +
               2 * l2 * lc6 * C3456 + 2 * l4 * l5 * C5 + 2 * l4 * lc6 * C56 +
               2 * l5 * lc6 * C6) +
         m7 * (l1 * l1 + l2 * l2 + l3 * l3 + lc7 * lc7 + 2 * l1 * l2 * C2 +
               2 * l1 * l3 * C23 + 2 * l1 * lc7 * C237 + 2 * l2 * l3 * C3 +
               2 * l2 * lc7 * C37 + 2 * l3 * lc7 * C7) +
         I;
}

// Phi of variant (b) with E11's coefficient corrections applied
Eigen::VectorXd PrintedCorrectPhi(const SagittalParams& p,
                                  const Eigen::VectorXd& q) {
  const double* l = p.l;
  const double* lc = p.lc;
  const double* m = p.m;
  const double g = p.g;
  auto c = [&](std::initializer_list<int> idx) {
    double s = 0;
    for (int i : idx) s += q[i - 1];
    return std::cos(s);
  };
  const double all_above1 = m[1] + m[2] + m[3] + m[4] + m[5] + m[6];
  const double all_above2 = m[2] + m[3] + m[4] + m[5] + m[6];
  const double t1 = (m[0] * lc[0] + all_above1 * l[0]) * c({1});
  const double t12 = (m[1] * lc[1] + all_above2 * l[1]) * c({1, 2});
  const double t123 = (m[2] * lc[2] + m[6] * l[2]) * c({1, 2, 3});
  const double t1234 = (m[3] * lc[3] + (m[4] + m[5]) * l[3]) * c({1, 2, 3, 4});
  const double t12345 = (m[4] * lc[4] + m[5] * l[4]) * c({1, 2, 3, 4, 5});
  const double t123456 = m[5] * lc[5] * c({1, 2, 3, 4, 5, 6});
  const double t1237 = m[6] * lc[6] * c({1, 2, 3, 7});
  Eigen::VectorXd phi(7);
  phi[6] = g * t1237;
  phi[5] = g * t123456;
  phi[4] = g * (t12345 + t123456);
  phi[3] = g * (t1234 + t12345 + t123456);
  phi[2] = g * (t123 + t1237) + phi[3];
  phi[1] = phi[2] + g * t12;
  phi[0] = phi[1] + g * t1;
  return phi;
}

TEST(AnalyticPlanarTree, SevenLinkMatchesCorrectedClosedFormsOfErrata) {
  for (int k = 0; k < 20; ++k) {
    const SagittalParams p = RandomSagittal();
    const Tree t = SagittalSevenLink(p);
    const Eigen::VectorXd q = RandomVector(7, M_PI);
    EXPECT_NEAR(t.MassMatrix(q)(0, 0), PrintedCorrectD11(p, q), kRoundoff);
    EXPECT_LT((t.Gravity(q) - PrintedCorrectPhi(p, q)).cwiseAbs().maxCoeff(),
              kRoundoff);
    // C_1j1 = 1/2 dD11/dq_j (printed right), numerically from the closed form
    for (int j = 1; j < 7; ++j) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(7, j);
      const double dD11 = (PrintedCorrectD11(p, q + kStep * e) -
                           PrintedCorrectD11(p, q - kStep * e)) /
                          (2 * kStep);
      EXPECT_NEAR(t.Christoffel(q, 0, j, 0), 0.5 * dD11, kFiniteDiff);
    }
  }
}

TEST(AnalyticPlanarTree, SevenLinkGeometryIsVariantB) {
  const SagittalParams p = RandomSagittal();
  const Tree t = SagittalSevenLink(p);
  const Eigen::VectorXd q = RandomVector(7, M_PI);
  const auto C = [&](double a) { return std::cos(a); };
  const auto S = [&](double a) { return std::sin(a); };
  const double q12 = q[0] + q[1], q123 = q12 + q[2], q1234 = q123 + q[3];
  // M_X4 = l1 c1 + l2 c12 + lc4 c1234 (no l3 term: E11)
  const Eigen::Vector2d c4 = t.ComPosition(q, 3);
  EXPECT_NEAR(c4.x(), p.l[0] * C(q[0]) + p.l[1] * C(q12) + p.lc[3] * C(q1234),
              kRoundoff);
  EXPECT_NEAR(c4.y(), p.l[0] * S(q[0]) + p.l[1] * S(q12) + p.lc[3] * S(q1234),
              kRoundoff);
  // M_X7 = l1 c1 + l2 c12 + l3 c123 + lc7 c1237
  const double q1237 = q123 + q[6];
  const Eigen::Vector2d c7 = t.ComPosition(q, 6);
  EXPECT_NEAR(c7.x(),
              p.l[0] * C(q[0]) + p.l[1] * C(q12) + p.l[2] * C(q123) +
                  p.lc[6] * C(q1237),
              kRoundoff);
  EXPECT_LT((t.JointPosition(q, 3) - t.TipPosition(q, 1)).norm(), kRoundoff);
  EXPECT_LT((t.JointPosition(q, 6) - t.TipPosition(q, 2)).norm(), kRoundoff);
}

TEST(AnalyticPlanarTree, RejectsBadParentAndSizes) {
  EXPECT_THROW(Tree({AtPoint(0, 0, 0, 1, 0.5, 1, 0.1)}), std::invalid_argument);
  const Tree t = SagittalSevenLink();
  EXPECT_THROW(t.MassMatrix(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace kubir::planar
