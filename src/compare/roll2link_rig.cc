// The two-link roll benchmark's rig (see roll2link_rig.h)
#include "compare/roll2link_rig.h"

#include "analytic/cubic.h"
#include "sim/mujoco_handles.h"

namespace kubir::roll2link_rig {

std::string ModelPath() { return SourceDir() + "/model/bench/roll2link.xml"; }

double ModelOffset(roll2link::Convention c) {
  return c == roll2link::Convention::kH ? -90 * roll2link::kDeg : 0.0;
}

roll2link::Params RigParams() {
  roll2link::Params p;
  p.h_a = kAnkleHeight;
  return p;
}

roll2link::State Trajectory(double theta2_final, double t) {
  const cubic::Cubic q1(0, kDuration, 0, 10 * roll2link::kDeg),
      q2(0, kDuration, 0, theta2_final);
  roll2link::State s;
  const cubic::Sample a = q1.At(t), b = q2.At(t);
  s.q << a.pos, b.pos;
  s.qd << a.vel, b.vel;
  s.qdd << a.acc, b.acc;
  return s;
}

void BaseZmp(const mjModel* m, const mjData* d, double* y, double* fz) {
  const int b = mj_name2id(m, mjOBJ_BODY, "link1");
  const mjtNum* f = d->cfrc_int + 6 * b;  // (torque, force) at subtree com
  const mjtNum* c = d->subtree_com + 3 * m->body_rootid[b];
  const mjtNum* a = d->xanchor + 3 * m->body_jntadr[b];
  mjtNum ca[3], mA[3];
  mju_sub3(ca, c, a);
  mju_cross(mA, ca, f + 3);
  mju_addTo3(mA, f);
  *fz = f[5];
  *y = (mA[0] - a[2] * f[4]) / f[5];
}

}  // namespace kubir::roll2link_rig
