// Sweep file axes at their bounds (src/sweep/sweep_file.cc): each kind of
// axis (values, range, random on a number and on a whole number, the
// model-override paths the base need not write) with the case a changed
// bound or comparison would get wrong.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sweep_test_util.h"

namespace {

using kubir::Sweep;

// the shared parse helpers (sweep_test_util.h) under this suite's names
constexpr auto& Parse = kubir::testing::ParseSweepText;
constexpr auto& ErrorOf = kubir::testing::SweepErrorOf;

std::string Axis(const std::string& path, const std::string& kind) {
  return "base: walk_forward_ideal\naxes:\n  - path: " + path + "\n    " +
         kind + "\n";
}

const char kLength[] = "controller.params.gait.step_length";
// a range point is start + (stop - start) i / (count - 1) in doubles,
// printed in full: 0.1 + 0.3 * 2 / 3 is 0.30000000000000004 [-]
constexpr double kRounding = 1e-12;

TEST(SweepAxisBounds, RangeSpacingAndCount) {
  // interior points at start + (stop - start) i / (count - 1), descending too
  const Sweep up =
      Parse(Axis(kLength, "range: {start: 0.1, stop: 0.4, count: 4}"));
  ASSERT_EQ(up.points.size(), 4u);
  const double want_up[4] = {0.1, 0.2, 0.3, 0.4};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(std::stod(up.points[i].values[0]), want_up[i], kRounding) << i;
  const Sweep down =
      Parse(Axis(kLength, "range: {start: 0.3, stop: 0.1, count: 3}"));
  ASSERT_EQ(down.points.size(), 3u);
  EXPECT_NEAR(std::stod(down.points[1].values[0]), 0.2, kRounding);
  EXPECT_EQ(down.points[2].values[0], "0.1");
  // count 1: the start alone; 0 and above the cap rejected
  const Sweep one =
      Parse(Axis(kLength, "range: {start: 0.25, stop: 0.4, count: 1}"));
  ASSERT_EQ(one.points.size(), 1u);
  EXPECT_EQ(one.points[0].values[0], "0.25");
  for (const char* bad : {"0", "-1", "100001"}) {
    const std::string e = ErrorOf(Axis(
        kLength,
        std::string("range: {start: 0.1, stop: 0.2, count: ") + bad + "}"));
    EXPECT_NE(e.find("'axes[0].range.count': value " + std::string(bad) +
                     " is outside [1, 100000]"),
              std::string::npos)
        << bad << ": " << e;
  }
}

TEST(SweepAxisBounds, GridCapCountsTheProduct) {
  // 400 x 400 = 160000 points: over the cap though each axis is under it
  const std::string text =
      "base: walk_forward_ideal\naxes:\n"
      "  - path: controller.params.gait.step_length\n"
      "    range: {start: 0.1, stop: 0.3, count: 400}\n"
      "  - path: seed\n"
      "    range: {start: 0, stop: 399, count: 400}\n";
  const std::string e = ErrorOf(text);
  EXPECT_NE(e.find("t.yaml:5: 'seed': the grid has more than 100000 points"),
            std::string::npos)
      << e;
}

TEST(SweepAxisBounds, CapsAcceptTheirBound) {
  // exactly 100000 points, on one axis and as a grid's product, pass both
  // caps: the parse goes on to the first point, whose actuator group 'kne'
  // is unknown (the point error, not a cap's)
  const std::string over = "no actuator group 'kne'";
  const std::string cases[2] = {
      "  - path: controller.params.gait.step_length\n"
      "    range: {start: 0.1, stop: 0.3, count: 100000}\n",
      "  - path: controller.params.gait.step_length\n"
      "    range: {start: 0.1, stop: 0.3, count: 50000}\n"
      "  - path: seed\n"
      "    values: [1, 2]\n"};
  for (const std::string& axes : cases) {
    const std::string e =
        ErrorOf("base: walk_forward_ideal\naxes:\n" + axes +
                "  - path: model_overrides.motors.kne.rating_scale\n"
                "    values: [2]\n");
    EXPECT_NE(e.find("point 0"), std::string::npos) << e;
    EXPECT_NE(e.find(over), std::string::npos) << e;
  }
}

TEST(SweepAxisBounds, RandomOnANumberStaysInItsInterval) {
  // min == max is allowed: every draw is that value
  const Sweep same =
      Parse(Axis(kLength, "random: {min: 0.15, max: 0.15, count: 5}"));
  ASSERT_EQ(same.points.size(), 5u);
  for (const auto& p : same.points) EXPECT_EQ(p.values[0], "0.15");
  const std::string below =
      ErrorOf(Axis(kLength, "random: {min: 0.2, max: 0.1, count: 5}"));
  EXPECT_NE(below.find("'axes[0].random.max': is below min"), std::string::npos)
      << below;
  const std::string seed = ErrorOf(
      Axis(kLength, "random: {min: 0.1, max: 0.2, count: 5, seed: -1}"));
  EXPECT_NE(seed.find("'axes[0].random.seed': expected a non-negative integer"),
            std::string::npos)
      << seed;
}

TEST(SweepAxisBounds, RandomOnAWholeNumberDrawsEveryWholeNumberInside) {
  // [0.5, 2.5] holds 1 and 2 only: 200 draws give both and nothing else
  const Sweep s =
      Parse(Axis("seed", "random: {min: 0.5, max: 2.5, count: 200}"));
  std::set<std::string> got;
  for (const auto& p : s.points) got.insert(p.values[0]);
  EXPECT_EQ(got, (std::set<std::string>{"1", "2"}));
  // a one-number interval: that number every time
  const Sweep three =
      Parse(Axis("seed", "random: {min: 3, max: 3, count: 20}"));
  for (const auto& p : three.points) EXPECT_EQ(p.values[0], "3");
  const std::string none =
      ErrorOf(Axis("seed", "random: {min: 1.2, max: 1.8, count: 2}"));
  EXPECT_NE(none.find("'axes[0].random': no whole number in [min, max]"),
            std::string::npos)
      << none;
}

TEST(SweepAxisBounds, OverridePathsAreExactlyTheDocumentedLeaves) {
  // model_overrides.body_mass_scale and model_overrides.motors.G.F need not
  // be in the base; one level short or long is the ordinary rule
  EXPECT_EQ(Parse(Axis("model_overrides.body_mass_scale", "values: [0.9]"))
                .points.size(),
            1u);
  EXPECT_EQ(
      Parse(Axis("model_overrides.motors.knee.rating_scale", "values: [2]"))
          .points.size(),
      1u);
  for (const char* path :
       {"model_overrides.motors.knee", "model_overrides.body_mass_scale.x",
        "model_overrides.motors.knee.rating_scale.x",
        "model_overrides.mass_scale"}) {
    const std::string e = ErrorOf(Axis(path, "values: [1]"));
    EXPECT_NE(e.find("not in the base"), std::string::npos)
        << path << ": " << e;
  }
}

TEST(SweepAxisBounds, ValuesAndZipLengths) {
  const std::string empty = ErrorOf(Axis(kLength, "values: []"));
  EXPECT_NE(empty.find("'axes[0].values': empty"), std::string::npos) << empty;
  const std::string zip = ErrorOf(
      "base: walk_forward_ideal\nmode: zip\naxes:\n"
      "  - path: controller.params.gait.step_length\n    values: [0.1, 0.2]\n"
      "  - path: seed\n    values: [1, 2, 3]\n");
  EXPECT_NE(zip.find("'seed': has 3 values, the first axis 2"),
            std::string::npos)
      << zip;
}

}  // namespace
