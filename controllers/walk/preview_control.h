// ZMP preview control on the cart-table model (Kajita et al. 2003, "Biped
// walking pattern generation by using preview control of zero-moment point",
// ICRA), with the integrator of the LQ preview servo (Katayama et al. 1985).
// Plain Eigen, no MuJoCo; docs/PREVIEW_CONTROL.md, tests in
// tests/walk_preview_control_test.cc.
//
// Per horizontal axis, sampled at dt with the COM jerk u held over a sample:
//
//   x = (c, c', c'')       x[k+1] = A x[k] + B u[k]      p[k] = C x[k]
//   A = | 1 dt dt^2/2 |    B = | dt^3/6 |    C = | 1  0  -z_c/g |
//       | 0  1  dt    |        | dt^2/2 |
//       | 0  0  1     |        | dt     |
//
// p = c - (z_c/g) c'' is the ZMP of a point mass at constant height z_c.
// With e[k] = p[k] - p_ref[k] and du[k] = u[k] - u[k-1], the controller
// minimises
//
//   J = sum_k  Q e[k]^2 + R du[k]^2
//
// (Kajita's cost with the state weight Qx = 0) over the augmented system of
// X[k] = (e[k], x[k] - x[k-1]):
//
//   X[k+1] = At X[k] + Bt du[k] - It (p_ref[k+1] - p_ref[k])
//   At = | 1  C A |   Bt = | C B |   It = (1, 0, 0, 0)'   Qt = It Q It'
//        | 0  A   |        | B   |
//
// P, the stabilising solution of the discrete algebraic Riccati equation
//   P = At'P At - At'P Bt (R + Bt'P Bt)^-1 Bt'P At + Qt,
// gives the gains (Kajita 2003, sec. III; Katayama et al. 1985):
//
//   [Gi Gx] = (R + Bt'P Bt)^-1 Bt'P At
//   Gd(1) = -Gi,  Gd(j) = (R + Bt'P Bt)^-1 Bt' X(j-1),  X(j) = Ac' X(j-1),
//   X(1) = -Ac' P It,  Ac = At - Bt [Gi Gx],   j = 1..N, N = round(T/dt),
//
// and the control law  u[k] = -Gi sum_{i<=k} e[i] - Gx x[k]
//                             - sum_{j=1..N} Gd(j) p_ref[k+j].
// The generator runs it in its incremental form,
//   du[k] = -Gi e[k] - Gx (x[k] - x[k-1])
//           - sum_{j=1..N} Gd(j) (p_ref[k+j] - p_ref[k+j-1]),
// which is the same law but holds the reference constant past the horizon
// (the summed form takes it as zero there), so a shift of the whole problem
// in the plane changes nothing and a robot at rest on a constant reference
// stays exactly at rest.
#ifndef KUBIR_CONTROLLERS_WALK_PREVIEW_CONTROL_H_
#define KUBIR_CONTROLLERS_WALK_PREVIEW_CONTROL_H_

#include <Eigen/Core>
#include <vector>

#include "footstep_plan.h"
#include "side.h"

