// The terrain's parts as boxes (sim/terrain.h): stairs, slopes, rough tiles
// and platforms at the heights the parts ask for; the merged scene compiles
// from its own folder, and the controller's reading of the compiled geoms
// (sim/terrain_geoms.h) gives the same ground.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/mujoco_handles.h"
#include "sim/terrain.h"
#include "sim/terrain_geoms.h"

namespace kubir {
namespace {

// the slab method and the box arithmetic on metre-sized boxes
constexpr double kGeomTol = 1e-12;
// geoms compiled from %.17g text and a quaternion: float round trips
constexpr double kCompiledTol = 1e-9;

std::vector<TerrainBox> Plain(const std::vector<NamedBox>& named) {
  std::vector<TerrainBox> out;
  for (const NamedBox& n : named) out.push_back(n.box);
  return out;
}

TerrainPart Stairs(bool up, bool down) {
  TerrainPart p;
  p.kind = TerrainKind::kStairs;
  p.start = 1.0;
  p.rise = 0.15;
  p.run = 0.3;
  p.count = 5;
  p.landing = 1.0;
  p.up = up;
  p.down = down;
  return p;
}

TEST(Terrain, StairsUpTreadsAndLanding) {
  const auto boxes = Plain(TerrainBoxes({{Stairs(true, false)}}, 0));
  ASSERT_EQ(boxes.size(), 5u);
  EXPECT_EQ(SurfaceAt(boxes, 0.99, 0).height, 0);
  for (int k = 1; k <= 5; ++k) {
    const double x = 1.0 + (k - 0.5) * 0.3;
    EXPECT_NEAR(SurfaceAt(boxes, x, 0.3).height, 0.15 * k, kGeomTol) << k;
  }
  // the landing: from the last step's front edge for run + landing
  EXPECT_NEAR(SurfaceAt(boxes, 1.0 + 1.2 + 0.3 + 0.99, 0).height, 0.75,
              kGeomTol);
  EXPECT_EQ(SurfaceAt(boxes, 1.0 + 1.5 + 1.01, 0).height, 0);
  // the stair is 2 m wide, centred on y = 0
  EXPECT_EQ(SurfaceAt(boxes, 1.1, 1.01).height, 0);
}

TEST(Terrain, StairsUpThenDownAndDescending) {
  const auto both = Plain(TerrainBoxes({{Stairs(true, true)}}, 0));
  ASSERT_EQ(both.size(), 9u);
  const double after = 1.0 + 1.5 + 1.0;  // the landing's end
  for (int k = 1; k <= 4; ++k) {
    EXPECT_NEAR(SurfaceAt(both, after + (k - 0.5) * 0.3, 0).height,
                0.15 * (5 - k), kGeomTol);
  }
  EXPECT_EQ(SurfaceAt(both, after + 4 * 0.3 + 0.01, 0).height, 0);
  const auto down = Plain(TerrainBoxes({{Stairs(false, false)}}, 0));
  ASSERT_EQ(down.size(), 5u);
  EXPECT_NEAR(SurfaceAt(down, 0.5, 0).height, 0.75, kGeomTol);
  EXPECT_NEAR(SurfaceAt(down, 1.05, 0).height, 0.6, kGeomTol);
  EXPECT_NEAR(SurfaceAt(down, 2.15, 0).height, 0.15, kGeomTol);
  EXPECT_EQ(SurfaceAt(down, 2.21, 0).height, 0);
}

TEST(Terrain, SlopesUpAndDown) {
  TerrainPart p;
  p.kind = TerrainKind::kSlope;
  p.start = 0.5;
  p.length = 2.0;
  p.angle_deg = 15;
  p.landing = 1.0;
  const double t = std::tan(15 * M_PI / 180), h = 2 * t;
  const auto up = Plain(TerrainBoxes({{p}}, 0));
  EXPECT_EQ(SurfaceAt(up, 0.49, 0).height, 0);
  EXPECT_NEAR(SurfaceAt(up, 1.5, 0).height, t, kGeomTol);
  EXPECT_NEAR(SurfaceAt(up, 1.5, 0).normal.x(), -std::sin(15 * M_PI / 180),
              kGeomTol);
  EXPECT_NEAR(SurfaceAt(up, 3.0, 0).height, h, kGeomTol);
  EXPECT_NEAR(SurfaceAt(up, 3.0, 0).normal.z(), 1, kGeomTol);
  p.angle_deg = -15;
  const auto down = Plain(TerrainBoxes({{p}}, 0));
  EXPECT_NEAR(SurfaceAt(down, 0.0, 0).height, h, kGeomTol);
  EXPECT_NEAR(SurfaceAt(down, 2.0, 0).height, 0.5 * t, kGeomTol);
  EXPECT_NEAR(SurfaceAt(down, 2.0, 0).normal.x(), std::sin(15 * M_PI / 180),
              kGeomTol);
  EXPECT_EQ(SurfaceAt(down, 2.51, 0).height, 0);
}

TEST(Terrain, RoughTilesWithinTheBandAndSeeded) {
  TerrainPart p;
  p.kind = TerrainKind::kRough;
  p.start = 0.5;
  p.length = 3.0;
  p.width = 1.0;
  p.tile = 0.25;
  p.height = 0.03;
  p.level = 0.03;
  const auto a = Plain(TerrainBoxes({{p}}, 1));
  ASSERT_EQ(a.size(), 12u * 4u);
  double lo = 1, hi = -1;
  for (double x = 0.51; x < 3.5; x += 0.05) {
    for (double y = -0.49; y < 0.5; y += 0.05) {
      const double z = SurfaceAt(a, x, y).height;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 0.06);
  // the draws spread over the band (48 uniform tiles in 6 cm)
  EXPECT_GT(hi - lo, 0.04);
  // the same seed, the same tiles; another seed, others
  const auto again = Plain(TerrainBoxes({{p}}, 1));
  const auto other = Plain(TerrainBoxes({{p}}, 2));
  int differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].half.z(), again[i].half.z());
    differ += a[i].half.z() != other[i].half.z();
  }
  EXPECT_GT(differ, 40);
}

