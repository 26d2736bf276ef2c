#include "runner/video_observer.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "render/frame_clock.h"
#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kMinSize = 16, kMaxSize = 4096;  // outputs.video.width range
// a foot counts as down when its logged contact flag (0/1) exceeds this
constexpr double kContactFlag = 0.5;
// default track camera: front-left of the robot, slightly above, far enough
// to keep the whole 1.3 m robot (head to soles) in a 16:9 frame
constexpr double kTrackAzimuth = 225;    // [deg]
constexpr double kTrackElevation = -12;  // [deg]
constexpr double kTrackDistance = 3.4;   // [m]
// fast preset tessellation (MuJoCo's defaults 28 / 16): measured on this
// 2-core llvmpipe machine, 1280x720 frames ~20 % faster (docs/VIDEO.md);
// coarser gains nothing more and shows facets
constexpr int kFastSlices = 12;
constexpr int kFastStacks = 6;

double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

int Column(const std::vector<std::string>& columns, const std::string& name) {
  auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

int RequireColumn(const std::vector<std::string>& columns,
                  const std::string& name) {
  const int c = Column(columns, name);
  if (c < 0) throw Error("video: log column '" + name + "' is missing");
  return c;
}

double Cross2(const double* o, const double* a, const double* b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// convex hull (monotone chain), counter-clockwise; n <= 8 points
int Hull(double (*p)[2], int n, double (*h)[2]) {
  for (int i = 1; i < n; ++i) {  // insertion sort by (x, y)
    for (int j = i; j > 0; --j) {
      const double* a = p[j];
      const double* b = p[j - 1];
      if (!(a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]))) break;
      std::swap(p[j][0], p[j - 1][0]);
      std::swap(p[j][1], p[j - 1][1]);
    }
  }
  double t[2 * 8 + 2][2];
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && Cross2(t[k - 2], t[k - 1], p[i]) <= 0) --k;
    t[k][0] = p[i][0], t[k][1] = p[i][1], ++k;
  }
  for (int i = n - 2, lo = k + 1; i >= 0; --i) {
    while (k >= lo && Cross2(t[k - 2], t[k - 1], p[i]) <= 0) --k;
    t[k][0] = p[i][0], t[k][1] = p[i][1], ++k;
  }
  const int size = n == 1 ? 1 : std::max(0, k - 1);
  for (int i = 0; i < size; ++i) h[i][0] = t[i][0], h[i][1] = t[i][1];
  return size;
}

void DrawBar(const char* what, int done, int total, double elapsed) {
  constexpr int kWidth = 30;
  const double frac = total > 0 ? static_cast<double>(done) / total : 1.0;
  const int fill = static_cast<int>(frac * kWidth);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < fill ? '#' : '.';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\r%s [%s] %3d%%  frame %d / %d  %.1f fps ", what, bar,
               static_cast<int>(frac * 100), done, total,
               elapsed > 0 ? done / elapsed : 0.0);
  std::fflush(stderr);
}

}  // namespace

// ---- options -----------------------------------------------------------

render::CameraSpec ParseCameraSpec(const std::string& name) {
  if (name.rfind("free:", 0) == 0) {
    double v[3];
    char tail;
    if (std::sscanf(name.c_str() + 5, "%lf,%lf,%lf%c", &v[0], &v[1], &v[2],
                    &tail) != 3 ||
        !(v[2] > 0)) {
      throw Error("camera '" + name +
                  "': a free camera is free:AZIMUTH,ELEVATION,DISTANCE "
                  "(degrees, degrees, metres > 0), e.g. free:135,-20,3");
    }
    const double lookat[3] = {NAN, NAN, NAN};
    return render::CameraSpec::Free(v[0], v[1], v[2], lookat);
  }
  // the library's default track distance crops KUBIR's feet at 16:9
  if (name.empty() || name == "track")
    return render::CameraSpec::Track(kTrackAzimuth, kTrackElevation,
                                     kTrackDistance);
  return render::CameraSpec::FromName(name);
}

void ParseVideoSize(const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  char tail;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 ||
      w < kMinSize || h < kMinSize || w > kMaxSize || h > kMaxSize || w % 2 ||
      h % 2) {
    throw Error("--size '" + text +
                "': expected WIDTHxHEIGHT, even numbers in 16..4096, e.g. "
                "1280x720");
  }
  *width = w;
  *height = h;
}

