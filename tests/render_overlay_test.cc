// Overlays: each marker shows in its colour where its point projects, and
// disappears when its flag is off; overlay state fills without allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "render/overlay.h"
#include "render/overlay_builder.h"
#include "render/renderer.h"
#include "render/video_encoder.h"
#include "render_test_models.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
// a pixel counts as a marker's colour within this chromaticity distance
// (shading scales colour but keeps r:g:b; the grey floor is > 0.4 away)
constexpr double kChromaTolerance = 0.12;
constexpr int kMinBrightness = 60;  // of r+g+b: skip shadowed pixels
// markers are discs of 1.75 / 1 cm radius seen from 1.2 m: tens of pixels
constexpr int kMinMarkerPixels = 15;
constexpr int kSearchRadius = 12;  // around the projected point [px]

class RenderOverlayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    ClearMujocoWarnings();
    m_ = LoadModelFromString(testing::kBoxXml, "render_box");
    d_ = MakeData(m_.get());
    mj_forward(m_.get(), d_.get());
    // looking down at the floor beside the box (box at the origin)
    const double lookat[3] = {0.0, -0.6, 0.0};
    renderer_ = std::make_unique<Renderer>(m_.get(), kWidth, kHeight);
    renderer_->SetCamera(CameraSpec::Free(90, -70, 1.2, lookat));
    s_.zmp[0] = -0.15, s_.zmp[1] = -0.6;
    s_.cop[0] = 0.15, s_.cop[1] = -0.6;
  }
  void TearDown() override { EXPECT_TRUE(MujocoWarnings().empty()); }

  // pixels of colour rgba within kSearchRadius of the projection of (x, y, 0)
  int CountNear(double x, double y, const float rgba[4]) {
    const double p[3] = {x, y, 0};
    double col, row;
    EXPECT_TRUE(renderer_->Project(p, &col, &row));
    const unsigned char* rgb = renderer_->pixels().data();
    const float sum_ref = rgba[0] + rgba[1] + rgba[2];
    int n = 0;
    for (int v = int(row) - kSearchRadius; v <= int(row) + kSearchRadius; ++v) {
      for (int u = int(col) - kSearchRadius; u <= int(col) + kSearchRadius;
           ++u) {
        if (u < 0 || v < 0 || u >= kWidth || v >= kHeight) continue;
        const unsigned char* px = rgb + 3 * (v * kWidth + u);
        const int sum = px[0] + px[1] + px[2];
        if (sum < kMinBrightness) continue;
        bool match = true;
        for (int k = 0; k < 3; ++k) {
          match &= std::abs(double(px[k]) / sum - rgba[k] / sum_ref) <
                   kChromaTolerance;
        }
        n += match;
      }
    }
    return n;
  }

  ModelPtr m_;
  DataPtr d_;
  std::unique_ptr<Renderer> renderer_;
  OverlayState s_;
};

TEST_F(RenderOverlayTest, ZmpAndCopMarkersShowInTheirColours) {
  renderer_->Render(d_.get(), &s_);
  const OverlayStyle& st = renderer_->overlay_style();
  EXPECT_GT(CountNear(s_.zmp[0], s_.zmp[1], st.zmp_rgba), kMinMarkerPixels);
  EXPECT_GT(CountNear(s_.cop[0], s_.cop[1], st.cop_rgba), kMinMarkerPixels);
  // and not swapped
  EXPECT_EQ(CountNear(s_.zmp[0], s_.zmp[1], st.cop_rgba), 0);
  EXPECT_EQ(CountNear(s_.cop[0], s_.cop[1], st.zmp_rgba), 0);
  EXPECT_EQ(renderer_->dropped_geoms(), 0);
}

TEST_F(RenderOverlayTest, FlagsSwitchMarkersOff) {
  OverlayFlags flags;
  flags.zmp = false;
  renderer_->SetOverlayFlags(flags);
  renderer_->Render(d_.get(), &s_);
  const OverlayStyle& st = renderer_->overlay_style();
  EXPECT_EQ(CountNear(s_.zmp[0], s_.zmp[1], st.zmp_rgba), 0);
  EXPECT_GT(CountNear(s_.cop[0], s_.cop[1], st.cop_rgba), kMinMarkerPixels);
}

TEST_F(RenderOverlayTest, NonFiniteMarkerIsHidden) {
  s_.zmp[0] = NAN;
  renderer_->Render(d_.get(), &s_);
  EXPECT_EQ(CountNear(-0.15, -0.6, renderer_->overlay_style().zmp_rgba), 0);
}

