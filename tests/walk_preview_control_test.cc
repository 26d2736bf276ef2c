// ZMP preview control (controllers/walk/preview_control.h): the Riccati
// solution against an independent iteration, the step response, a generated
// walk, and the parameter checks. Eigen and GoogleTest only (built with
// EIGEN_RUNTIME_NO_MALLOC and Eigen's asserts on: tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../controllers/walk/preview_control.h"

namespace kubir::walk {
namespace {

using Eigen::Matrix4d;
using Eigen::Vector2d;
using Eigen::Vector4d;

// KUBIR's COM height above the soles in the stand keyframe [m]
// (docs/PREVIEW_CONTROL.md: `kubir run stand`, log com_z at t = 0: 1.058)
constexpr double kZc = 1.058;
constexpr double kG = 9.81;

// the plain Riccati iteration stops when P changes by less than this, relative
// to |P|: its error is then about this over (1 - rho^2), rho the slowest
// closed-loop pole (rho = 0.9970 at 1 ms: 1 - rho^2 = 0.006), plus the
// roundoff its 8e3 steps gather (4e-11 measured against the doubling)
constexpr double kFixedPointStop = 1e-14;
// over 100x the iterations it needs at 1 ms (8.0e3)
constexpr int kFixedPointCap = 1000000;
// the doubling and the plain iteration agree within the latter's error
// (4e-11 at 1 ms, 3e-13 at 10 ms) with a 20x margin [rel.]
constexpr double kRiccatiAgreement = 1e-9;
// DARE residual at the doubling's solution, relative to |P|: roundoff of
// products of entries of very different size (|Gx| ~ 5e5 at 1 ms)
constexpr double kDareResidual = 1e-9;
// gains derived from the two Riccati solutions agree as the solutions do
constexpr double kGainAgreement = 1e-8;
// Gd(1) = -Gi holds exactly (At It = It); roundoff of the two routes [rel.]
constexpr double kIdentityRounding = 1e-12;
// the preview gains have decayed by the end of a 1.6 s horizon: the last is
// below 2 % of the first, so the reference past the horizon would add little
// (they fall with the slowest closed-loop mode, time constant 0.33 s at
// z_c = 1.058 m: exp(-1.6 / 0.33) = 8e-3, times that mode's share)
constexpr double kPreviewTailFraction = 0.02;

// step response: a 0.1 m step in the ZMP reference at t = 3 s
constexpr double kStep = 0.1;
constexpr double kStepTime = 3.0;
// one preview time after the step the ZMP is within 1 mm (1 % of the step)
// of the reference: the servo has settled
constexpr double kStepTracked = 1e-3;
// and the COM within the same
constexpr double kStepComTracked = 1e-3;
// preview acts: at the step time the COM has covered at least 30 % of the
// step (the optimal response is nearly symmetric about the step: ~50 %;
// without preview it would not have moved)
constexpr double kPreviewLeadFraction = 0.3;
// and the ZMP has moved toward the step by more than 1 mm before it comes
constexpr double kPreviewZmpLead = 1e-3;
// overshoot of the COM past the step: below 5 % of it
constexpr double kStepOvershootFraction = 0.05;

// the ZMP reported is C x to roundoff of positions below 3 m [m]
constexpr double kCartTableRounding = 1e-12;
// the ZMP from positions alone, c - (z/g) (second difference), matches the
// reported one once the jerk change (du dt/6, exact for a piecewise cubic)
// is accounted for; left is roundoff of the second difference:
// 4 eps |c| / dt^2 (z/g) ~ 2e-10 m at 1 ms for |c| < 3 m [m]
constexpr double kFdZmpTolerance = 1e-8;
// the ZMP at the middle of each single support is within 2 mm of the foot
// centre: a fifth of the 1 cm ZMP margin issue 11 asks of the robot, the
// rest left to the stabiliser (foot: 0.26 m x 0.16 m)
constexpr double kSingleSupportZmpError = 2e-3;
// 3 s after the end of the plan (about 10 COM time constants) the COM rests
// over the final feet centre: position [m], speed [m/s], acceleration [m/s^2]
constexpr double kSettleTime = 3.0;
constexpr double kRestPosition = 1e-4;
constexpr double kRestSpeed = 1e-4;
constexpr double kRestAccel = 1e-3;
// Interpolate(tau) at tau = dt lands on the next sample to roundoff [m]
constexpr double kInterpRounding = 1e-12;
// a 5 ms generator, interpolated to 1 ms, follows the 1 ms generator within
// 0.1 mm (COM) on the sample walk: two samplings of the same continuous
// servo, whose gains differ by O(dt); 0.1 mm is 4e-4 of a 0.25 m step [m]
constexpr double kCoarseComAgreement = 1e-4;

PreviewParams Params(double dt) {
  PreviewParams p;
  p.dt = dt;
  p.z_c = kZc;
  p.g = kG;
  return p;
}

// ---- independent Riccati: Kajita 2003's matrices typed out, plain
// iteration of the Riccati difference equation from Qt ----
struct Augmented {
  Matrix4d a, q;
  Vector4d b;
  double r;
};

Augmented KajitaAugmented(const PreviewParams& p) {
  const double dt = p.dt, h = p.z_c / p.g;
  Eigen::Matrix3d a;
  a << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  const Eigen::Vector3d b(dt * dt * dt / 6, dt * dt / 2, dt);
  const Eigen::RowVector3d c(1, 0, -h);
  Augmented s;
  s.a.setZero();
  s.a(0, 0) = 1;
  s.a.block<1, 3>(0, 1) = c * a;
  s.a.block<3, 3>(1, 1) = a;
  s.b << c * b, b;
  s.q.setZero();
  s.q(0, 0) = p.q;
  s.r = p.r;
  return s;
}

Matrix4d RiccatiStep(const Augmented& s, const Matrix4d& x) {
  const double den = s.r + s.b.dot(x * s.b);
  const Eigen::RowVector4d bxa = s.b.transpose() * x * s.a;
  return s.a.transpose() * x * s.a - bxa.transpose() * bxa / den + s.q;
}

Matrix4d FixedPointRiccati(const Augmented& s, int* iterations) {
  Matrix4d x = s.q;
  for (int it = 1; it <= kFixedPointCap; ++it) {
    Matrix4d next = RiccatiStep(s, x);
    next = 0.5 * (next + next.transpose()).eval();
    const double change = (next - x).norm();
    x = next;
    if (change <= kFixedPointStop * x.norm()) {
      *iterations = it;
      return x;
    }
  }
  ADD_FAILURE() << "plain Riccati iteration did not converge";
  return x;
}

class RiccatiTest : public testing::TestWithParam<double> {};

TEST_P(RiccatiTest, MatchesFixedPointIterationAndStabilises) {
  const PreviewParams p = Params(GetParam());
  const PreviewGains g = ComputePreviewGains(p);
  const Augmented s = KajitaAugmented(p);
  int it = 0;
  const Matrix4d x = FixedPointRiccati(s, &it);
  std::printf(
      "dt %.3f: doubling %d steps, plain iteration %d steps; |dP|/|P| %.1e, "
      "DARE residual %.1e\n",
      p.dt, g.iterations, it, (g.p - x).norm() / x.norm(),
      (RiccatiStep(s, g.p) - g.p).norm() / g.p.norm());
  EXPECT_LE((g.p - x).norm(), kRiccatiAgreement * x.norm());
  // residual of the DARE at the doubling's solution
  EXPECT_LE((RiccatiStep(s, g.p) - g.p).norm(), kDareResidual * g.p.norm());

  // gains from the independent solution
  const double den = s.r + s.b.dot(x * s.b);
  const Eigen::RowVector4d k = s.b.transpose() * x * s.a / den;
  EXPECT_NEAR(g.gi, k(0), kGainAgreement * std::abs(k(0)));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(g.gx(i), k(i + 1), kGainAgreement * k.tail<3>().norm());
  }
  // closed loop At - Bt K strictly inside the unit circle
  const Matrix4d ac = s.a - s.b * k;
  const Eigen::Vector4cd lambda = ac.eigenvalues();
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(lambda(i)), 1.0) << i;
  std::printf("  closed-loop |lambda| max %.6f, Gi %.6g, Gx %.6g %.6g %.6g\n",
              lambda.cwiseAbs().maxCoeff(), g.gi, g.gx(0), g.gx(1), g.gx(2));

