#include "viewer/view.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "analytic/terrain_surface.h"
#include "log/log_reader.h"
#include "render/camera.h"
#include "render/frame_sink.h"
#include "render/overlay.h"
#include "render/overlay_builder.h"
#include "render/render_model.h"
#include "render/renderer.h"
#include "render/replay.h"
#include "render/video_encoder.h"
#include "runner/run_folder.h"
#include "runner/scenario.h"
#include "sim/error.h"
#include "sim/mujoco_handles.h"
#include "viewer/controls.h"
#include "viewer/pacing.h"
#include "viewer/plots.h"
#include "viewer/script.h"
#include "viewer/session.h"
#include "viewer/timeline.h"
#include "viewer/window.h"

namespace kubir::viewer {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

constexpr double kRecordFps = 30;        // the record key's MP4 [frames/s]
constexpr double kMessageTime = 2.5;     // a status message shows this long [s]
constexpr double kFpsWindow = 0.5;       // the frame rate's smoothing [s]
constexpr int kTimelineHeight = 28;      // the replay's bar [px]
constexpr double kZoomPerScroll = 0.05;  // mjv_moveCamera zoom per notch
constexpr double kJumpTime = 1.0;        // replay: left / right jump [s]
constexpr size_t kTrackingCamera = 0, kFreeCamera = 1;  // then the model's
constexpr double kGamepadInterval = 0.5;  // the sticks' command changes [s]

constexpr const char* kHelpLive =
    "Space\nN / .\nBackspace\n- / = / 0\nUp / Down\nLeft / Right\n"
    "Shift+Left/Right\nX\nI K J L\n[ / ]\nDouble-click\nCtrl+right drag\n"
    "Ctrl+left drag\nleft / right drag\nscroll\nC\nP\nR\nO / G / H\nEsc";
constexpr const char* kHelpLiveWhat =
    "pause / run\none step\nrestart\nslower / faster / real time\n"
    "command forward + / -\nyaw rate + / -\nlateral + / -\nstop command\n"
    "push +x -x +y -y (trunk)\npush size - / +\nselect body\ndrag: force\n"
    "drag: torque\ncamera rotate / move\nzoom\nnext camera\nscreenshot\n"
    "record MP4\noverlays / plots / help\nquit";
constexpr const char* kHelpReplay =
    "Space\n. / ,\nLeft / Right\nHome / End\n- / =\nclick the bar\n"
    "left / right drag\nscroll\nC\nP\nR\nO / G / H\nEsc";
constexpr const char* kHelpReplayWhat =
    "play / pause\nframe + / -\njump 1 s\nstart / end\nslower / faster\n"
    "scrub\ncamera rotate / move\nzoom\nnext camera\nscreenshot\n"
    "record MP4\noverlays / plots / help\nquit";

std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

// the panel's phase and worst-motor lines
std::string PhaseAndWorstMotor(const render::OverlayState& s) {
  return std::string(*s.phase ? s.phase : "-") + "\n" +
         (std::isfinite(s.worst_ratio)
              ? std::string(s.worst_joint) +
                    Fmt(" %.0f %% of rated", 100 * s.worst_ratio)
              : std::string("-"));
}

// the 3D view: renderer, camera modes, mouse camera moves, screenshots and
// the MP4 recorder, and the 2D parts common to live and replay
class View {
 public:
  // m is copied: the session's runner (and its model) is made anew on a
  // restart or a command change
  View(const mjModel* m, int w, int h, const std::string& out_dir)
      : own_(mj_copyModel(nullptr, m)),
        m_(own_.get()),
        d_(MakeData(m_)),
        render_model_(render::RenderModel(m_, render::Quality::kFast)),
        r_(render_model_.get(), w, h, render::Quality::kFast),
        out_dir_(out_dir) {
    render::OverlayFlags f;
    f.text = false;  // the viewer's own panel
    r_.SetOverlayFlags(f);
    r_.options().flags[mjVIS_PERTFORCE] = 1;
    r_.options().flags[mjVIS_PERTOBJ] = 1;
    // ours first (the model may have a camera named "track" too)
    cameras_ = {"tracking the pelvis", "free"};
    for (int i = 0; i < m->ncam; ++i) {
      const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
      if (n) cameras_.push_back(n);
    }
    SetCamera(0);
  }

  render::Renderer& renderer() { return r_; }
  const mjModel* model() const { return m_; }
  mjData* data() { return d_.get(); }

  // the state to draw: time, positions, velocities and applied forces of
  // src (a model like ours), its kinematics computed here
  void SetState(const mjData* src) {
    mjData* d = d_.get();
    d->time = src->time;
    mju_copy(d->qpos, src->qpos, m_->nq);
    mju_copy(d->qvel, src->qvel, m_->nv);
    mju_copy(d->xfrc_applied, src->xfrc_applied, 6 * m_->nbody);
    mj_fwdPosition(m_, d);
  }
  const std::string& camera_name() const { return cameras_[cam_]; }

