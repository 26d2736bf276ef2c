// Which foot: the one convention of the walk controller, and which feet
// support. Arrays of two
// (feet, legs) are indexed by Index(side): [0] left, [1] right.
#ifndef KUBIR_CONTROLLERS_WALK_SIDE_H_
#define KUBIR_CONTROLLERS_WALK_SIDE_H_

namespace kubir::walk {

enum class Side { kLeft = 0, kRight = 1 };

constexpr Side kSides[2] = {Side::kLeft, Side::kRight};

// index into per-foot arrays: 0 left, 1 right
constexpr int Index(Side s) { return s == Side::kLeft ? 0 : 1; }
constexpr Side Other(Side s) {
  return s == Side::kLeft ? Side::kRight : Side::kLeft;
}
// the lateral direction of the foot from the body's centre line: +1 left
// (+y), -1 right
constexpr double LateralSign(Side s) { return s == Side::kLeft ? 1.0 : -1.0; }
constexpr const char* Name(Side s) {
  return s == Side::kLeft ? "left" : "right";
}

// Which feet carry the robot: the one answer to "which foot supports". The
// state machine's (walk_state.h, from the measured touchdowns) and the
// plan's (pattern_generator.h Reference) are both of this type.
struct Support {
  bool single = false;  // one foot: `stance`; else both
  Side stance = Side::kLeft;
  // the foot on the ground in single support
  constexpr bool IsStance(Side s) const { return single && stance == s; }
  // the foot in the air in single support
  constexpr bool IsSwing(Side s) const { return single && stance != s; }
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_SIDE_H_