TEST_F(RenderOverlayTest, SupportPolygonComAndForcesAddGeoms) {
  // every overlay drawn: the frame differs from one without overlays
  const double poly[4][2] = {
      {-0.2, -0.8}, {0.2, -0.8}, {0.2, -0.4}, {-0.2, -0.4}};
  s_.SetSupport(poly, 4);
  s_.com[0] = 0, s_.com[1] = -0.6, s_.com[2] = 0.3;
  const double p[3] = {0.1, -0.6, 0}, f[3] = {0, 0, 200};
  s_.AddFootForce(p, f);
  s_.time = 0.5;
  s_.SetPhase("left support");
  s_.worst_ratio = 0.75;
  s_.SetWorstJoint("left_knee");
  renderer_->Render(d_.get(), &s_);
  const std::vector<unsigned char> with = renderer_->pixels();
  // KUBIR_RENDER_DUMP=dir keeps the frame for a look
  if (const char* dir = std::getenv("KUBIR_RENDER_DUMP")) {
    WritePng(std::string(dir) + "/overlays.png", with.data(), kWidth, kHeight);
  }
  renderer_->SetOverlayFlags(OverlayFlags::None());
  renderer_->Render(d_.get(), &s_);
  EXPECT_NE(0,
            std::memcmp(with.data(), renderer_->pixels().data(), with.size()));
  // the support polygon edge (0, -0.8) is drawn in its colour
  renderer_->SetOverlayFlags(OverlayFlags());
  renderer_->Render(d_.get(), &s_);
  EXPECT_GT(CountNear(0.0, -0.8, renderer_->overlay_style().support_rgba),
            kMinMarkerPixels);
}

// on terrain the ground markers lie on the box under them, elsewhere on the
// plane: a ZMP over a 0.3 m platform, a CoP beside it
TEST_F(RenderOverlayTest, GroundMarkersLieOnTheTerrainUnderThem) {
  // a disc's centre is within its lift (<= 4 mm) above the ground [m]
  constexpr double kLiftTol = 0.005;
  OverlayStyle style;
  TerrainBox box;
  box.center = Eigen::Vector3d(-0.15, -0.6, 0.1);
  box.half = Eigen::Vector3d(0.1, 0.1, 0.2);  // top at 0.3 m
  style.terrain.push_back(box);
  OverlayFlags flags = OverlayFlags::None();
  flags.zmp = flags.cop = true;
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(m_.get(), &scn, MaxOverlayGeoms());
  ASSERT_EQ(AddOverlayGeoms(s_, flags, style, &scn), 0);
  ASSERT_EQ(scn.ngeom, 2);
  EXPECT_NEAR(scn.geoms[0].pos[2], 0.3, kLiftTol);  // ZMP, on the box
  EXPECT_GT(scn.geoms[0].pos[2], 0.3);
  EXPECT_NEAR(scn.geoms[1].pos[2], 0.0, kLiftTol);  // CoP, on the floor
  EXPECT_GT(scn.geoms[1].pos[2], 0.0);
  mjv_freeScene(&scn);
}

TEST(RenderOverlayStateTest, CopiesAreTruncatedAndBounded) {
  OverlayState s;
  s.SetPhase("a very long gait phase name that does not fit the buffer");
  EXPECT_EQ(std::strlen(s.phase), size_t(kOverlayTextSize - 1));
  double many[kMaxSupportVertices + 5][2] = {};
  s.SetSupport(many, kMaxSupportVertices + 5);
  EXPECT_EQ(s.support_count, kMaxSupportVertices);
  const double p[3] = {0, 0, 0};
  for (int i = 0; i < 5; ++i) s.AddFootForce(p, p);
  EXPECT_EQ(s.force_count, kMaxFootForces);
}

TEST(RenderOverlayStateTest, TextShowsTimePhaseAndWorstJoint) {
  OverlayState s;
  s.time = 1.5;
  s.SetPhase("double support");
  s.worst_ratio = 0.82;
  s.SetWorstJoint("right_knee");
  char labels[256], values[256];
  FormatOverlayText(s, labels, values, sizeof(values));
  EXPECT_STREQ(values, "1.500 s\ndouble support\n82 % rated (right_knee)");
  EXPECT_STREQ(labels, "time\nphase\nworst torque");
}

// two feet with box soles (the walk model's: centre 4 cm ahead of the
// ankle, 0.13 x 0.08 half size)
constexpr const char* kFeetXml = R"(
<mujoco model="feet">
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="left_foot" pos="0 0.1 0.1">
      <geom name="left_sole" type="box" pos="0.04 0 -0.08" size="0.13 0.08 0.02"/>
    </body>
    <body name="right_foot" pos="0 -0.1 0.1">
      <geom name="right_sole" type="box" pos="0.04 0 -0.08" size="0.13 0.08 0.02"/>
    </body>
  </worldbody>
</mujoco>)";