  void NextCamera() { SetCamera((cam_ + 1) % cameras_.size()); }
  void SetCamera(size_t i) {
    cam_ = i;
    if (i == kTrackingCamera) {
      r_.SetCamera(render::CameraSpec::Track());
    } else if (i == kFreeCamera) {
      // the free camera starts where the view is and stays there
      render::ResolvedCamera& c = r_.camera();
      c.follow_body = -1;
      c.cam.type = mjCAMERA_FREE;
    } else {
      r_.SetCamera(render::CameraSpec::Model(cameras_[i]));
    }
  }

  // mouse: camera moves (not on a model camera)
  void MoveCamera(int button, bool shift, double dx, double dy) {
    const int action = button == 0
                           ? (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V)
                       : button == 1 ? (shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V)
                                     : mjMOUSE_ZOOM;
    mjv_moveCamera(m_, action, dx / r_.height(), dy / r_.height(), &r_.scene(),
                   &r_.camera().cam);
  }
  void Zoom(double notches) {
    mjv_moveCamera(m_, mjMOUSE_ZOOM, 0, -kZoomPerScroll * notches, &r_.scene(),
                   &r_.camera().cam);
  }

  // (from either thread)
  void Message(const std::string& s) {
    std::lock_guard<std::mutex> lk(message_mu_);
    message_ = s;
    message_until_ = Clock::now() + std::chrono::milliseconds(
                                        static_cast<int>(kMessageTime * 1000));
    std::fprintf(stderr, "kubir view: %s\n", s.c_str());
  }
  std::string message() const {
    std::lock_guard<std::mutex> lk(message_mu_);
    return Clock::now() < message_until_ ? message_ : std::string();
  }

  // the frame's pixels as a PNG (a relative name: in the run folder)
  std::string Screenshot(const std::string& name = "") {
    std::string file = name;
    if (file.empty()) file = FreeName("screenshot_%03d.png", &shots_);
    const std::string path = file[0] == '/' ? file : out_dir_ + "/" + file;
    render::WritePng(path, r_.pixels().data(), r_.width(), r_.height());
    Message("screenshot " + path);
    return path;
  }

  // The R key: starts a recording with the frame shown now, or ends it. A
  // failure (ffmpeg) is a message: the session goes on.
  void ToggleRecord() {
    try {
      if (enc_) {
        enc_->Close();
        Message("recorded " + enc_->path() + " (" +
                std::to_string(enc_->frames()) + " frames)");
        enc_.reset();
        return;
      }
      const std::string b = FreeName("record_%03d.mp4", &records_);
      enc_ = std::make_unique<render::VideoEncoder>(
          out_dir_ + "/" + b, r_.width(), r_.height(), kRecordFps);
      rec_start_ = Clock::now();
      // its first frame: the one shown (so even a press and release between
      // two frames records one)
      if (!r_.pixels().empty()) enc_->AddFrame(r_.pixels().data());
      Message("recording " + out_dir_ + "/" + b);
    } catch (const Error& e) {
      enc_.reset();
      Message(std::string("record failed: ") + e.what());
    }
  }
  bool recording() const { return enc_ != nullptr; }
  // the recorder takes the shown frame as often as its clock is due
  void RecordFrame() {
    if (!enc_) return;
    const int due =
        static_cast<int>(Seconds(Clock::now() - rec_start_) * kRecordFps) + 1;
    try {
      for (int k = enc_->frames(); k < due; ++k)
        enc_->AddFrame(r_.pixels().data());
    } catch (const Error& e) {
      enc_.reset();
      Message(std::string("record failed: ") + e.what());
    }
  }
  void Close() {
    if (enc_) ToggleRecord();
  }

  // the next numbered name not yet in the run folder (a replay adds to a
  // live session's screenshots)
  std::string FreeName(const char* pattern, int* counter) const {
    struct stat st;
    for (;;) {
      char b[64];
      std::snprintf(b, sizeof(b), pattern, ++*counter);
      if (stat((out_dir_ + "/" + b).c_str(), &st) != 0) return b;
    }
  }

  void Tick() {
    const auto now = Clock::now();
    const double dt = Seconds(now - last_frame_);
    last_frame_ = now;
    if (dt > 0) fps_ += std::min(1.0, dt / kFpsWindow) * (1 / dt - fps_);
  }
  double fps() const { return fps_; }

  bool overlays = true, plots_on = true, help = false;
  render::OverlayState overlay;
  PlotSeries plots_{std::vector<std::string>{}};

