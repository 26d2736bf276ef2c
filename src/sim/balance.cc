#include "sim/balance.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "analytic/support_polygon.h"
#include "sim/model_data.h"
#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

using Eigen::Map;
using Eigen::Vector2d;
using Eigen::Vector3d;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// a foot counts as supporting when its normal force exceeds this [N]
// (1 % of the robot's weight: filters grazing contacts of a swinging foot)
constexpr double kSupportForce = 9.0;

}  // namespace

BalanceProbe::BalanceProbe(const mjModel* m) {
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    foot_body_[s] = RequireId(m, mjOBJ_BODY, std::string(sides[s]) + "_foot");
    const int g = RequireId(m, mjOBJ_GEOM, std::string(sides[s]) + "_sole");
    if (m->geom_type[g] != mjGEOM_BOX || m->geom_bodyid[g] != foot_body_[s]) {
      throw Error(std::string("model: geom '") + sides[s] +
                  "_sole' must be a box on the foot body");
    }
    // bottom-face corners of the sole box in the foot frame
    mjtNum R[9];
    mju_quat2Mat(R, m->geom_quat + 4 * g);
    const mjtNum* sz = m->geom_size + 3 * g;
    const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, -1, 1};
    for (int c = 0; c < 4; ++c) {
      const mjtNum local[3] = {sx[c] * sz[0], sy[c] * sz[1], -sz[2]};
      mjtNum rotated[3];
      mju_rotVecMat(rotated, local, R);
      sole_corners_[s][c] = Map<const Vector3d>(m->geom_pos + 3 * g) +
                            Map<const Vector3d>(rotated);
    }
  }
  floor_geom_ = mj_name2id(m, mjOBJ_GEOM, "floor");
  // terrain (sim/terrain.h): every geom of the world body is ground
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 && g != floor_geom_) terrain_ = true;
  }
  // the trees below the world (a static body of the world's is one too), and
  // the heaviest, whose origin the wrenches are summed about
  double heaviest = -1;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != b) continue;
    roots_.push_back(b);
    if (m->body_subtreemass[b] > heaviest) {
      heaviest = m->body_subtreemass[b];
      reference_root_ = b;
    }
  }
  step_computes_cacc_ = StepComputesBodyAccelerations(m);
}

bool StepComputesBodyAccelerations(const mjModel* m) {
  if (m->opt.disableflags & mjDSBL_SENSOR) return false;
  for (int i = 0; i < m->nsensor; ++i) {
    if (m->sensor_needstage[i] != mjSTAGE_ACC) continue;
    const int type = m->sensor_type[i];
    if (type != mjSENS_TOUCH && type != mjSENS_ACTUATORFRC &&
        type != mjSENS_JOINTLIMITFRC && type != mjSENS_TENDONLIMITFRC) {
      return true;
    }
  }
  return false;
}

void BalanceProbe::Evaluate(const mjModel* m, mjData* d, BalanceState* out) {
  EvaluateContacts(m, d, out);
  EvaluateZmp(m, d, out);
}

void BalanceProbe::EvaluateAfterStep(const mjModel* m, mjData* d,
                                     BalanceState* out) {
  // the flag is read here: a caller may change m->opt between steps
  if (!step_computes_cacc_ || (m->opt.disableflags & mjDSBL_SENSOR)) {
    Evaluate(m, d, out);
    return;
  }
  EvaluateContacts(m, d, out);
  ZmpFromBodyForces(m, d, out);
}

void BalanceProbe::EvaluateZmp(const mjModel* m, mjData* d, BalanceState* out) {
  // the body forces (cfrc_int, cfrc_ext) of the last forward pass
  mj_rnePostConstraint(m, d);
  ZmpFromBodyForces(m, d, out);
}

