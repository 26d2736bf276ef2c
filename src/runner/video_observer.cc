#include "runner/video_observer.h"

#include <utility>

#include "log/log_reader.h"
#include "render/camera.h"
#include "render/frame_clock.h"

namespace kubir {

render::VideoSettings MakeVideoSettings(const VideoOptions &sv,
                                        const std::string &file,
                                        const VideoOverrides &o) {
  render::VideoSettings s;
  s.path = file;
  s.png_frames = o.png_frames;
  s.width = o.width > 0 ? o.width : sv.width;
  s.height = o.height > 0 ? o.height : sv.height;
  s.fps = o.fps > 0 ? o.fps : sv.fps;
  s.camera = !o.camera.empty()    ? o.camera
             : !sv.camera.empty() ? sv.camera
                                  : "track";
  if (!o.preset.empty()) s.quality = render::ParseQuality(o.preset);
  if (!sv.overlay) s.overlays = render::OverlayFlags::None();
  render::DisableOverlays(o.no_overlay, &s.overlays);
  render::ParseCameraSpec(s.camera);  // syntax check before anything runs
  return s;
}

struct VideoObserver::Impl {
  render::VideoSettings settings;
  render::FrameSink sink;
  render::FrameClock clock;
  bool warned = false;
  int time_col = -1;
  explicit Impl(const render::VideoSettings &s)
      : settings(s), sink(s, true), clock(s.fps) {}
};

VideoObserver::VideoObserver(const render::VideoSettings &settings,
                             double log_period)
    : impl_(std::make_unique<Impl>(settings)) {
  if (log_period > 1.0 / settings.fps + render::kFrameTimeSlack) {
    render::WarnFrameRepeats(log_period, settings.fps);
    impl_->warned = true;
  }
}

VideoObserver::~VideoObserver() = default;

void VideoObserver::Begin(const mjModel *m, const mjData *d,
                          const std::vector<std::string> &columns,
                          const Controller *controller) {
  (void)controller;
  impl_->sink.Begin(m, columns);
  impl_->time_col = RequireColumn(columns, "time", "video");
  impl_->clock = render::FrameClock(impl_->settings.fps, d->time);
}

void VideoObserver::Sample(const mjModel *m, const mjData *d, const double *row,
                           const BalanceState &balance, const char *phase) {
  (void)balance;  // the overlay comes from the logged row, as in a replay
  const int n = impl_->clock.FramesDue(row[impl_->time_col]);
  if (n <= 0) return;
  if (n > 1 && !impl_->warned && impl_->sink.stats().frames > 0) {
    render::WarnFrameRepeats(0, impl_->settings.fps);
    impl_->warned = true;
  }
  (void)d;  // rendered from the row's own state, as in a replay
  impl_->sink.Frame(m, row, phase, n);
}

void VideoObserver::Finish(RunSummary *summary) {
  impl_->sink.Close();
  stats_ = impl_->sink.stats();
  // a second video observer of the same run gets "video_2", ...
  std::string key = "video";
  int n = 1;
  for (const auto &e : summary->extra)
    if (e.first.rfind("video", 0) == 0) ++n;
  if (n > 1) key += "_" + std::to_string(n);
  summary->extra.emplace_back(key, stats_.JsonText());
}

const std::vector<unsigned char> &VideoObserver::last_frame() const {
  return impl_->sink.pixels();
}

void InstallVideoObserver(const VideoOverrides &overrides) {
  SetVideoObserverFactory(
      [overrides](const Scenario &sc,
                  const VideoOptions &v) -> std::unique_ptr<RunObserver> {
        render::VideoSettings s = MakeVideoSettings(v, v.file, overrides);
        return std::make_unique<VideoObserver>(s, sc.log_period);
      });
}

}  // namespace kubir