  // the keys live and replay share: cameras, screenshot, record, toggles
  void Key(viewer::Key k) {
    switch (k) {
      case Key::kC:
        NextCamera();
        Message("camera " + camera_name());
        break;
      case Key::kP:
        shot_pending_ = true;  // of the next frame
        break;
      case Key::kR:
        ToggleRecord();
        break;
      case Key::kO:
        overlays = !overlays;
        break;
      case Key::kG:
        plots_on = !plots_on;
        break;
      case Key::kH:
        help = !help;
        break;
      default:
        break;
    }
  }
  // after a frame: the P key's screenshot of it (a failure is a message)
  void ShotIfAsked() {
    if (!shot_pending_) return;
    shot_pending_ = false;
    try {
      Screenshot();
    } catch (const Error& e) {
      Message(std::string("screenshot failed: ") + e.what());
    }
  }

  // the plots' figures over [t0, t1], the cursor at `cursor` (before the
  // frame: the live plots are filled while the physics waits)
  void FillPlots(double t0, double t1, double cursor) {
    figures_ = plots_.plots();
    for (int i = 0; i < figures_; ++i) plots_.Fill(i, t0, t1, cursor, &fig_[i]);
  }
  // the plots down the right side
  void DrawPlots(const mjrRect& vp, mjrContext* con) {
    if (!plots_on || help || figures_ == 0) return;
    const int w = vp.width / 4;
    const int h = std::min(vp.height / 4, vp.height / figures_);
    for (int i = 0; i < figures_; ++i) {
      const mjrRect r = {vp.width - w, vp.height - (i + 1) * h, w, h};
      mjr_figure(r, &fig_[i], con);
    }
  }
  void DrawHelp(const mjrRect& vp, mjrContext* con, const char* keys,
                const char* what) {
    if (help) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, vp, keys, what, con);
  }

 private:
  ModelPtr own_;
  const mjModel* m_;
  DataPtr d_;
  ModelPtr render_model_;
  render::Renderer r_;
  std::string out_dir_;
  std::vector<std::string> cameras_;
  size_t cam_ = 0;
  mutable std::mutex message_mu_;
  std::string message_;
  Clock::time_point message_until_{};
  int shots_ = 0, records_ = 0;
  bool shot_pending_ = false;
  std::unique_ptr<render::VideoEncoder> enc_;
  Clock::time_point rec_start_{}, last_frame_ = Clock::now();
  double fps_ = 0;
  mjvFigure fig_[kPlotCount];
  int figures_ = 0;
};

// the keys View::Key handles (cameras, screenshot, record, toggles)
bool IsViewKey(Key k) {
  return k == Key::kC || k == Key::kP || k == Key::kR || k == Key::kO ||
         k == Key::kG || k == Key::kH;
}

// the events live and replay handle alike (closing, keys, the scroll
// wheel); false for the others (buttons, moves)
template <typename KeyFn>
bool CommonEvent(const InputEvent& e, View* view, std::atomic<bool>* quit,
                 KeyFn key) {
  switch (e.type) {
    case InputEvent::Type::kClose:
      *quit = true;
      return true;
    case InputEvent::Type::kKey:
      if (e.key == Key::kEscape)
        *quit = true;
      else
        key(e);
      return true;
    case InputEvent::Type::kScroll:
      view->Zoom(e.dy);
      return true;
    default:
      return false;
  }
}

// ---------------------------------- live -----------------------------------

// the session's samples: the overlays and the plots
class LiveObserver : public RunObserver {
 public:
  explicit LiveObserver(View** view) : view_(view) {}
  void Begin(const mjModel* m, const mjData*,
             const std::vector<std::string>& columns,
             const Controller*) override {
    builder_.reset();
    try {
      builder_ = std::make_unique<render::OverlayBuilder>(m, columns);
    } catch (const Error&) {
      // a model without feet: no balance overlays
    }
    columns_ = columns;
    samples_ = 0;
    if (*view_) (*view_)->plots_ = PlotSeries(columns);
  }
  void Sample(const mjModel* m, const mjData* d, const double* row,
              const BalanceState& bal, const char* phase) override {
    View* v = *view_;
    if (!v) return;
    const double t_prev = v->overlay.time;
    double com_prev[3];
    std::copy(v->overlay.com, v->overlay.com + 3, com_prev);
    if (builder_) builder_->Fill(m, d, row, phase, &v->overlay);
    v->overlay.time = row[0];
    v->overlay.capture[0] = v->overlay.capture[1] = NAN;
    if (samples_++ > 0)
      CapturePoint(com_prev, v->overlay.com, row[0] - t_prev, bal.ground_z,
                   v->overlay.capture);
    v->plots_.Add(row, v->overlay.worst_ratio);
  }
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  View** view_;
  std::unique_ptr<render::OverlayBuilder> builder_;
  std::vector<std::string> columns_;
  long samples_ = 0;
};

