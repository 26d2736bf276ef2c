// Real-time pacing of the live physics: how many physics steps are due for
// the wall time that has passed, at a chosen speed (slow motion to fast
// forward), paused or one step at a time; and the rate actually reached.
// No clock of its own: the caller hands it wall-time intervals, so the unit
// test (tests/viewer_pacing_test.cc) drives it with made-up times.
#ifndef KUBIR_VIEWER_PACING_H_
#define KUBIR_VIEWER_PACING_H_

namespace kubir::viewer {

// speeds: 2^k for k in [kMinSpeedExp, kMaxSpeedExp] (1/16x ... 16x)
inline constexpr int kMinSpeedExp = -4;
inline constexpr int kMaxSpeedExp = 4;
// the most sim time one frame may fall behind before the debt is dropped
// (the machine cannot keep up: the rate shown drops, the frames go on) [s]
inline constexpr double kMaxDebt = 0.1;
// the measured rate's smoothing time [s of wall time]
inline constexpr double kRateWindow = 0.5;

class Pacer {
 public:
  explicit Pacer(double timestep) : dt_(timestep) {}

  void Faster() { SetSpeedExp(exp_ + 1); }
  void Slower() { SetSpeedExp(exp_ - 1); }
  void RealTime() { SetSpeedExp(0); }
  double speed() const;  // the target: sim seconds per wall second

  void SetPaused(bool paused);
  void TogglePause() { SetPaused(!paused_); }
  bool paused() const { return paused_; }
  // while paused: the next StepsDue gives one step
  void RequestStep() { single_ = true; }

  // Steps due after wall_dt seconds since the last call (at most what
  // kMaxDebt allows; the rest is dropped).
  int StepsDue(double wall_dt);
  // After running `steps` of the due ones (fewer when the session ends or
  // falls) in `wall_dt`: updates the measured rate.
  void Ran(int steps, double wall_dt);
  // measured sim seconds per wall second (smoothed over kRateWindow)
  double rate() const { return rate_; }

 private:
  void SetSpeedExp(int e);

  double dt_;
  int exp_ = 0;
  bool paused_ = false;
  bool single_ = false;
  double debt_ = 0;  // sim time due and not yet stepped [s]
  double rate_ = 0;
};

}  // namespace kubir::viewer

#endif  // KUBIR_VIEWER_PACING_H_
