// Offscreen renderer: frames are not blank, show the known geom where the
// camera projects it, are deterministic, and reject unknown cameras.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "render_test_models.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
// a uniform (blank) frame has variance 0; a floor, sky and a box give
// thousands; 50 (std 7 grey levels) separates the two with a wide margin
constexpr double kMinPixelVariance = 50.0;
// shading scales a face's colour but keeps its chromaticity r:g:b; a box
// pixel's chromaticity is within this of the box rgba's (grey floor: 0.5 off)
constexpr double kChromaTolerance = 0.1;
// darker pixels carry too little colour to classify (shadowed edges)
constexpr int kMinBrightness = 40;
// the box covers ~ 1100 px of a 320x240 frame from the track camera
constexpr int kMinBoxPixels = 600;
// side / front views at 3 m show one 0.2 m face (~ 90 px): "visible at all"
constexpr int kMinVisiblePixels = 40;
// projected box centre vs centroid of its pixels (perspective and shading
// shift the centroid a little) [px]
constexpr double kCentroidTolerance = 12.0;

class RenderRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    m_ = LoadModelFromString(testing::kBoxXml, "render_box");
    d_ = MakeData(m_.get());
    mj_forward(m_.get(), d_.get());
  }
  void TearDown() override { EXPECT_TRUE(MujocoWarnings().empty()); }

  ModelPtr m_;
  DataPtr d_;
};

// KUBIR_RENDER_DUMP=dir writes each checked frame as dir/<name>.ppm
void MaybeDump(const char* name, const unsigned char* rgb, int w, int h) {
  const char* dir = std::getenv("KUBIR_RENDER_DUMP");
  if (!dir) return;
  std::string path = std::string(dir) + "/" + name + ".ppm";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P6 %d %d 255\n", w, h);
  std::fwrite(rgb, 1, static_cast<size_t>(w) * h * 3, f);
  std::fclose(f);
}

double Variance(const unsigned char* rgb, int n) {
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    sum += rgb[i];
    sum2 += static_cast<double>(rgb[i]) * rgb[i];
  }
  const double mean = sum / n;
  return sum2 / n - mean * mean;
}

constexpr float kBoxRgba[3] = {0.9f, 0.1f, 0.1f};  // as in kBoxXml

// box pixels: chromaticity near the box rgba's
bool IsBoxColour(const unsigned char* p) {
  const int sum = p[0] + p[1] + p[2];
  if (sum < kMinBrightness) return false;
  const float rgba_sum = kBoxRgba[0] + kBoxRgba[1] + kBoxRgba[2];
  for (int k = 0; k < 3; ++k) {
    const double c = static_cast<double>(p[k]) / sum;
    if (std::abs(c - kBoxRgba[k] / rgba_sum) > kChromaTolerance) return false;
  }
  return true;
}

struct Blob {
  int count = 0;
  double col = 0, row = 0;
};

Blob FindBox(const unsigned char* rgb, int w, int h) {
  Blob b;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (IsBoxColour(rgb + 3 * (y * w + x))) {
        ++b.count;
        b.col += x + 0.5;
        b.row += y + 0.5;
      }
    }
  }
  if (b.count) {
    b.col /= b.count;
    b.row /= b.count;
  }
  return b;
}

TEST_F(RenderRendererTest, FrameIsNotBlank) {
  Renderer r(m_.get(), kWidth, kHeight);
  const unsigned char* rgb = r.Render(d_.get());
  EXPECT_GT(Variance(rgb, kWidth * kHeight * 3), kMinPixelVariance);
}

