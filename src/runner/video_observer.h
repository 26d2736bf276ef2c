// Video of a run while it runs: a RunObserver that hands every log sample
// to the renderer (render/frame_sink.h), registered with
// SetVideoObserverFactory. The frames are those of a replay of the finished
// run's log.csv (render/replay.h).
#ifndef KUBIR_RUNNER_VIDEO_OBSERVER_H_
#define KUBIR_RUNNER_VIDEO_OBSERVER_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "render/frame_sink.h"
#include "render/video_settings.h"
#include "runner/runner.h"
#include "runner/scenario.h"

namespace kubir {

// Command-line / scenario values that override a scenario's outputs.video;
// a zero / empty field keeps the scenario's value.
struct VideoOverrides {
  int width = 0, height = 0;
  double fps = 0;
  std::string camera;
  std::string preset;       // "fast" / "pretty"
  std::string no_overlay;   // comma-separated overlay names, or "all"
  bool png_frames = false;  // the video path is a folder of PNG frames
};

// Settings for a run: the scenario's outputs.video, file, then overrides.
render::VideoSettings MakeVideoSettings(const VideoOptions &scenario_video,
                                        const std::string &file,
                                        const VideoOverrides &o);

// Renders a video of a run while it runs.
class VideoObserver : public RunObserver {
 public:
  // Checks the output and starts the encoder (throws kubir::Error: ffmpeg
  // missing, folder not writable...). log_period: warn once if coarser than
  // the frame period.
  VideoObserver(const render::VideoSettings &settings, double log_period);
  ~VideoObserver() override;

  void Begin(const mjModel *m, const mjData *d,
             const std::vector<std::string> &columns,
             const Controller *controller) override;
  void Sample(const mjModel *m, const mjData *d, const double *row,
              const BalanceState &balance, const char *phase) override;
  void Finish(RunSummary *summary) override;

  const render::VideoStats &stats() const { return stats_; }
  // Pixels of the last rendered frame (RGB, top row first).
  const std::vector<unsigned char> &last_frame() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  render::VideoStats stats_;
};

// Registers the factory making VideoObservers for --video / outputs.video.
void InstallVideoObserver(const VideoOverrides &overrides = {});

}  // namespace kubir

#endif  // KUBIR_RUNNER_VIDEO_OBSERVER_H_
