#include "terrain_steps.h"

#include <algorithm>
#include <cmath>

#include "analytic/cubic.h"
#include "params.h"

namespace kubir::walk {

namespace {

// eq 5.19's shape on [0, 1]: 3s^2 - 2s^3
double Smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}

// the sole's pitch and roll on a surface of normal n, in the foot's yaw
// frame (pitch > 0: toes down, roll about +x)
void Tilt(const Eigen::Vector3d& n, double yaw, double* pitch, double* roll) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector3d l(c * n.x() + s * n.y(), -s * n.x() + c * n.y(), n.z());
  *pitch = std::atan2(l.x(), l.z());
  *roll = std::atan2(-l.y(), std::hypot(l.x(), l.z()));
}

}  // namespace

TerrainGait::TerrainGait(std::unique_ptr<PatternGenerator> inner,
                         std::vector<TerrainBox> boxes,
                         const TerrainStepParams& p)
    : inner_(std::move(inner)), boxes_(std::move(boxes)), p_(p) {}

SurfacePoint TerrainGait::Ground(const Footprint& f) const {
  SurfacePoint g = SurfaceAt(boxes_, f.p.x(), f.p.y());
  const Eigen::Vector2d ax(std::cos(f.yaw), std::sin(f.yaw));
  const Eigen::Vector2d ay(-ax.y(), ax.x());
  for (const double dx : {-p_.heel, 0.0, p_.toe}) {
    for (const double dy : {-p_.half_width, 0.0, p_.half_width}) {
      const Eigen::Vector2d c = f.p + dx * ax + dy * ay;
      // the tilted sole plane's height at c, relative to the sole point
      const Eigen::Vector2d d = c - f.p;
      const double rise =
          -(g.normal.x() * d.x() + g.normal.y() * d.y()) / g.normal.z();
      g.height =
          std::max(g.height, SurfaceAt(boxes_, c.x(), c.y()).height - rise);
    }
  }
  return g;
}

void TerrainGait::Plan(const FootstepPlan& plan, const GeneratorStart& start) {
  inner_->Plan(plan, start);
  plan_ = plan;
  start_ = start;
  Survey();
}

void TerrainGait::Replan(const FootstepPlan& plan, int from,
                         const MeasuredState& now) {
  const FootstepPlan kept =
      p_.keep_footholds ? KeptFootholds(plan, from) : plan;
  inner_->Replan(kept, from, now);
  plan_ = kept;
  Survey();
}

FootstepPlan TerrainGait::KeptFootholds(const FootstepPlan& plan,
                                        int from) const {
  const int n = plan.size();
  if (n != plan_.size() || from < 0 || from >= n) return plan;
  std::vector<PlannedStep> steps(plan.steps().begin() + from,
                                 plan.steps().end());
  for (int k = from + 1; k < n; ++k) steps[k - from].pose = plan_.step(k).pose;
  FootstepPlan kept = plan;
  kept.Replan(from, steps);
  return kept;
}

