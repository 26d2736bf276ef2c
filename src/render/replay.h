// Video of a finished run from its log.csv (kubir render): the logged qpos
// replayed, no re-simulation; the frames are those of kubir run --video.
#ifndef KUBIR_RENDER_REPLAY_H_
#define KUBIR_RENDER_REPLAY_H_

#include <string>
#include <vector>

#include "log/log_reader.h"
#include "render/frame_sink.h"
#include "render/video_settings.h"

namespace kubir::render {

// A finished run folder read back.
struct RunFolder {
  std::string model;  // summary.json's model path
  // the run's own model.mjb (the model that ran: terrain and overrides
  // included), "" for a run folder written before it existed
  std::string model_mjb;
  LogTable log;  // log.csv (at least one row)
  std::string log_path;
  // summary.json's terrain.boxes (the terrain's box geoms), -1 if absent
  long terrain_boxes = -1;
};
// Throws kubir::Error naming the folder or file: no summary.json, a run
// that did not complete, no log.csv or a bad one, no samples. (The replay
// then refuses a model whose nq, nv or terrain differ from the log's.)
RunFolder ReadRunFolder(const std::string& run_dir);

// Renders the run in run_dir to settings.path. Optional: only_frame >= 0
// renders just that frame index into *frame (no output written).
VideoStats RenderRun(const std::string& run_dir, const VideoSettings& settings,
                     int only_frame = -1,
                     std::vector<unsigned char>* frame = nullptr);

// A still: the first sample with time >= t, written as a PNG.
void RenderStill(const std::string& run_dir, double t,
                 const std::string& png_path, const VideoSettings& settings);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_REPLAY_H_
