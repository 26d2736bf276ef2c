// The replay's timeline, the script of timed input events and the live
// plots' series (src/viewer/timeline.h, script.h, plots.h), without OpenGL.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/error.h"
#include "viewer/plots.h"
#include "viewer/script.h"
#include "viewer/timeline.h"

namespace kubir::viewer {
namespace {

std::vector<double> Times(int n, double dt) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(i * dt);
  return t;
}

TEST(ViewerTimeline, SeekScrubAndStep) {
  Timeline tl(Times(101, 0.01));  // 0 ... 1 s
  EXPECT_EQ(tl.index(), 0u);
  tl.Seek(0.255);
  EXPECT_EQ(tl.index(), 25u);  // the last sample at or before
  tl.SeekFraction(0.5);
  EXPECT_EQ(tl.index(), 50u);
  EXPECT_NEAR(tl.fraction(), 0.5, 1e-12);
  tl.SeekFraction(7);  // beyond the bar: the end
  EXPECT_EQ(tl.index(), 100u);
  tl.SeekFraction(-1);
  EXPECT_EQ(tl.index(), 0u);
  tl.StepSamples(3);
  EXPECT_EQ(tl.index(), 3u);
  EXPECT_FALSE(tl.playing());  // a frame step pauses
  tl.StepSamples(-10);
  EXPECT_EQ(tl.index(), 0u);
  tl.StepSamples(1000);
  EXPECT_EQ(tl.index(), 100u);
}

TEST(ViewerTimeline, PlaysAtItsSpeedAndStopsAtTheEnd) {
  Timeline tl(Times(101, 0.01));
  ASSERT_TRUE(tl.playing());
  tl.Advance(0.1);
  EXPECT_EQ(tl.index(), 10u);
  tl.Slower();
  EXPECT_DOUBLE_EQ(tl.speed(), 0.5);
  tl.Advance(0.1);  // 0.05 s of the run
  EXPECT_EQ(tl.index(), 15u);
  tl.Faster();
  tl.Faster();
  tl.Advance(10);
  EXPECT_EQ(tl.index(), 100u);
  EXPECT_FALSE(tl.playing());
  tl.TogglePlay();  // at the end: from the start again
  EXPECT_TRUE(tl.playing());
  EXPECT_EQ(tl.index(), 0u);
  EXPECT_THROW(Timeline(std::vector<double>{}), Error);
}

TEST(ViewerScript, ParsesTimedEvents) {
  const auto ev = ParseScript(
      "# a walk\n"
      "0.5 key l\n"
      "0.6 key left shift   # lateral\n"
      "\n"
      "0.8 drag trunk 0 0.3 0\n"
      "1.0 release\n"
      "1.2 screenshot a.png\n"
      "3 quit\n",
      "s.txt");
  ASSERT_EQ(ev.size(), 6u);
  EXPECT_EQ(ev[0].kind, ScriptEvent::Kind::kKey);
  EXPECT_EQ(ev[0].key, Key::kL);
  EXPECT_TRUE(ev[1].shift);
  EXPECT_EQ(ev[2].kind, ScriptEvent::Kind::kDrag);
  EXPECT_EQ(ev[2].body, "trunk");
  EXPECT_EQ(ev[2].offset[1], 0.3);
  EXPECT_EQ(ev[3].kind, ScriptEvent::Kind::kRelease);
  EXPECT_EQ(ev[4].file, "a.png");
  EXPECT_EQ(ev[5].kind, ScriptEvent::Kind::kQuit);
  EXPECT_EQ(ev[5].line, 8);

  ScriptPlayer p(ev);
  EXPECT_EQ(p.Next(0.4), nullptr);
  EXPECT_EQ(p.Next(0.7)->key, Key::kL);
  EXPECT_TRUE(p.Next(0.7)->shift);
  EXPECT_EQ(p.Next(0.7), nullptr);
  for (int i = 0; i < 4; ++i) EXPECT_NE(p.Next(5), nullptr);
  EXPECT_TRUE(p.done());
}

void ExpectScriptError(const std::string& text, const std::string& what) {
  try {
    ParseScript(text, "s.txt");
    ADD_FAILURE() << "no error for: " << text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ViewerScript, BadLinesNameFileLineAndWord) {
  ExpectScriptError("0.5 key hyperspace\n", "s.txt:1: key 'hyperspace'");
  ExpectScriptError("x key l\n", "s.txt:1: time 'x'");
  ExpectScriptError("1 key l\n0.5 key l\n", "s.txt:2: time '0.5': earlier");
  ExpectScriptError("1 jump\n", "s.txt:1: event 'jump'");
  ExpectScriptError("1 drag trunk 0 9 0\n", "s.txt:1: offset '9'");
  ExpectScriptError("1 screenshot a.jpg\n", "s.txt:1: screenshot 'a.jpg'");
  ExpectScriptError("1 quit now\n", "s.txt:1: quit");
}

TEST(ViewerPlots, SeriesAndFigures) {
  const std::vector<std::string> cols = {"time", "zmp_margin", "a_motor_rpm",
                                         "b_motor_rpm", "a_winding_temp"};
  PlotSeries ps(cols);
  ASSERT_TRUE(ps.has_drives());
  EXPECT_EQ(ps.plots(), kPlotCount);
  for (int i = 0; i < 3000; ++i) {
    const double row[5] = {i * 0.005, 0.02, -300.0 - i, 100, 40.0 + i};
    ps.Add(row, 0.5);
  }
  EXPECT_DOUBLE_EQ(ps.value(kZmpMargin, 0), 2.0);      // cm
  EXPECT_DOUBLE_EQ(ps.value(kMotorSpeed, 10), 310.0);  // the fastest, |rpm|
  EXPECT_DOUBLE_EQ(ps.value(kWindingTemp, 10), 50.0);
  mjvFigure fig;
  ps.Fill(kMotorSpeed, 0, 15, 7.5, &fig);
  EXPECT_LE(fig.linepnt[0], mjMAXLINEPNT);  // thinned to fit
  EXPECT_GT(fig.linepnt[0], mjMAXLINEPNT / 2);
  EXPECT_EQ(fig.linepnt[1], 2);  // the cursor
  EXPECT_FLOAT_EQ(fig.linedata[1][0], 7.5f);
  ps.Fill(kZmpMargin, 5, 6, NAN, &fig);
  EXPECT_EQ(fig.linepnt[0], 201);  // 5.000 ... 6.000 s every 5 ms
  EXPECT_EQ(fig.linepnt[1], 0);

  const PlotSeries ideal(std::vector<std::string>{"time", "zmp_margin"});
  EXPECT_FALSE(ideal.has_drives());
  EXPECT_EQ(ideal.plots(), kMotorSpeed);  // margin and load only
}

TEST(ViewerPlots, CapturePointOfTheInvertedPendulum) {
  // standing still: the capture point is under the COM
  const double still[3] = {0.1, 0.2, 0.9};
  double xi[2] = {NAN, NAN};
  ASSERT_TRUE(CapturePoint(still, still, 0.005, 0.0, xi));
  EXPECT_EQ(xi[0], 0.1);
  EXPECT_EQ(xi[1], 0.2);
  // moving at 0.3 m/s along x at h = 0.981 m (omega = sqrt(10) 1/s): ahead by
  // v / omega
  const double a[3] = {0, 0, 1.081}, b[3] = {0.0015, 0, 1.081};
  ASSERT_TRUE(CapturePoint(a, b, 0.005, 0.1, xi));
  EXPECT_NEAR(xi[0], 0.0015 + 0.3 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(xi[1], 0, 1e-15);
  // below the ground or no time between the samples: none
  double keep[2] = {7, 7};
  EXPECT_FALSE(CapturePoint(a, b, 0.005, 2.0, keep));
  EXPECT_FALSE(CapturePoint(a, b, 0.0, 0.0, keep));
  EXPECT_EQ(keep[0], 7);
}

}  // namespace
}  // namespace kubir::viewer