double TerrainGait::SoleDrop(double yaw, const Eigen::Vector3d& n) const {
  const Eigen::Vector2d ax(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d ay(-ax.y(), ax.x());
  double drop = 0;
  for (const double dx : {-p_.heel, p_.toe}) {
    for (const double dy : {-p_.half_width, p_.half_width}) {
      const Eigen::Vector2d d = dx * ax + dy * ay;
      drop = std::max(drop, (n.x() * d.x() + n.y() * d.y()) / n.z());
    }
  }
  return drop;
}

// the ground of every footprint, each swing's apex, the support levels
void TerrainGait::Survey() {
  const int n = plan_.size();
  steps_.assign(n, StepGround());
  level0_ = 0.5 * (Ground(plan_.initial(Side::kLeft)).height +
                   Ground(plan_.initial(Side::kRight)).height);
  for (int i = 0; i < n; ++i) {
    const PlannedStep& st = plan_.step(i);
    const Footprint from = plan_.FootBefore(i, st.side);
    StepGround& g = steps_[i];
    g.from = Ground(from);
    g.to = Ground(st.pose);
    g.level = Ground(plan_.FootBefore(i, Other(st.side))).height;
    g.low = g.level - p_.step_down_share * std::max(0.0, g.level - g.to.height);
    // the sole box's path: heel of the start to toe of the end, along
    // the step's direction (the foot's heading when it does not move)
    Eigen::Vector2d dir = st.pose.p - from.p;
    if (dir.norm() < 1e-9)
      dir = Eigen::Vector2d(std::cos(st.pose.yaw), std::sin(st.pose.yaw));
    dir.normalize();
    const double edges = MaxHeightAlong(
        boxes_, from.p - (p_.heel + p_.reach) * dir,
        st.pose.p + (p_.toe + p_.reach) * dir, p_.half_width, p_.spacing);
    // the clearance is the tilted sole's lowest corner's: on a slope that
    // corner (the heel going up, the toe going down) lies below the sole point
    const double drop = std::max(SoleDrop(from.yaw, g.from.normal),
                                 SoleDrop(st.pose.yaw, g.to.normal));
    g.apex = std::max({g.from.height, g.to.height, edges}) + drop +
             std::max(p_.clearance, st.height);
  }
  level_end_ = 0.5 * (Ground(plan_.FootBefore(n, Side::kLeft)).height +
                      Ground(plan_.FootBefore(n, Side::kRight)).height);
}

// the ground the pelvis follows at plan time t: up to a higher stance in
// that stance's single support (the trailing leg is off the ground, so it
// need not reach), down to a lower one in the double support before it (the
// leading leg then reaches its foot at the walking height)
double TerrainGait::LevelAt(double t) const {
  const int n = plan_.size();
  double prev = level0_;
  for (int i = 0; i < n; ++i) {
    const double next = steps_[i].level;
    const double t0 = next > prev ? plan_.SingleStart(i) : plan_.DoubleStart(i);
    const double t1 = next > prev ? plan_.SingleEnd(i) : plan_.SingleStart(i);
    // a swing down to a lower foot (step_down_share > 0): on down towards
    // its level in that single support, from the stance's level (or from
    // the lower one before it)
    const double low = steps_[i].low;
    const double s0 = plan_.SingleStart(i), s1 = plan_.SingleEnd(i);
    if (low < next && t >= s0) {
      const double from = next > prev ? prev : next;
      if (t < s1) return from + (low - from) * Smooth((t - s0) / (s1 - s0));
      prev = low;
      continue;
    }
    if (t < t0) return prev;
    if (t < t1) return prev + (next - prev) * Smooth((t - t0) / (t1 - t0));
    prev = next;
  }
  const double t0 = plan_.end_time(), t1 = inner_->end_time();
  if (t1 <= t0) return level_end_;
  return prev + (level_end_ - prev) * Smooth((t - t0) / (t1 - t0));
}

void TerrainGait::Sample(double t, Reference* out) {
  inner_->Sample(t, out);
  out->pelvis_z += LevelAt(t) - level0_;
  const int n = plan_.size();
  const int k = out->step;
  for (const Side side : kSides) {
    const int i = Index(side);
    if (out->support().IsSwing(side) && k >= 0 && k < n) {
      const StepGround& g = steps_[k];
      const Footprint from = plan_.FootBefore(k, side);
      const Footprint& to = plan_.step(k).pose;
      const double s = out->swing_s, a = p_.lift;
      // up, across, down
      double z = g.apex;
      if (s < a) z = g.from.height + (g.apex - g.from.height) * Smooth(s / a);
      if (s > 1 - a)
        z = g.to.height + (g.apex - g.to.height) * Smooth((1 - s) / a);
      const double u = Smooth((s - a) / (1 - 2 * a));
      const Eigen::Vector2d xy = from.p + u * (to.p - from.p);
      out->foot[i] = Eigen::Vector3d(xy.x(), xy.y(), z);
      const Eigen::Vector3d nrm = (1 - u) * g.from.normal + u * g.to.normal;
      out->foot_normal[i] = nrm.normalized();
      continue;
    }
    // on the ground: the footprint it stands on (before step k; the stop
    // and the start have theirs)
    const int before = std::clamp(k < 0 ? 0 : k, 0, n);
    const Footprint f =
        k < 0 ? plan_.initial(side) : plan_.FootBefore(before, side);
    const SurfacePoint g = Ground(f);
    out->foot[i].z() += g.height - start_.sole_z;
    out->foot_normal[i] = g.normal;
  }
}

bool LegInverseOnSurface(const LegDims& g, Side side,
                         const Eigen::Vector3d& sole, double yaw,
                         const Eigen::Vector3d& n, LegAngles* q,
                         double knee_min) {
  if (n == Eigen::Vector3d::UnitZ())
    return LegInverse(g, side, sole, yaw, q, knee_min);
  double pitch = 0, roll = 0;
  Tilt(n, yaw, &pitch, &roll);
  // the ankle above the tilted sole point: sole + R (0, 0, ankle_to_sole),
  // R = Rz(yaw) Ry(pitch) Rx(roll); LegInverse puts it at sole' + a2s z
  const Eigen::Matrix3d r = RotZ(yaw) * RotY(pitch) * RotX(roll);
  const Eigen::Vector3d up = r.col(2) * g.ankle_to_sole;
  const Eigen::Vector3d flat_sole =
      sole + up - Eigen::Vector3d(0, 0, g.ankle_to_sole);
  const bool ok = LegInverse(g, side, flat_sole, yaw, q, knee_min);
  q->ankle_pitch += pitch;
  q->ankle_roll += roll;
  return ok;
}

TerrainStepParams ReadTerrainStepParams(const Params& p) {
  TerrainStepParams t;
  t.clearance = p.Double("terrain.clearance", t.clearance, 0, 0.3);
  t.lift = p.Double("terrain.lift_fraction", t.lift, 0.05, 0.45);
  t.reach = p.Double("terrain.edge_reach", t.reach, 0, 0.3);
  t.step_down_share =
      p.Double("terrain.step_down_share", t.step_down_share, 0, 1);
  t.keep_footholds = p.Bool("terrain.keep_footholds", t.keep_footholds);
  return t;
}

}  // namespace kubir::walk
