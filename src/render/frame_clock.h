// Which simulation samples become video frames. Frame k of a video at fps
// frames/s is the first sample with time >= t0 + k / fps; the runner uses
// the same rule live and when replaying a log, so both give the same frames.
#ifndef KUBIR_RENDER_FRAME_CLOCK_H_
#define KUBIR_RENDER_FRAME_CLOCK_H_

#include <vector>

namespace kubir::render {

// Times within this of a frame time count as reaching it: far below the
// 1 ms step / 5 ms log period, above the rounding of times summed from dt
// and of times stored in a log with >= 9 significant digits [s].
inline constexpr double kFrameTimeSlack = 1e-6;

class FrameClock {
 public:
  // fps > 0 (throws kubir::Error otherwise); frame 0 at start_time.
  explicit FrameClock(double fps, double start_time = 0);

  // Call once per sample, in time order: the number of frames due at this
  // sample (usually 0 or 1; more if samples are sparser than frames, each
  // a repeat of this sample). Advances the clock.
  int FramesDue(double time);

  int next_frame() const { return next_; }  // frames handed out so far
  double FrameTime(int k) const;            // t0 + k / fps
  double fps() const { return fps_; }

 private:
  double fps_;
  double t0_;
  int next_ = 0;
};

// Replay helper: for sample times in order, the sample index of each frame.
std::vector<int> FrameSamples(const std::vector<double>& times, double fps,
                              double start_time = 0);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_FRAME_CLOCK_H_
