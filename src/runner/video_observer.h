// Video of a run: rendering while simulating (a RunObserver registered with
// SetVideoObserverFactory) and rendering an existing run from its log.csv
// (qpos replay, no re-simulation). Both build the overlays from the same
// logged values with the same code, so they give the same frames.
#ifndef KUBIR_RUNNER_VIDEO_OBSERVER_H_
#define KUBIR_RUNNER_VIDEO_OBSERVER_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/overlay.h"
#include "render/renderer.h"
#include "render/video_encoder.h"
#include "runner/runner.h"
#include "runner/scenario.h"

namespace kubir {

// Everything that decides the frames and the output.
struct VideoSettings {
  std::string path;         // MP4 file, or the folder for PNG frames
  bool png_frames = false;  // --frames DIR: path/frame_%06d.png
  int width = 1280, height = 720;
  double fps = 30;
  std::string camera = "track";  // a name ParseCameraSpec accepts
  render::Quality quality = render::Quality::kFast;
  render::OverlayFlags overlays;  // all on by default
  bool progress = false;          // progress bar on stderr (replay only;
                                  // the runner draws its own)
};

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

// "track", "side", "front", "left_eye", "right_eye" (any model camera), or a
// free camera "free:AZIMUTH,ELEVATION,DISTANCE" [deg, deg, m] looking at the
// pelvis's start position. Throws kubir::Error on bad syntax.
render::CameraSpec ParseCameraSpec(const std::string& name);
// "WxH" with even W, H in 16..4096; throws kubir::Error otherwise.
void ParseVideoSize(const std::string& text, int* width, int* height);
// Switches off the named overlays: zmp, cop, support, com, forces, text, all.
void DisableOverlays(const std::string& names, render::OverlayFlags* flags);
// Settings for a run: the scenario's outputs.video, file, then overrides.
VideoSettings MakeVideoSettings(const VideoOptions& scenario_video,
                                const std::string& file,
                                const VideoOverrides& o);

// Fills an OverlayState from a log row (columns as named in the log) and
// the kinematics of that row's state (xpos / geom_xpos current). Used live
// and in replay, so both draw the same overlays.
class OverlayBuilder {
 public:
  // Throws kubir::Error if a balance column is missing.
  OverlayBuilder(const mjModel* m, const std::vector<std::string>& columns);
  void Fill(const mjModel* m, const mjData* d, const double* row,
            const char* phase, render::OverlayState* out) const;

 private:
  int time_ = -1, zmp_ = -1, cop_ = -1, com_ = -1;
  int contact_[2] = {-1, -1}, fz_[2] = {-1, -1};
  int sole_geom_[2] = {-1, -1};
  // worst rated ratio: per actuator, column and divisor (ratio = |v| / div)
  struct Ratio {
    std::string name;
    int column;
    double divisor;
  };
  std::vector<Ratio> ratios_;
};

// Timing and size of a finished video (also written to summary.json).
struct VideoStats {
  std::string path;
  int frames = 0;    // frames written (repeats included)
  int rendered = 0;  // frames rendered (repeats not rendered again)
  int repeated = 0;  // frames that repeat the previous sample
  int width = 0, height = 0;
  double fps = 0;
  std::string camera, preset;
  double render_time_s = 0;  // wall time in Render (GL + read-back)
  double encode_wait_s = 0;  // wall time blocked on the encoder's queue/close
  double video_duration_s = 0;
  std::string JsonText() const;
};

// Renders a video of a run while it runs.
class VideoObserver : public RunObserver {
 public:
  // Checks the output and starts the encoder (throws kubir::Error: ffmpeg
  // missing, folder not writable...). log_period: warn once if coarser than
  // the frame period.
  VideoObserver(const VideoSettings& settings, double log_period);
  ~VideoObserver() override;

  void Begin(const mjModel* m, const mjData* d,
             const std::vector<std::string>& columns,
             const Controller* controller) override;
  void Sample(const mjModel* m, const mjData* d, const double* row,
              const BalanceState& balance, const char* phase) override;
  void Finish(RunSummary* summary) override;

  const VideoStats& stats() const { return stats_; }
  // Pixels of the last rendered frame (RGB, top row first).
  const std::vector<unsigned char>& last_frame() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  VideoStats stats_;
};

// The model the renderer draws for a preset: a copy of m whose `fast`
// preset tessellates capsules / cylinders / spheres more coarsely (llvmpipe
// spends most of a 1280x720 frame on vertices, not pixels); `pretty` keeps
// m's visual settings.
ModelPtr RenderModel(const mjModel* m, render::Quality quality);

// Registers the factory making VideoObservers for --video / outputs.video.
void InstallVideoObserver(const VideoOverrides& overrides = {});

// ---- replay of a finished run (kubir render) --------------------------

// A run folder's log.csv, read back (numbers exact).
struct RunLog {
  std::string model;                 // summary.json's model path
  std::vector<std::string> columns;  // numeric columns (phase separate)
  std::vector<double> values;        // rows * columns.size()
  std::vector<std::string> phases;   // per row ("" without a phase column)
  size_t rows() const {
    return columns.empty() ? 0 : values.size() / columns.size();
  }
  const double* row(size_t i) const {
    return values.data() + i * columns.size();
  }
};
RunLog ReadRunLog(const std::string& run_dir);

// Renders the run in run_dir to settings.path. Optional: only_frame >= 0
// renders just that frame index into *frame (no output written).
VideoStats RenderRun(const std::string& run_dir, const VideoSettings& settings,
                     int only_frame = -1,
                     std::vector<unsigned char>* frame = nullptr);

// A still: the first sample with time >= t, written as a PNG.
void RenderStill(const std::string& run_dir, double t,
                 const std::string& png_path, const VideoSettings& settings);

}  // namespace kubir

#endif  // KUBIR_RUNNER_VIDEO_OBSERVER_H_