void DisableOverlays(const std::string& names, render::OverlayFlags* f) {
  std::stringstream ss(names);
  std::string n;
  while (std::getline(ss, n, ',')) {
    if (n == "all") {
      *f = render::OverlayFlags::None();
    } else if (n == "zmp") {
      f->zmp = false;
    } else if (n == "cop") {
      f->cop = false;
    } else if (n == "support") {
      f->support_polygon = false;
    } else if (n == "com") {
      f->com = false;
    } else if (n == "forces") {
      f->forces = false;
    } else if (n == "text") {
      f->text = false;
    } else if (!n.empty()) {
      throw Error("--no-overlay '" + n +
                  "': unknown overlay; valid: zmp, cop, support, com, "
                  "forces, text, all");
    }
  }
}

VideoSettings MakeVideoSettings(const VideoOptions& sv, const std::string& file,
                                const VideoOverrides& o) {
  VideoSettings s;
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
  DisableOverlays(o.no_overlay, &s.overlays);
  ParseCameraSpec(s.camera);  // syntax check before anything runs
  return s;
}

// ---- overlays from a log row -------------------------------------------

OverlayBuilder::OverlayBuilder(const mjModel* m,
                               const std::vector<std::string>& columns) {
  time_ = RequireColumn(columns, "time");
  zmp_ = RequireColumn(columns, "zmp_x");
  if (RequireColumn(columns, "zmp_y") != zmp_ + 1 ||
      RequireColumn(columns, "cop_x") < 0 ||
      RequireColumn(columns, "com_z") < 0) {
    throw Error("video: log columns zmp_x, zmp_y out of order");
  }
  cop_ = RequireColumn(columns, "cop_x");
  com_ = RequireColumn(columns, "com_x");
  const char* side[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    contact_[s] = RequireColumn(columns, std::string(side[s]) + "_contact");
    fz_[s] = RequireColumn(columns, std::string(side[s]) + "_fz");
    const int g =
        mj_name2id(m, mjOBJ_GEOM, (std::string(side[s]) + "_sole").c_str());
    sole_geom_[s] = g >= 0 && m->geom_type[g] == mjGEOM_BOX ? g : -1;
  }
  // worst motor / rated: linkage joints log it; direct joints' motor torque
  // is the joint torque over the gear
  for (int a = 0; a < m->nu; ++a) {
    const char* an = mj_id2name(m, mjOBJ_ACTUATOR, a);
    if (!an) continue;
    const std::string name = an;
    const int rr = Column(columns, name + "_rated_ratio");
    if (rr >= 0) {
      ratios_.push_back({name, rr, 1.0});
      continue;
    }
    const int tau = Column(columns, name + "_tau");
    const int rid =
        mj_name2id(m, mjOBJ_NUMERIC, ("rated_torque/" + name).c_str());
    if (tau < 0 || rid < 0 || m->numeric_size[rid] < 1) continue;
    const double div = m->numeric_data[m->numeric_adr[rid]] *
                       std::fabs(m->actuator_gear[6 * a]);
    if (div > 0) ratios_.push_back({name, tau, div});
  }
}

void OverlayBuilder::Fill(const mjModel* m, const mjData* d, const double* row,
                          const char* phase, render::OverlayState* out) const {
  (void)m;
  render::OverlayState& s = *out;
  s.time = row[time_];
  s.zmp[0] = row[zmp_], s.zmp[1] = row[zmp_ + 1];
  s.cop[0] = row[cop_], s.cop[1] = row[cop_ + 1];
  for (int k = 0; k < 3; ++k) s.com[k] = row[com_ + k];

  // support polygon: hull of the sole corners of the feet logged in contact
  // (BalanceProbe's rule, from the logged flags: identical in a replay)
  double pts[8][2];
  int n = 0;
  bool down[2];
  s.ClearForces();
  for (int f = 0; f < 2; ++f) {
    down[f] = row[contact_[f]] > kContactFlag;
    const int g = sole_geom_[f];
    if (!down[f] || g < 0) continue;
    const mjtNum* p = d->geom_xpos + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;
    const mjtNum* sz = m->geom_size + 3 * g;
    const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, -1, 1};
    for (int c = 0; c < 4; ++c) {
      const double l[3] = {sx[c] * sz[0], sy[c] * sz[1], -sz[2]};
      for (int k = 0; k < 2; ++k)
        pts[n][k] =
            p[k] + R[3 * k] * l[0] + R[3 * k + 1] * l[1] + R[3 * k + 2] * l[2];
      ++n;
    }
    // normal force arrow from the sole centre on the ground
    const double at[3] = {p[0], p[1], 0.0};
    const double force[3] = {0.0, 0.0, row[fz_[f]]};
    s.AddFootForce(at, force);
  }
  double hull[16][2];
  const int h = n > 0 ? Hull(pts, n, hull) : 0;
  s.SetSupport(hull, h);

  if (phase && *phase) {
    s.SetPhase(phase);
  } else {
    s.SetPhase(down[0] && down[1] ? "double support"
               : down[0]          ? "left support"
               : down[1]          ? "right support"
                                  : "no support");
  }
  s.worst_ratio = ratios_.empty() ? NAN : 0.0;
  s.SetWorstJoint("");
  for (const Ratio& r : ratios_) {
    const double v = std::fabs(row[r.column]) / r.divisor;
    if (v > s.worst_ratio) {
      s.worst_ratio = v;
      s.SetWorstJoint(r.name.c_str());
    }
  }
}

