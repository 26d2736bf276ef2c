#include "gait.h"

#include <cmath>

namespace kubir::walk {

namespace {

Eigen::Vector2d Dir(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

// eq 5.19 between two 2-D points: position, rate and acceleration
void Cubic2(double t0, double tf, const Eigen::Vector2d& a,
            const Eigen::Vector2d& b, double t, Eigen::Vector2d* p,
            Eigen::Vector2d* v, Eigen::Vector2d* acc) {
  for (int k = 0; k < 2; ++k) {
    const cubic::Sample s = cubic::Cubic(t0, tf, a[k], b[k]).At(t);
    (*p)[k] = s.pos;
    (*v)[k] = s.vel;
    (*acc)[k] = s.acc;
  }
}

// Rest-to-rest COM transfer in two Hermite segments (the multi-segment form
// of eq 5.19) through the midpoint at twice the mean speed: each segment then
// has constant acceleration +-4 D / T^2, the smallest peak for a rest-to-rest
// move (eq 5.19 alone peaks at 6 D / T^2), so the ZMP excursion beyond the
// feet, (z / g) x'', is a third smaller.
void Transfer2(double t0, double tf, const Eigen::Vector2d& a,
               const Eigen::Vector2d& b, double t, Eigen::Vector2d* p,
               Eigen::Vector2d* v, Eigen::Vector2d* acc) {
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
    (*acc)[k] = s.acc;
  }
}

}  // namespace

// step i of the plan: its double support (the COM from *c to over the
// stance foot), then its single support (lift, swing, place); feet, *c and
// *yaw move on to where the step leaves them
void CubicGait::AddStep(const FootstepPlan& plan, int i, Footprint feet[2],
                        Eigen::Vector2d* c, double* yaw) {
  const GeneratorParams& p = p_;
  auto centre = [&](const Footprint& f) {
    return Eigen::Vector2d(f.p + p.foot_centre_x * Dir(f.yaw));
  };
  const PlannedStep& step = plan.step(i);
  const Side stance_side = Other(step.side);
  const int swing = Index(step.side), stance = Index(stance_side);

  // double support: COM from where it is to over the stance foot
  Phase ds;
  ds.kind = PhaseKind::kDouble;
  ds.t0 = plan.DoubleStart(i);
  ds.tf = plan.SingleStart(i);
  ds.stance = stance_side;
  ds.step = i;
  ds.com0 = *c;
  const Eigen::Vector2d mid = 0.5 * (centre(feet[0]) + centre(feet[1]));
  ds.com1 = mid + p.com_shift * (centre(feet[stance]) - mid);
  ds.yaw0 = ds.yaw1 = *yaw;
  ds.feet[0] = feet[0];
  ds.feet[1] = feet[1];
  phases_.push_back(ds);
  *c = ds.com1;

  // single support: lift, swing, place
  Phase ss;
  ss.kind = PhaseKind::kSingle;
  ss.t0 = plan.SingleStart(i);
  ss.tf = plan.SingleEnd(i);
  ss.stance = stance_side;
  ss.step = i;
  ss.com0 = *c;
  ss.com1 = *c + p.ss_com_advance * (step.pose.p - feet[swing].p) * 0.5;
  ss.feet[0] = feet[0];
  ss.feet[1] = feet[1];
  ss.swing_to = step.pose;
  ss.yaw0 = *yaw;
  ss.yaw1 = 0.5 * (feet[stance].yaw + step.pose.yaw);
  ss.lift = static_cast<int>(lift_.size());
  lift_.emplace_back(std::vector<double>{ss.t0, 0.5 * (ss.t0 + ss.tf), ss.tf},
                     std::vector<double>{0.0, step.height, 0.0});
  phases_.push_back(ss);
  *c = ss.com1;
  *yaw = ss.yaw1;
  feet[swing] = step.pose;
}

void CubicGait::Plan(const FootstepPlan& plan, const GeneratorStart& start) {
  const GeneratorParams& p = p_;
  start_ = start;
  phases_.clear();
  lift_.clear();
  Footprint feet[2] = {plan.initial(Side::kLeft), plan.initial(Side::kRight)};
  auto centre = [&](const Footprint& f) {
    return Eigen::Vector2d(f.p + p.foot_centre_x * Dir(f.yaw));
  };
  double yaw = 0.5 * (feet[0].yaw + feet[1].yaw);
  Eigen::Vector2d c = start.com;

  // start: hold, then lower the pelvis to walking height (knees bend more)
  Phase start_phase;
  start_phase.kind = PhaseKind::kStart;
  start_phase.t0 = 0;
  start_phase.tf = plan.walk_start();
  start_phase.com0 = start_phase.com1 = c;
  start_phase.yaw0 = start_phase.yaw1 = yaw;
  start_phase.feet[0] = feet[0];
  start_phase.feet[1] = feet[1];
  phases_.push_back(start_phase);

  for (int i = 0; i < plan.size(); ++i) AddStep(plan, i, feet, &c, &yaw);

  // stop: COM back to the middle of the feet, then hold
  Phase stop;
  stop.kind = PhaseKind::kStop;
  stop.t0 = plan.end_time();
  stop.tf = stop.t0 + p.stop_time;
  stop.step = plan.size();
  stop.com0 = c;
  stop.com1 = 0.5 * (centre(feet[0]) + centre(feet[1]));
  stop.yaw0 = stop.yaw1 = yaw;
  stop.feet[0] = feet[0];
  stop.feet[1] = feet[1];
  phases_.push_back(stop);
}

void CubicGait::Replan(const FootstepPlan& plan, int /*from*/,
                       const MeasuredState& /*now*/) {
  Plan(plan, start_);
}

void CubicGait::At(double t, Reference* out) const {
  int i = 0;
  const int n = static_cast<int>(phases_.size());
  while (i + 1 < n && t >= phases_[i].tf) ++i;
  const Phase& ph = phases_[i];
  out->kind = ph.kind;
  out->stance = ph.stance;
  out->step = ph.step;
  out->swing_s = 0;
  if (p_.ds_hermite2 &&
      (ph.kind == PhaseKind::kDouble || ph.kind == PhaseKind::kStop)) {
    Transfer2(ph.t0, ph.tf, ph.com0, ph.com1, t, &out->com, &out->com_vel,
              &out->com_acc);
  } else {
    Cubic2(ph.t0, ph.tf, ph.com0, ph.com1, t, &out->com, &out->com_vel,
           &out->com_acc);
  }
  out->zmp = out->com - (start_.com_height / kGravity) * out->com_acc;
  out->yaw = cubic::Cubic(ph.t0, ph.tf, ph.yaw0, ph.yaw1).Position(t);
  const double z0 = start_.pelvis_z, sole_z = start_.sole_z;
  out->pelvis_z = z0 - p_.pelvis_drop;
  if (ph.kind == PhaseKind::kStart) {
    out->pelvis_z =
        cubic::Cubic(ph.t0 + p_.start_hold, ph.tf, z0, z0 - p_.pelvis_drop)
            .Position(t);
  }
  if (ph.kind != PhaseKind::kSingle) {
    // both feet stay where the phase found them
    for (int k = 0; k < 2; ++k) {
      out->foot[k] =
          Eigen::Vector3d(ph.feet[k].p.x(), ph.feet[k].p.y(), sole_z);
      out->foot_yaw[k] = ph.feet[k].yaw;
    }
    return;
  }
  const int stance = Index(ph.stance), swing = Index(Other(ph.stance));
  const double span = ph.tf - ph.t0;
  out->swing_s = span > 0 ? (t - ph.t0) / span : 1;
  // stance foot: where it was at the start of the phase
  const Footprint& st = ph.feet[stance];
  out->foot[stance] = Eigen::Vector3d(st.p.x(), st.p.y(), sole_z);
  out->foot_yaw[stance] = st.yaw;
  // swing foot: horizontal eq 5.19 inside the lift, lift in two segments
  const double lift_t0 = ph.t0 + p_.swing_lift_frac * span;
  const double lift_tf = ph.tf - p_.swing_lift_frac * span;
  const double s = cubic::Cubic(lift_t0, lift_tf, 0.0, 1.0).Position(t);
  const Footprint& from = ph.feet[swing];
  const Eigen::Vector2d xy = from.p + s * (ph.swing_to.p - from.p);
  const double z = sole_z + lift_[ph.lift].At(t).pos;
  out->foot[swing] = Eigen::Vector3d(xy.x(), xy.y(), z);
  out->foot_yaw[swing] = from.yaw + s * (ph.swing_to.yaw - from.yaw);
}

}  // namespace kubir::walk
