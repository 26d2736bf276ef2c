// D-H leg kinematics (Table 3.1) against the corrected compact T_0^6 of
// docs/ERRATA.md E13, an independent composition of elementary transforms, and
// the inverse kinematics against the forward map.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "analytic/dh.h"

namespace kubir::dh {
namespace {

// products of six 4x4 transforms with O(1) entries
constexpr double kRoundoff = 1e-12;
// the brief's bar for IK: FK(IK(T)) == T
constexpr double kInverse = 1e-9;

std::mt19937& Rng() {
  static std::mt19937 rng(316);
  return rng;
}
double Uniform(double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(Rng());
}
Vector6d RandomAngles() {
  Vector6d t;
  for (int i = 0; i < 6; ++i) t[i] = Uniform(-M_PI, M_PI);
  return t;
}
LegGeometry RandomGeometry() {
  LegGeometry g;
  g.d1 = Uniform(-0.1, 0.1);
  g.a2 = Uniform(-0.1, 0.1);
  g.a3 = Uniform(0.2, 0.6);
  g.a4 = Uniform(0.2, 0.6);
  g.a5 = Uniform(-0.1, 0.1);
  g.a6 = Uniform(-0.15, 0.15);
  return g;
}

TEST(AnalyticDh, TransformIsRotzTranszTransxRotx) {
  for (int k = 0; k < 20; ++k) {
    const Row r{Uniform(-1, 1), Uniform(-M_PI, M_PI), Uniform(-1, 1)};
    const double th = Uniform(-M_PI, M_PI);
    const Eigen::Affine3d A =
        Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(0, 0, r.d) * Eigen::Translation3d(r.a, 0, 0) *
        Eigen::AngleAxisd(r.alpha, Eigen::Vector3d::UnitX());
    EXPECT_LT((Transform(r, th) - A.matrix()).cwiseAbs().maxCoeff(), kRoundoff);
  }
}

TEST(AnalyticDh, LegForwardMatchesCorrectedCompactT06) {
  for (int k = 0; k < 50; ++k) {
    const LegGeometry g = RandomGeometry();
    Vector6d t = RandomAngles();
    t[0] = 0;  // the compact T_0^6 holds for theta1 = 0
    const double c2 = std::cos(t[1]), s2 = std::sin(t[1]);
    const double c3 = std::cos(t[2]), s3 = std::sin(t[2]);
    const double c6 = std::cos(t[5]), s6 = std::sin(t[5]);
    const double c34 = std::cos(t[2] + t[3]), s34 = std::sin(t[2] + t[3]);
    const double c345 = std::cos(t[2] + t[3] + t[4]);
    const double s345 = std::sin(t[2] + t[3] + t[4]);
    const double reach =
        g.a2 + g.a3 * c3 + g.a4 * c34 + g.a5 * c345 + g.a6 * c6 * c345;
    Eigen::Matrix4d T;
    T << c2 * c6 * c345 - s2 * s6, -c2 * s6 * c345 - s2 * c6, c2 * s345,
        c2 * reach - g.a6 * s2 * s6,  //
        s345 * c6, -s345 * s6, -c345,
        g.a3 * s3 + g.a4 * s34 + g.a5 * s345 + g.a6 * c6 * s345,  //
        s2 * c6 * c345 + c2 * s6, -s2 * s6 * c345 + c2 * c6, s2 * s345,
        g.d1 + s2 * reach + g.a6 * c2 * s6,  //
        0, 0, 0, 1;
    EXPECT_LT((LegForward(g, t) - T).cwiseAbs().maxCoeff(), kRoundoff);
    // the generic Forward over the table agrees
    const auto table = LegTable(g);
    EXPECT_LT((Forward({table.begin(), table.end()},
                       {t[0], t[1], t[2], t[3], t[4], t[5]}) -
               T)
                  .cwiseAbs()
                  .maxCoeff(),
              kRoundoff);
  }
}

TEST(AnalyticDh, InverseReproducesRandomPoses) {
  int solved = 0;
  for (int k = 0; k < 500; ++k) {
    const LegGeometry g = k % 2 ? RandomGeometry() : LegGeometry{};
    Vector6d t = RandomAngles();
    // keep the knee clearly bent (theta4 = 0 is the stretched singularity)
    if (std::abs(t[3]) < 0.05) continue;
    const Eigen::Matrix4d T = LegForward(g, t);
    const Knee knee = t[3] > 0 ? Knee::kPositive : Knee::kNegative;
    // the reference is a perturbed copy of the true angles: the solver must
    // find the true branch
    Vector6d ref = t;
    for (int i = 0; i < 6; ++i) ref[i] += Uniform(-0.05, 0.05);
    const auto sol = LegInverse(g, T, knee, ref);
    ASSERT_TRUE(sol.has_value()) << "k=" << k;
    EXPECT_LT((LegForward(g, *sol) - T).cwiseAbs().maxCoeff(), kInverse);
    for (int i = 0; i < 6; ++i) {
      EXPECT_LT(std::abs(std::remainder((*sol)[i] - t[i], 2 * M_PI)), 1e-6)
          << "k=" << k << " joint " << i + 1;
    }
    EXPECT_EQ((*sol)[3] > 0, knee == Knee::kPositive);
    ++solved;
  }
  EXPECT_GT(solved, 400);
}

TEST(AnalyticDh, EverySolutionIsExactAndBothKneesExist) {
  for (int k = 0; k < 50; ++k) {
    const LegGeometry g = RandomGeometry();
    Vector6d t = RandomAngles();
    if (std::abs(t[3]) < 0.05) t[3] = 0.5;
    const Eigen::Matrix4d T = LegForward(g, t);
    const auto all = LegInverseAll(g, T);
    ASSERT_GE(all.size(), 2u);
    bool pos = false, neg = false;
    for (const Vector6d& s : all) {
      EXPECT_LT((LegForward(g, s) - T).cwiseAbs().maxCoeff(), kInverse);
      pos |= s[3] > 0;
      neg |= s[3] < 0;
    }
    EXPECT_TRUE(pos && neg);
    EXPECT_TRUE(LegInverse(g, T, Knee::kPositive).has_value());
    EXPECT_TRUE(LegInverse(g, T, Knee::kNegative).has_value());
  }
}

TEST(AnalyticDh, UnreachablePoseHasNoSolution) {
  const LegGeometry g;
  Eigen::Matrix4d T = LegForward(g, Vector6d::Zero());
  T(0, 3) += 0.5;  // 0.5 m beyond the stretched leg
  EXPECT_FALSE(LegInverse(g, T, Knee::kPositive).has_value());
  EXPECT_TRUE(LegInverseAll(g, T).empty());
}

}  // namespace
}  // namespace kubir::dh
