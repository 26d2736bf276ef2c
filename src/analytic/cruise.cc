#include "analytic/cruise.h"

#include <cstddef>
#include <utility>

namespace kubir {

Cruise FindCruise(const std::vector<double>& t, const std::vector<double>& x,
                  const std::vector<int>& feet_down) {
  // the one-foot spans [first, last sample], a landing's bounces joined
  std::vector<std::pair<size_t, size_t>> spans;
  for (size_t i = 0; i < feet_down.size(); ++i) {
    if (feet_down[i] != 1) continue;
    if (!spans.empty() && (spans.back().second + 1 == i ||
                           t[i] - t[spans.back().second] < kCruiseMergeGap))
      spans.back().second = i;
    else
      spans.emplace_back(i, i);
  }
  std::vector<size_t> lift;
  for (const auto& [a, b] : spans)
    if (t[b] - t[a] >= kCruiseMinSingleSupport) lift.push_back(a);
  Cruise c;
  c.lift_offs = static_cast<int>(lift.size());
  if (c.lift_offs < kCruiseSkipStart + kCruiseSkipEnd + 2) return c;
  const size_t i0 = lift[kCruiseSkipStart];
  const size_t i1 = lift[lift.size() - 1 - kCruiseSkipEnd];
  c.found = true;
  c.t0 = t[i0];
  c.t1 = t[i1];
  c.distance = x[i1] - x[i0];
  c.speed = c.distance / (c.t1 - c.t0);
  return c;
}

}  // namespace kubir