namespace kubir::walk {

// Parameters of the preview controller. Constructors that take them throw
// std::invalid_argument naming the field and its value when one is not
// usable.
struct PreviewParams {
  double dt = 0.001;          // sample time [s], > 0
  double z_c = 0;             // COM height above the ground [m], > 0
  double g = 9.81;            // gravity [m/s^2], > 0
  double preview_time = 1.6;  // horizon T [s], >= dt (hrpsys-base: 1.6 s)
  double q = 1;               // weight of the ZMP error e^2, > 0
  double r = 1e-6;            // weight of the jerk increment du^2, > 0
};

// Checks p (throws std::invalid_argument: "PreviewParams.<field> = <value>:
// <what is expected>").
void ValidatePreviewParams(const PreviewParams& p);

// The number of preview samples N = round(preview_time / dt).
int PreviewSamples(const PreviewParams& p);

// The cart-table model of one horizontal axis (header comment).
struct CartTableModel {
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  Eigen::RowVector3d c;
};
CartTableModel MakeCartTable(double dt, double z_c, double g);

// Riccati solution and gains of the preview servo (header comment).
struct PreviewGains {
  Eigen::Matrix4d p;  // DARE solution on X = (e, dx)
  double gi = 0;      // integral gain Gi (on the ZMP error sum)
  Eigen::RowVector3d gx = Eigen::RowVector3d::Zero();  // state gain Gx
  Eigen::VectorXd gd;  // preview gains: gd(j - 1) = Gd(j), j = 1..N
  int iterations = 0;  // doubling steps the Riccati solver took
};

// Solves the DARE P = A'PA - A'PB (r + B'PB)^-1 B'PA + Q for a single input
// by the structured doubling algorithm (Chu, Fan & Lin 2005), which doubles
// the horizon of the Riccati difference equation at each step. Stops when the
// relative change of P is below kRiccatiTolerance; throws std::runtime_error
// after kRiccatiMaxIterations. The caller checks stabilisability and
// detectability (true for the preview servo with q, r > 0).
Eigen::Matrix4d SolveDare(const Eigen::Matrix4d& a, const Eigen::Vector4d& b,
                          const Eigen::Matrix4d& q, double r,
                          int* iterations = nullptr);
// relative change of P between doubling steps at convergence: a few
// roundoffs of the largest entry (each step squares the remaining error)
constexpr double kRiccatiTolerance = 1e-13;
// 60 doublings is a horizon of 2^60 samples: never reached when it converges
constexpr int kRiccatiMaxIterations = 60;

// The gains for p (validates p).
PreviewGains ComputePreviewGains(const PreviewParams& p);

// One sample of the generated motion, both axes (x, y): COM position,
// velocity, acceleration, the jerk that was held over the interval ending at
// this sample (u[k-1] for sample k; 0 after Reset), and the ZMP
// p = c - (z_c/g) c''.
struct CartTableSample {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  Eigen::Vector2d c_dot = Eigen::Vector2d::Zero();
  Eigen::Vector2d c_ddot = Eigen::Vector2d::Zero();
  Eigen::Vector2d jerk = Eigen::Vector2d::Zero();
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
};

// A Step window in sparse form (ZmpReference::Window): p_ref at sample k and
// the increments p_ref[k + j] - p_ref[k + j - 1], j = 1..N, that are not
// exactly zero, in ascending j. Step sums the preview term over these only;
// the terms it leaves out are exactly zero (gd * 0), and adding a zero to
// the sum changes nothing (it starts at +0 and so is never -0): the result
// is bit-identical to the dense window's. A walk's reference rests on a foot
// most of the time, so most increments are zero. Allocates at construction
// only.
class ReferenceWindow {
 public:
  // room for the increments of a horizon of `horizon` samples
  explicit ReferenceWindow(int horizon);

  // starts a window: p_ref at sample k, no increments
  void Start(const Eigen::Vector2d& first) {
    first_ = first;
    count_ = 0;
  }
  // adds the increment of sample j (> the last one added, <= horizon())
  void Add(int j, const Eigen::Vector2d& increment) {
    index_[count_] = j;
    increment_.col(count_) = increment;
    ++count_;
  }

  int horizon() const { return static_cast<int>(index_.size()); }
  const Eigen::Vector2d& first() const { return first_; }
  // the increments held: sample index(i), increment(i), i < count()
  int count() const { return count_; }
  int index(int i) const { return index_[i]; }
  Eigen::Ref<const Eigen::Vector2d> increment(int i) const {
    return increment_.col(i);
  }
  // the same, as arrays: index(i) = indices()[i], increment(i) = the pair
  // increments()[2 i], [2 i + 1]
  const int* indices() const { return index_.data(); }
  const double* increments() const { return increment_.data(); }

 private:
  Eigen::Vector2d first_ = Eigen::Vector2d::Zero();
  std::vector<int> index_;
  Eigen::Matrix2Xd increment_;
  int count_ = 0;
};

class ZmpReference;

// The COM pattern generator: the preview servo driving one cart-table per
// axis, with shared gains. Everything is allocated at construction; Reset and
// Step do not allocate.
//
// Use: Reset(c0) puts the cart at rest at c0 (sample k = 0). Each Step(ref)
// takes the reference window ref.col(j) = p_ref at sample k + j, j = 0..N
// (N + 1 columns; more are ignored), applies u[k] and advances to sample
// k + 1, whose state it returns. So at time t_k the caller passes
// p_ref(t_k .. t_k + N dt) and receives the COM reference for t_k + dt.
class PreviewGenerator {
 public:
  explicit PreviewGenerator(const PreviewParams& p);

