#include "viewer/timeline.h"

#include <algorithm>
#include <cmath>

#include "sim/error.h"
#include "viewer/pacing.h"

namespace kubir::viewer {

Timeline::Timeline(std::vector<double> times) : times_(std::move(times)) {
  if (times_.empty()) throw Error("replay: the log has no samples");
  t_ = times_.front();
}

void Timeline::Seek(double t) {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  i_ = it == times_.begin() ? 0 : static_cast<size_t>(it - times_.begin()) - 1;
  t_ = std::clamp(t, start(), end());
}

void Timeline::SeekFraction(double f) {
  Seek(start() + std::clamp(f, 0.0, 1.0) * (end() - start()));
}

double Timeline::fraction() const {
  return end() > start() ? (time() - start()) / (end() - start()) : 0.0;
}

void Timeline::StepSamples(long n) {
  playing_ = false;
  const long last = static_cast<long>(times_.size()) - 1;
  i_ = static_cast<size_t>(std::clamp(static_cast<long>(i_) + n, 0L, last));
  t_ = times_[i_];
}

void Timeline::Advance(double wall_dt) {
  if (!playing_) return;
  Seek(t_ + std::max(0.0, wall_dt) * speed());
  if (i_ + 1 == times_.size()) playing_ = false;
}

void Timeline::TogglePlay() {
  if (!playing_ && i_ + 1 == times_.size()) Seek(start());  // again
  playing_ = !playing_;
}

void Timeline::Faster() { exp_ = std::min(exp_ + 1, kMaxSpeedExp); }
void Timeline::Slower() { exp_ = std::max(exp_ - 1, kMinSpeedExp); }
double Timeline::speed() const { return std::ldexp(1.0, exp_); }

}  // namespace kubir::viewer