// the log columns the builder requires, then the walk's footstep signals
std::vector<std::string> BalanceColumns() {
  return {"time",         "zmp_x",   "zmp_y",         "cop_x",
          "cop_y",        "com_x",   "com_y",         "com_z",
          "left_contact", "left_fz", "right_contact", "right_fz"};
}

// the builder reads the published footsteps (sig_step<i>_*) into planned
// feet, the overlay draws each as a sole-sized outline (4 edges) on the
// ground; a log without them, or a step side of 0, draws none
TEST(RenderOverlayBuilderTest, FootstepSignalsDrawSoleOutlines) {
  // the sole box centre from the sole point, the edges' ends at the
  // ground plus their lift (<= 5 mm) [m]
  constexpr double kTol = 1e-9;
  constexpr double kFloatTol = 1e-6;  // mjvGeom holds floats
  constexpr double kLiftTol = 0.006;
  InstallMujocoHandlers();
  ModelPtr m = LoadModelFromString(kFeetXml, "feet");
  DataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  std::vector<std::string> cols = BalanceColumns();
  const std::vector<double> base(cols.size(), 0.0);
  const double plan[3][4] = {
      {-1, 0.2, -0.1, 0.0}, {1, 0.4, 0.1, M_PI / 2}, {0, 0.6, -0.1, 0}};
  std::vector<double> row = base;
  for (int i = 0; i < 3; ++i) {
    for (const char* f : {"side", "x", "y", "yaw"}) {
      cols.push_back("sig_step" + std::to_string(i) + "_" + f);
    }
    row.insert(row.end(), plan[i], plan[i] + 4);
  }
  OverlayFlags flags = OverlayFlags::None();
  flags.footsteps = true;
  OverlayStyle style;
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(m.get(), &scn, MaxOverlayGeoms());

  OverlayState s;
  OverlayBuilder(m.get(), cols).Fill(m.get(), d.get(), row.data(), "", &s);
  ASSERT_EQ(s.step_count, 2);  // the third has no side: no such step
  EXPECT_FALSE(s.steps[0].left);
  EXPECT_TRUE(s.steps[1].left);
  EXPECT_NEAR(s.steps[0].x, 0.24, kTol);  // 4 cm ahead along +x
  EXPECT_NEAR(s.steps[0].y, -0.1, kTol);
  EXPECT_NEAR(s.steps[1].x, 0.4, kTol);  // ahead along +y at 90 deg
  EXPECT_NEAR(s.steps[1].y, 0.14, kTol);
  EXPECT_NEAR(s.sole_half[0], 0.13, kTol);
  EXPECT_NEAR(s.sole_half[1], 0.08, kTol);
  ASSERT_EQ(AddOverlayGeoms(s, flags, style, &scn), 0);
  ASSERT_EQ(scn.ngeom, 8);
  for (int g = 0; g < scn.ngeom; ++g) {
    EXPECT_NEAR(scn.geoms[g].pos[2], 0.0, kLiftTol);
    EXPECT_GT(scn.geoms[g].pos[2], 0.0);
  }
  // the next step brighter than the later one (right pink, left cyan)
  EXPECT_FLOAT_EQ(scn.geoms[0].rgba[0], style.step_right_rgba[0]);
  EXPECT_FLOAT_EQ(scn.geoms[4].rgba[1],
                  style.step_dim * style.step_left_rgba[1]);
  // the first outline spans the sole around (0.24, -0.1)
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (int g = 0; g < 4; ++g) {
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], double(scn.geoms[g].pos[k]));
      hi[k] = std::max(hi[k], double(scn.geoms[g].pos[k]));
    }
  }
  EXPECT_NEAR(lo[0], 0.24 - 0.13, kFloatTol);
  EXPECT_NEAR(hi[0], 0.24 + 0.13, kFloatTol);
  EXPECT_NEAR(lo[1], -0.1 - 0.08, kFloatTol);
  EXPECT_NEAR(hi[1], -0.1 + 0.08, kFloatTol);
  // flag off: none
  scn.ngeom = 0;
  ASSERT_EQ(AddOverlayGeoms(s, OverlayFlags::None(), style, &scn), 0);
  EXPECT_EQ(scn.ngeom, 0);

  // a log without the signals: no planned feet, no outline
  OverlayState none;
  OverlayBuilder(m.get(), BalanceColumns())
      .Fill(m.get(), d.get(), base.data(), "", &none);
  EXPECT_EQ(none.step_count, 0);
  scn.ngeom = 0;
  ASSERT_EQ(AddOverlayGeoms(none, flags, style, &scn), 0);
  EXPECT_EQ(scn.ngeom, 0);
  mjv_freeScene(&scn);
}

}  // namespace
}  // namespace kubir::render
