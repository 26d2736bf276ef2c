// Variants of the generated robot MJCF (model/kubir.xml), made at run time
// from its text so that no hand-copied second model exists:
//  - rigid: the six four-bar loops replaced by direct hinge actuators,
//  - fixed pelvis: the free joint removed (the pelvis welded to the world).
// The comparisons of docs/COMPARISONS.md use them.
#ifndef KUBIR_COMPARE_RIGID_VARIANT_H_
#define KUBIR_COMPARE_RIGID_VARIANT_H_

#include <string>

namespace kubir {

// Reads a text file; throws kubir::Error naming the file if it cannot.
std::string ReadTextFile(const std::string& path);

// The rigid variant of a kubir.xml text: every `<body name="*_housing">`
// block (housing, nut, their joints, inertias and sites) is removed, every
// `<connect name="*_loop">` too, and each linkage motor
// `<motor name="J" joint="J_screw" gear="G" .../>` drives the hinge J with
// gear G * |dd/dq| at q = 0 (from `fourbar/J`), so that ctrl stays the motor
// torque and the reference-pose torque limit is unchanged. The
// `fourbar/J` numerics are removed (FindLinkageLoops then finds no loops).
// Throws kubir::Error if the text does not have the expected structure.
std::string RigidVariantXml(const std::string& kubir_xml);

// Convenience: RigidVariantXml of the file at `path`.
std::string RigidVariantFromFile(const std::string& path);

// The same text with the `<freejoint .../>` of the root body removed: the
// pelvis is then fixed to the world at its body pose. Throws kubir::Error if
// there is no free joint.
std::string FixedPelvisXml(const std::string& kubir_xml);

}  // namespace kubir

#endif  // KUBIR_COMPARE_RIGID_VARIANT_H_
