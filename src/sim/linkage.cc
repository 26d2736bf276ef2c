#include "sim/linkage.h"

#include <cmath>

#include "sim/model_data.h"
#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

// Newton iterations for CloseLoops; a loop converges in 3–4 from a pose a few
// degrees off, 10 leaves ample room
constexpr int kCloseIterations = 20;
// stop when the anchor gap is below this [m] (well under the 1 µm spec)
constexpr double kCloseTolerance = 1e-13;
// finite-difference step for the closure Jacobian [rad or m]
constexpr double kCloseStep = 1e-7;

void Anchors(const mjModel* m, const mjData* d, int eq, mjtNum a1[3],
             mjtNum a2[3]) {
  const int b1 = m->eq_obj1id[eq], b2 = m->eq_obj2id[eq];
  const mjtNum* data = m->eq_data + mjNEQDATA * eq;
  mju_rotVecMat(a1, data, d->xmat + 9 * b1);
  mju_addTo3(a1, d->xpos + 3 * b1);
  mju_rotVecMat(a2, data + 3, d->xmat + 9 * b2);
  mju_addTo3(a2, d->xpos + 3 * b2);
}

// a2 - a1 for one loop
void Residual(const mjModel* m, const mjData* d, int eq, mjtNum r[3]) {
  mjtNum a1[3], a2[3];
  Anchors(m, d, eq, a1, a2);
  mju_sub3(r, a2, a1);
}

}  // namespace

std::vector<LinkageLoop> FindLinkageLoops(const mjModel* m) {
  std::vector<LinkageLoop> loops;
  for (int j = 0; j < m->njnt; ++j) {
    const std::string name = Name(m, mjOBJ_JOINT, j);
    const std::vector<double> fb = Numeric(m, "fourbar/" + name);
    if (fb.empty()) continue;
    if (fb.size() != 6) {
      throw Error("model: numeric 'fourbar/" + name +
                  "' must hold 6 values (a2 a3 a4 alpha beta0 sign), has " +
                  std::to_string(fb.size()));
    }
    LinkageLoop l;
    l.joint = name;
    l.hinge = j;
    l.pivot = RequireId(m, mjOBJ_JOINT, name + "_pivot");
    l.screw = RequireId(m, mjOBJ_JOINT, name + "_screw");
    l.eq = RequireId(m, mjOBJ_EQUALITY, name + "_loop");
    l.actuator = RequireId(m, mjOBJ_ACTUATOR, name);
    l.geom = {fb[0], fb[1], fb[2], fb[3]};
    l.beta0 = fb[4];
    l.sign = fb[5];
    if (m->jnt_type[l.screw] != mjJNT_SLIDE ||
        m->jnt_type[l.hinge] != mjJNT_HINGE) {
      throw Error("model: linkage '" + name + "' needs a hinge and a slide '" +
                  name + "_screw'");
    }
    if (m->eq_type[l.eq] != mjEQ_CONNECT) {
      throw Error("model: equality '" + name + "_loop' must be a connect");
    }
    const std::vector<double> rated = Numeric(m, "rated_torque/" + name);
    l.rated_torque = rated.empty() ? 0.0 : rated[0];
    loops.push_back(l);
  }
  return loops;
}

double HingeAngle(const mjModel* m, const mjData* d, const LinkageLoop& l) {
  return d->qpos[m->jnt_qposadr[l.hinge]];
}

double Beta(const LinkageLoop& l, double q) { return l.beta0 + l.sign * q; }

double JointFromBeta(const LinkageLoop& l, double beta) {
  return (beta - l.beta0) / l.sign;
}

double ScrewLength(const mjModel* m, const mjData* d, const LinkageLoop& l) {
  return d->qpos[m->jnt_qposadr[l.screw]];
}

double ScrewForce(const mjModel* m, const mjData* d, const LinkageLoop& l) {
  return d->qfrc_actuator[m->jnt_dofadr[l.screw]];
}

double ScrewLengthAt(const LinkageLoop& l, double q) {
  return fourbar::ScrewLength(l.geom, Beta(l, q));
}

double MomentArmAt(const LinkageLoop& l, double q) {
  // dd/dq = dd/dbeta * dbeta/dq
  return l.sign * fourbar::MomentArm(l.geom, Beta(l, q));
}

double MomentArm(const mjModel* m, const mjData* d, const LinkageLoop& l) {
  return MomentArmAt(l, HingeAngle(m, d, l));
}

double LoopGap(const mjModel* m, const mjData* d, const LinkageLoop& l) {
  mjtNum r[3];
  Residual(m, d, l.eq, r);
  return mju_norm3(r);
}

double MaxLoopGap(const mjModel* m, const mjData* d,
                  const std::vector<LinkageLoop>& loops) {
  double worst = 0;
  for (const LinkageLoop& l : loops) worst = std::max(worst, LoopGap(m, d, l));
  return worst;
}

double CloseLoops(const mjModel* m, mjData* d,
                  const std::vector<LinkageLoop>& loops) {
  mj_kinematics(m, d);
  for (const LinkageLoop& l : loops) {
    mjtNum* qp = d->qpos + m->jnt_qposadr[l.pivot];
    mjtNum* qs = d->qpos + m->jnt_qposadr[l.screw];
    // start the screw from the analytic length: the Newton step then only
    // has to find the housing angle
    *qs = ScrewLengthAt(l, HingeAngle(m, d, l));
    for (int it = 0; it < kCloseIterations; ++it) {
      mj_kinematics(m, d);
      mjtNum r[3];
      Residual(m, d, l.eq, r);
      if (mju_norm3(r) < kCloseTolerance) break;
      // Jacobian of the residual w.r.t. (pivot angle, screw length)
      mjtNum J[3][2];
      mjtNum* unknown[2] = {qp, qs};
      for (int k = 0; k < 2; ++k) {
        const mjtNum saved = *unknown[k];
        *unknown[k] = saved + kCloseStep;
        mj_kinematics(m, d);
        mjtNum rp[3];
        Residual(m, d, l.eq, rp);
        *unknown[k] = saved;
        for (int i = 0; i < 3; ++i) J[i][k] = (rp[i] - r[i]) / kCloseStep;
      }
      // Gauss-Newton: (J^T J) dx = -J^T r
      mjtNum a = 0, b = 0, c = 0, g0 = 0, g1 = 0;
      for (int i = 0; i < 3; ++i) {
        a += J[i][0] * J[i][0];
        b += J[i][0] * J[i][1];
        c += J[i][1] * J[i][1];
        g0 += J[i][0] * r[i];
        g1 += J[i][1] * r[i];
      }
      const mjtNum det = a * c - b * b;
      if (std::fabs(det) < 1e-300) break;
      *qp -= (c * g0 - b * g1) / det;
      *qs -= (a * g1 - b * g0) / det;
    }
  }
  mj_kinematics(m, d);
  return MaxLoopGap(m, d, loops);
}

}  // namespace kubir
