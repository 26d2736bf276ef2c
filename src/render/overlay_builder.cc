#include "render/overlay_builder.h"

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "analytic/support_polygon.h"
#include "log/log_reader.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {

namespace {

// a foot counts as down when its logged contact flag (0/1) exceeds this
constexpr double kContactFlag = 0.5;
// a planned step's side signal: +1 left, -1 right, 0 none
constexpr double kStepSide = 0.5;

int Require(const std::vector<std::string>& columns, const std::string& name) {
  return RequireColumn(columns, name, "video");
}

}  // namespace

OverlayBuilder::OverlayBuilder(const mjModel* m,
                               const std::vector<std::string>& columns) {
  time_ = Require(columns, "time");
  zmp_ = Require(columns, "zmp_x");
  if (Require(columns, "zmp_y") != zmp_ + 1 || Require(columns, "cop_x") < 0 ||
      Require(columns, "com_z") < 0) {
    throw Error("video: log columns zmp_x, zmp_y out of order");
  }
  cop_ = Require(columns, "cop_x");
  com_ = Require(columns, "com_x");
  const char* side[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    contact_[s] = Require(columns, std::string(side[s]) + "_contact");
    fz_[s] = Require(columns, std::string(side[s]) + "_fz");
    const int g =
        mj_name2id(m, mjOBJ_GEOM, (std::string(side[s]) + "_sole").c_str());
    sole_geom_[s] = g >= 0 && m->geom_type[g] == mjGEOM_BOX ? g : -1;
  }
  // the footstep plan, when the controller publishes one: four adjacent
  // columns per step (WalkPlanner::RegisterSignals)
  for (int i = 0; i < kMaxPlannedSteps; ++i) {
    const std::string p = "sig_step" + std::to_string(i) + "_";
    const int c = FindColumn(columns, p + "side");
    if (c >= 0 && FindColumn(columns, p + "x") == c + 1 &&
        FindColumn(columns, p + "y") == c + 2 &&
        FindColumn(columns, p + "yaw") == c + 3) {
      step_[i] = c;
    }
  }
  const int sole = sole_geom_[0] >= 0 ? sole_geom_[0] : sole_geom_[1];
  if (sole >= 0) {
    sole_half_[0] = m->geom_size[3 * sole];
    sole_half_[1] = m->geom_size[3 * sole + 1];
    sole_centre_x_ = m->geom_pos[3 * sole];
  }
  // worst motor / rated: linkage joints log it; direct joints' motor torque
  // is the joint torque over the gear
  for (int a = 0; a < m->nu; ++a) {
    const char* an = mj_id2name(m, mjOBJ_ACTUATOR, a);
    if (!an) continue;
    const std::string name = an;
    const int rr = FindColumn(columns, name + "_rated_ratio");
    if (rr >= 0) {
      ratios_.push_back({name, rr, 1.0});
      continue;
    }
    const int tau = FindColumn(columns, name + "_tau");
    const int rid =
        mj_name2id(m, mjOBJ_NUMERIC, ("rated_torque/" + name).c_str());
    if (tau < 0 || rid < 0 || m->numeric_size[rid] < 1) continue;
    const double div = m->numeric_data[m->numeric_adr[rid]] *
                       std::fabs(m->actuator_gear[6 * a]);
    if (div > 0) ratios_.push_back({name, tau, div});
  }
}

void OverlayBuilder::Fill(const mjModel* m, const mjData* d, const double* row,
                          const char* phase, OverlayState* out) const {
  OverlayState& s = *out;
  s.time = row[time_];
  s.zmp[0] = row[zmp_], s.zmp[1] = row[zmp_ + 1];
  s.cop[0] = row[cop_], s.cop[1] = row[cop_ + 1];
  for (int k = 0; k < 3; ++k) s.com[k] = row[com_ + k];

  // support polygon: hull of the sole corners of the feet logged in contact
  // (BalanceProbe's rule, from the logged flags: identical in a replay)
  Eigen::Vector2d pts[8];
  int n = 0;
  bool down[2];
  s.ClearForces();
  for (int f = 0; f < 2; ++f) {
    down[f] = row[contact_[f]] > kContactFlag;
    const int g = sole_geom_[f];
    if (!down[f] || g < 0) continue;
    const mjtNum* p = d->geom_xpos + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;
    const mjtNum* sz = m->geom_size + 3 * g;
    const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, -1, 1};
    for (int c = 0; c < 4; ++c) {
      const double l[3] = {sx[c] * sz[0], sy[c] * sz[1], -sz[2]};
      for (int k = 0; k < 2; ++k)
        pts[n][k] =
            p[k] + R[3 * k] * l[0] + R[3 * k + 1] * l[1] + R[3 * k + 2] * l[2];
      ++n;
    }
    // normal force arrow from the sole centre on the ground
    const double at[3] = {p[0], p[1], 0.0};
    const double force[3] = {0.0, 0.0, row[fz_[f]]};
    s.AddFootForce(at, force);
  }
  Eigen::Vector2d hull[8];
  const int h = support::ConvexHull(pts, n, hull);
  double xy[8][2];
  for (int i = 0; i < h; ++i) xy[i][0] = hull[i].x(), xy[i][1] = hull[i].y();
  s.SetSupport(xy, h);

  // planned footsteps: the sole box's centre ahead of the sole point
  s.step_count = 0;
  s.sole_half[0] = sole_half_[0], s.sole_half[1] = sole_half_[1];
  for (int i = 0; i < kMaxPlannedSteps; ++i) {
    if (step_[i] < 0) continue;
    const double* v = row + step_[i];
    if (!(std::fabs(v[0]) > kStepSide)) continue;
    PlannedFoot f;
    f.left = v[0] > 0;
    f.yaw = v[3];
    f.x = v[1] + sole_centre_x_ * std::cos(f.yaw);
    f.y = v[2] + sole_centre_x_ * std::sin(f.yaw);
    s.AddPlannedStep(f);
  }

  if (phase && *phase) {
    s.SetPhase(phase);
  } else {
    s.SetPhase(down[0] && down[1] ? "double support"
               : down[0]          ? "left support"
               : down[1]          ? "right support"
                                  : "no support");
  }
  s.worst_ratio = ratios_.empty() ? NAN : 0.0;
  s.SetWorstJoint("");
  for (const Ratio& r : ratios_) {
    const double v = std::fabs(row[r.column]) / r.divisor;
    if (v > s.worst_ratio) {
      s.worst_ratio = v;
      s.SetWorstJoint(r.name.c_str());
    }
  }
}

}  // namespace kubir::render
