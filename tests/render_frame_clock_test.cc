// Frame timing: frame k is the first sample with time >= k / fps.
#include <gtest/gtest.h>

#include <vector>

#include "render/frame_clock.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {
namespace {

// sample times as a run produces them: n * dt summed in floating point
std::vector<double> SummedTimes(double dt, int n) {
  std::vector<double> t;
  double time = 0;
  for (int i = 0; i <= n; ++i, time += dt) t.push_back(time);
  return t;
}

TEST(RenderFrameClockTest, FirstSampleAtOrAfterFrameTime) {
  // 5 ms log, 30 fps: frame 1 at 33.3 ms -> sample 7 (35 ms)
  const std::vector<int> idx = FrameSamples(SummedTimes(0.005, 200), 30);
  ASSERT_EQ(idx.size(), 31u);  // frames 0..30 over 1 s
  EXPECT_EQ(idx[0], 0);
  EXPECT_EQ(idx[1], 7);
  EXPECT_EQ(idx[2], 14);  // 66.7 ms -> 70 ms
  EXPECT_EQ(idx[3], 20);  // 100 ms exactly, despite summation rounding
  EXPECT_EQ(idx[30], 200);
}

TEST(RenderFrameClockTest, LiveAndReplayAgreeWithRoundedLogTimes) {
  // live: times summed from dt; replay: the same times printed with %.9g
  const std::vector<double> live = SummedTimes(0.001, 3000);
  std::vector<double> replay;
  for (double t : live) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.9g", t);
    replay.push_back(std::atof(buf));
  }
  EXPECT_EQ(FrameSamples(live, 25), FrameSamples(replay, 25));
}

TEST(RenderFrameClockTest, SparseSamplesRepeatFrames) {
  // 10 Hz samples at 30 fps: three frames per sample
  FrameClock c(30);
  EXPECT_EQ(c.FramesDue(0.0), 1);
  EXPECT_EQ(c.FramesDue(0.1), 3);
  EXPECT_EQ(c.FramesDue(0.2), 3);
  EXPECT_EQ(c.next_frame(), 7);
}

TEST(RenderFrameClockTest, StartTimeAndBadFps) {
  FrameClock c(10, 2.0);
  EXPECT_EQ(c.FramesDue(1.99), 0);
  EXPECT_EQ(c.FramesDue(2.0), 1);
  EXPECT_EQ(c.FramesDue(2.05), 0);
  EXPECT_THROW(FrameClock(0), Error);
}

}  // namespace
}  // namespace kubir::render
