// ZMP preview control on the cart-table model (preview_control.h).
#include "preview_control.h"

#include <Eigen/LU>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kubir::walk {
namespace {

// "<what> = <value>: <expected>", the value in its shortest exact form
std::string Bad(const std::string& what, double value,
                const std::string& expected) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, value);
  return what + " = " + std::string(buf, r.ptr) + ": " + expected;
}

void RequirePositive(const char* field, double value, const char* meaning) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(
        Bad(std::string("PreviewParams.") + field, value,
            std::string("must be finite and > 0 (") + meaning + ")"));
  }
}

void RequireNonNegative(const std::string& what, double value) {
  if (!(value >= 0) || !std::isfinite(value)) {
    throw std::invalid_argument(Bad(what, value, "must be finite and >= 0"));
  }
}

void RequireFinite(const std::string& what, double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(Bad(what, value, "must be finite"));
  }
}

}  // namespace

void ValidatePreviewParams(const PreviewParams& p) {
  RequirePositive("dt", p.dt, "sample time [s]");
  RequirePositive("z_c", p.z_c, "COM height above the ground [m]");
  RequirePositive("g", p.g, "gravity [m/s^2]");
  RequirePositive("q", p.q, "weight of the ZMP error");
  RequirePositive("r", p.r, "weight of the jerk increment");
  RequirePositive("preview_time", p.preview_time, "preview horizon [s]");
  if (p.preview_time < p.dt) {
    char dt[64];
    const std::to_chars_result r = std::to_chars(dt, dt + sizeof dt, p.dt);
    throw std::invalid_argument(
        Bad("PreviewParams.preview_time", p.preview_time,
            "must be >= dt = " + std::string(dt, r.ptr) +
                " (at least one preview sample)"));
  }
  // the window is a dense buffer of N + 1 samples: keep N an int
  if (p.preview_time / p.dt > 1e7) {
    throw std::invalid_argument(
        Bad("PreviewParams.preview_time", p.preview_time,
            "gives more than 1e7 preview samples at this dt"));
  }
}

int PreviewSamples(const PreviewParams& p) {
  return static_cast<int>(std::lround(p.preview_time / p.dt));
}

CartTableModel MakeCartTable(double dt, double z_c, double g) {
  CartTableModel m;
  m.a << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  m.b << dt * dt * dt / 6, dt * dt / 2, dt;
  m.c << 1, 0, -z_c / g;
  return m;
}

Eigen::Matrix4d SolveDare(const Eigen::Matrix4d& a, const Eigen::Vector4d& b,
                          const Eigen::Matrix4d& q, double r, int* iterations) {
  if (!(r > 0) || !std::isfinite(r)) {
    throw std::invalid_argument(Bad("SolveDare r", r, "must be > 0"));
  }
  // SDA-1: A0 = A, G0 = B r^-1 B', H0 = Q; with W = I + Gk Hk,
  //   A(k+1) = Ak W^-1 Ak
  //   G(k+1) = Gk + Ak W^-1 Gk Ak'
  //   H(k+1) = Hk + Ak' Hk W^-1 Ak
  // Hk is the Riccati difference equation from Q after 2^k steps: -> P
  const Eigen::Matrix4d eye = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d ak = a, gk = b * b.transpose() / r, hk = q;
  for (int it = 1; it <= kRiccatiMaxIterations; ++it) {
    const Eigen::PartialPivLU<Eigen::Matrix4d> w(eye + gk * hk);
    const Eigen::Matrix4d w_a = w.solve(ak), w_g = w.solve(gk);
    Eigen::Matrix4d g_next = gk + ak * w_g * ak.transpose();
    Eigen::Matrix4d h_next = hk + ak.transpose() * hk * w_a;
    ak = ak * w_a;
    // G and H are symmetric in exact arithmetic
    g_next = 0.5 * (g_next + g_next.transpose()).eval();
    h_next = 0.5 * (h_next + h_next.transpose()).eval();
    if (!h_next.allFinite() || !g_next.allFinite() || !ak.allFinite()) break;
    // max-abs norms: a diverging H overflows a Frobenius norm first
    const double change = (h_next - hk).cwiseAbs().maxCoeff();
    gk = g_next;
    hk = h_next;
    if (change <= kRiccatiTolerance * hk.cwiseAbs().maxCoeff()) {
      if (iterations) *iterations = it;
      return hk;
    }
  }
  throw std::runtime_error(
      "SolveDare: the Riccati equation did not converge in " +
      std::to_string(kRiccatiMaxIterations) +
      " doubling steps (is the system stabilisable and detectable?)");
}