  // at rest at c0 (c' = c'' = 0, jerk 0)
  void Reset(const Eigen::Vector2d& c0);

  // the cart moved to (c, c', c'') at the current sample, as if it had come
  // there with zero jerk (the servo's increment and jerk restart from it);
  // the sample count is kept. For a generator re-based on a measured state.
  void SetState(const Eigen::Vector2d& c, const Eigen::Vector2d& c_dot,
                const Eigen::Vector2d& c_ddot);

  // one sample forward (class comment); throws std::invalid_argument if ref
  // has fewer than N + 1 columns
  const CartTableSample& Step(const Eigen::Ref<const Eigen::Matrix2Xd>& ref);

  // the same from the sparse window (ReferenceWindow: bit-identical to the
  // dense one); throws std::invalid_argument if its horizon is below N
  const CartTableSample& Step(const ReferenceWindow& ref);

  // the same straight from the reference, p_ref(t0 + j dt) for the window
  // (ZmpReference::PreviewSumByRuns: on a linear plan the terms of each run
  // of samples on one transfer summed at once, equal to Step(ReferenceWindow)
  // on ZmpReference::Window(t0, dt) up to round-off; a cubic plan's terms
  // summed as they are evaluated, bit-identical to it); throws
  // std::invalid_argument if dt is not > 0
  const CartTableSample& Step(const ZmpReference& ref, double t0);

  // the same with the window filled from ref_at(j) -> p_ref at sample k + j
  // (into a buffer owned by the generator)
  template <class RefAt>
  const CartTableSample& StepWith(RefAt&& ref_at) {
    for (int j = 0; j <= n_; ++j) window_.col(j) = ref_at(j);
    return Step(window_);
  }

  // the exact state at tau in [0, dt] after the previous sample, on the
  // interval the last Step covered (constant jerk: the cart-table relation
  // holds at every tau). For a controller that runs faster than dt.
  void Interpolate(double tau, CartTableSample* out) const;

  // the current sample (after Reset: the rest state)
  const CartTableSample& sample() const { return now_; }
  // samples stepped since Reset
  long step_count() const { return k_; }
  int horizon() const { return n_; }
  const PreviewParams& params() const { return params_; }
  const PreviewGains& gains() const { return gains_; }

 private:
  void Publish(CartTableSample* out) const;
  // the servo law from the ZMP error and the preview sum, then the cart step
  const CartTableSample& Advance(const Eigen::RowVector2d& e,
                                 const Eigen::Vector2d& preview);

  PreviewParams params_;
  PreviewGains gains_;
  CartTableModel model_;
  int n_ = 0;
  // per axis (columns x, y): state, its last increment, the jerk in force
  Eigen::Matrix<double, 3, 2> x_, dx_, x_prev_;
  Eigen::RowVector2d u_ = Eigen::RowVector2d::Zero();
  long k_ = 0;
  CartTableSample now_, prev_;
  Eigen::Matrix2Xd window_;
  // gd_sum_(k) = gd(0) + ... + gd(k - 1), k = 0..N (PreviewSumByRuns)
  Eigen::VectorXd gd_sum_;
};

// How the ZMP moves between the feet in double support.
enum class ZmpTransfer {
  kLinear,  // at constant speed (Kajita 2003): continuous, kinked
  kCubic,   // smoothstep s = 3 t^2 - 2 t^3: zero speed at either end (C1)
};

// What the ZMP reference is made of: the walk's footstep plan
// (footstep_plan.h) itself. From t = 0 it rests at start until the plan's
// walk_start(), then for each step i moves, in the step's double support,
// onto support i (the centre of the foot that stays while step i swings:
// foot_centre_x ahead of its sole point along its heading) and stays there
// for the step's single support; after the last step it moves to the
// midpoint of the final feet's centres in end_transfer and rests there for
// good.
//
// For a walk from feet L0 and R0, swing right first, with footprints R1, L2,
// ..., and a closing step F beside the last support S: supports = L0, R1,
// L2, ..., S; end = midpoint of S and F.
struct ZmpPlan {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  FootstepPlan steps;
  double foot_centre_x = 0;  // [m]
  // support `moved_support` (-1: none) is at moved_at, not at its foot's
  // centre (a reference re-based on the measured ZMP, preview_gait.h)
  int moved_support = -1;
  Eigen::Vector2d moved_at = Eigen::Vector2d::Zero();
  double end_transfer = 0;  // [s], >= 0
  ZmpTransfer transfer = ZmpTransfer::kLinear;
};

// The ZMP reference of a ZmpPlan as a function of time (clamped at both
// ends). Allocates at construction only.
class ZmpReference {
 public:
  // validates the plan (throws std::invalid_argument naming
  // "ZmpPlan.steps[i].ss_time = ..." and so on)
  explicit ZmpReference(const ZmpPlan& plan);

