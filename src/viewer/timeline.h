// The replay's timeline (kubir view RUN_DIR): the sample shown, moved by
// playing at a speed, by frame steps and jumps, or by a point on the
// timeline bar (a mouse scrub). Plain numbers, unit-tested in
// tests/viewer_timeline_test.cc.
#ifndef KUBIR_VIEWER_TIMELINE_H_
#define KUBIR_VIEWER_TIMELINE_H_

#include <cstddef>
#include <vector>

namespace kubir::viewer {

class Timeline {
 public:
  // the samples' times, non-decreasing, at least one
  explicit Timeline(std::vector<double> times);

  size_t index() const { return i_; }
  double time() const { return times_[i_]; }
  size_t size() const { return times_.size(); }
  double start() const { return times_.front(); }
  double end() const { return times_.back(); }

  // the last sample at or before t (the first one before it all)
  void Seek(double t);
  // the bar's point f in [0, 1] (clamped): start + f (end - start)
  void SeekFraction(double f);
  double fraction() const;
  void StepSamples(long n);  // +-n samples, clamped; stops playing

  // playing: wall_dt seconds of wall time at speed() sim s per wall s;
  // stops at the end
  void Advance(double wall_dt);
  bool playing() const { return playing_; }
  void TogglePlay();
  void Faster();  // x2, at most 16
  void Slower();  // /2, at least 1/16
  double speed() const;

 private:
  std::vector<double> times_;
  size_t i_ = 0;
  double t_ = 0;  // the play clock (between samples)
  bool playing_ = true;
  int exp_ = 0;
};

}  // namespace kubir::viewer

#endif  // KUBIR_VIEWER_TIMELINE_H_
