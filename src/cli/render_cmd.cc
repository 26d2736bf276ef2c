// kubir render RUN_DIR: video / PNG frames / a still of a finished run, from
// its log.csv (qpos replay, no re-simulation); the video options of
// `kubir run`; the render section of `kubir bench`.
#include "cli/render_cmd.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cli/registry.h"
#include "render/bench.h"
#include "render/camera.h"
#include "render/render_model.h"
#include "render/replay.h"
#include "render/video_settings.h"
#include "runner/runner.h"
#include "sim/mujoco_handles.h"
#include "sim/temp_files.h"

namespace kubir::cli {

namespace {

constexpr int kBenchFastFrames = 60;       // per size, fast preset
constexpr int kBenchPrettyFrames = 15;     // pretty is several times slower
constexpr double kBenchPrettyVideo = 2.0;  // [s] simulated, pretty video

}  // namespace

void AddVideoCliOptions(CLI::App* cmd, VideoCliArgs* a) {
  cmd->add_option("--camera", a->camera,
                  "track (default), side, front, left_eye, right_eye, any "
                  "model camera, or free:AZIMUTH,ELEVATION,DISTANCE");
  cmd->add_option("--fps", a->fps, "frames per second of sim time (default 30)")
      ->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--size", a->size, "WIDTHxHEIGHT (default 1280x720)");
  cmd->add_option("--preset", a->preset, "fast (default) or pretty");
  cmd->add_option("--no-overlay", a->no_overlay,
                  "overlays to hide, comma-separated: zmp, cop, support, com, "
                  "forces, footsteps, text, all");
  cmd->add_option("--frames", a->frames,
                  "write PNG frames DIR/frame_%06d.png instead of a video");
}

VideoOverrides ToOverrides(const VideoCliArgs& a) {
  VideoOverrides o;
  if (!a.size.empty()) render::ParseVideoSize(a.size, &o.width, &o.height);
  o.fps = a.fps;
  o.camera = a.camera;
  if (!a.preset.empty()) {
    render::ParseQuality(a.preset);
    o.preset = a.preset;
  }
  render::OverlayFlags f;
  render::DisableOverlays(a.no_overlay, &f);  // syntax check now
  o.no_overlay = a.no_overlay;
  if (!a.camera.empty()) render::ParseCameraSpec(a.camera);
  o.png_frames = !a.frames.empty();
  return o;
}

void MakeFramesDir(const std::string& dir) {
  if (mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST) {
    throw Error("--frames '" + dir +
                "': cannot create the folder: " + std::strerror(errno));
  }
}

void BenchRender(const Scenario& sc, double duration) {
  ModelPtr m = LoadModel(sc.model);
  std::printf("render (%s, llvmpipe, LP_NUM_THREADS=%s)\n", sc.model.c_str(),
              std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS")
                                            : "unset (the renderer sets 2+)");
  const int sizes[2][2] = {{640, 480}, {1280, 720}};
  for (render::Quality q : {render::Quality::kFast, render::Quality::kPretty}) {
    for (const auto& sz : sizes) {
      const int n =
          q == render::Quality::kFast ? kBenchFastFrames : kBenchPrettyFrames;
      ModelPtr rm =
          render::RenderModel(m.get(), q);  // what kubir run --video draws
      const render::RenderBenchResult r =
          render::BenchmarkRender(rm.get(), sz[0], sz[1], q, n);
      std::printf("  %-6s %4dx%-4d        %10.1f frames/s\n",
                  render::QualityName(q), sz[0], sz[1], r.fps);
    }
  }

  // the whole `kubir run --video`: simulation, rendering, encoding; the
  // pretty preset on a shorter stretch (several times slower)
  const TempDir dir("kubir_bench_video_", "kubir bench");
  const std::string video = dir.path() + "/bench.mp4";
  for (const char* preset : {"fast", "pretty"}) {
    const bool fast = std::string(preset) == "fast";
    VideoOverrides o;
    o.preset = preset;
    InstallVideoObserver(o);
    RunOptions opt;
    opt.duration = fast ? duration : std::min(duration, kBenchPrettyVideo);
    opt.video_file = video;
    Scenario s = sc;
    s.video.width = 1280, s.video.height = 720, s.video.fps = 30;
    s.video.camera = "track";
    const auto t0 = std::chrono::steady_clock::now();
    RunSummary sum;
    {
      Runner runner(s, opt);
      sum = runner.Run();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
            .count();
    std::remove(video.c_str());
    std::printf(
        "  video %-6s 1280x720 30 fps, %.1f s simulated: %.2fx real time "
        "(simulation + rendering + encoding, %.1f s wall)\n",
        preset, sum.sim_time, wall > 0 ? sum.sim_time / wall : 0.0, wall);
    std::fflush(stdout);
  }
  InstallVideoObserver();
}

namespace {

struct RenderArgs {
  std::string run_dir;
  std::string video;
  std::vector<std::string> png;  // t=SECONDS FILE
  VideoCliArgs v;
};

void Render(const RenderArgs& a) {
  const int outputs = (a.video.empty() ? 0 : 1) + (a.png.empty() ? 0 : 1) +
                      (a.v.frames.empty() ? 0 : 1);
  if (outputs != 1) {
    throw Error(
        "kubir render: give exactly one of --video FILE, --frames DIR, "
        "--png t=SECONDS FILE");
  }
  const VideoOverrides o = ToOverrides(a.v);
  VideoOptions defaults;
  render::VideoSettings s =
      MakeVideoSettings(defaults, a.v.frames.empty() ? a.video : a.v.frames, o);
  s.progress = isatty(fileno(stderr));
  if (!a.png.empty()) {
    std::string t = a.png[0];
    if (t.rfind("t=", 0) == 0) t = t.substr(2);
    char* end = nullptr;
    const double time = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !(time >= 0)) {
      throw Error("--png '" + a.png[0] +
                  "': expected t=SECONDS FILE, e.g. --png t=2.5 still.png");
    }
    render::RenderStill(a.run_dir, time, a.png[1], s);
    std::fprintf(stderr, "kubir render: t = %g s -> %s (%dx%d, %s)\n", time,
                 a.png[1].c_str(), s.width, s.height,
                 render::QualityName(s.quality));
    return;
  }
  if (s.png_frames) MakeFramesDir(s.path);
  const auto t0 = std::chrono::steady_clock::now();
  const render::VideoStats st = render::RenderRun(a.run_dir, s);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  std::fprintf(stderr,
               "kubir render: %d frames (%d rendered), %dx%d at %g fps, "
               "%.2f s of video, camera %s, preset %s, render %.2f s, total "
               "%.2f s (%.2fx real time) -> %s\n",
               st.frames, st.rendered, st.width, st.height, st.fps,
               st.video_duration_s, st.camera.c_str(), st.preset.c_str(),
               st.render_time_s, wall,
               wall > 0 ? st.video_duration_s / wall : 0.0, st.path.c_str());
}

void Register(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand(
      "render",
      "Render a finished run from its log.csv: video, PNG frames or a still");
  cmd->add_option("run_dir", args->run_dir,
                  "run folder (log.csv, summary.json)")
      ->required();
  cmd->add_option("--video", args->video, "MP4 file to write");
  cmd->add_option("--png", args->png, "a still: t=SECONDS FILE.png")
      ->expected(2);
  AddVideoCliOptions(cmd, &args->v);
  cmd->callback([args] { Render(*args); });
}

}  // namespace

}  // namespace kubir::cli

KUBIR_CLI_COMMAND(15, kubir::cli::Register);
