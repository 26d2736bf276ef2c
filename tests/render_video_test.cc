// Video and PNG output through ffmpeg: frame count, duration and size of an
// encoded video, PNG stills, and clear errors for bad output paths.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "render/video_encoder.h"
#include "render_test_models.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kFps = 30;

// runs a shell command and returns its stdout
std::string Capture(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[256];
  while (std::fgets(buf, sizeof(buf), p)) out += buf;
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) {
    out.pop_back();
  }
  return out;
}

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

// a fresh folder under /tmp per test
class RenderVideoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    char tmpl[] = "/tmp/kubir_render_test_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    m_ = LoadModelFromString(testing::kBoxXml, "render_box");
    d_ = MakeData(m_.get());
    mj_forward(m_.get(), d_.get());
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }

  // renders n frames of the box falling onto the floor
  void Encode(VideoEncoder* enc, int n) {
    Renderer r(m_.get(), kWidth, kHeight);
    const int steps_per_frame =
        static_cast<int>(1.0 / (kFps * m_->opt.timestep) + 0.5);
    for (int k = 0; k < n; ++k) {
      for (int s = 0; s < steps_per_frame; ++s) mj_step(m_.get(), d_.get());
      enc->AddFrame(r.Render(d_.get()));
    }
  }

  std::string dir_;
  ModelPtr m_;
  DataPtr d_;
};

TEST_F(RenderVideoTest, OneSecondVideoHasRightFramesDurationAndSize) {
  const std::string out = dir_ + "/run.mp4";
  VideoEncoder enc(out, kWidth, kHeight, kFps);
  Encode(&enc, kFps);
  // not complete (no file under the final name) until Close succeeds
  EXPECT_FALSE(Exists(out));
  enc.Close();
  ASSERT_TRUE(Exists(out));
  EXPECT_FALSE(Exists(dir_ + "/.run.mp4.partial.mp4"));
  EXPECT_EQ(enc.frames(), kFps);

  const std::string probe = Capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,r_frame_rate,nb_read_frames -of csv=p=0 '" +
      out + "'");
  EXPECT_EQ(probe, "320,240,30/1,30");
  // duration: 30 frames at 30 fps
  const std::string duration = Capture(
      "ffprobe -v error -select_streams v:0 -show_entries stream=duration "
      "-of csv=p=0 '" +
      out + "'");
  EXPECT_NEAR(std::atof(duration.c_str()), 1.0, 1.0 / kFps);
}

TEST_F(RenderVideoTest, PngFramesFolder) {
  VideoEncoder enc(dir_, kWidth, kHeight, kFps, VideoFormat::kPngFrames);
  Encode(&enc, 3);
  enc.Close();
  EXPECT_TRUE(Exists(dir_ + "/frame_000000.png"));
  EXPECT_TRUE(Exists(dir_ + "/frame_000002.png"));
  EXPECT_FALSE(Exists(dir_ + "/frame_000003.png"));
}

TEST_F(RenderVideoTest, PngStillIsReadableByFfprobe) {
  Renderer r(m_.get(), kWidth, kHeight);
  const std::string out = dir_ + "/still.png";
  WritePng(out, r.Render(d_.get()), kWidth, kHeight);
  ASSERT_TRUE(Exists(out));
  EXPECT_EQ(Capture("ffprobe -v error -select_streams v:0 -show_entries "
                    "stream=codec_name,width,height -of csv=p=0 '" +
                    out + "'"),
            "png,320,240");
}

TEST_F(RenderVideoTest, MissingFolderIsAnError) {
  const std::string out = dir_ + "/no/such/folder/run.mp4";
  try {
    VideoEncoder enc(out, kWidth, kHeight, kFps);
    FAIL() << "no error for " << out;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not writable"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(WritePng(dir_ + "/no/x.png", nullptr, 4, 4), Error);
}

TEST_F(RenderVideoTest, ReadOnlyFolderIsAnError) {
  if (geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const std::string ro = dir_ + "/ro";
  ASSERT_EQ(mkdir(ro.c_str(), 0555), 0);
  EXPECT_THROW(VideoEncoder(ro + "/run.mp4", kWidth, kHeight, kFps), Error);
}

TEST_F(RenderVideoTest, PathUnderAFileIsAnError) {
  // unwritable even for root: the "folder" is a regular file
  const std::string file = dir_ + "/file.txt";
  std::FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
  EXPECT_THROW(VideoEncoder(file + "/run.mp4", kWidth, kHeight, kFps), Error);
  EXPECT_THROW(WritePng(file + "/still.png", nullptr, 4, 4), Error);
}

TEST_F(RenderVideoTest, BadSizeOrExtensionIsAnError) {
  EXPECT_THROW(VideoEncoder(dir_ + "/odd.mp4", 321, 240, kFps), Error);
  EXPECT_THROW(VideoEncoder(dir_ + "/run.avi", kWidth, kHeight, kFps), Error);
  EXPECT_THROW(VideoEncoder(dir_ + "/run.mp4", kWidth, kHeight, 0), Error);
}

TEST_F(RenderVideoTest, FfmpegNotOnPathIsAnError) {
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent", 1);
  try {
    VideoEncoder enc(dir_ + "/run.mp4", kWidth, kHeight, kFps);
    ADD_FAILURE() << "no error without ffmpeg";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos);
  }
  setenv("PATH", saved.c_str(), 1);
}

TEST_F(RenderVideoTest, AbandonedVideoLeavesNoFile) {
  const std::string out = dir_ + "/run.mp4";
  {
    VideoEncoder enc(out, kWidth, kHeight, kFps);
    Encode(&enc, 5);
    // destroyed without Close(), as when a run throws
  }
  EXPECT_FALSE(Exists(out));
  EXPECT_FALSE(Exists(dir_ + "/.run.mp4.partial.mp4"));
}

TEST_F(RenderVideoTest, EmptyVideoIsAnErrorAndLeavesNoFile) {
  const std::string out = dir_ + "/run.mp4";
  VideoEncoder enc(out, kWidth, kHeight, kFps);
  try {
    enc.Close();
    ADD_FAILURE() << "no error for an empty video";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no frames"), std::string::npos);
  }
  EXPECT_FALSE(Exists(out));
}

}  // namespace
}  // namespace kubir::render