// The live window: the physics runs in its own thread, paced to the wall
// clock (Pacer); the window's thread takes a snapshot of the state under the
// lock, draws it and shows it at the rate the machine allows. Input is
// applied under the lock between steps. A script's screenshot stops the
// physics until the frame of that state is written.
class Live {
 public:
  Live(const ViewOptions& o, Window* win)
      : o_(o),
        win_(win),
        observer_(&view_ptr_),
        session_(o.target, o.out_dir, &observer_, o.duration),
        view_(session_.model(), o.width, o.height, o.out_dir),
        pacer_(session_.timestep()) {
    view_ptr_ = &view_;
    view_.plots_ = PlotSeries(observer_.columns());
    if (session_.command_mode())
      limits_ = ReadCommandLimits(session_.base().params);
    if (!o.script.empty()) script_.emplace(LoadScript(o.script));
    mjv_defaultPerturb(&pert_);
    view_.renderer().SetDraw2d(
        [this](const mjrRect& vp, mjrContext* con) { Draw2d(vp, con); });
  }

  int Run() {
    const auto start = Clock::now();
    std::thread physics([this] { Physics(); });
    try {
      while (!quit_) {
        const std::vector<InputEvent> events = win_->Poll();
        std::string shot;
        {
          std::lock_guard<std::mutex> lk(mu_);
          for (const InputEvent& e : events) Handle(e);
          for (viewer::Key k : view_keys_) view_.Key(k);
          view_keys_.clear();
          Gamepad();
          Snapshot();
          shot = shot_file_;
        }
        Frame();
        ++frames_;
        view_.ShotIfAsked();
        if (!shot.empty()) {
          view_.Screenshot(shot);
          std::lock_guard<std::mutex> lk(mu_);
          shot_file_.clear();
          shot_cv_.notify_all();
        }
      }
    } catch (...) {
      Stop(&physics);
      throw;
    }
    Stop(&physics);
    if (physics_error_) std::rethrow_exception(physics_error_);
    const double wall = Seconds(Clock::now() - start);
    std::fprintf(stderr,
                 "kubir view: %d frames in %.2f s (%.1f frames/s: %.1f ms "
                 "drawing, %.1f ms showing a frame), %.3f s simulated (%.2fx "
                 "real time, paused time included)\n",
                 frames_, wall, frames_ / wall,
                 1e3 * render_s_ / std::max(1, frames_),
                 1e3 * show_s_ / std::max(1, frames_), session_.time(),
                 session_.time() / wall);
    view_.Close();
    return Finish();
  }

 private:
  void Stop(std::thread* physics) {
    {
      std::lock_guard<std::mutex> lk(mu_);
      quit_ = true;
      shot_cv_.notify_all();
    }
    physics->join();
  }

