// The thesis's planar 7-link sagittal tree (thesis §3.2; docs/ERRATA.md E11)
// derived from a compiled KUBIR model: q1 support ankle, q2 support knee,
// q3 support thigh, q4 swing thigh, q5 swing knee, q6 swing ankle, q7 upper
// body (trunk with head and arms) on the trunk–pelvis weld, which the model
// holds rigid (q7 = 0). Masses, COMs (projected on the sagittal x–z plane)
// and inertias about y are summed from the model's bodies at qpos0 (legs
// straight, pelvis level); lateral offsets drop out because roll and yaw are
// locked. Mapping of angles (pitch axes are +y in the model, the plane's
// angles counter-clockwise in (x, z)): the support leg runs foot -> pelvis
// against the model's tree, so q_i = +q_model (q1 adds pi/2: link 1 starts
// upright); the swing leg runs with it, so q_i = -q_model.
#ifndef KUBIR_COMPARE_SAGITTAL_MAP_H_
#define KUBIR_COMPARE_SAGITTAL_MAP_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <string>

#include "analytic/planar_tree.h"

namespace kubir {

struct SagittalMap {
  std::string support, swing;  // "left" / "right"
  // model joint ids of q1..q6 (q7 has none)
  std::array<int, 6> joint{};
  // q_tree = sign * q_model + offset; tau_model = sign * tau_tree
  std::array<double, 6> sign{};
  std::array<double, 6> offset{};
  // the 7 links; index 0 = link 1
  std::vector<planar::Link> links;
  // bodies of the support foot (held fixed) and the link of every body
  // (-1: the fixed support foot group)
  int support_foot = -1;
  std::vector<int> body_link;
  // world (x, z) of the support ankle pitch axis at qpos0: the tree's origin
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
};

// Builds the map from m at qpos0. Throws kubir::Error if a named body or
// joint is missing. `support` is "left" or "right".
SagittalMap MakeSagittalMap(const mjModel* m, const std::string& support);

// the tree of the map (gravity from m)
planar::Tree SagittalTree(const SagittalMap& map, double g);

}  // namespace kubir

#endif  // KUBIR_COMPARE_SAGITTAL_MAP_H_
