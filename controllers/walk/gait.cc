#include "gait.h"

#include <cmath>

namespace kubir::walk {

namespace {

Eigen::Vector2d Dir(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
Eigen::Vector2d Normal(double yaw) { return {-std::sin(yaw), std::cos(yaw)}; }

// eq 5.19 between two 2-D points: position and rate
void Cubic2(double t0, double tf, const Eigen::Vector2d& a,
            const Eigen::Vector2d& b, double t, Eigen::Vector2d* p,
            Eigen::Vector2d* v) {
  for (int k = 0; k < 2; ++k) {
    const cubic::Sample s = cubic::Cubic(t0, tf, a[k], b[k]).At(t);
    (*p)[k] = s.pos;
    if (v) (*v)[k] = s.vel;
  }
}

// Rest-to-rest COM transfer in two Hermite segments (the multi-segment form
// of eq 5.19) through the midpoint at twice the mean speed: each segment then
// has constant acceleration +-4 D / T^2, the smallest peak for a rest-to-rest
// move (eq 5.19 alone peaks at 6 D / T^2), so the ZMP excursion beyond the
// feet, (z / g) x'', is a third smaller.
void Transfer2(double t0, double tf, const Eigen::Vector2d& a,
               const Eigen::Vector2d& b, double t, Eigen::Vector2d* p,
               Eigen::Vector2d* v) {
  const double tm = 0.5 * (t0 + tf), span = tf - t0;
  for (int k = 0; k < 2; ++k) {
    const double mid = 0.5 * (a[k] + b[k]);
    const double vm = 2.0 * (b[k] - a[k]) / span;
    const cubic::Cubic c =
        t < tm ? cubic::Cubic::Hermite(t0, tm, a[k], mid, 0.0, vm)
               : cubic::Cubic::Hermite(tm, tf, mid, b[k], vm, 0.0);
    const cubic::Sample s = c.At(t);
    (*p)[k] = s.pos;
    (*v)[k] = s.vel;
  }
}

}  // namespace

void Gait::Plan(const GaitParams& p, const Footprint feet0[2],
                const Eigen::Vector2d& com, double pelvis_z, double sole_z) {
  p_ = p;
  z0_ = pelvis_z;
  sole_z_ = sole_z;
  phases_.clear();
  lift_.clear();
  Footprint feet[2] = {feet0[0], feet0[1]};
  auto centre = [&](const Footprint& f) {
    return Eigen::Vector2d(f.p + p.foot_centre_x * Dir(f.yaw));
  };
  double t = 0;
  double yaw = 0.5 * (feet[0].yaw + feet[1].yaw);
  Eigen::Vector2d path = 0.5 * (feet[0].p + feet[1].p);
  Eigen::Vector2d c = com;

  // start: hold, then lower the pelvis to walking height (knees bend more)
  Phase start;
  start.kind = PhaseKind::kStart;
  start.t0 = 0;
  start.tf = p.start_hold + p.start_time;
  start.com0 = start.com1 = c;
  start.yaw0 = start.yaw1 = yaw;
  start.feet[0] = feet[0];
  start.feet[1] = feet[1];
  phases_.push_back(start);
  t = start.tf;

  const int total = p.steps + 1;  // the last one closes the feet together
  for (int i = 1; i <= total; ++i) {
    const bool odd = (i % 2) == 1;
    const Side swing_side =
        (odd == p.first_swing_right) ? Side::kRight : Side::kLeft;
    const Side stance_side = Other(swing_side);
    const int swing = Index(swing_side), stance = Index(stance_side);
    const bool closing = i == total;
    const double yaw_i = closing ? yaw : yaw + p.turn;
    if (!closing) path += p.step_length * Dir(yaw_i);
    Footprint target;
    target.p =
        path + LateralSign(swing_side) * 0.5 * p.step_width * Normal(yaw_i);
    target.yaw = yaw_i;

    // double support: COM from where it is to over the support foot
    Phase ds;
    ds.kind = PhaseKind::kDouble;
    ds.t0 = t;
    ds.tf = t + p.ds_time;
    ds.stance = stance_side;
    ds.com0 = c;
    const Eigen::Vector2d mid = 0.5 * (centre(feet[0]) + centre(feet[1]));
    ds.com1 = mid + p.com_shift * (centre(feet[stance]) - mid);
    ds.yaw0 = ds.yaw1 = yaw;
    ds.feet[0] = feet[0];
    ds.feet[1] = feet[1];
    phases_.push_back(ds);
    t = ds.tf;
    c = ds.com1;

    // single support: lift, swing, place
    Phase ss;
    ss.kind = PhaseKind::kSingle;
    ss.t0 = t;
    ss.tf = t + p.ss_time;
    ss.stance = stance_side;
    ss.com0 = c;
    ss.com1 = c + p.ss_com_advance * (target.p - feet[swing].p) * 0.5;
    ss.feet[0] = feet[0];
    ss.feet[1] = feet[1];
    ss.swing_to = target;
    ss.yaw0 = yaw;
    ss.yaw1 = 0.5 * (feet[stance].yaw + target.yaw);
    ss.lift = static_cast<int>(lift_.size());
    lift_.emplace_back(std::vector<double>{ss.t0, 0.5 * (ss.t0 + ss.tf), ss.tf},
                       std::vector<double>{0.0, p.swing_height, 0.0});
    phases_.push_back(ss);
    t = ss.tf;
    c = ss.com1;
    yaw = ss.yaw1;
    feet[swing] = target;
  }

  // stop: COM back to the middle of the feet, then hold
  Phase stop;
  stop.kind = PhaseKind::kStop;
  stop.t0 = t;
  stop.tf = t + p.stop_time;
  stop.com0 = c;
  stop.com1 = 0.5 * (centre(feet[0]) + centre(feet[1]));
  stop.yaw0 = stop.yaw1 = yaw;
  stop.feet[0] = feet[0];
  stop.feet[1] = feet[1];
  phases_.push_back(stop);
}

void Gait::At(double t, GaitSample* out) const {
  int i = 0;
  const int n = static_cast<int>(phases_.size());
  while (i + 1 < n && t >= phases_[i].tf) ++i;
  const Phase& ph = phases_[i];
  out->phase = i;
  out->single_support = false;
  out->stance = ph.stance;
  out->swing_s = 0;
  if (p_.ds_hermite2 &&
      (ph.kind == PhaseKind::kDouble || ph.kind == PhaseKind::kStop)) {
    Transfer2(ph.t0, ph.tf, ph.com0, ph.com1, t, &out->com, &out->com_vel);
  } else {
    Cubic2(ph.t0, ph.tf, ph.com0, ph.com1, t, &out->com, &out->com_vel);
  }
  out->yaw = cubic::Cubic(ph.t0, ph.tf, ph.yaw0, ph.yaw1).Position(t);
  out->pelvis_z = z0_ - p_.pelvis_drop;
  if (ph.kind == PhaseKind::kStart) {
    out->pelvis_z =
        cubic::Cubic(ph.t0 + p_.start_hold, ph.tf, z0_, z0_ - p_.pelvis_drop)
            .Position(t);
  }
  if (ph.kind != PhaseKind::kSingle) {
    // both feet stay where the phase found them
    for (int k = 0; k < 2; ++k) {
      out->foot[k] =
          Eigen::Vector3d(ph.feet[k].p.x(), ph.feet[k].p.y(), sole_z_);
      out->foot_yaw[k] = ph.feet[k].yaw;
    }
    return;
  }
  const int stance = Index(ph.stance), swing = Index(Other(ph.stance));
  out->single_support = true;
  const double span = ph.tf - ph.t0;
  out->swing_s = span > 0 ? (t - ph.t0) / span : 1;
  // stance foot: where it was at the start of the phase
  const Footprint& st = ph.feet[stance];
  out->foot[stance] = Eigen::Vector3d(st.p.x(), st.p.y(), sole_z_);
  out->foot_yaw[stance] = st.yaw;
  // swing foot: horizontal eq 5.19 inside the lift, lift in two segments
  const double lift_t0 = ph.t0 + p_.swing_lift_frac * span;
  const double lift_tf = ph.tf - p_.swing_lift_frac * span;
  const double s = cubic::Cubic(lift_t0, lift_tf, 0.0, 1.0).Position(t);
  const Footprint& from = ph.feet[swing];
  const Eigen::Vector2d xy = from.p + s * (ph.swing_to.p - from.p);
  const double z = sole_z_ + lift_[ph.lift].At(t).pos;
  out->foot[swing] = Eigen::Vector3d(xy.x(), xy.y(), z);
  out->foot_yaw[swing] = from.yaw + s * (ph.swing_to.yaw - from.yaw);
}

const char* Gait::PhaseName(int i) const {
  const Phase& ph = phases_[i];
  switch (ph.kind) {
    case PhaseKind::kStart:
      return "start";
    case PhaseKind::kDouble:
      return "double";
    case PhaseKind::kSingle:
      return ph.stance == Side::kLeft ? "single_left" : "single_right";
    case PhaseKind::kStop:
      return "stop";
  }
  return "";
}

}  // namespace kubir::walk
