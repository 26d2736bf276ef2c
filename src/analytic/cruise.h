// The cruise of a walk, from its samples: the single supports found from the
// feet's contacts, the cruise from the third lift-off to the second-to-last
// (whole steps, the start and the closing step left out), its speed = pelvis
// x change / time. The same rule as scripts/capability.py's `cruise`
// (docs/CAPABILITIES.md "Cruise speed"); summary.json `walk`.
#ifndef KUBIR_ANALYTIC_CRUISE_H_
#define KUBIR_ANALYTIC_CRUISE_H_

#include <vector>

namespace kubir {

// a landing foot's bounces: one-foot spans closer than this are one [s]
constexpr double kCruiseMergeGap = 0.15;
// one-foot spans shorter than this are no single support [s]
constexpr double kCruiseMinSingleSupport = 0.15;
// lift-offs left out at the start and at the end
constexpr int kCruiseSkipStart = 2;
constexpr int kCruiseSkipEnd = 1;

struct Cruise {
  bool found = false;     // false: fewer than 5 lift-offs
  int lift_offs = 0;      // single supports found in the whole walk
  double t0 = 0, t1 = 0;  // [s] the cruise's first and last lift-off
  double distance = 0;    // [m] pelvis x over it
  double speed = 0;       // [m/s]
};

// `t`, `x` (pelvis) and `feet_down` (feet in contact, 0-2) per sample
Cruise FindCruise(const std::vector<double>& t, const std::vector<double>& x,
                  const std::vector<int>& feet_down);

}  // namespace kubir

#endif  // KUBIR_ANALYTIC_CRUISE_H_