  // preview gains: Gd(1) = -Gi, and decayed by the end of the horizon
  ASSERT_EQ(g.gd.size(), PreviewSamples(p));
  EXPECT_NEAR(g.gd(0), -g.gi, kIdentityRounding * std::abs(g.gi));
  std::printf("  |Gd(N)| / |Gd(1)| = %.1e\n",
              std::abs(g.gd(g.gd.size() - 1) / g.gd(0)));
  EXPECT_LT(std::abs(g.gd(g.gd.size() - 1)),
            kPreviewTailFraction * std::abs(g.gd(0)));
}

INSTANTIATE_TEST_SUITE_P(SampleTimes, RiccatiTest,
                         testing::Values(0.001, 0.005, 0.01));

// ---- step response ----
class StepTest : public testing::TestWithParam<double> {};

TEST_P(StepTest, TrackedAfterPreviewTimeAndAnticipated) {
  const PreviewParams p = Params(GetParam());
  PreviewGenerator gen(p);
  gen.Reset(Vector2d::Zero());
  const long steps = std::lround((kStepTime + 2 * p.preview_time) / p.dt);
  const auto ref = [&](long k) {
    return Vector2d(k * p.dt >= kStepTime - 1e-9 ? kStep : 0.0, 0.0);
  };
  const long k_step = std::lround(kStepTime / p.dt);
  const long k_tracked = std::lround((kStepTime + p.preview_time) / p.dt);
  double zmp_min = 0, zmp_max = 0, com_at_step = 0, c_max = 0, settle = 0;
  for (long k = 0; k < steps; ++k) {
    const CartTableSample& s = gen.StepWith([&](int j) { return ref(k + j); });
    const long k1 = k + 1;  // the sample s is
    if (k1 < k_step) {
      zmp_min = std::min(zmp_min, s.p.x());
      zmp_max = std::max(zmp_max, s.p.x());
    }
    if (k1 == k_step) com_at_step = s.c.x();
    c_max = std::max(c_max, s.c.x());
    if (k1 >= k_tracked) {
      EXPECT_LE(std::abs(s.p.x() - kStep), kStepTracked) << "t " << k1 * p.dt;
      EXPECT_LE(std::abs(s.c.x() - kStep), kStepComTracked)
          << "t " << k1 * p.dt;
    }
    if (std::abs(s.c.x() - kStep) > 0.02 * kStep) settle = k1 * p.dt;
    // axes are independent: y stays at its constant reference
    EXPECT_EQ(s.c.y(), 0.0);
  }
  std::printf(
      "dt %.3f: ZMP before the step in [%.4f, %.4f] m, COM at step %.4f m, "
      "overshoot %.2f %%, 2%% settling at %.3f s after the step\n",
      p.dt, zmp_min, zmp_max, com_at_step, 100 * (c_max - kStep) / kStep,
      settle - kStepTime);
  EXPECT_GT(com_at_step, kPreviewLeadFraction * kStep);
  EXPECT_GT(zmp_max, kPreviewZmpLead);
  // the cart at rest can only start toward the step with the ZMP behind it
  // (c'' = (c - p) g / z_c): a dip away from the step comes first
  EXPECT_LT(zmp_min, 0.0);
  EXPECT_LT(c_max - kStep, kStepOvershootFraction * kStep);
}

