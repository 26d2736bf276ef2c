#include "render/bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "render/overlay.h"
#include "render/video_encoder.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {

namespace {

constexpr double kStepBetweenFrames = 0.005;  // the runner's log period [s]
constexpr int kLimbs = 5;

// overlay values of a plausible stance, so overlay geoms are drawn too
OverlayState BenchOverlay(const mjData* d) {
  OverlayState s;
  s.time = d->time;
  s.zmp[0] = 0.02, s.zmp[1] = 0.0;
  s.cop[0] = 0.03, s.cop[1] = 0.01;
  s.com[0] = 0.0, s.com[1] = 0.0, s.com[2] = 0.6;
  const double poly[4][2] = {
      {-0.1, -0.15}, {0.15, -0.15}, {0.15, 0.15}, {-0.1, 0.15}};
  s.SetSupport(poly, 4);
  const double p[3] = {0.0, 0.1, 0.0}, f[3] = {10, 0, 300};
  const double q[3] = {0.0, -0.1, 0.0}, g[3] = {-10, 0, 300};
  s.AddFootForce(p, f);
  s.AddFootForce(q, g);
  s.SetPhase("double support");
  s.worst_ratio = 0.8;
  s.SetWorstJoint("left_knee");
  return s;
}

}  // namespace

RenderBenchResult BenchmarkRender(const mjModel* m, int width, int height,
                                  Quality quality, int frames,
                                  const std::string& video_path) {
  DataPtr d = MakeData(m);
  if (m->nkey > 0) mj_resetDataKeyframe(m, d.get(), 0);
  mj_forward(m, d.get());
  Renderer r(m, width, height, quality);
  std::unique_ptr<VideoEncoder> enc;
  if (!video_path.empty()) {
    enc = std::make_unique<VideoEncoder>(video_path, width, height, 30.0);
  }
  OverlayState s = BenchOverlay(d.get());
  r.Render(d.get(), &s);  // warm-up: first-frame allocations in the driver

  using Clock = std::chrono::steady_clock;
  Clock::duration spent{};
  const int steps =
      std::max(1, static_cast<int>(kStepBetweenFrames / m->opt.timestep + 0.5));
  for (int k = 0; k < frames; ++k) {
    for (int i = 0; i < steps; ++i) mj_step(m, d.get());
    s.time = d->time;
    const auto t = Clock::now();
    const unsigned char* rgb = r.Render(d.get(), &s);
    if (enc) enc->AddFrame(rgb);
    spent += Clock::now() - t;
  }
  if (enc) {
    const auto t = Clock::now();
    enc->Close();
    spent += Clock::now() - t;
  }
  RenderBenchResult res;
  res.frames = frames;
  res.seconds = std::chrono::duration<double>(spent).count();
  res.fps = res.seconds > 0 ? frames / res.seconds : 0;
  return res;
}

std::string BenchModelXml(int n_capsules) {
  std::string xml = R"(<mujoco model="render_bench">
  <option timestep="0.001"/>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0 0 0" width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.3 0.4 0.5" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.2"/>
  </asset>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true" castshadow="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" material="grid"/>
    <body name="pelvis" pos="0 0 1.2">
      <freejoint name="root"/>
      <geom type="box" size="0.1 0.15 0.08" rgba="0.8 0.3 0.2 1"/>
)";
  const int per_limb = std::max(1, n_capsules / kLimbs);
  const double dirs[kLimbs][3] = {
      {0, 0.1, -1}, {0, -0.1, -1}, {0, 0.6, 0.6}, {0, -0.6, 0.6}, {0, 0, 1}};
  char buf[512];
  for (int l = 0; l < kLimbs; ++l) {
    const int n = l < kLimbs - 1
                      ? per_limb
                      : std::max(1, n_capsules - per_limb * (kLimbs - 1));
    const double len = 0.12;
    for (int i = 0; i < n; ++i) {
      const double* v = dirs[l];  // each segment starts where the last ends
      std::snprintf(buf, sizeof(buf),
                    "<body pos=\"%.3f %.3f %.3f\"><joint type=\"hinge\" "
                    "axis=\"0 1 0\" damping=\"1\"/><geom type=\"capsule\" "
                    "fromto=\"0 0 0 %.3f %.3f %.3f\" size=\"0.03\" "
                    "rgba=\"0.3 0.5 0.8 1\"/>\n",
                    v[0] * len, v[1] * len, v[2] * len, v[0] * len, v[1] * len,
                    v[2] * len);
      xml += buf;
    }
    for (int i = 0; i < n; ++i) xml += "</body>";
    xml += "\n";
  }
  xml += "    </body>\n  </worldbody>\n</mujoco>\n";
  return xml;
}

}  // namespace kubir::render