PreviewGains ComputePreviewGains(const PreviewParams& p) {
  ValidatePreviewParams(p);
  const CartTableModel m = MakeCartTable(p.dt, p.z_c, p.g);
  // augmented system on X = (e, dx), header comment
  Eigen::Matrix4d at = Eigen::Matrix4d::Zero();
  at(0, 0) = 1;
  at.block<1, 3>(0, 1) = m.c * m.a;
  at.block<3, 3>(1, 1) = m.a;
  Eigen::Vector4d bt;
  bt(0) = m.c.dot(m.b);
  bt.tail<3>() = m.b;
  Eigen::Matrix4d qt = Eigen::Matrix4d::Zero();
  qt(0, 0) = p.q;

  PreviewGains gains;
  gains.p = SolveDare(at, bt, qt, p.r, &gains.iterations);
  const double s = p.r + bt.dot(gains.p * bt);
  const Eigen::RowVector4d k = bt.transpose() * gains.p * at / s;
  gains.gi = k(0);
  gains.gx = k.tail<3>();

  // preview gains: Gd(j) = s^-1 Bt' (Ac')^(j-1) (-P It); Gd(1) = -Gi
  const Eigen::Matrix4d ac_t = (at - bt * k).transpose();
  const int n = PreviewSamples(p);
  gains.gd.resize(n);
  Eigen::Vector4d x = -gains.p.col(0);
  for (int j = 0; j < n; ++j) {
    gains.gd(j) = bt.dot(x) / s;
    x = (ac_t * x).eval();
  }
  return gains;
}

PreviewGenerator::PreviewGenerator(const PreviewParams& p)
    : params_(p),
      gains_(ComputePreviewGains(p)),
      model_(MakeCartTable(p.dt, p.z_c, p.g)),
      n_(PreviewSamples(p)),
      window_(2, PreviewSamples(p) + 1) {
  window_.setZero();
  gd_sum_.resize(n_ + 1);
  gd_sum_(0) = 0;
  for (int k = 1; k <= n_; ++k) gd_sum_(k) = gd_sum_(k - 1) + gains_.gd(k - 1);
  Reset(Eigen::Vector2d::Zero());
}

void PreviewGenerator::Reset(const Eigen::Vector2d& c0) {
  x_.setZero();
  x_.row(0) = c0.transpose();
  x_prev_ = x_;
  dx_.setZero();
  u_.setZero();
  k_ = 0;
  Publish(&now_);
  prev_ = now_;
}

void PreviewGenerator::SetState(const Eigen::Vector2d& c,
                                const Eigen::Vector2d& c_dot,
                                const Eigen::Vector2d& c_ddot) {
  x_.row(0) = c.transpose();
  x_.row(1) = c_dot.transpose();
  x_.row(2) = c_ddot.transpose();
  // the sample before under zero jerk: x = A x_prev
  u_.setZero();
  x_prev_ = model_.a.inverse() * x_;
  dx_ = x_ - x_prev_;
  Publish(&now_);
  prev_ = now_;
  prev_.c = x_prev_.row(0).transpose();
  prev_.c_dot = x_prev_.row(1).transpose();
  prev_.c_ddot = x_prev_.row(2).transpose();
  prev_.p = (model_.c * x_prev_).transpose();
}

const CartTableSample& PreviewGenerator::Step(
    const Eigen::Ref<const Eigen::Matrix2Xd>& ref) {
  if (ref.cols() < n_ + 1) {
    throw std::invalid_argument(
        "PreviewGenerator::Step: the reference window has " +
        std::to_string(ref.cols()) + " samples, the horizon needs " +
        std::to_string(n_ + 1));
  }
  // ZMP error now, and the previewed reference increments
  const Eigen::RowVector2d e = model_.c * x_ - ref.col(0).transpose();
  Eigen::Vector2d preview = Eigen::Vector2d::Zero();
  for (int j = 1; j <= n_; ++j) {
    preview += gains_.gd(j - 1) * (ref.col(j) - ref.col(j - 1));
  }
  return Advance(e, preview);
}

