// Video of a run: kubir run --video (live) and kubir render (log replay).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/renderer.h"
#include "render/replay.h"
#include "render/video_encoder.h"
#include "render/video_settings.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "runner/video_observer.h"
#include "sim/mujoco_handles.h"
#include "sim/process.h"

namespace kubir {
namespace {

constexpr double kDuration = 1.0;  // [s] of the short stand run
constexpr int kWidth = 320, kHeight = 240;
constexpr double kFps = 30;
// 1 s at 30 fps: frames at t = 0, 1/30, ..., 29/30 (last sample 0.995 s)
constexpr int kExpectedFrames = 30;
// ffprobe's duration is frames / fps up to the container's time base [s]
constexpr double kDurationTol = 1e-3;
// a frame with the robot, floor and overlays varies far more than this; a
// blank (one-colour) frame has variance 0 [grey levels^2]
constexpr double kMinPixelVariance = 50;

std::string TempDir() {
  char tmpl[] = "/tmp/kubir_video_test_XXXXXX";
  const char* d = mkdtemp(tmpl);
  EXPECT_NE(d, nullptr);
  return d ? d : "/tmp";
}

std::string Exec(const std::string& cmd) {
  std::string out;
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  return out;
}

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

Scenario StandScenario() {
  Scenario sc = LoadScenario(ResolveScenarioPath("stand"));
  sc.duration = kDuration;
  sc.video.width = kWidth;
  sc.video.height = kHeight;
  sc.video.fps = kFps;
  return sc;
}

render::VideoSettings SmallSettings(const std::string& path) {
  render::VideoSettings s;
  s.path = path;
  s.width = kWidth;
  s.height = kHeight;
  s.fps = kFps;
  return s;
}

double Variance(const std::vector<unsigned char>& rgb) {
  double sum = 0, sum2 = 0;
  for (unsigned char c : rgb) sum += c, sum2 += double(c) * c;
  const double n = static_cast<double>(rgb.size());
  return sum2 / n - (sum / n) * (sum / n);
}

// One live run shared by the tests: video through the factory (as
// `kubir run --video`) and a second VideoObserver kept for its last frame.
class VideoRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(TempDir());
    InstallVideoObserver();
    RunOptions opt;
    opt.out_dir = *dir_ + "/run";
    opt.video_file = *dir_ + "/live.mp4";
    Scenario sc = StandScenario();
    observer_ =
        new VideoObserver(SmallSettings(*dir_ + "/second.mp4"), sc.log_period);
    Runner runner(sc, opt);
    runner.Run(observer_);
  }
  static void TearDownTestSuite() {
    delete observer_;
    Exec("rm -rf '" + *dir_ + "'");
    delete dir_;
  }
  static std::string* dir_;
  static VideoObserver* observer_;
};
std::string* VideoRunTest::dir_ = nullptr;
VideoObserver* VideoRunTest::observer_ = nullptr;

TEST_F(VideoRunTest, VideoHasTheAskedFramesDurationAndSize) {
  ASSERT_FALSE(kubir::FindOnPath("ffprobe").empty()) << "ffprobe needed";
  const std::string out = Exec(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,pix_fmt:format=duration -of json '" +
      *dir_ + "/live.mp4'");
  const nlohmann::json j = nlohmann::json::parse(out);
  const auto& st = j.at("streams").at(0);
  EXPECT_EQ(st.at("width").get<int>(), kWidth);
  EXPECT_EQ(st.at("height").get<int>(), kHeight);
  EXPECT_EQ(st.at("pix_fmt").get<std::string>(), "yuv420p");
  EXPECT_EQ(std::stoi(st.at("nb_read_frames").get<std::string>()),
            kExpectedFrames);
  EXPECT_NEAR(std::stod(j.at("format").at("duration").get<std::string>()),
              kExpectedFrames / kFps, kDurationTol);
}