  // the physics thread: the steps due, one at a time under the lock
  void Physics() {
    try {
      auto last = Clock::now();
      while (!quit_) {
        const auto now = Clock::now();
        const double wall = Seconds(now - last);
        last = now;
        int due = 0, done = 0;
        {
          std::lock_guard<std::mutex> lk(mu_);
          due = pacer_.StepsDue(wall);
        }
        for (int i = 0; i < due && !quit_; ++i) {
          std::unique_lock<std::mutex> lk(mu_);
          RunScript(&lk);
          if (quit_ || !session_.Step()) break;
          ++done;
        }
        {
          std::unique_lock<std::mutex> lk(mu_);
          if (script_) RunScript(&lk);  // events at the end time
          pacer_.Ran(done, wall);
          if (script_ && session_.ended()) quit_ = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(mu_);
      physics_error_ = std::current_exception();
      quit_ = true;
    }
  }

  // what the frame shows, taken under the lock
  void Snapshot() {
    view_.SetState(session_.data());
    view_.renderer().perturb() = pert_;  // drawn from the copy
    overlay_ = view_.overlay;
    const double t = session_.time();
    view_.FillPlots(std::max(0.0, t - kLiveWindow), std::max(kLiveWindow, t),
                    NAN);
    const render::OverlayState& s = overlay_;
    const Command c = session_.command();
    std::string v;
    v += Fmt("%.3f s", t) + "\n";
    v += PhaseAndWorstMotor(s);
    v += "\n" + Fmt("x%g", pacer_.speed()) + Fmt(" (%.2f)", pacer_.rate()) +
         "\n";
    v += Fmt("%.1f", view_.fps()) + "\n";
    v += session_.command_mode()
             ? Fmt("vx %.2f", c.vx) + Fmt(" vy %.3f", c.vy) +
                   Fmt(" yaw %.0f", c.yaw_deg)
             : std::string("(not a command walk)");
    v +=
        "\n" + Fmt("%g N s", kPushImpulses[push_]) + "\n" + view_.camera_name();
    values_ = v;
    std::string status;
    if (pacer_.paused()) status += "PAUSED  ";
    if (session_.fallen())
      status += "FELL (" + session_.fall_reason() + ")  Backspace restarts  ";
    else if (session_.ended())
      status += "END of the scenario  ";
    if (view_.recording()) status += "REC  ";
    const int sel = pert_.select;
    if (sel > 0)
      status += std::string("selected ") +
                mj_id2name(view_.model(), mjOBJ_BODY, sel) + "  ";
    status += view_.message();
    status_ = status.empty() ? "H: keys" : status;
  }

  void Frame() {
    view_.Tick();
    const auto t0 = Clock::now();
    view_.renderer().Render(view_.data(), view_.overlays ? &overlay_ : nullptr);
    const auto t1 = Clock::now();
    win_->Show(view_.renderer().pixels().data());
    render_s_ += Seconds(t1 - t0);
    show_s_ += Seconds(Clock::now() - t1);
    view_.RecordFrame();
  }

  int Finish() {
    std::fprintf(stderr,
                 "kubir view: session of %.3f s (%lld steps); running its "
                 "scenario headless...\n",
                 session_.time(), static_cast<long long>(session_.steps()));
    const SessionEnd end = session_.Finish();
    if (end.run_dir.empty()) {
      std::fprintf(stderr, "kubir view: no step was run: no run folder\n");
      return 0;
    }
    std::printf(
        "kubir view %s: %.3f s, %zu pushes, %zu commands -> %s "
        "(scenario.yaml, log.csv, summary.json); live log %s the headless "
        "run's\n",
        session_.base().name.c_str(), end.summary.sim_time,
        session_.record().pushes.size(), session_.record().commands.size(),
        end.run_dir.c_str(), end.identical ? "identical to" : "DIFFERS from");
    if (!end.identical) {
      std::fprintf(stderr, "kubir view: error: %s\n", end.difference.c_str());
      return 1;
    }
    return 0;
  }

  // the script's events due now (physics thread, the lock held)
  void RunScript(std::unique_lock<std::mutex>* lk) {
    if (!script_) return;
    while (const ScriptEvent* e = script_->Next(session_.time())) {
      switch (e->kind) {
        case ScriptEvent::Kind::kKey: {
          InputEvent k;
          k.key = e->key;
          k.shift = e->shift;
          if (k.key == Key::kEscape) quit_ = true;
          if (IsViewKey(k.key))
            view_keys_.push_back(k.key);  // the window's thread owns the view
          else
            Key(k);
          break;
        }
        case ScriptEvent::Kind::kDrag:
        case ScriptEvent::Kind::kTwist:
          ScriptDrag(*e);
          break;
        case ScriptEvent::Kind::kRelease:
          EndDrag();
          break;
        case ScriptEvent::Kind::kScreenshot:
          // the window's thread draws this state and writes the file
          shot_file_ = e->file;
          shot_cv_.wait(*lk, [this] { return shot_file_.empty() || quit_; });
          break;
        case ScriptEvent::Kind::kQuit:
          quit_ = true;
          return;
      }
    }
  }

  void ScriptDrag(const ScriptEvent& e) {
    const mjModel* m = session_.model();
    mjData* d = session_.data();
    const int b = mj_name2id(m, mjOBJ_BODY, e.body.c_str());
    if (b <= 0)
      throw Error(o_.script + ":" + std::to_string(e.line) + ": body '" +
                  e.body + "': not a body of the model (nor the world)");
    mjvPerturb& p = pert_;
    p.select = b;
    // grabbed at the COM, the reference where the body is (mjv_initPerturb's
    // pose, without the scene the window's thread is drawing)
    mju_copy3(p.localpos, m->body_ipos + 3 * b);
    mju_copy3(p.refpos, d->xipos + 3 * b);
    mju_copy4(p.refquat, d->xquat + 4 * b);
    if (e.kind == ScriptEvent::Kind::kDrag) {
      for (int k = 0; k < 3; ++k) p.refpos[k] += e.offset[k];
      p.active = mjPERT_TRANSLATE;
    } else {
      double q[4], axis[3] = {e.offset[0], e.offset[1], e.offset[2]};
      const double angle = mju_normalize3(axis);
      mju_axisAngle2Quat(q, axis, angle);
      double r[4];
      mju_mulQuat(r, q, p.refquat);
      mju_copy4(p.refquat, r);
      p.active = mjPERT_ROTATE;
    }
    StartDrag();
  }

  // the session samples the perturbation's force every kDragSteps
  void StartDrag() {
    mjvPerturb* p = &pert_;
    session_.SetDrag([p](const mjModel* m, mjData* d, int* body, double x[6]) {
      const int b = p->select;
      if (b <= 0 || !p->active) return false;
      double* f = d->xfrc_applied + 6 * b;
      double keep[6];
      std::copy(f, f + 6, keep);
      std::fill(f, f + 6, 0.0);
      mjv_applyPerturbForce(m, d, p);
      std::copy(f, f + 6, x);
      std::copy(keep, keep + 6, f);
      *body = b;
      return true;
    });
  }
  void EndDrag() {
    pert_.active = 0;
    session_.SetDrag({});
  }

  void Handle(const InputEvent& e) {
    if (CommonEvent(e, &view_, &quit_, [this](const InputEvent& k) { Key(k); }))
      return;
    switch (e.type) {
      case InputEvent::Type::kButton:
        Button(e);
        break;
      case InputEvent::Type::kMove:
        if (button_ < 0) break;
        if (pert_.active) {
          const int action = pert_.active == mjPERT_ROTATE
                                 ? mjMOUSE_ROTATE_V
                                 : (e.shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V);
          const double h = view_.renderer().height();
          mjv_movePerturb(view_.model(), view_.data(), action, e.dx / h,
                          e.dy / h, &view_.renderer().scene(), &pert_);
        } else {
          view_.MoveCamera(button_, e.shift, e.dx, e.dy);
        }
        break;
      default:
        break;
    }
  }

  void Button(const InputEvent& e) {
    if (!e.press) {
      button_ = -1;
      if (pert_.active) EndDrag();
      return;
    }
    button_ = e.button;
    mjvPerturb& p = pert_;
    if (e.double_click) Select(e);
    if (e.ctrl && p.select > 0 && e.button < 2) {
      mjv_initPerturb(view_.model(), view_.data(), &view_.renderer().scene(),
                      &p);
      p.active = e.button == 1 ? mjPERT_TRANSLATE : mjPERT_ROTATE;
      StartDrag();
    }
  }

  void Select(const InputEvent& e) {
    const mjModel* m = view_.model();
    mjData* d = view_.data();
    render::Renderer& r = view_.renderer();
    mjtNum pos[3];
    int geom = -1, skin = -1;
    const double aspect = static_cast<double>(r.width()) / r.height();
    const int body =
        mjv_select(m, d, &r.options(), aspect, e.x / r.width(),
                   1 - e.y / r.height(), &r.scene(), pos, &geom, &skin);
    mjvPerturb& p = pert_;
    if (body <= 0) {
      p.select = 0;
      return;
    }
    p.select = body;
    // the grabbed point in the body's frame
    mjtNum rel[3];
    mju_sub3(rel, pos, d->xpos + 3 * body);
    mju_mulMatTVec(p.localpos, d->xmat + 9 * body, rel, 3, 3);
    view_.Message(std::string("selected ") + mj_id2name(m, mjOBJ_BODY, body) +
                  " (Ctrl+right drag: force, Ctrl+left drag: torque)");
  }

  void Key(const InputEvent& e) {
    switch (e.key) {
      case Key::kSpace:
        pacer_.TogglePause();
        break;
      case Key::kPeriod:
        if (!pacer_.paused()) pacer_.SetPaused(true);
        pacer_.RequestStep();
        break;
      case Key::kBackspace:
        session_.Restart();
        EndDrag();
        view_.Message("restarted");
        break;
      case Key::kMinus:
        pacer_.Slower();
        break;
      case Key::kEqual:
        pacer_.Faster();
        break;
      case Key::kZero:
        pacer_.RealTime();
        break;
      case Key::kUp:
      case Key::kDown:
      case Key::kLeft:
      case Key::kRight:
      case Key::kX:
        Steer(e);
        break;
      case Key::kI:
      case Key::kK:
      case Key::kJ:
      case Key::kL: {
        Eigen::Vector3d f;
        const double j = kPushImpulses[push_];
        PushForKey(e.key, j, &f);
        session_.Push("trunk", f, kPushDuration);
        view_.Message("push " + Fmt("%g N s", j) + " along " +
                      (f[0] > 0   ? "+x"
                       : f[0] < 0 ? "-x"
                       : f[1] > 0 ? "+y"
                                  : "-y") +
                      Fmt(" at %.3f s", session_.time()));
        break;
      }
      case Key::kLeftBracket:
        push_ = std::max(0, push_ - 1);
        break;
      case Key::kRightBracket:
        push_ =
            std::min(static_cast<int>(std::size(kPushImpulses)) - 1, push_ + 1);
        break;
      default:
        view_.Key(e.key);
        break;
    }
  }

  // a gamepad's sticks steer a walk on commands, a change at most every
  // kGamepadInterval of wall time
  void Gamepad() {
    double lx, ly, rx;
    if (!session_.command_mode() || !win_->Gamepad(&lx, &ly, &rx)) return;
    const Command c = CommandFromSticks(lx, ly, rx, limits_);
    const auto now = Clock::now();
    if (c == session_.command() || Seconds(now - last_pad_) < kGamepadInterval)
      return;
    last_pad_ = now;
    session_.SetCommand(c);
    view_.Message(Fmt("gamepad: vx %.2f m/s", c.vx) +
                  Fmt(" vy %.3f m/s", c.vy) +
                  Fmt(" yaw %.0f deg/s", c.yaw_deg));
  }

  void Steer(const InputEvent& e) {
    if (!session_.command_mode()) {
      view_.Message("this walk is not on velocity commands (gait.command)");
      return;
    }
    Steering st(limits_, session_.command());
    if (!st.Key(e.key, e.shift)) return;
    const auto t0 = Clock::now();
    session_.SetCommand(st.command());
    const Command& c = st.command();
    view_.Message(Fmt("command vx %.2f m/s", c.vx) + Fmt(" vy %.3f m/s", c.vy) +
                  Fmt(" yaw %.0f deg/s", c.yaw_deg) +
                  Fmt(" (re-run to now: %.2f s)", Seconds(Clock::now() - t0)));
  }

  // during Render, from the snapshot only
  void Draw2d(const mjrRect& vp, mjrContext* con) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, vp,
                "time\nphase\nworst motor\nspeed (real)\nframes/s\ncommand\n"
                "push\ncamera",
                values_.c_str(), con);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, vp, status_.c_str(), nullptr,
                con);
    view_.DrawPlots(vp, con);
    view_.DrawHelp(vp, con, kHelpLive, kHelpLiveWhat);
  }

  ViewOptions o_;
  Window* win_;
  View* view_ptr_ = nullptr;
  LiveObserver observer_;
  Session session_;
  View view_;
  Pacer pacer_;
  CommandLimits limits_;
  std::optional<ScriptPlayer> script_;
  int push_ = kDefaultPushIndex;
  int button_ = -1;

  std::mutex mu_;  // the session, the pacer, the perturbation, the script
  std::atomic<bool> quit_{false};
  std::condition_variable shot_cv_;
  std::string shot_file_;  // a script's screenshot waiting for its frame
  int frames_ = 0;
  double render_s_ = 0, show_s_ = 0;  // wall time drawing, showing [s]
  Clock::time_point last_pad_{};
  std::vector<viewer::Key> view_keys_;  // a script's, for the window's thread
  // the perturbation (selection, drag), under the lock; the renderer draws
  // its copy of it
  mjvPerturb pert_;
  std::exception_ptr physics_error_;
  // the snapshot: overlays, panel values, status line
  render::OverlayState overlay_;
  std::string values_, status_;
};

