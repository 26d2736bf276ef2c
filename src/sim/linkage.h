// The six four-bar ball-screw loops of KUBIR's leg pitch joints, found in a
// compiled model by name (docs/CONVENTIONS.md), and their read-outs.
#ifndef KUBIR_SIM_LINKAGE_H_
#define KUBIR_SIM_LINKAGE_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "analytic/fourbar.h"

namespace kubir {

struct LinkageLoop {
  std::string joint;       // passive hinge, e.g. "left_knee"
  int hinge = -1;          // joint id of the passive hinge
  int pivot = -1;          // joint id of the screw-housing hinge
  int screw = -1;          // joint id of the slide (qpos = screw length d)
  int eq = -1;             // equality (connect) id closing the loop
  int actuator = -1;       // actuator driving the slide
  fourbar::Geometry geom;  // a2, a3, a4, alpha
  double beta0 = 0;        // beta = beta0 + sign * q
  double sign = 1;
  double rated_torque = 0;  // rated motor torque [N m]
};

// All loops of the model, in model joint order; empty for a rigid model.
// Throws kubir::Error if a loop is incomplete (names missing, bad data).
std::vector<LinkageLoop> FindLinkageLoops(const mjModel* m);

// joint angle q of the passive hinge and the four-bar angle beta
double HingeAngle(const mjModel* m, const mjData* d, const LinkageLoop& l);
double Beta(const LinkageLoop& l, double q);
double JointFromBeta(const LinkageLoop& l, double beta);

// screw length d (slide qpos), screw force F (qfrc_actuator on the slide),
// analytic moment arm dd/dq = sign * dd/dbeta at the current hinge angle, and
// the torque delivered about the hinge, tau = F dd/dq
double ScrewLength(const mjModel* m, const mjData* d, const LinkageLoop& l);
double ScrewForce(const mjModel* m, const mjData* d, const LinkageLoop& l);
double MomentArm(const mjModel* m, const mjData* d, const LinkageLoop& l);
double ScrewLengthAt(const LinkageLoop& l, double q);  // analytic d(q)
double MomentArmAt(const LinkageLoop& l, double q);    // analytic dd/dq

// distance between the two connect anchors [m] (needs mj_kinematics)
double LoopGap(const mjModel* m, const mjData* d, const LinkageLoop& l);
double MaxLoopGap(const mjModel* m, const mjData* d,
                  const std::vector<LinkageLoop>& loops);

// Sets the housing hinge and slide of every loop so that each loop closes for
// the current passive hinge angles (Newton on the connect residual); calls
// mj_kinematics. Returns the largest remaining gap.
double CloseLoops(const mjModel* m, mjData* d,
                  const std::vector<LinkageLoop>& loops);

}  // namespace kubir

#endif  // KUBIR_SIM_LINKAGE_H_
