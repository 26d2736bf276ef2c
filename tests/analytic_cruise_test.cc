// The cruise of a walk from made-up samples (analytic/cruise.h): single
// supports from the feet's contacts, a landing's bounces joined, short
// spans dropped, the cruise from the third lift-off to the second-to-last,
// as scripts/capability.py's `cruise`.
#include <gtest/gtest.h>

#include <vector>

#include "analytic/cruise.h"

namespace {

// the samples' period [s]
constexpr double kDt = 0.01;
// a speed from sums of kDt steps against the exact one: round-off
constexpr double kRoundoff = 1e-9;

struct Walk {
  std::vector<double> t, x;
  std::vector<int> feet;
  // `n` samples of `feet` feet down, the pelvis moving at `v` [m/s]
  void Add(int n, int feet_down, double v) {
    for (int i = 0; i < n; ++i) {
      const double tp = t.empty() ? 0 : t.back() + kDt;
      x.push_back(x.empty() ? 0 : x.back() + v * kDt);
      t.push_back(tp);
      feet.push_back(feet_down);
    }
  }
};

// `steps` steps of 0.4 s single and 0.2 s double support at 0.5 m/s after
// a 1 s stand
Walk Steps(int steps) {
  Walk w;
  w.Add(100, 2, 0);
  for (int s = 0; s < steps; ++s) {
    w.Add(40, 1, 0.5);
    w.Add(20, 2, 0.5);
  }
  w.Add(100, 2, 0);
  return w;
}

TEST(Cruise, FromTheThirdLiftOffToTheSecondToLast) {
  const Walk w = Steps(8);
  const kubir::Cruise c = kubir::FindCruise(w.t, w.x, w.feet);
  ASSERT_TRUE(c.found);
  EXPECT_EQ(c.lift_offs, 8);
  // lift-offs at 1.0 + 0.6 k s: the cruise from k = 2 to k = 6
  EXPECT_NEAR(c.t0, 2.2, kRoundoff);
  EXPECT_NEAR(c.t1, 4.6, kRoundoff);
  EXPECT_NEAR(c.speed, 0.5, kRoundoff);
}

TEST(Cruise, BouncesAreJoinedAndShortSpansDropped) {
  Walk w;
  w.Add(100, 2, 0);
  for (int s = 0; s < 6; ++s) {
    w.Add(20, 1, 0.5);
    w.Add(5, 2, 0.5);  // a landing's bounce (0.05 s): one span
    w.Add(20, 1, 0.5);
    w.Add(20, 2, 0.5);
    w.Add(5, 1, 0.5);  // 0.05 s on one foot: no single support
    w.Add(20, 2, 0.5);
  }
  const kubir::Cruise c = kubir::FindCruise(w.t, w.x, w.feet);
  ASSERT_TRUE(c.found);
  EXPECT_EQ(c.lift_offs, 6);
}

TEST(Cruise, FewerThanFiveLiftOffsHaveNone) {
  const Walk w = Steps(4);
  const kubir::Cruise c = kubir::FindCruise(w.t, w.x, w.feet);
  EXPECT_FALSE(c.found);
  EXPECT_EQ(c.lift_offs, 4);
}

}  // namespace