TEST(Terrain, PlatformAndNames) {
  TerrainPart p;
  p.kind = TerrainKind::kPlatform;
  p.x = 5;  // beyond the stair's landing (3.5 m)
  p.y = 0.5;
  p.size_x = 1;
  p.size_y = 0.4;
  p.height = 0.1;
  const auto named = TerrainBoxes({{p, Stairs(true, false)}}, 0);
  EXPECT_EQ(named[0].name, "terrain_platform0_0");
  EXPECT_EQ(named[1].name, "terrain_stairs1_0");
  const auto boxes = Plain(named);
  EXPECT_NEAR(SurfaceAt(boxes, 5.4, 0.65).height, 0.1, kGeomTol);
  EXPECT_EQ(SurfaceAt(boxes, 5.4, 0.75).height, 0);
}

TEST(Terrain, MergedSceneCompilesAndReadsBackTheSameGround) {
  TerrainPart slope;
  slope.kind = TerrainKind::kSlope;
  slope.start = 3.0;
  slope.length = 1.0;
  slope.angle_deg = 10;
  const Terrain t{{Stairs(true, false), slope}};
  ModelPtr m = LoadModelWithTerrain(DefaultModelPath(), t, 0);
  // the robot (included from scene.xml's folder) and the terrain are there
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "left_foot"), 0);
  const auto built = Plain(TerrainBoxes(t, 0));
  const auto read = TerrainBoxesFromModel(m.get());
  ASSERT_EQ(read.size(), built.size());
  for (double x = -0.5; x < 6; x += 0.037) {
    const SurfacePoint a = SurfaceAt(built, x, 0.2);
    const SurfacePoint b = SurfaceAt(read, x, 0.2);
    EXPECT_NEAR(a.height, b.height, kCompiledTol) << x;
    EXPECT_NEAR((a.normal - b.normal).norm(), 0, kCompiledTol) << x;
  }
  // a scene without a closing tag is refused, naming the file
  try {
    LoadModelWithTerrain("/nonexistent/scene.xml", t, 0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.xml"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace kubir