void BalanceProbe::ZmpFromBodyForces(const mjModel* m, const mjData* d,
                                     BalanceState* out) {
  // model ZMP, eq 5.7, from the whole robot's inertial wrench: the sum over
  // the bodies of m (a - g) and of the moments of those forces plus each
  // body's rate of angular momentum. mj_rnePostConstraint leaves, per tree,
  // cfrc_int[root] = sum over the tree of (body force - cfrc_ext), every
  // body force I cacc + cvel x* I cvel (cacc carries -g), all in the tree's
  // com-based frame (at subtree_com of its root, world axes); adding the
  // cfrc_ext back gives the sum of the body forces
  const Map<const Vector3d> o(d->subtree_com + 3 * reference_root_);
  Vector3d moment = Vector3d::Zero(), force = Vector3d::Zero();
  for (int r : roots_) {
    double w[6];  // [moment; force] of the tree at its own origin
    for (int i = 0; i < 6; ++i) w[i] = d->cfrc_int[6 * r + i];
    for (int b = r; b < m->nbody; ++b) {
      if (m->body_rootid[b] != r) continue;
      for (int i = 0; i < 6; ++i) w[i] += d->cfrc_ext[6 * b + i];
    }
    const Map<const Vector3d> n(w), f(w + 3);
    // the moment about the reference tree's origin o
    const Vector3d shift = Map<const Vector3d>(d->subtree_com + 3 * r) - o;
    moment += n + shift.cross(f);
    force += f;
  }
  // the point on the plane z = ground_z about which the moment has no
  // horizontal part: n_p = n_o - (p - o) x f with p - o = (x, y, h)
  const double h = out->ground_z - o.z();
  out->fz_model = force.z();
  out->zmp = Vector2d(o.x() + (h * force.x() - moment.y()) / force.z(),
                      o.y() + (h * force.y() + moment.x()) / force.z());
  out->zmp_margin =
      support::SignedMargin(out->zmp, out->polygon.data(), out->polygon_size);
}

void BalanceProbe::EvaluateContacts(const mjModel* m, const mjData* d,
                                    BalanceState* out) const {
  out->zmp = Vector2d::Zero();
  out->fz_model = 0;
  out->zmp_margin = 0;
  out->ground_z = 0;
  out->com = Map<const Vector3d>(d->subtree_com);

  // contacts: per-foot force and centre of pressure on the plane z = 0
  for (FootContact& f : out->feet) f = FootContact();
  out->non_foot_ground_contact = false;
  double mx[2] = {0, 0}, my[2] = {0, 0}, hz[2] = {0, 0};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    int other;
    double sign;  // the force of mj_contactForce acts on geom2 along +normal
    if (IsGround(m, c.geom1)) {
      other = c.geom2;
      sign = 1;
    } else if (IsGround(m, c.geom2)) {
      other = c.geom1;
      sign = -1;
    } else {
      continue;  // robot self-contact (none in the default model)
    }
    const int body = m->geom_bodyid[other];
    const int side = body == foot_body_[0] ? 0 : body == foot_body_[1] ? 1 : -1;
    if (side < 0) {
      out->non_foot_ground_contact = true;
      continue;
    }
    mjtNum local[6], world[3];
    mj_contactForce(m, d, i, local);
    // contact frame rows: normal, tangent1, tangent2
    mju_mulMatTVec(world, c.frame, local, 3, 3);
    const Vector3d F = sign * Map<const Vector3d>(world);
    FootContact& f = out->feet[side];
    f.contacts += 1;
    f.force += F;
    // moment of F at c.pos about the ground point: x = px - pz Fx/Fz
    mx[side] += c.pos[0] * F.z() - c.pos[2] * F.x();
    my[side] += c.pos[1] * F.z() - c.pos[2] * F.y();
    hz[side] += c.pos[2] * F.z();
  }
  // on terrain each foot's CoP is taken on the horizontal plane at its
  // contacts' force-weighted height h, not on z = 0: m_h = m + h F_xy
  if (terrain_) {
    for (int s = 0; s < 2; ++s) {
      const FootContact& f = out->feet[s];
      if (f.force.z() <= 0) continue;
      const double h = hz[s] / f.force.z();
      mx[s] += h * f.force.x();
      my[s] += h * f.force.y();
    }
  }
  out->fz_contact = 0;
  double tx = 0, ty = 0;
  for (int s = 0; s < 2; ++s) {
    FootContact& f = out->feet[s];
    f.in_contact = f.force.z() > kSupportForce;
    if (f.force.z() > 0) f.cop = Vector2d(mx[s], my[s]) / f.force.z();
    out->fz_contact += f.force.z();
    tx += mx[s];
    ty += my[s];
  }
  out->cop = out->fz_contact > 0 ? Vector2d(tx, ty) / out->fz_contact
                                 : Vector2d(out->com.x(), out->com.y());
  if (terrain_ && out->fz_contact > 0) {
    out->ground_z = (hz[0] + hz[1]) / out->fz_contact;
  }

  // support polygon: hull of the sole corners of the feet in contact
  Vector2d pts[8];
  int n = 0;
  for (int s = 0; s < 2; ++s) {
    if (!out->feet[s].in_contact) continue;
    const int b = foot_body_[s];
    const Map<const RowMat3> R(d->xmat + 9 * b);
    const Map<const Vector3d> p(d->xpos + 3 * b);
    for (const Vector3d& corner : sole_corners_[s]) {
      const Vector3d w = p + R * corner;
      pts[n++] = Vector2d(w.x(), w.y());
    }
  }
  out->polygon_size = support::ConvexHull(pts, n, out->polygon.data());
}

}  // namespace kubir
