// Render speed, printed only (no timing assertions). Run by hand:
//   render_bench_test --gtest_also_run_disabled_tests
#include <gtest/gtest.h>

#include <cstdio>

#include "render/bench.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {
namespace {

constexpr int kFrames = 60;

TEST(RenderBench, BenchModelCompilesAndRenders) {
  InstallMujocoHandlers();
  ModelPtr m = LoadModelFromString(BenchModelXml(30), "bench");
  EXPECT_EQ(m->ngeom, 32);  // floor, pelvis box, 30 capsules
  RenderBenchResult r = BenchmarkRender(m.get(), 64, 48, Quality::kFast, 2);
  EXPECT_EQ(r.frames, 2);
}

TEST(RenderBench, DISABLED_PrintFps) {
  InstallMujocoHandlers();
  ModelPtr m = LoadModelFromString(BenchModelXml(30), "bench");
  const int sizes[][2] = {{640, 480}, {1280, 720}};
  for (Quality q : {Quality::kFast, Quality::kPretty}) {
    for (const auto& wh : sizes) {
      RenderBenchResult r = BenchmarkRender(m.get(), wh[0], wh[1], q, kFrames);
      RenderBenchResult v = BenchmarkRender(m.get(), wh[0], wh[1], q, kFrames,
                                            "/tmp/kubir_bench.mp4");
      std::printf("%-6s %4dx%-4d render %6.1f frames/s, render+encode %6.1f\n",
                  QualityName(q), wh[0], wh[1], r.fps, v.fps);
    }
  }
  std::remove("/tmp/kubir_bench.mp4");
}

}  // namespace
}  // namespace kubir::render