TEST_F(RenderRendererTest, KnownColourGeomIsVisibleWhereProjected) {
  for (Quality q : {Quality::kFast, Quality::kPretty}) {
    SCOPED_TRACE(QualityName(q));
    Renderer r(m_.get(), kWidth, kHeight, q);
    const unsigned char* rgb = r.Render(d_.get());
    MaybeDump(QualityName(q), rgb, kWidth, kHeight);
    Blob b = FindBox(rgb, kWidth, kHeight);
    EXPECT_GT(b.count, kMinBoxPixels);

    // the body's position projects inside the frame, onto its pixels
    const int body = mj_name2id(m_.get(), mjOBJ_BODY, "pelvis");
    double col = -1, row = -1;
    ASSERT_TRUE(r.Project(d_->xpos + 3 * body, &col, &row));
    EXPECT_GE(col, 0);
    EXPECT_LT(col, kWidth);
    EXPECT_GE(row, 0);
    EXPECT_LT(row, kHeight);
    EXPECT_NEAR(col, b.col, kCentroidTolerance);
    EXPECT_NEAR(row, b.row, kCentroidTolerance);
  }
}

TEST_F(RenderRendererTest, SameDataGivesIdenticalPixels) {
  Renderer r(m_.get(), kWidth, kHeight);
  OverlayState s;
  s.com[0] = 0.0, s.com[1] = 0.0, s.com[2] = 0.5;
  s.zmp[0] = 0.05, s.zmp[1] = 0.0;
  s.time = 1.25;
  s.SetPhase("double support");
  r.Render(d_.get(), &s);
  const std::vector<unsigned char> first = r.pixels();
  const unsigned char* again = r.Render(d_.get(), &s);
  EXPECT_EQ(0, std::memcmp(first.data(), again, first.size()));
}

TEST_F(RenderRendererTest, TwoRenderersGiveIdenticalPixels) {
  Renderer a(m_.get(), kWidth, kHeight);
  Renderer b(m_.get(), kWidth, kHeight);
  a.Render(d_.get());
  const std::vector<unsigned char> pa = a.pixels();
  const unsigned char* pb = b.Render(d_.get());
  EXPECT_EQ(0, std::memcmp(pa.data(), pb, pa.size()));
}

TEST_F(RenderRendererTest, RowsAreTopFirst) {
  // the default track camera looks down at the floor: the bottom rows are
  // floor (grey), the top rows are sky (the fast preset draws no skybox)
  Renderer r(m_.get(), kWidth, kHeight);
  const unsigned char* rgb = r.Render(d_.get());
  const unsigned char* bottom = rgb + 3 * ((kHeight - 1) * kWidth + kWidth / 2);
  const unsigned char* top = rgb + 3 * (kWidth / 2);
  EXPECT_NE(std::memcmp(bottom, top, 3), 0);
  // the floor is neutral grey
  EXPECT_NEAR(bottom[0], bottom[1], 8);
  EXPECT_GT(bottom[0], 20);
}

TEST_F(RenderRendererTest, ModelCamerasByName) {
  Renderer r(m_.get(), kWidth, kHeight);
  for (const char* name : {"left_eye", "right_eye", "side", "front", "track"}) {
    SCOPED_TRACE(name);
    r.SetCamera(CameraSpec::FromName(name));
    const unsigned char* rgb = r.Render(d_.get());
    MaybeDump(name, rgb, kWidth, kHeight);
    Blob b = FindBox(rgb, kWidth, kHeight);
    EXPECT_GT(b.count, kMinVisiblePixels);
  }
}

TEST_F(RenderRendererTest, UnknownCameraNamesTheValidOnes) {
  Renderer r(m_.get(), kWidth, kHeight);
  try {
    r.SetCamera(CameraSpec::FromName("nose"));
    FAIL() << "no error for an unknown camera";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'nose'"), std::string::npos) << msg;
    for (const char* n : {"track", "side", "front", "left_eye", "right_eye"}) {
      EXPECT_NE(msg.find(n), std::string::npos) << msg;
    }
  }
}

TEST_F(RenderRendererTest, EnlargesSmallOffscreenBuffer) {
  // the model declares 320x240; 640x480 must still work
  Renderer r(m_.get(), 640, 480);
  Blob b = FindBox(r.Render(d_.get()), 640, 480);
  EXPECT_GT(b.count, 4 * kMinBoxPixels);
}

TEST_F(RenderRendererTest, UnknownQualityIsAnError) {
  EXPECT_THROW(ParseQuality("ultra"), Error);
  EXPECT_EQ(ParseQuality("pretty"), Quality::kPretty);
}

}  // namespace
}  // namespace kubir::render
