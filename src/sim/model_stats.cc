#include "sim/model_stats.h"

#include <algorithm>
#include <cmath>

#include "sim/model_data.h"
#include "sim/mujoco_handles.h"

namespace kubir {

std::string JointGroup(const std::string& joint) {
  static const char* const kLeg[] = {"waist_yaw", "waist_roll",  "thigh",
                                     "knee",      "ankle_pitch", "ankle_roll"};
  static const char* const kArm[] = {"armpit", "shoulder", "elbow", "wrist",
                                     "hand"};
  if (joint == "neck_pitch" || joint == "left_eye_yaw" ||
      joint == "right_eye_yaw") {
    return "head";
  }
  for (const char* side : {"left_", "right_"}) {
    if (joint.rfind(side, 0) != 0) continue;
    const std::string rest = joint.substr(std::string(side).size());
    for (const char* k : kLeg) {
      if (rest == k) return "leg";
    }
    for (const char* k : kArm) {
      if (rest == k) return "arm";
    }
  }
  return "";
}

std::vector<std::string> ActuatedJoints(const mjModel* m) {
  std::vector<std::string> out;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT) continue;
    std::string joint = Name(m, mjOBJ_JOINT, m->actuator_trnid[2 * a]);
    // a linkage actuator drives `<joint>_screw`: report the hinge
    const std::string suffix = "_screw";
    if (joint.size() > suffix.size() &&
        joint.compare(joint.size() - suffix.size(), suffix.size(), suffix) ==
            0) {
      joint.resize(joint.size() - suffix.size());
    }
    out.push_back(joint);
  }
  return out;
}

double TotalMass(const mjModel* m) {
  double total = 0;
  for (int b = 0; b < m->nbody; ++b) total += m->body_mass[b];
  return total;
}

void RobotZExtent(const mjModel* m, const mjData* d, double* zmin,
                  double* zmax) {
  double lo = 1e30, hi = -1e30;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0) continue;  // floor and other world geoms
    const mjtNum* R = d->geom_xmat + 9 * g;
    const mjtNum* s = m->geom_size + 3 * g;
    const double z = d->geom_xpos[3 * g + 2];
    double half = 0;
    // half-height of the geom along world z, from its type and orientation
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE:
        half = s[0];
        break;
      case mjGEOM_CAPSULE:
        half = s[0] + s[1] * std::fabs(R[8]);
        break;
      case mjGEOM_CYLINDER:
        half = s[1] * std::fabs(R[8]) +
               s[0] * std::sqrt(std::max(0.0, 1.0 - R[8] * R[8]));
        break;
      case mjGEOM_BOX:
        half = s[0] * std::fabs(R[6]) + s[1] * std::fabs(R[7]) +
               s[2] * std::fabs(R[8]);
        break;
      default:
        half = m->geom_rbound[g];
    }
    lo = std::min(lo, z - half);
    hi = std::max(hi, z + half);
  }
  *zmin = lo;
  *zmax = hi;
}

double RobotHeight(const mjModel* m, const mjData* d) {
  double lo, hi;
  RobotZExtent(m, d, &lo, &hi);
  return hi - lo;
}

void ResetToKeyframe(const mjModel* m, mjData* d, const std::string& name) {
  const int key = mj_name2id(m, mjOBJ_KEY, name.c_str());
  if (key < 0) throw Error("model: no keyframe named '" + name + "'");
  mj_resetDataKeyframe(m, d, key);
  mj_forward(m, d);
}

}  // namespace kubir