// --------------------------------- replay ----------------------------------

class Replay {
 public:
  Replay(const ViewOptions& o, Window* win)
      : win_(win),
        run_(render::ReadRunFolder(o.target)),
        m_(LoadRunModel()),
        state_(m_.get(), run_.log.columns),
        view_(m_.get(), o.width, o.height, o.target),
        timeline_(Times()) {
    try {
      builder_ =
          std::make_unique<render::OverlayBuilder>(m_.get(), run_.log.columns);
    } catch (const Error&) {
      // no balance columns: no overlays
    }
    view_.plots_ = PlotSeries(run_.log.columns);
    com_ = FindColumn(run_.log.columns, "com_x");
    for (size_t i = 0; i < run_.log.rows(); ++i) {
      Fill(i);
      view_.plots_.Add(run_.log.row(i), view_.overlay.worst_ratio);
    }
    view_.renderer().SetDraw2d(
        [this](const mjrRect& vp, mjrContext* con) { Draw2d(vp, con); });
  }

  int Run() {
    auto last = Clock::now();
    while (!quit_) {
      for (const InputEvent& e : win_->Poll()) Handle(e);
      const auto now = Clock::now();
      timeline_.Advance(Seconds(now - last));
      last = now;
      view_.Tick();
      mjData* d = Fill(timeline_.index());
      view_.FillPlots(timeline_.start(), timeline_.end(), timeline_.time());
      view_.renderer().Render(d, view_.overlays ? &view_.overlay : nullptr);
      win_->Show(view_.renderer().pixels().data());
      view_.RecordFrame();
      view_.ShotIfAsked();
    }
    view_.Close();
    return 0;
  }

