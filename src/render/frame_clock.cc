#include "render/frame_clock.h"

#include <cmath>
#include <string>

#include "sim/mujoco_handles.h"

namespace kubir::render {

FrameClock::FrameClock(double fps, double start_time)
    : fps_(fps), t0_(start_time) {
  if (!(fps > 0) || !std::isfinite(fps)) {
    throw Error("video: fps " + std::to_string(fps) + " is not positive");
  }
}

double FrameClock::FrameTime(int k) const { return t0_ + k / fps_; }

int FrameClock::FramesDue(double time) {
  int n = 0;
  while (time >= FrameTime(next_) - kFrameTimeSlack) {
    ++next_;
    ++n;
  }
  return n;
}

std::vector<int> FrameSamples(const std::vector<double>& times, double fps,
                              double start_time) {
  FrameClock clock(fps, start_time);
  std::vector<int> out;
  for (size_t i = 0; i < times.size(); ++i) {
    for (int n = clock.FramesDue(times[i]); n > 0; --n) {
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

}  // namespace kubir::render