INSTANTIATE_TEST_SUITE_P(SampleTimes, StepTest, testing::Values(0.001, 0.005));

// a constant reference at the rest point keeps the cart exactly at rest,
// wherever it is (incremental law: nothing depends on the absolute position)
TEST(PreviewGenerator, RestsAtRestAnywhere) {
  PreviewGenerator gen(Params(0.005));
  const Vector2d c0(12.345, -6.789);
  gen.Reset(c0);
  Eigen::Matrix2Xd window(2, gen.horizon() + 1);
  window.colwise() = c0;
  for (int k = 0; k < 1000; ++k) {
    const CartTableSample& s = gen.Step(window);
    ASSERT_EQ(s.c, c0);
    ASSERT_EQ(s.c_dot, Vector2d::Zero());
    ASSERT_EQ(s.p, c0);
  }
}

// ---- a walk ----
// 8 steps of 0.25 m, 0.6 s single + 0.2 s double support, feet 0.2 m apart,
// the right foot first, then a closing step: supports L0, R1, ..., L8
std::vector<PlannedStep> SampleSteps() {
  const int kSteps = 8;
  std::vector<PlannedStep> steps;
  for (int i = 0; i <= kSteps; ++i) {
    PlannedStep f;
    f.side = i % 2 == 0 ? Side::kRight : Side::kLeft;  // the swing foot
    // the closing step lands beside the last support
    f.pose.p = Vector2d(0.25 * std::min(i + 1, kSteps),
                        f.side == Side::kLeft ? 0.1 : -0.1);
    f.ss_time = 0.6;
    f.ds_time = 0.2;
    steps.push_back(f);
  }
  return steps;
}