 private:
  ModelPtr LoadRunModel() const {
    if (!run_.model_mjb.empty()) {
      ModelPtr m(mj_loadModel(run_.model_mjb.c_str(), nullptr));
      if (!m) throw Error("'" + run_.model_mjb + "': MuJoCo cannot load it");
      return m;
    }
    return LoadModel(run_.model);
  }
  std::vector<double> Times() const {
    std::vector<double> t;
    for (size_t i = 0; i < run_.log.rows(); ++i)
      t.push_back(run_.log.row(i)[0]);
    return t;
  }
  mjData* Fill(size_t i) {
    mjData* d = state_.Set(m_.get(), run_.log.row(i));
    render::OverlayState& o = view_.overlay;
    if (builder_)
      builder_->Fill(m_.get(), d, run_.log.row(i), run_.log.phases[i].c_str(),
                     &o);
    o.time = run_.log.row(i)[0];
    o.capture[0] = o.capture[1] = NAN;
    const double* r0 = i > 0 ? run_.log.row(i - 1) : nullptr;
    if (r0 && com_ >= 0) {
      // the ground under the COM: the plane of the markers (the floor, or
      // the terrain's top there)
      const render::OverlayStyle& st = view_.renderer().overlay_style();
      const double ground =
          st.terrain.empty() ? st.ground_z
                             : SurfaceAt(st.terrain, o.com[0], o.com[1]).height;
      CapturePoint(r0 + com_, o.com, o.time - r0[0], ground, o.capture);
    }
    return d;
  }