const CartTableSample& PreviewGenerator::Step(const ReferenceWindow& ref) {
  if (ref.horizon() < n_) {
    throw std::invalid_argument(
        "PreviewGenerator::Step: the reference window has " +
        std::to_string(ref.horizon() + 1) + " samples, the horizon needs " +
        std::to_string(n_ + 1));
  }
  // as the dense Step, without its terms gd * 0 (ReferenceWindow)
  const Eigen::RowVector2d e = model_.c * x_ - ref.first().transpose();
  // on the raw arrays: per axis the same product and sum as
  // preview += gd * increment
  const int* index = ref.indices();
  const double* inc = ref.increments();
  const double* gd = gains_.gd.data();
  double px = 0, py = 0;
  for (int i = 0; i < ref.count() && index[i] <= n_; ++i) {
    const double g = gd[index[i] - 1];
    px += g * inc[2 * i];
    py += g * inc[2 * i + 1];
  }
  return Advance(e, Eigen::Vector2d(px, py));
}

const CartTableSample& PreviewGenerator::Step(const ZmpReference& ref,
                                              double t0) {
  Eigen::Vector2d first;
  const Eigen::Vector2d preview = ref.PreviewSumByRuns(
      t0, params_.dt, gains_.gd.data(), gd_sum_.data(), n_, &first);
  const Eigen::RowVector2d e = model_.c * x_ - first.transpose();
  return Advance(e, preview);
}

const CartTableSample& PreviewGenerator::Advance(
    const Eigen::RowVector2d& e, const Eigen::Vector2d& preview) {
  // incremental servo law (header comment), then the cart-table step
  const Eigen::RowVector2d du =
      -gains_.gi * e - gains_.gx * dx_ - preview.transpose();
  u_ += du;
  prev_ = now_;
  x_prev_ = x_;
  x_ = model_.a * x_prev_ + model_.b * u_;
  dx_ = x_ - x_prev_;
  ++k_;
  Publish(&now_);
  now_.jerk = u_.transpose();
  return now_;
}

ReferenceWindow::ReferenceWindow(int horizon)
    : index_(std::max(horizon, 0)), increment_(2, std::max(horizon, 0)) {}

void PreviewGenerator::Interpolate(double tau, CartTableSample* out) const {
  // the interval [prev_, now_] under the constant jerk now_.jerk
  const Eigen::Vector2d& u = now_.jerk;
  out->c = prev_.c + tau * prev_.c_dot + tau * tau / 2 * prev_.c_ddot +
           tau * tau * tau / 6 * u;
  out->c_dot = prev_.c_dot + tau * prev_.c_ddot + tau * tau / 2 * u;
  out->c_ddot = prev_.c_ddot + tau * u;
  out->jerk = u;
  out->p = out->c - params_.z_c / params_.g * out->c_ddot;
}

void PreviewGenerator::Publish(CartTableSample* out) const {
  out->c = x_.row(0).transpose();
  out->c_dot = x_.row(1).transpose();
  out->c_ddot = x_.row(2).transpose();
  out->jerk.setZero();
  out->p = (model_.c * x_).transpose();
}

namespace {

// a foot's centre: `ahead` of its sole point along its heading
Eigen::Vector2d Centre(const Footprint& f, double ahead) {
  return f.p + ahead * Eigen::Vector2d(std::cos(f.yaw), std::sin(f.yaw));
}

}  // namespace