  // p_ref(t); t < 0 gives start, t >= end_time() gives end
  Eigen::Vector2d At(double t) const;

  // window.col(j) = p_ref(t0 + j dt) for every column (a Step window)
  void Fill(double t0, double dt, Eigen::Ref<Eigen::Matrix2Xd> window) const;
  // the same window, j = 0..window->horizon(), in sparse form: the same
  // values p_ref(t0 + j dt) (as At gives them), evaluated only where they
  // can change, on the transfers; a run of samples on a rest is skipped to
  // the rest's end. Per step it costs the samples on transfers in the
  // horizon, not the whole horizon.
  void Window(double t0, double dt, ReferenceWindow* window) const;
  // the preview sum over that window without holding it: sum over the
  // non-zero increments p_ref[j] - p_ref[j - 1], j = 1..n, of gd[j - 1]
  // times the increment, added in ascending j from +0 (the products and
  // sums of PreviewGenerator::Step(ReferenceWindow), in its order); *first
  // = p_ref(t0)
  Eigen::Vector2d PreviewSum(double t0, double dt, const double* gd, int n,
                             Eigen::Vector2d* first) const;
  // the same sum run by run: the samples j - 1 and j on one linear transfer
  // have the increment (dt / span) x move, so that run's terms are that
  // times gd_sum[hi] - gd_sum[lo] (gd_sum[k] = gd[0] + ... + gd[k - 1],
  // k = 0..n); a pair across two segments is evaluated at both samples, as
  // PreviewSum does. O(segments in the window), not O(samples on
  // transfers); equal to PreviewSum up to round-off (the products regrouped,
  // tests/walk_preview_control_test.cc). A cubic plan is summed by
  // PreviewSum, bit-identically.
  Eigen::Vector2d PreviewSumByRuns(double t0, double dt, const double* gd,
                                   const double* gd_sum, int n,
                                   Eigen::Vector2d* first) const;

  // when the ZMP reaches end
  double end_time() const { return t_.back(); }
  // start and end of supports[i]'s single support
  double single_start(int i) const { return t_[2 * i + 2]; }
  double single_end(int i) const { return t_[2 * i + 3]; }
  const ZmpPlan& plan() const { return plan_; }
  // the ZMP where support i rests (its foot's centre, or moved_at)
  Eigen::Vector2d support(int i) const { return pt_[2 * i + 2]; }
  int supports() const { return plan_.steps.size(); }
  // where the ZMP rests at the end: the final feet's centres' midpoint
  Eigen::Vector2d end() const { return pt_.back(); }

 private:
  ZmpPlan plan_;
  // way-points: the ZMP is at pt_[s] at t_[s] and moves to pt_[s + 1] at
  // t_[s + 1]
  std::vector<double> t_;
  std::vector<Eigen::Vector2d> pt_;
  // segment s covers [t_[s], t_[s + 1]]: a rest (even s, equal points) or
  // a transfer (odd s)
  Eigen::Vector2d OnSegment(int s, double t) const;
  // the last way-point at or before t (-1 before the first)
  int SegmentAt(double t) const;
  // p_ref(t0 + j dt), j = 0..n, given to put(j, value) where it can change
  // (Window's walk: every sample on a transfer, the first of each rest)
  template <class Put>
  void Traverse(double t0, double dt, int n, Put&& put) const;
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_PREVIEW_CONTROL_H_