  // the timeline bar along the bottom edge
  mjrRect Bar() { return {0, 0, view_.renderer().width(), kTimelineHeight}; }
  bool OnBar(double y) {
    return y >= view_.renderer().height() - kTimelineHeight;
  }

  void Handle(const InputEvent& e) {
    if (CommonEvent(e, &view_, &quit_, [this](const InputEvent& k) { Key(k); }))
      return;
    switch (e.type) {
      case InputEvent::Type::kButton:
        button_ = e.press ? e.button : -1;
        scrubbing_ = e.press && e.button == 0 && OnBar(e.y);
        if (scrubbing_) timeline_.SeekFraction(e.x / view_.renderer().width());
        break;
      case InputEvent::Type::kMove:
        if (scrubbing_)
          timeline_.SeekFraction(e.x / view_.renderer().width());
        else if (button_ >= 0)
          view_.MoveCamera(button_, e.shift, e.dx, e.dy);
        break;
      default:
        break;
    }
  }

  void Key(const InputEvent& e) {
    switch (e.key) {
      case Key::kSpace:
        timeline_.TogglePlay();
        break;
      case Key::kPeriod:
        timeline_.StepSamples(1);
        break;
      case Key::kComma:
        timeline_.StepSamples(-1);
        break;
      case Key::kLeft:
        timeline_.Seek(timeline_.time() - kJumpTime);
        break;
      case Key::kRight:
        timeline_.Seek(timeline_.time() + kJumpTime);
        break;
      case Key::kHome:
      case Key::kBackspace:
        timeline_.Seek(timeline_.start());
        break;
      case Key::kEnd:
        timeline_.Seek(timeline_.end());
        break;
      case Key::kMinus:
        timeline_.Slower();
        break;
      case Key::kEqual:
        timeline_.Faster();
        break;
      default:
        view_.Key(e.key);
        break;
    }
  }

  void Draw2d(const mjrRect& vp, mjrContext* con) {
    const render::OverlayState& s = view_.overlay;
    std::string v = Fmt("%.3f s", timeline_.time()) +
                    Fmt(" / %.3f s", timeline_.end()) + "\n";
    v += PhaseAndWorstMotor(s);
    v += "\n" + Fmt("x%g", timeline_.speed()) +
         (timeline_.playing() ? "" : " (paused)") + "\n" +
         Fmt("%.1f", view_.fps()) + "\n" + view_.camera_name();
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, vp,
                "time\nphase\nworst motor\nplay speed\nframes/s\ncamera",
                v.c_str(), con);
    // the bar: the whole run, the part played, the cursor
    const mjrRect bar = Bar();
    mjr_rectangle(bar, 0.15f, 0.15f, 0.15f, 0.8f);
    mjrRect done = bar;
    done.width = static_cast<int>(timeline_.fraction() * bar.width);
    mjr_rectangle(done, 0.2f, 0.45f, 0.8f, 0.8f);
    const std::string msg = view_.message();
    mjr_overlay(
        mjFONT_NORMAL, mjGRID_BOTTOMLEFT,
        {vp.left, vp.bottom + kTimelineHeight, vp.width, vp.height},
        msg.empty() ? "H: keys; click or drag the bar to scrub" : msg.c_str(),
        nullptr, con);
    view_.DrawPlots(vp, con);
    view_.DrawHelp(vp, con, kHelpReplay, kHelpReplayWhat);
  }

  Window* win_;
  render::RunFolder run_;
  ModelPtr m_;
  render::RowState state_;
  View view_;
  Timeline timeline_;
  std::unique_ptr<render::OverlayBuilder> builder_;
  int button_ = -1;
  int com_ = -1;  // the log's com_x column
  bool scrubbing_ = false;
  std::atomic<bool> quit_{false};
};

}  // namespace

bool IsRunFolder(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode) &&
         stat((path + "/" + kSummary).c_str(), &st) == 0;
}

int RunView(const ViewOptions& o) {
  const bool replay = IsRunFolder(o.target);
  if (replay && !o.script.empty())
    throw Error("kubir view: --script drives a live session, not a replay ('" +
                o.target + "' is a run folder)");
  // the input checked first, then the window: without a display nothing is
  // written
  if (replay) {
    render::ReadRunFolder(o.target);
  } else {
    LoadScenario(ResolveScenarioPath(o.target));
    CheckSessionDuration(o.duration);
    if (!o.script.empty()) LoadScript(o.script);
  }
  Window win(o.width, o.height, "kubir view: " + o.target);
  if (replay) return Replay(o, &win).Run();
  return Live(o, &win).Run();
}

}  // namespace kubir::viewer
