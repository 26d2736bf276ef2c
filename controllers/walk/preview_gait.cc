#include "preview_gait.h"

namespace kubir::walk {

// the plan itself is the ZMP reference's (preview_control.h ZmpPlan)
ZmpPlan PreviewGait::MakeZmpPlan(const FootstepPlan& plan) const {
  ZmpPlan z;
  z.start = start_.com;
  z.steps = plan;
  z.foot_centre_x = p_.foot_centre_x;
  z.moved_support = rebased_step_;
  z.moved_at = rebased_zmp_;
  z.end_transfer = p_.stop_time;
  z.transfer = ZmpTransfer::kLinear;
  return z;
}

void PreviewGait::Plan(const FootstepPlan& plan, const GeneratorStart& start) {
  start_ = start;
  rebased_step_ = -1;
  feet_.Plan(plan, start);
  PreviewParams pp;
  pp.dt = start.dt;
  pp.z_c = start.com_height;
  pp.g = kGravity;
  pp.preview_time = p_.preview_time;
  pp.q = p_.preview_q;
  pp.r = p_.preview_r;
  servo_ = std::make_unique<PreviewGenerator>(pp);
  servo_->Reset(start.com);
  zmp_ = std::make_unique<ZmpReference>(MakeZmpPlan(plan));
}

void PreviewGait::Replan(const FootstepPlan& plan, int from,
                         const MeasuredState& now) {
  feet_.Plan(plan, start_);
  if (now.rebase) {
    // the ZMP reference leaves step `from`'s support from the measured ZMP
    rebased_step_ = from;
    rebased_zmp_ = now.zmp;
  }
  zmp_ = std::make_unique<ZmpReference>(MakeZmpPlan(plan));
  if (!now.rebase) return;
  // the cart from the measured COM and rate, its ZMP on the measured one
  // (c'' = (c - p) g / z_c)
  const PreviewParams& pp = servo_->params();
  servo_->SetState(now.com, now.com_vel, (now.com - now.zmp) * pp.g / pp.z_c);
}

void PreviewGait::Sample(double t, Reference* out) {
  feet_.At(t, out);
  const double dt = servo_->params().dt;
  // sample k is the state at k dt: step until it is the one at t
  while ((servo_->step_count() + 0.5) * dt <= t) {
    const double t0 = servo_->step_count() * dt;
    servo_->Step(*zmp_, t0);
  }
  const CartTableSample& s = servo_->sample();
  out->com = s.c;
  out->com_vel = s.c_dot;
  out->com_acc = s.c_ddot;
  out->zmp = s.p;
}

}  // namespace kubir::walk