ZmpPlan SampleWalk(ZmpTransfer transfer,
                   std::vector<PlannedStep> steps = SampleSteps()) {
  Footprint feet[2];
  feet[Index(Side::kLeft)].p = Vector2d(0, 0.1);
  feet[Index(Side::kRight)].p = Vector2d(0, -0.1);
  ZmpPlan plan;
  plan.transfer = transfer;
  plan.start = Vector2d(0, 0);
  plan.steps = FootstepPlan(feet, 1.0, std::move(steps));
  plan.end_transfer = 0.2;
  return plan;
}

struct WalkRun {
  std::vector<CartTableSample> s;  // s[k]: sample k (t = k dt)
  std::vector<Vector2d> ref;
};

WalkRun RunWalk(const PreviewParams& p, const ZmpReference& zmp) {
  PreviewGenerator gen(p);
  gen.Reset(zmp.At(0));
  Eigen::Matrix2Xd window(2, gen.horizon() + 1);
  const long steps = std::lround((zmp.end_time() + kSettleTime) / p.dt);
  WalkRun run;
  run.s.reserve(steps + 1);
  run.s.push_back(gen.sample());
  for (long k = 0; k < steps; ++k) {
    zmp.Fill(k * p.dt, p.dt, window);
    run.s.push_back(gen.Step(window));
  }
  for (long k = 0; k <= steps; ++k) run.ref.push_back(zmp.At(k * p.dt));
  return run;
}

struct WalkCase {
  double dt;
  ZmpTransfer transfer;
};

void PrintTo(const WalkCase& c, std::ostream* os) {
  *os << "dt " << c.dt
      << (c.transfer == ZmpTransfer::kCubic ? " cubic" : " linear");
}

class WalkTest : public testing::TestWithParam<WalkCase> {};

