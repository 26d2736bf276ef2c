// MuJoCo rig of the thesis's 4-link frontal roll chain (§4.2, Fig 4.7),
// generated from a roll_load::Chain: each link a body on a hinge about +x,
// one motor (gear 1) per joint. Used by compare_roll_load_test and
// `kubir thesis` (Fig 4.8–4.11).
#ifndef KUBIR_COMPARE_ROLL_LOAD_RIG_H_
#define KUBIR_COMPARE_ROLL_LOAD_RIG_H_

#include <string>

#include "analytic/roll_load.h"

namespace kubir {

// MJCF of the chain: joints theta1..theta4; inertias only keep the tensors
// valid (statics)
std::string RollLoadRigXml(const roll_load::Chain& c);

}  // namespace kubir

#endif  // KUBIR_COMPARE_ROLL_LOAD_RIG_H_