ZmpReference::ZmpReference(const ZmpPlan& plan) : plan_(plan) {
  const FootstepPlan& steps = plan.steps;
  const int n = steps.size();
  const Eigen::Vector2d end =
      0.5 * (Centre(steps.FootBefore(n, Side::kLeft), plan.foot_centre_x) +
             Centre(steps.FootBefore(n, Side::kRight), plan.foot_centre_x));
  RequireFinite("ZmpPlan.start.x", plan.start.x());
  RequireFinite("ZmpPlan.start.y", plan.start.y());
  RequireFinite("ZmpPlan end.x", end.x());
  RequireFinite("ZmpPlan end.y", end.y());
  RequireNonNegative("ZmpPlan.steps.walk_start", steps.walk_start());
  RequireNonNegative("ZmpPlan.end_transfer", plan.end_transfer);

  // way-points: start, start (hold), then each support twice (arrive,
  // leave), then end
  const size_t points = 3 + 2 * n;
  t_.reserve(points);
  pt_.reserve(points);
  t_.push_back(0);
  pt_.push_back(plan.start);
  t_.push_back(steps.walk_start());
  pt_.push_back(plan.start);
  for (int i = 0; i < n; ++i) {
    const PlannedStep& f = steps.step(i);
    const std::string at = "ZmpPlan.steps[" + std::to_string(i) + "].";
    const Eigen::Vector2d centre =
        i == plan.moved_support
            ? plan.moved_at
            : Centre(steps.FootBefore(i, Other(f.side)), plan.foot_centre_x);
    RequireFinite(at + "support x", centre.x());
    RequireFinite(at + "support y", centre.y());
    RequireNonNegative(at + "ss_time", f.ss_time);
    RequireNonNegative(at + "ds_time", f.ds_time);
    t_.push_back(t_.back() + f.ds_time);
    pt_.push_back(centre);
    t_.push_back(t_.back() + f.ss_time);
    pt_.push_back(centre);
  }
  t_.push_back(t_.back() + plan.end_transfer);
  pt_.push_back(end);
}

namespace {

// the first j in [lo, n + 1] whose time t0 + j dt (computed as for the
// sample) is at or after tb: the times do not decrease with j
int FirstSampleAt(double t0, double dt, int n, double tb, int lo) {
  int hi = n + 1;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (t0 + mid * dt >= tb) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo;
}

}  // namespace

int ZmpReference::SegmentAt(double t) const {
  return static_cast<int>(std::upper_bound(t_.begin(), t_.end(), t) -
                          t_.begin()) -
         1;
}

Eigen::Vector2d ZmpReference::OnSegment(int s, double t) const {
  if (s < 0) return pt_.front();
  if (s + 1 >= static_cast<int>(t_.size())) return pt_.back();
  // upper_bound-style search: t_[s] <= t < t_[s + 1], so the span is > 0
  const double tau = (t - t_[s]) / (t_[s + 1] - t_[s]);
  const double w =
      plan_.transfer == ZmpTransfer::kCubic ? tau * tau * (3 - 2 * tau) : tau;
  return pt_[s] + w * (pt_[s + 1] - pt_[s]);
}

Eigen::Vector2d ZmpReference::At(double t) const {
  // the last way-point at or before t
  return OnSegment(SegmentAt(t), t);
}

void ZmpReference::Fill(double t0, double dt,
                        Eigen::Ref<Eigen::Matrix2Xd> window) const {
  if (!(dt > 0)) {
    throw std::invalid_argument(
        Bad("ZmpReference::Fill dt", dt, "must be > 0"));
  }
  const int last = static_cast<int>(t_.size()) - 1;
  int s = SegmentAt(t0);
  for (int j = 0; j < window.cols(); ++j) {
    const double t = t0 + j * dt;
    // same segment as At(t) would find: the last way-point at or before t
    while (s < last && t_[s + 1] <= t) ++s;
    window.col(j) = OnSegment(s, t);
  }
}

template <class Put>
void ZmpReference::Traverse(double t0, double dt, int n, Put&& put) const {
  const int last = static_cast<int>(t_.size()) - 1;
  // as Fill: s is the last way-point at or before the sample's time
  int s = SegmentAt(t0);
  for (int j = 0; j <= n;) {
    const double t = t0 + j * dt;
    while (s < last && t_[s + 1] <= t) ++s;
    // after the end: at rest for good
    if (s >= last) {
      put(j, OnSegment(s, t));
      break;
    }
    // before t_[0] (pt_.front()), or on a rest (equal ends: OnSegment gives
    // pt_[s] + w 0, the same for every t in it): every sample up to the
    // segment's end has sample j's value, their increments are exactly zero
    if (s < 0 || pt_[s] == pt_[s + 1]) {
      put(j, OnSegment(s, t));
      j = FirstSampleAt(t0, dt, n, t_[s + 1], j + 1);
      continue;
    }
    // on a transfer: each sample up to its end, as OnSegment computes it
    // (the same operations in the same order, the loop's invariants
    // hoisted)
    const double t_start = t_[s], t_end = t_[s + 1];
    const double span = t_end - t_start;
    const Eigen::Vector2d from = pt_[s], move = pt_[s + 1] - pt_[s];
    const bool cubic = plan_.transfer == ZmpTransfer::kCubic;
    for (double tj = t; tj < t_end;) {
      const double tau = (tj - t_start) / span;
      const double w = cubic ? tau * tau * (3 - 2 * tau) : tau;
      put(j, from + w * move);
      if (++j > n) break;
      tj = t0 + j * dt;
    }
  }
}