ModelPtr RenderModel(const mjModel* m, render::Quality quality) {
  ModelPtr c(mj_copyModel(nullptr, m));
  if (!c) throw Error("video: cannot copy the model");
  if (quality == render::Quality::kFast) {
    c->vis.quality.numslices = std::min(c->vis.quality.numslices, kFastSlices);
    c->vis.quality.numstacks = std::min(c->vis.quality.numstacks, kFastStacks);
  }
  return c;
}

// ---- stats -------------------------------------------------------------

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

// ---- frames: shared by live and replay ---------------------------------

namespace {

// The state of a log row in a private mjData: qpos, qvel and time from the
// row, then mj_fwdPosition. Live and replay both render from this, so a
// frame depends only on the logged numbers (which read back exactly).
class RowState {
 public:
  RowState(const mjModel* m, const std::vector<std::string>& columns)
      : d_(MakeData(m)) {
    time_ = RequireColumn(columns, "time");
    for (int i = 0; i < m->nq; ++i)
      qpos_.push_back(RequireColumn(columns, "qpos_" + std::to_string(i)));
    for (int i = 0; i < m->nv; ++i)
      qvel_.push_back(RequireColumn(columns, "qvel_" + std::to_string(i)));
  }
  mjData* Set(const mjModel* m, const double* row) {
    mjData* d = d_.get();
    for (int k = 0; k < m->nq; ++k) d->qpos[k] = row[qpos_[k]];
    for (int k = 0; k < m->nv; ++k) d->qvel[k] = row[qvel_[k]];
    d->time = row[time_];
    mj_fwdPosition(m, d);
    return d;
  }

 private:
  DataPtr d_;
  int time_ = -1;
  std::vector<int> qpos_, qvel_;
};

// Renderer + encoder + overlay state: one frame source for both paths.
class FrameSink {
 public:
  FrameSink(const VideoSettings& s, bool write) : s_(s) {
    if (write) {
      enc_ = std::make_unique<render::VideoEncoder>(
          s.path, s.width, s.height, s.fps,
          s.png_frames ? render::VideoFormat::kPngFrames
                       : render::VideoFormat::kMp4);
    }
    stats_.path = s.path;
    stats_.width = s.width;
    stats_.height = s.height;
    stats_.fps = s.fps;
    stats_.camera = s.camera;
    stats_.preset = render::QualityName(s.quality);
  }

  void Begin(const mjModel* m, const std::vector<std::string>& columns) {
    render_model_ = RenderModel(m, s_.quality);
    renderer_ = std::make_unique<render::Renderer>(
        render_model_.get(), s_.width, s_.height, s_.quality);
    renderer_->SetCamera(ParseCameraSpec(s_.camera));
    renderer_->SetOverlayFlags(s_.overlays);
    builder_ = std::make_unique<OverlayBuilder>(m, columns);
    state_ = std::make_unique<RowState>(m, columns);
  }