TEST_P(WalkTest, CartTableZmpTracksAndEndsAtRest) {
  const PreviewParams p = Params(GetParam().dt);
  const ZmpReference zmp(SampleWalk(GetParam().transfer));
  const WalkRun run = RunWalk(p, zmp);
  const double h = p.z_c / p.g;
  const long n = static_cast<long>(run.s.size());

  // cart-table relation: reported, and from positions alone
  double fd_err = 0;
  for (long k = 0; k < n; ++k) {
    const CartTableSample& s = run.s[k];
    ASSERT_LE((s.p - (s.c - h * s.c_ddot)).cwiseAbs().maxCoeff(),
              kCartTableRounding);
    if (k == 0 || k + 1 == n) continue;
    // second difference = c''[k] + (u[k] - u[k-1]) dt/6 for constant jerk
    // u[k] over [k, k+1] (sample k+1 carries it)
    const Vector2d fd2 =
        (run.s[k + 1].c - 2 * s.c + run.s[k - 1].c) / (p.dt * p.dt);
    const Vector2d accel = fd2 - (run.s[k + 1].jerk - s.jerk) * p.dt / 6;
    const Vector2d p_fd = s.c - h * accel;
    fd_err = std::max(fd_err, (p_fd - s.p).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(fd_err, kFdZmpTolerance);

  // ZMP at the middle of each single support, and its worst over them
  double mid_err = 0, ss_err = 0;
  for (int i = 0; i < zmp.supports(); ++i) {
    const double t0 = zmp.single_start(i), t1 = zmp.single_end(i);
    const long km = std::lround(0.5 * (t0 + t1) / p.dt);
    const Vector2d centre = zmp.support(i);
    const double e = (run.s[km].p - centre).norm();
    EXPECT_LE(e, kSingleSupportZmpError) << "support " << i;
    mid_err = std::max(mid_err, e);
    for (long k = std::lround(t0 / p.dt); k <= std::lround(t1 / p.dt); ++k) {
      ss_err = std::max(ss_err, (run.s[k].p - centre).norm());
    }
  }
  double any_err = 0;
  for (long k = 0; k < n; ++k) {
    any_err = std::max(any_err, (run.s[k].p - run.ref[k]).norm());
  }

  // at rest over the final feet centre
  const CartTableSample& last = run.s.back();
  EXPECT_LE((last.c - zmp.end()).norm(), kRestPosition);
  EXPECT_LE(last.c_dot.norm(), kRestSpeed);
  EXPECT_LE(last.c_ddot.norm(), kRestAccel);
  std::printf(
      "dt %.3f %s: |p - p_ref| mid single support max %.2e m, over single "
      "support %.2e m, anywhere %.2e m; fd ZMP %.1e m; end |c - end| %.1e m\n",
      p.dt, GetParam().transfer == ZmpTransfer::kCubic ? "cubic" : "linear",
      mid_err, ss_err, any_err, fd_err, (last.c - zmp.end()).norm());
}

INSTANTIATE_TEST_SUITE_P(SampleTimes, WalkTest,
                         testing::Values(WalkCase{0.001, ZmpTransfer::kLinear},
                                         WalkCase{0.005, ZmpTransfer::kLinear},
                                         WalkCase{0.001, ZmpTransfer::kCubic},
                                         WalkCase{0.005, ZmpTransfer::kCubic}),
                         [](const testing::TestParamInfo<WalkCase>& info) {
                           return std::string(info.param.dt < 0.002 ? "dt1ms"
                                                                    : "dt5ms") +
                                  (info.param.transfer == ZmpTransfer::kCubic
                                       ? "_cubic"
                                       : "_linear");
                         });

// a coarse generator, interpolated, is a usable reference for a 1 ms loop
TEST(PreviewGenerator, CoarseInterpolatedFollowsFine) {
  const ZmpReference zmp(SampleWalk(ZmpTransfer::kLinear));
  const WalkRun fine = RunWalk(Params(0.001), zmp);
  const PreviewParams pc = Params(0.005);
  PreviewGenerator gen(pc);
  gen.Reset(zmp.At(0));
  Eigen::Matrix2Xd window(2, gen.horizon() + 1);
  const int sub = 5;  // 1 ms ticks per 5 ms sample
  double worst = 0;
  for (long k = 0; (k + 1) * sub < static_cast<long>(fine.s.size()); ++k) {
    const CartTableSample before = gen.sample();
    zmp.Fill(k * pc.dt, pc.dt, window);
    const CartTableSample& after = gen.Step(window);
    CartTableSample s;
    gen.Interpolate(0, &s);
    ASSERT_LE((s.c - before.c).cwiseAbs().maxCoeff(), kInterpRounding);
    gen.Interpolate(pc.dt, &s);
    ASSERT_LE((s.c - after.c).cwiseAbs().maxCoeff(), kInterpRounding);
    ASSERT_LE((s.c_dot - after.c_dot).cwiseAbs().maxCoeff(), kInterpRounding);
    ASSERT_LE((s.c_ddot - after.c_ddot).cwiseAbs().maxCoeff(), kInterpRounding);
    for (int i = 0; i < sub; ++i) {
      gen.Interpolate(i * 0.001, &s);
      ASSERT_LE((s.p - (s.c - pc.z_c / pc.g * s.c_ddot)).norm(),
                kCartTableRounding);
      worst = std::max(worst, (s.c - fine.s[k * sub + i].c).norm());
    }
  }
  std::printf("5 ms interpolated vs 1 ms: COM differs by %.2e m at most\n",
              worst);
  EXPECT_LE(worst, kCoarseComAgreement);
}

// the run-by-run preview sum regroups the products of a transfer's terms:
// the servo's COM and ZMP stay within round-off of the dense window's over a
// whole walk [m]
constexpr double kRunSumRounding = 1e-12;

// the sparse window (ReferenceWindow) drives the servo bit for bit as the
// dense one does, over a whole walk and its rest, at both transfers and both
// sample times; on the rests it holds far fewer samples than the horizon.
// The run-by-run sum (PreviewSumByRuns) does too on a cubic plan, and within
// round-off on a linear one.
TEST_P(WalkTest, SparseWindowIsBitIdenticalToTheDenseOne) {
  const PreviewParams p = Params(GetParam().dt);
  const ZmpReference zmp(SampleWalk(GetParam().transfer));
  PreviewGenerator dense(p), sparse(p), fused(p);
  dense.Reset(zmp.At(0));
  sparse.Reset(zmp.At(0));
  fused.Reset(zmp.At(0));
  Eigen::Matrix2Xd window(2, dense.horizon() + 1);
  ReferenceWindow increments(sparse.horizon());
  const long steps = std::lround((zmp.end_time() + kSettleTime) / p.dt);
  long held = 0;
  double worst_com = 0, worst_zmp = 0;
  for (long k = 0; k < steps; ++k) {
    const double t0 = k * p.dt;
    zmp.Fill(t0, p.dt, window);
    zmp.Window(t0, p.dt, &increments);
    // the same p_ref(t0) and every non-zero increment of the dense window
    ASSERT_EQ(increments.first(), Vector2d(window.col(0))) << k;
    int i = 0;
    for (int j = 1; j <= dense.horizon(); ++j) {
      const Vector2d d = window.col(j) - window.col(j - 1);
      if ((d.array() == 0).all()) continue;
      ASSERT_LT(i, increments.count()) << k << " " << j;
      ASSERT_EQ(increments.index(i), j) << k;
      ASSERT_EQ(Vector2d(increments.increment(i)), d) << k << " " << j;
      ++i;
    }
    ASSERT_EQ(i, increments.count()) << k;
    held += increments.count();
    const CartTableSample& a = dense.Step(window);
    const CartTableSample& b = sparse.Step(increments);
    // PreviewGait's way: straight from the reference, a linear plan's
    // transfers summed run by run, a cubic plan's terms as evaluated
    const CartTableSample& c = fused.Step(zmp, t0);
    // bit-identical: compared with ==, no tolerance
    std::vector<const CartTableSample*> same = {&b};
    if (GetParam().transfer == ZmpTransfer::kCubic) same.push_back(&c);
    for (const CartTableSample* x : same) {
      ASSERT_EQ(a.c, x->c) << k;
      ASSERT_EQ(a.c_dot, x->c_dot) << k;
      ASSERT_EQ(a.c_ddot, x->c_ddot) << k;
      ASSERT_EQ(a.jerk, x->jerk) << k;
      ASSERT_EQ(a.p, x->p) << k;
    }
    worst_com = std::max(worst_com, (a.c - c.c).cwiseAbs().maxCoeff());
    worst_zmp = std::max(worst_zmp, (a.p - c.p).cwiseAbs().maxCoeff());
  }
  std::printf(
      "run-by-run preview sum against the dense window: COM %.2e m, "
      "ZMP %.2e m at most\n",
      worst_com, worst_zmp);
  EXPECT_LE(worst_com, kRunSumRounding);
  EXPECT_LE(worst_zmp, kRunSumRounding);
  // the transfers take 0.2 s of each 0.8 s step: well under half the samples
  EXPECT_LT(held, steps * dense.horizon() / 2);
  std::printf("sparse window: %.0f of %d samples held per step on average\n",
              static_cast<double>(held) / steps, dense.horizon());
}

// a reference at rest gives a window without increments
TEST(ReferenceWindow, RestHasNoIncrements) {
  const ZmpReference zmp(SampleWalk(ZmpTransfer::kLinear));
  ReferenceWindow w(1600);
  // before walk_start (1 s) the reference rests at start; the first
  // transfer starts at 1 s, past a 0.5 s horizon from t = 0.2 s
  ReferenceWindow short_w(500);
  zmp.Window(0.2, 0.001, &short_w);
  EXPECT_EQ(short_w.first(), zmp.At(0.2));
  EXPECT_EQ(short_w.count(), 0);
  // long after the end: at rest for good
  zmp.Window(zmp.end_time() + 1, 0.001, &w);
  EXPECT_EQ(w.first(), zmp.end());
  EXPECT_EQ(w.count(), 0);
  // a horizon into the first transfer holds its samples, from the first
  // sample past walk_start (at walk_start itself the ZMP is still at start)
  zmp.Window(0.2, 0.001, &w);
  ASSERT_GT(w.count(), 0);
  EXPECT_GT(0.2 + w.index(0) * 0.001, 1.0);
  EXPECT_LE(0.2 + (w.index(0) - 1) * 0.001, 1.0);
}

TEST(ReferenceWindow, ShortWindowIsRefused) {
  PreviewGenerator gen(Params(0.001));
  const ReferenceWindow w(gen.horizon() - 1);
  EXPECT_THROW(gen.Step(w), std::invalid_argument);
}

// Reset, Step, Fill, Window and Interpolate do not touch the heap
TEST(PreviewGenerator, StepDoesNotAllocate) {
  const ZmpReference zmp(SampleWalk(ZmpTransfer::kCubic));
  PreviewGenerator gen(Params(0.001));
  Eigen::Matrix2Xd window(2, gen.horizon() + 1);
  ReferenceWindow increments(gen.horizon());
  CartTableSample s;
  Eigen::internal::set_is_malloc_allowed(false);
  gen.Reset(zmp.At(0));
  for (int k = 0; k < 500; ++k) {
    zmp.Fill(k * 0.001, 0.001, window);
    gen.Step(window);
    gen.StepWith([&](int j) { return zmp.At((k + j) * 0.001); });
    zmp.Window(k * 0.001, 0.001, &increments);
    gen.Step(increments);
    gen.Interpolate(0.0005, &s);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_GT(gen.sample().c.x(), 0.0);  // it did walk
}

// ---- the ZMP reference ----
TEST(ZmpReference, FollowsThePlan) {
  const ZmpPlan plan = SampleWalk(ZmpTransfer::kLinear);
  const ZmpReference zmp(plan);
  // at rest at start, then at each centre through its single support
  EXPECT_EQ(zmp.At(-1), plan.start);
  EXPECT_EQ(zmp.At(0.5 * plan.steps.walk_start()), plan.start);
  // the supports: the foot that stays while each step swings, L0, R1, ...
  ASSERT_EQ(zmp.supports(), 9);
  for (int i = 0; i < zmp.supports(); ++i) {
    const Vector2d c(0.25 * i, i % 2 == 0 ? 0.1 : -0.1);
    EXPECT_EQ(zmp.support(i), c) << "support " << i;
    EXPECT_EQ(zmp.At(zmp.single_start(i)), c);
    EXPECT_EQ(zmp.At(0.5 * (zmp.single_start(i) + zmp.single_end(i))), c);
  }
  // the end: the midpoint of the last support and the closing step
  const Vector2d end(2.0, 0.0);
  EXPECT_EQ(zmp.At(zmp.end_time()), end);
  EXPECT_EQ(zmp.At(zmp.end_time() + 10), end);
  EXPECT_DOUBLE_EQ(zmp.end_time(), 1.0 + 9 * 0.8 + 0.2);
  // half-way through a linear transfer: the midpoint of the two feet
  const double t = zmp.single_end(2) + 0.1;
  const Vector2d mid = 0.5 * (zmp.support(2) + zmp.support(3));
  EXPECT_LE((zmp.At(t) - mid).norm(), kCartTableRounding);
  // Fill gives what At gives
  Eigen::Matrix2Xd w(2, 2000);
  zmp.Fill(0.3, 0.005, w);
  for (int j = 0; j < w.cols(); ++j) {
    ASSERT_EQ(Vector2d(w.col(j)), zmp.At(0.3 + j * 0.005)) << j;
  }
}

TEST(ZmpReference, CubicTransferHasZeroSpeedAtTheFeet) {
  const ZmpReference zmp(SampleWalk(ZmpTransfer::kCubic));
  // one-sided difference quotient over 1 us at the start of a transfer:
  // s(t) = 3t^2 - 2t^3 gives 3 (1e-6 / 0.2)^2 0.25 m / 1e-6 s ~ 2e-5 m/s,
  // the linear transfer 1.25 m/s
  constexpr double kTiny = 1e-6;
  constexpr double kSlow = 1e-3;
  const double t = zmp.single_end(3);
  EXPECT_LT((zmp.At(t + kTiny) - zmp.At(t)).norm() / kTiny, kSlow);
  const ZmpReference lin(SampleWalk(ZmpTransfer::kLinear));
  EXPECT_GT((lin.At(t + kTiny) - lin.At(t)).norm() / kTiny, 1.0);
}

// ---- bad input ----
std::string ThrownMessage(const PreviewParams& p) {
  try {
    PreviewGenerator gen(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(PreviewParams, BadValuesNameTheField) {
  struct Case {
    void (*set)(PreviewParams*);
    const char* message;
  };
  const Case cases[] = {
      {[](PreviewParams* p) { p->dt = 0; }, "PreviewParams.dt = 0:"},
      {[](PreviewParams* p) { p->dt = -0.001; }, "PreviewParams.dt = -0.001:"},
      {[](PreviewParams* p) { p->z_c = 0; }, "PreviewParams.z_c = 0:"},
      {[](PreviewParams* p) { p->z_c = -1; }, "PreviewParams.z_c = -1:"},
      {[](PreviewParams* p) { p->g = 0; }, "PreviewParams.g = 0:"},
      {[](PreviewParams* p) { p->r = 0; }, "PreviewParams.r = 0:"},
      {[](PreviewParams* p) { p->r = -1e-6; }, "PreviewParams.r = -1e-06:"},
      {[](PreviewParams* p) { p->q = 0; }, "PreviewParams.q = 0:"},
      {[](PreviewParams* p) { p->preview_time = 0.0005; },
       "PreviewParams.preview_time = 5e-04: must be >= dt = 0.001"},
      {[](PreviewParams* p) { p->preview_time = 0; },
       "PreviewParams.preview_time = 0:"},
      {[](PreviewParams* p) { p->dt = std::nan(""); },
       "PreviewParams.dt = nan"},
      {[](PreviewParams* p) {
         p->z_c = std::numeric_limits<double>::infinity();
       },
       "PreviewParams.z_c = inf"},
  };
  for (const Case& c : cases) {
    PreviewParams p = Params(0.001);
    c.set(&p);
    EXPECT_NE(ThrownMessage(p).find(c.message), std::string::npos)
        << ThrownMessage(p);
  }
  // the defaults want only z_c
  PreviewParams p;
  EXPECT_NE(ThrownMessage(p).find("PreviewParams.z_c = 0:"), std::string::npos);
  p.z_c = kZc;
  EXPECT_EQ(ThrownMessage(p), "(nothing thrown)");
}

TEST(PreviewParams, RiccatiWithoutStabilisingSolutionThrows) {
  // an unstable mode the input cannot reach, seen by the cost: no
  // stabilising solution; the doubling diverges and says so
  const Matrix4d a = 2 * Matrix4d::Identity();
  const Vector4d b(1, 0, 0, 0);
  try {
    SolveDare(a, b, Matrix4d::Identity(), 1.0);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos)
        << e.what();
  }
}

TEST(PreviewGenerator, ShortWindowThrows) {
  PreviewGenerator gen(Params(0.01));
  Eigen::Matrix2Xd w = Eigen::Matrix2Xd::Zero(2, gen.horizon());
  try {
    gen.Step(w);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has 160 samples, the horizon needs "
                                         "161"),
              std::string::npos)
        << e.what();
  }
}

TEST(ZmpReference, BadPlanNamesTheField) {
  const auto message = [](const ZmpPlan& plan) -> std::string {
    try {
      ZmpReference r(plan);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(nothing thrown)";
  };
  ZmpPlan plan = SampleWalk(ZmpTransfer::kLinear);
  EXPECT_EQ(message(plan), "(nothing thrown)");
  std::vector<PlannedStep> steps = SampleSteps();
  steps[2].ss_time = -0.1;
  plan = SampleWalk(ZmpTransfer::kLinear, steps);
  EXPECT_NE(message(plan).find("ZmpPlan.steps[2].ss_time = -0.1"),
            std::string::npos)
      << message(plan);
  steps = SampleSteps();
  steps[4].pose.p.x() = std::nan("");
  plan = SampleWalk(ZmpTransfer::kLinear, steps);
  // step 4's landing is support 5's foot
  EXPECT_NE(message(plan).find("ZmpPlan.steps[5].support x = nan"),
            std::string::npos)
      << message(plan);
  plan = SampleWalk(ZmpTransfer::kLinear);
  plan.end_transfer = std::nan("");
  EXPECT_NE(message(plan).find("ZmpPlan.end_transfer = nan"), std::string::npos)
      << message(plan);
}

}  // namespace
}  // namespace kubir::walk