void ZmpReference::Window(double t0, double dt, ReferenceWindow* window) const {
  if (!(dt > 0)) {
    throw std::invalid_argument(
        Bad("ZmpReference::Window dt", dt, "must be > 0"));
  }
  Eigen::Vector2d before = Eigen::Vector2d::Zero();
  // sample j's value: the window's first, or its increment if not zero
  Traverse(t0, dt, window->horizon(), [&](int j, const Eigen::Vector2d& now) {
    if (j == 0) {
      window->Start(now);
    } else {
      const Eigen::Vector2d increment = now - before;
      if ((increment.array() != 0).any()) window->Add(j, increment);
    }
    before = now;
  });
}

Eigen::Vector2d ZmpReference::PreviewSum(double t0, double dt, const double* gd,
                                         int n, Eigen::Vector2d* first) const {
  if (!(dt > 0)) {
    throw std::invalid_argument(
        Bad("ZmpReference::PreviewSum dt", dt, "must be > 0"));
  }
  Eigen::Vector2d before = Eigen::Vector2d::Zero();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  // as Window then Step(ReferenceWindow): per axis sum += gd * increment
  Traverse(t0, dt, n, [&](int j, const Eigen::Vector2d& now) {
    if (j == 0) {
      *first = now;
    } else {
      const Eigen::Vector2d increment = now - before;
      if ((increment.array() != 0).any()) sum += gd[j - 1] * increment;
    }
    before = now;
  });
  return sum;
}

Eigen::Vector2d ZmpReference::PreviewSumByRuns(double t0, double dt,
                                               const double* gd,
                                               const double* gd_sum, int n,
                                               Eigen::Vector2d* first) const {
  if (plan_.transfer != ZmpTransfer::kLinear)
    return PreviewSum(t0, dt, gd, n, first);
  if (!(dt > 0)) {
    throw std::invalid_argument(
        Bad("ZmpReference::PreviewSumByRuns dt", dt, "must be > 0"));
  }
  const int last = static_cast<int>(t_.size()) - 1;
  // the segment of sample j's time, as Traverse finds it
  int s = SegmentAt(t0);
  *first = OnSegment(s, t0);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  // a run: samples j0 .. end - 1, all on segment s
  for (int j0 = 0;;) {
    const int end =
        s >= last ? n + 1 : FirstSampleAt(t0, dt, n, t_[s + 1], j0 + 1);
    // pairs (j - 1, j), j = j0 + 1 .. min(end - 1, n), inside the segment:
    // zero on a rest, (dt / span) move each on a transfer
    const int hi = std::min(end - 1, n);
    if (s >= 0 && s < last && hi > j0 && pt_[s] != pt_[s + 1]) {
      const Eigen::Vector2d step =
          (dt / (t_[s + 1] - t_[s])) * (pt_[s + 1] - pt_[s]);
      sum += (gd_sum[hi] - gd_sum[j0]) * step;
    }
    if (end > n) break;
    // the pair (end - 1, end) across segments: both samples evaluated
    const Eigen::Vector2d before = OnSegment(s, t0 + (end - 1) * dt);
    const double t = t0 + end * dt;
    while (s < last && t_[s + 1] <= t) ++s;
    const Eigen::Vector2d increment = OnSegment(s, t) - before;
    if ((increment.array() != 0).any()) sum += gd[end - 1] * increment;
    j0 = end;
  }
  return sum;
}

}  // namespace kubir::walk