  // renders the row's state and writes it `copies` times
  void Frame(const mjModel* m, const double* row, const char* phase,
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

  void Close() {
    const auto t0 = Clock::now();
    if (enc_) enc_->Close();
    stats_.encode_wait_s += Seconds(Clock::now() - t0);
    stats_.video_duration_s = stats_.frames / s_.fps;
  }

  const std::vector<unsigned char>& pixels() const {
    return renderer_->pixels();
  }
  VideoStats& stats() { return stats_; }

 private:
  VideoSettings s_;
  std::unique_ptr<render::VideoEncoder> enc_;
  ModelPtr render_model_;  // outlives renderer_ (declared first)
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<OverlayBuilder> builder_;
  std::unique_ptr<RowState> state_;
  bool warmed_up_ = false;
  render::OverlayState overlay_;
  VideoStats stats_;
};

void WarnRepeats(double log_period, double fps) {
  std::fprintf(stderr,
               "kubir video: warning: the log period %.4g s is longer than "
               "the frame period %.4g s; frames repeat (shorten "
               "outputs.log_period or lower --fps)\n",
               log_period, 1.0 / fps);
}

}  // namespace

// ---- live --------------------------------------------------------------

struct VideoObserver::Impl {
  VideoSettings settings;
  FrameSink sink;
  render::FrameClock clock;
  bool warned = false;
  int time_col = -1;
  Impl(const VideoSettings& s) : settings(s), sink(s, true), clock(s.fps) {}
};

VideoObserver::VideoObserver(const VideoSettings& settings, double log_period)
    : impl_(std::make_unique<Impl>(settings)) {
  if (log_period > 1.0 / settings.fps + render::kFrameTimeSlack) {
    WarnRepeats(log_period, settings.fps);
    impl_->warned = true;
  }
}

VideoObserver::~VideoObserver() = default;

void VideoObserver::Begin(const mjModel* m, const mjData* d,
                          const std::vector<std::string>& columns,
                          const Controller* controller) {
  (void)controller;
  impl_->sink.Begin(m, columns);
  impl_->time_col = RequireColumn(columns, "time");
  impl_->clock = render::FrameClock(impl_->settings.fps, d->time);
}

void VideoObserver::Sample(const mjModel* m, const mjData* d, const double* row,
                           const BalanceState& balance, const char* phase) {
  (void)balance;  // the overlay comes from the logged row, as in a replay
  const int n = impl_->clock.FramesDue(row[impl_->time_col]);
  if (n <= 0) return;
  if (n > 1 && !impl_->warned && impl_->sink.stats().frames > 0) {
    WarnRepeats(0, impl_->settings.fps);
    impl_->warned = true;
  }
  (void)d;  // rendered from the row's own state, as in a replay
  impl_->sink.Frame(m, row, phase, n);
}

void VideoObserver::Finish(RunSummary* summary) {
  impl_->sink.Close();
  stats_ = impl_->sink.stats();
  // a second video observer of the same run gets "video_2", ...
  std::string key = "video";
  int n = 1;
  for (const auto& e : summary->extra)
    if (e.first.rfind("video", 0) == 0) ++n;
  if (n > 1) key += "_" + std::to_string(n);
  summary->extra.emplace_back(key, stats_.JsonText());
}

const std::vector<unsigned char>& VideoObserver::last_frame() const {
  return impl_->sink.pixels();
}

void InstallVideoObserver(const VideoOverrides& overrides) {
  SetVideoObserverFactory(
      [overrides](const Scenario& sc,
                  const VideoOptions& v) -> std::unique_ptr<RunObserver> {
        VideoSettings s = MakeVideoSettings(v, v.file, overrides);
        return std::make_unique<VideoObserver>(s, sc.log_period);
      });
}

// ---- replay ------------------------------------------------------------

RunLog ReadRunLog(const std::string& run_dir) {
  RunLog log;
  const std::string sum_path = run_dir + "/summary.json";
  std::ifstream sf(sum_path);
  if (!sf) {
    throw Error("run folder '" + run_dir +
                "': no summary.json (not a finished kubir run)");
  }
  try {
    nlohmann::json j = nlohmann::json::parse(sf);
    if (j.value("status", "") != "completed")
      throw Error("run folder '" + run_dir + "': the run did not complete");
    log.model = j.at("model").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw Error("'" + sum_path + "': " + e.what());
  }

  const std::string log_path = run_dir + "/log.csv";
  std::FILE* f = std::fopen(log_path.c_str(), "rb");
  if (!f) throw Error("run folder '" + run_dir + "': no log.csv");
  std::string text;
  char buf[1 << 16];
  size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, got);
  std::fclose(f);

