// Video options shared by `kubir run` and `kubir render`, and the render
// section of `kubir bench` (src/cli/render_cmd.cc).
#ifndef KUBIR_CLI_RENDER_CMD_H_
#define KUBIR_CLI_RENDER_CMD_H_

#include <CLI/CLI.hpp>
#include <string>

#include "runner/scenario.h"
#include "runner/video_observer.h"

namespace kubir::cli {

struct VideoCliArgs {
  std::string camera, size, preset, no_overlay, frames;
  double fps = 0;
};

// --camera, --fps, --size, --preset, --no-overlay, --frames
void AddVideoCliOptions(CLI::App* cmd, VideoCliArgs* a);
// Checked overrides (throws kubir::Error on a bad value).
VideoOverrides ToOverrides(const VideoCliArgs& a);
// Creates --frames DIR (one level) if needed.
void MakeFramesDir(const std::string& dir);

// `kubir bench`: render fps at 640x480 and 1280x720 per preset, and the
// speed of `kubir run --video` (fast, 1280x720, 30 fps) over duration
// simulated seconds as a multiple of real time.
void BenchRender(const Scenario& sc, double duration);

}  // namespace kubir::cli

#endif  // KUBIR_CLI_RENDER_CMD_H_