TEST_F(VideoRunTest, SummaryRecordsTheVideo) {
  std::ifstream f(*dir_ + "/run/summary.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  const auto& v = j.at("video");
  EXPECT_EQ(v.at("frames").get<int>(), kExpectedFrames);
  EXPECT_EQ(v.at("width").get<int>(), kWidth);
  EXPECT_EQ(v.at("height").get<int>(), kHeight);
  EXPECT_EQ(v.at("fps").get<double>(), kFps);
  EXPECT_EQ(v.at("camera").get<std::string>(), "track");
  EXPECT_EQ(v.at("preset").get<std::string>(), "fast");
  EXPECT_EQ(v.at("file").get<std::string>(), *dir_ + "/live.mp4");
  EXPECT_GT(v.at("render_time_s").get<double>(), 0);
}

TEST_F(VideoRunTest, FrameIsNotBlankAndThePelvisIsInView) {
  const std::vector<unsigned char>& px = observer_->last_frame();
  ASSERT_EQ(px.size(), static_cast<size_t>(kWidth) * kHeight * 3);
  EXPECT_GT(Variance(px), kMinPixelVariance);

  // the default camera, on the last frame's state replayed from the log
  const render::RunFolder run = render::ReadRunFolder(*dir_ + "/run");
  const LogTable& log = run.log;
  ModelPtr m = LoadModel(run.model);
  DataPtr d = MakeData(m.get());
  const double* row = log.row(log.rows() - 1);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = row[1 + i];  // after "time"
  ASSERT_EQ(log.columns[1], "qpos_0");
  mj_fwdPosition(m.get(), d.get());
  render::Renderer r(m.get(), kWidth, kHeight);
  r.SetCamera(render::ParseCameraSpec("track"));
  r.Render(d.get());
  const int pelvis = mj_name2id(m.get(), mjOBJ_BODY, "pelvis");
  ASSERT_GE(pelvis, 0);
  for (int b : {pelvis, mj_name2id(m.get(), mjOBJ_BODY, "left_foot"),
                mj_name2id(m.get(), mjOBJ_BODY, "head")}) {
    ASSERT_GE(b, 0);
    double col, rw;
    ASSERT_TRUE(r.Project(d->xpos + 3 * b, &col, &rw));
    EXPECT_GT(col, 0);
    EXPECT_LT(col, kWidth);
    EXPECT_GT(rw, 0);
    EXPECT_LT(rw, kHeight);
  }
}

TEST_F(VideoRunTest, ReplayGivesTheSameFrameAsLive) {
  // the observer's last frame is frame kExpectedFrames - 1; the replay
  // renders only that frame, in a fresh GL context: exactly equal
  std::vector<unsigned char> replay;
  const render::VideoSettings s = SmallSettings("");
  render::RenderRun(*dir_ + "/run", s, kExpectedFrames - 1, &replay);
  const std::vector<unsigned char>& live = observer_->last_frame();
  ASSERT_EQ(replay.size(), live.size());
  size_t differ = 0;
  for (size_t i = 0; i < live.size(); ++i) {
    differ += live[i] != replay[i];
  }
  EXPECT_EQ(differ, 0u) << "bytes differing between live and replay";
}

TEST_F(VideoRunTest, ReplayVideoHasTheSameFrames) {
  render::VideoSettings s = SmallSettings(*dir_ + "/replay.mp4");
  const render::VideoStats st = render::RenderRun(*dir_ + "/run", s);
  EXPECT_EQ(st.frames, kExpectedFrames);
  EXPECT_EQ(st.repeated, 0);
  EXPECT_TRUE(Exists(*dir_ + "/replay.mp4"));
  // and a still
  render::RenderStill(*dir_ + "/run", 0.5, *dir_ + "/still.png", s);
  EXPECT_TRUE(Exists(*dir_ + "/still.png"));
}

TEST(VideoErrorTest, UnwritableOutputIsAClearErrorAndWritesNothing) {
  const std::string dir = TempDir();
  InstallVideoObserver();
  RunOptions opt;
  opt.out_dir = dir + "/run";
  opt.video_file = dir + "/no_such_folder/out.mp4";
  try {
    Runner runner(StandScenario(), opt);
    runner.Run();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("not writable"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(Exists(dir + "/no_such_folder/out.mp4"));
  EXPECT_FALSE(Exists(dir + "/run/summary.json"));
  Exec("rm -rf '" + dir + "'");
}

TEST(VideoErrorTest, MissingFfmpegIsAClearError) {
  const std::string dir = TempDir();
  const std::string old_path = getenv("PATH") ? getenv("PATH") : "";
  setenv("PATH", dir.c_str(), 1);  // a folder without ffmpeg
  InstallVideoObserver();
  RunOptions opt;
  opt.video_file = dir + "/out.mp4";
  std::string msg;
  try {
    Runner runner(StandScenario(), opt);
  } catch (const Error& e) {
    msg = e.what();
  }
  setenv("PATH", old_path.c_str(), 1);
  EXPECT_NE(msg.find("ffmpeg"), std::string::npos) << msg;
  EXPECT_FALSE(Exists(dir + "/out.mp4"));
  Exec("rm -rf '" + dir + "'");
}

TEST(VideoOptionsTest, BadValuesAreClearErrors) {
  int w, h;
  EXPECT_THROW(render::ParseVideoSize("1280x", &w, &h), Error);
  EXPECT_THROW(render::ParseVideoSize("1281x720", &w, &h), Error);
  render::ParseVideoSize("640x480", &w, &h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  EXPECT_THROW(render::ParseCameraSpec("free:1,2"), Error);
  EXPECT_EQ(render::ParseCameraSpec("free:90,-20,3").kind,
            render::CameraSpec::Kind::kFree);
  render::OverlayFlags f;
  EXPECT_THROW(render::DisableOverlays("zmp,bogus", &f), Error);
  render::DisableOverlays("zmp,text", &f);
  EXPECT_FALSE(f.zmp);
  EXPECT_FALSE(f.text);
  EXPECT_TRUE(f.cop);
}

}  // namespace
}  // namespace kubir
