// kubir view in a real window, under Xvfb (xvfb-run): a scripted walk with a
// push key and a drag (screenshots not blank, the robot moved between them,
// the push moved the pelvis its way, the session's scenario run headless
// gives the live log byte for byte), a smoke test driving the window with
// xdotool (live and replay), and the error without a display. Skipped only
// when xvfb-run (or, for the xdotool tests, xdotool) is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "log/log_reader.h"
#include "runner/run_folder.h"
#include "runner/scenario.h"
#include "test_util.h"
#include "viewer/session.h"

namespace kubir::viewer {
namespace {

using kubir::testing::Exists;
using kubir::testing::ReadCsv;
using kubir::testing::ReadFile;
using kubir::testing::RunCommand;
using kubir::testing::RunKubir;
using kubir::testing::TestOutDir;

constexpr int kWidth = 640, kHeight = 360;  // small frames: a quick test
// xvfb-run's screen: 24-bit TrueColor, the viewer's need
const char* const kXvfb = "xvfb-run -a -s '-screen 0 1024x768x24' ";

bool Have(const char* program) {
  return RunCommand(std::string("command -v ") + program + " >/dev/null")
             .status == 0;
}

std::string Kubir() { return std::string(KUBIR_BINARY_DIR) + "/kubir"; }

// a PNG's RGB pixels, decoded by ffmpeg (the project's encoder)
std::vector<std::uint8_t> Pixels(const std::string& png) {
  const std::string raw = png + ".rgb";
  const auto r = RunCommand("ffmpeg -v error -y -i " + png +
                            " -f rawvideo -pix_fmt rgb24 " + raw);
  EXPECT_EQ(r.status, 0) << r.out;
  const std::string s = ReadFile(raw);
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

// the standard deviation of the pixels' values: a blank frame has ~0
double Spread(const std::vector<std::uint8_t>& p) {
  double sum = 0, sq = 0;
  for (std::uint8_t v : p) sum += v, sq += double(v) * v;
  const double n = static_cast<double>(p.size());
  return n > 0 ? std::sqrt(std::max(0.0, sq / n - (sum / n) * (sum / n))) : 0;
}

// mean |a - b| over the picture's middle (between the text panel and the
// plots): where the robot is
double MiddleChange(const std::vector<std::uint8_t>& a,
                    const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size() || a.size() != size_t(kWidth) * kHeight * 3)
    return -1;
  double sum = 0;
  long n = 0;
  for (int y = kHeight / 4; y < kHeight; ++y) {
    for (int x = kWidth / 3; x < 2 * kWidth / 3; ++x) {
      for (int c = 0; c < 3; ++c) {
        const size_t i = (size_t(y) * kWidth + x) * 3 + c;
        sum += std::abs(int(a[i]) - int(b[i]));
        ++n;
      }
    }
  }
  return sum / n;
}

// a frame with a scene in it: far from one colour [grey levels]
constexpr double kMinSpread = 20;
// the robot walked or swayed between two frames [mean grey levels]
constexpr double kMinChange = 1.0;
// the +y push of 20 N s moved the pelvis this much to the left at least,
// 0.4 s later, against the same walk without it [m]
constexpr double kMinPushMove = 0.005;

std::string Size() {
  return " --width " + std::to_string(kWidth) + " --height " +
         std::to_string(kHeight);
}

TEST(ViewerWindow, NoDisplayIsOneClearError) {
  const std::string out = TestOutDir("viewer", "no_display");
  const auto r =
      RunCommand("env -u DISPLAY " + Kubir() + " view stand --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("kubir view: no display"), std::string::npos) << r.out;
  EXPECT_FALSE(Exists(out));  // nothing loaded, nothing written
  // a display that is not there
  const auto r2 =
      RunCommand("env DISPLAY=:97531 " + Kubir() + " view stand --out " + out);
  EXPECT_NE(r2.status, 0);
  EXPECT_NE(r2.out.find("kubir view: cannot open the display ':97531'"),
            std::string::npos)
      << r2.out;
  EXPECT_FALSE(Exists(out));
}

TEST(ViewerWindow, BadInputIsReportedBeforeAnyWindow) {
  const std::string out = TestOutDir("viewer", "bad_input");
  const auto r = RunCommand("env -u DISPLAY " + Kubir() +
                            " view no_such_scenario --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no_such_scenario"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("no display"), std::string::npos) << r.out;
  const std::string script = out + ".script";
  std::ofstream(script) << "0.5 key hyperspace\n";
  const auto r2 =
      RunCommand("env -u DISPLAY " + Kubir() + " view stand --script " +
                 script + " --out " + out);
  EXPECT_NE(r2.status, 0);
  EXPECT_NE(r2.out.find(script + ":1: key 'hyperspace'"), std::string::npos)
      << r2.out;
  const auto r3 = RunCommand("env -u DISPLAY " + Kubir() +
                             " view stand --duration -2 --out " + out);
  EXPECT_EQ(r3.status >> 8, 1) << r3.out;  // kubir::Error's exit status
  EXPECT_NE(r3.out.find("--duration -2 s: expected a number in (0, 3600] s"),
            std::string::npos)
      << r3.out;
  EXPECT_FALSE(Exists(out));
}

TEST(ViewerWindow, A256ColourDisplayIsOneClearError) {
  if (!Have("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string out = TestOutDir("viewer", "depth8");
  const auto r = RunCommand("xvfb-run -a -s '-screen 0 640x480x8' " + Kubir() +
                            " view stand --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("has depth 8 (24-bit TrueColor needed"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(Exists(out));
}

TEST(ViewerWindow, ScriptedWalkWithPushAndDrag) {
  if (!Have("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string out = TestOutDir("viewer", "window_walk");
  const std::string script = out + ".script";
  std::ofstream(script) << "0.5 screenshot a.png\n"
                           "0.6 key j          # 20 N s along +y\n"
                           "1.2 drag trunk 0 -0.05 0\n"
                           "1.4 release\n"
                           "1.8 screenshot b.png\n"
                           "1.8 quit\n";
  const auto r =
      RunCommand(kXvfb + Kubir() + " view walk_command_ideal --out " + out +
                 " --script " + script + Size());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("live log identical"), std::string::npos) << r.out;

  const auto a = Pixels(out + "/a.png"), b = Pixels(out + "/b.png");
  EXPECT_GT(Spread(a), kMinSpread);
  EXPECT_GT(Spread(b), kMinSpread);
  EXPECT_GT(MiddleChange(a, b), kMinChange);

  // the push: the pelvis left of where the same walk without it is
  const std::string base = TestOutDir("viewer", "window_walk_base");
  ASSERT_EQ(
      RunKubir("run walk_command_ideal --duration 1.1 --out " + base).status,
      0);
  const auto live = ReadCsv(out + "/" + kLiveLog);
  const auto ref = ReadCsv(base + "/" + kLog);
  const size_t row = 200;  // 1.0 s at 5 ms
  ASSERT_GT(ref.size(), row);
  ASSERT_GT(live.size(), row);
  EXPECT_NEAR(live.At(row, "time"), 1.0, 1e-9);
  EXPECT_GT(live.At(row, "qpos_1") - ref.At(row, "qpos_1"), kMinPushMove);
  EXPECT_EQ(live.At(100, "qpos_1"), ref.At(100, "qpos_1"));  // before it

  // the session's scenario (push and drag holds in it) run headless by the
  // program gives the live log byte for byte
  const Scenario sc = LoadScenario(out + "/" + kSessionScenario);
  EXPECT_GT(sc.pushes.size(), 1u);
  const std::string again = TestOutDir("viewer", "window_walk_again");
  const auto run =
      RunKubir("run " + out + "/" + kSessionScenario + " --out " + again);
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_EQ(ReadFile(again + "/" + kLog), ReadFile(out + "/" + kLiveLog));
}

TEST(ViewerWindow, CamerasTrackingFreeAndEachOfTheModel) {
  if (!Have("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string out = TestOutDir("viewer", "window_cameras");
  const std::string script = out + ".script";
  // ours (tracking, free), then the model's in its order: scene.xml's side
  // and front, kubir.xml's track, left_eye, right_eye; a screenshot of each
  std::ofstream f(script);
  f << "0.1 screenshot c0.png\n";
  for (int i = 1; i <= 6; ++i)
    f << "0.1 key c\n0.1 screenshot c" << i << ".png\n";
  f << "0.1 quit\n";
  f.close();
  const auto r = RunCommand(kXvfb + Kubir() + " view stand --out " + out +
                            " --script " + script + Size());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* cam :
       {"camera free", "camera side", "camera front", "camera track",
        "camera left_eye", "camera right_eye"})
    EXPECT_NE(r.out.find(cam), std::string::npos) << cam << "\n" << r.out;
  std::vector<std::vector<std::uint8_t>> shot;
  for (int i = 0; i <= 6; ++i)
    shot.push_back(Pixels(out + "/c" + std::to_string(i) + ".png"));
  // the free camera starts where the tracking one is (only the status
  // line's text differs); every model camera looks from elsewhere
  EXPECT_LT(MiddleChange(shot[0], shot[1]), kMinChange);
  for (int i : {2, 3, 4, 5}) {
    EXPECT_GT(Spread(shot[i]), kMinSpread) << i;
    EXPECT_GT(MiddleChange(shot[0], shot[i]), kMinChange) << i;
    EXPECT_GT(MiddleChange(shot[i], shot[i + 1]), kMinChange) << i;
  }
}

// xdotool drives the real window: the keys and the mouse reach it through
// the X server. `actions`: one xdotool command a line, run 0.4 s apart.
kubir::testing::CommandResult Drive(const std::string& out,
                                    const std::string& target,
                                    const std::string& actions) {
  const std::string sh = out + ".sh", acts = out + ".actions";
  std::ofstream(acts) << actions;
  std::ofstream(sh)
      << "set -e\n"
         "\"$1\" view \"$2\" --out \"$3\" --duration 30 "
         "--width $4 --height $5 &\n"
         "pid=$!\n"
         "w=$(xdotool search --sync --name 'kubir view')\n"
         "xdotool windowfocus --sync \"$w\" || true\n"
         "sleep 1\n"
         "while read -r a; do xdotool $a; sleep 0.4; done < \"$6\"\n"
         "xdotool key Escape\n"
         "wait $pid\n";
  return RunCommand(kXvfb + std::string("bash ") + sh + " " + Kubir() + " " +
                    target + " " + out + " " + std::to_string(kWidth) + " " +
                    std::to_string(kHeight) + " " + acts);
}

TEST(ViewerWindow, XdotoolDrivesTheLiveWindowAndTheReplay) {
  if (!Have("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  if (!Have("xdotool")) GTEST_SKIP() << "xdotool is not installed";
  const std::string out = TestOutDir("viewer", "window_xdotool");
  // live: a push key, a screenshot, a recording; a double click on the
  // robot (the track camera keeps the pelvis in the middle; the two clicks
  // 1 ms apart, so a slow frame cannot part them beyond the double click's
  // 0.3 s) and a Ctrl+right drag of what it selected
  const std::string mid =
      std::to_string(kWidth / 2) + " " + std::to_string(kHeight / 2);
  const auto r =
      Drive(out, "stand",
            "key j\nkey p\nkey r\nkey r\n"
            "mousemove " +
                mid +
                "\nclick --repeat 2 --delay 1 1\n"
                "keydown ctrl\nmousedown 3\n"
                "mousemove_relative -- 0 30\nmousemove_relative -- 0 30\n"
                "mouseup 3\nkeyup ctrl\n");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("push 20 N s along +y"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("selected "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("live log identical"), std::string::npos) << r.out;
  ASSERT_TRUE(Exists(out + "/screenshot_001.png"));
  EXPECT_GT(Spread(Pixels(out + "/screenshot_001.png")), kMinSpread);
  EXPECT_GT(ReadFile(out + "/record_001.mp4").size(), 0u) << r.out;
  // the push and the drag's holds are in the session's scenario
  EXPECT_GT(LoadScenario(out + "/" + kSessionScenario).pushes.size(), 1u)
      << r.out;

  // the replay of that run: the end, the start, the middle of the bar
  // (a click scrubs), a screenshot of each
  const std::string bar =
      std::to_string(kWidth / 2) + " " + std::to_string(kHeight - 5);
  const auto rp = Drive(out, out,
                        "key space\nkey End\nkey p\nkey Home\nkey p\n"
                        "mousemove " +
                            bar + "\nclick 1\nkey p\n");
  ASSERT_EQ(rp.status, 0) << rp.out;
  for (const char* f :
       {"/screenshot_002.png", "/screenshot_003.png", "/screenshot_004.png"})
    ASSERT_TRUE(Exists(out + f)) << rp.out;
  const auto end = Pixels(out + "/screenshot_002.png");
  const auto start = Pixels(out + "/screenshot_003.png");
  const auto middle = Pixels(out + "/screenshot_004.png");
  EXPECT_GT(Spread(end), kMinSpread);
  EXPECT_NE(end, start);  // the time cursor and the robot differ
  EXPECT_NE(middle, start);
  EXPECT_NE(middle, end);
}

}  // namespace
}  // namespace kubir::viewer
