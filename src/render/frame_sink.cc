#include "render/frame_sink.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "log/log_reader.h"
#include "render/camera.h"
#include "render/render_model.h"

namespace kubir::render {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

std::string VideoStats::JsonText() const {
  nlohmann::json j = {{"file", path},
                      {"frames", frames},
                      {"rendered_frames", rendered},
                      {"repeated_frames", repeated},
                      {"width", width},
                      {"height", height},
                      {"fps", fps},
                      {"duration_s", video_duration_s},
                      {"camera", camera},
                      {"preset", preset},
                      {"render_time_s", render_time_s},
                      {"encode_wait_s", encode_wait_s}};
  return j.dump();
}

RowState::RowState(const mjModel* m, const std::vector<std::string>& columns)
    : d_(MakeData(m)) {
  time_ = RequireColumn(columns, "time", "video");
  for (int i = 0; i < m->nq; ++i) {
    qpos_.push_back(
        RequireColumn(columns, "qpos_" + std::to_string(i), "video"));
  }
  for (int i = 0; i < m->nv; ++i) {
    qvel_.push_back(
        RequireColumn(columns, "qvel_" + std::to_string(i), "video"));
  }
}

mjData* RowState::Set(const mjModel* m, const double* row) {
  mjData* d = d_.get();
  for (int k = 0; k < m->nq; ++k) d->qpos[k] = row[qpos_[k]];
  for (int k = 0; k < m->nv; ++k) d->qvel[k] = row[qvel_[k]];
  d->time = row[time_];
  mj_fwdPosition(m, d);
  return d;
}

FrameSink::FrameSink(const VideoSettings& s, bool write) : s_(s) {
  if (write) {
    enc_ = std::make_unique<VideoEncoder>(
        s.path, s.width, s.height, s.fps,
        s.png_frames ? VideoFormat::kPngFrames : VideoFormat::kMp4);
  }
  stats_.path = s.path;
  stats_.width = s.width;
  stats_.height = s.height;
  stats_.fps = s.fps;
  stats_.camera = s.camera;
  stats_.preset = QualityName(s.quality);
}

void FrameSink::Begin(const mjModel* m,
                      const std::vector<std::string>& columns) {
  render_model_ = RenderModel(m, s_.quality);
  renderer_ = std::make_unique<Renderer>(render_model_.get(), s_.width,
                                         s_.height, s_.quality);
  renderer_->SetCamera(ParseCameraSpec(s_.camera));
  renderer_->SetOverlayFlags(s_.overlays);
  builder_ = std::make_unique<OverlayBuilder>(m, columns);
  state_ = std::make_unique<RowState>(m, columns);
}

void FrameSink::Frame(const mjModel* m, const double* row, const char* phase,
                      int copies) {
  mjData* d = state_->Set(m, row);
  builder_->Fill(m, d, row, phase, &overlay_);
  const auto t0 = Clock::now();
  // llvmpipe's first draw in a new context differs from later draws of
  // the same scene by 1 grey level in a few floor pixels; a warm-up draw
  // makes every frame (live, replay, still) depend only on its state
  if (!warmed_up_) renderer_->Render(d, &overlay_);
  warmed_up_ = true;
  const unsigned char* rgb = renderer_->Render(d, &overlay_);
  const auto t1 = Clock::now();
  stats_.render_time_s += Seconds(t1 - t0);
  ++stats_.rendered;
  for (int i = 0; i < copies; ++i) {
    if (enc_) enc_->AddFrame(rgb);
    ++stats_.frames;
  }
  stats_.repeated += copies - 1;
  stats_.encode_wait_s += Seconds(Clock::now() - t1);
}

void FrameSink::Close() {
  const auto t0 = Clock::now();
  if (enc_) enc_->Close();
  stats_.encode_wait_s += Seconds(Clock::now() - t0);
  stats_.video_duration_s = stats_.frames / s_.fps;
}

const std::vector<unsigned char>& FrameSink::pixels() const {
  return renderer_->pixels();
}

void WarnFrameRepeats(double log_period, double fps) {
  std::fprintf(stderr,
               "kubir video: warning: the log period %.4g s is longer than "
               "the frame period %.4g s; frames repeat (shorten "
               "outputs.log_period or lower --fps)\n",
               log_period, 1.0 / fps);
}

}  // namespace kubir::render
