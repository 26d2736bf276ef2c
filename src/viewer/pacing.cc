#include "viewer/pacing.h"

#include <algorithm>
#include <cmath>

namespace kubir::viewer {

double Pacer::speed() const { return std::ldexp(1.0, exp_); }

void Pacer::SetSpeedExp(int e) {
  exp_ = std::clamp(e, kMinSpeedExp, kMaxSpeedExp);
}

void Pacer::SetPaused(bool paused) {
  paused_ = paused;
  debt_ = 0;  // a pause owes nothing: the run goes on from where it is
  single_ = false;
}

int Pacer::StepsDue(double wall_dt) {
  if (paused_) {
    const int n = single_ ? 1 : 0;
    single_ = false;
    return n;
  }
  debt_ = std::min(debt_ + std::max(0.0, wall_dt) * speed(), kMaxDebt);
  // a step is due once its whole dt is owed (a rounding below it counts)
  constexpr double kDueSlack = 1e-9;  // [fraction of a step]
  const int n = static_cast<int>(std::floor(debt_ / dt_ + kDueSlack));
  debt_ = std::max(0.0, debt_ - n * dt_);
  return n;
}

void Pacer::Ran(int steps, double wall_dt) {
  if (!(wall_dt > 0)) return;
  const double r = steps * dt_ / wall_dt;
  const double a = std::min(1.0, wall_dt / kRateWindow);
  rate_ += a * (r - rate_);
}

}  // namespace kubir::viewer
