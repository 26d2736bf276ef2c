// One frame source for a live video and a replay: a log row's state in a
// private mjData, the overlays built from the row, the renderer and the
// encoder. A frame depends only on the logged numbers (which read back
// exactly), so live and replay give the same frames.
#ifndef KUBIR_RENDER_FRAME_SINK_H_
#define KUBIR_RENDER_FRAME_SINK_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "render/overlay.h"
#include "render/overlay_builder.h"
#include "render/renderer.h"
#include "render/video_encoder.h"
#include "render/video_settings.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {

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

// The state of a log row in a private mjData: qpos, qvel and time from the
// row, then mj_fwdPosition.
class RowState {
 public:
  // Throws kubir::Error if a time / qpos_i / qvel_i column is missing.
  RowState(const mjModel* m, const std::vector<std::string>& columns);
  mjData* Set(const mjModel* m, const double* row);

 private:
  DataPtr d_;
  int time_ = -1;
  std::vector<int> qpos_, qvel_;
};

class FrameSink {
 public:
  // write: start the encoder on settings.path (else frames are only
  // rendered, e.g. for a still); throws kubir::Error if it cannot start.
  FrameSink(const VideoSettings& settings, bool write);

  // the run's model and log columns; throws kubir::Error on a bad camera
  // or a missing column
  void Begin(const mjModel* m, const std::vector<std::string>& columns);
  // renders the row's state and writes it `copies` times
  void Frame(const mjModel* m, const double* row, const char* phase,
             int copies);
  // closes the encoder (waits for it)
  void Close();

  // pixels of the last rendered frame (RGB, top row first)
  const std::vector<unsigned char>& pixels() const;
  VideoStats& stats() { return stats_; }

 private:
  VideoSettings s_;
  std::unique_ptr<VideoEncoder> enc_;
  ModelPtr render_model_;  // outlives renderer_ (declared first)
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<OverlayBuilder> builder_;
  std::unique_ptr<RowState> state_;
  bool warmed_up_ = false;
  OverlayState overlay_;
  VideoStats stats_;
};

// The warning that a log period longer than the frame period makes frames
// repeat (log_period 0: found while running, period unknown).
void WarnFrameRepeats(double log_period, double fps);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_FRAME_SINK_H_