  size_t pos = text.find('\n');
  if (pos == std::string::npos) throw Error("'" + log_path + "': no header");
  {
    std::stringstream hs(text.substr(0, pos));
    std::string c;
    while (std::getline(hs, c, ',')) log.columns.push_back(c);
  }
  const bool has_phase = !log.columns.empty() && log.columns.back() == "phase";
  if (has_phase) log.columns.pop_back();
  const size_t nc = log.columns.size();
  size_t line = 1;
  for (size_t at = pos + 1; at < text.size();) {
    ++line;
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const char* p = text.c_str() + at;
    for (size_t i = 0; i < nc; ++i) {
      char* q;
      const double v = std::strtod(p, &q);
      if (q == p || (*q != ',' && *q != '\n' && *q != '\0') ||
          (i + 1 < nc && *q != ',')) {
        throw Error("'" + log_path + "':" + std::to_string(line) +
                    ": bad number in column '" + log.columns[i] + "'");
      }
      log.values.push_back(v);
      p = *q == ',' ? q + 1 : q;
    }
    const char* e = text.c_str() + end;
    log.phases.emplace_back(has_phase && p < e ? std::string(p, e) : "");
    at = end + 1;
  }
  if (log.rows() == 0) throw Error("'" + log_path + "': no samples");
  return log;
}

namespace {

struct Replay {
  RunLog log;
  ModelPtr m;
  int time_col;

  explicit Replay(const std::string& run_dir) : log(ReadRunLog(run_dir)) {
    m = LoadModel(log.model);
    time_col = RequireColumn(log.columns, "time");
  }
  const char* Phase(size_t i) const { return log.phases[i].c_str(); }
};

}  // namespace

VideoStats RenderRun(const std::string& run_dir, const VideoSettings& settings,
                     int only_frame, std::vector<unsigned char>* frame) {
  Replay rp(run_dir);
  const size_t rows = rp.log.rows();
  std::vector<double> times(rows);
  for (size_t i = 0; i < rows; ++i) times[i] = rp.log.row(i)[rp.time_col];
  if (rows >= 2 &&
      times[1] - times[0] > 1.0 / settings.fps + render::kFrameTimeSlack) {
    WarnRepeats(times[1] - times[0], settings.fps);
  }
  const std::vector<int> frames =
      render::FrameSamples(times, settings.fps, times[0]);
  FrameSink sink(settings, only_frame < 0);
  sink.Begin(rp.m.get(), rp.log.columns);
  if (only_frame >= 0) {
    if (only_frame >= static_cast<int>(frames.size()))
      throw Error("render: frame " + std::to_string(only_frame) +
                  " is past the end of the run");
    const size_t i = frames[only_frame];
    sink.Frame(rp.m.get(), rp.log.row(i), rp.Phase(i), 1);
    if (frame) *frame = sink.pixels();
    return sink.stats();
  }
  const auto t0 = Clock::now();
  auto last_draw = t0;
  const int total = static_cast<int>(frames.size());
  for (int k = 0; k < total;) {
    int copies = 1;
    while (k + copies < total && frames[k + copies] == frames[k]) ++copies;
    const size_t i = frames[k];
    sink.Frame(rp.m.get(), rp.log.row(i), rp.Phase(i), copies);
    k += copies;
    const auto now = Clock::now();
    if (settings.progress && now - last_draw > std::chrono::milliseconds(100)) {
      last_draw = now;
      DrawBar("kubir render", k, total, Seconds(now - t0));
    }
  }
  sink.Close();
  if (settings.progress) {
    DrawBar("kubir render", total, total, Seconds(Clock::now() - t0));
    std::fprintf(stderr, "\n");
  }
  return sink.stats();
}

void RenderStill(const std::string& run_dir, double t,
                 const std::string& png_path, const VideoSettings& settings) {
  Replay rp(run_dir);
  const size_t rows = rp.log.rows();
  size_t i = 0;
  while (i < rows && rp.log.row(i)[rp.time_col] < t - render::kFrameTimeSlack)
    ++i;
  if (i == rows) {
    throw Error("--png t=" + std::to_string(t) + ": past the end of the run (" +
                std::to_string(rp.log.row(rows - 1)[rp.time_col]) + " s)");
  }
  FrameSink sink(settings, false);
  sink.Begin(rp.m.get(), rp.log.columns);
  sink.Frame(rp.m.get(), rp.log.row(i), rp.Phase(i), 1);
  render::WritePng(png_path, sink.pixels().data(), settings.width,
                   settings.height);
}

}  // namespace kubir
