// Rendering speed measurement for `kubir bench` (never used in tests'
// assertions: timings depend on the machine).
#ifndef KUBIR_RENDER_BENCH_H_
#define KUBIR_RENDER_BENCH_H_

#include <mujoco/mujoco.h>

#include <string>

#include "render/renderer.h"

namespace kubir::render {

struct RenderBenchResult {
  int frames = 0;
  double seconds = 0;  // wall time spent in Render (and encoding)
  double fps = 0;      // frames / seconds
};

// Renders `frames` frames of m (from keyframe 0 if any, else qpos0,
// stepping 5 ms between frames outside the timing) at width x height with
// the track camera and all overlays. If video_path is not empty the frames
// are also encoded there (then the timing includes the encoder's queue).
RenderBenchResult BenchmarkRender(const mjModel* m, int width, int height,
                                  Quality quality, int frames,
                                  const std::string& video_path = "");

// A moderately complex test model: a floor, a light and a free "pelvis"
// with five hinged limbs of capsules, n_capsules in all.
std::string BenchModelXml(int n_capsules = 30);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_BENCH_H_
