#include "render/replay.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "log/progress.h"
#include "render/frame_clock.h"
#include "render/video_encoder.h"
#include "sim/mujoco_handles.h"
#include "sim/terrain_geoms.h"

namespace kubir::render {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// the run folder, its model loaded
struct Replay {
  RunFolder run;
  ModelPtr m;
  int time_col;

  explicit Replay(const std::string& run_dir) : run(ReadRunFolder(run_dir)) {
    if (!run.model_mjb.empty()) {
      m = ModelPtr(mj_loadModel(run.model_mjb.c_str(), nullptr));
      if (!m) throw Error("'" + run.model_mjb + "': MuJoCo cannot load it");
    } else {
      m = LoadModel(run.model);
    }
    time_col = RequireColumn(run.log.columns, "time", "video");
    CheckModelFitsLog();
  }
  // the model must be the one that ran: as many qpos_ and qvel_ columns as
  // it has coordinates, and the terrain's boxes of summary.json
  void CheckModelFitsLog() const {
    const std::string which = run.model_mjb.empty() ? "'" + run.model + "'"
                                                    : "'" + run.model_mjb + "'";
    auto count = [&](const std::string& prefix) {
      int n = 0;
      while (std::find(run.log.columns.begin(), run.log.columns.end(),
                       prefix + std::to_string(n)) != run.log.columns.end())
        ++n;
      return n;
    };
    const int nq = count("qpos_"), nv = count("qvel_");
    if (nq != m->nq || (nv > 0 && nv != m->nv))
      throw Error("render: the model " + which + " (nq " +
                  std::to_string(m->nq) + ", nv " + std::to_string(m->nv) +
                  ") is not the one of the log '" + run.log_path + "' (nq " +
                  std::to_string(nq) + ", nv " + std::to_string(nv) +
                  "): another run's model?");
    const long boxes = static_cast<long>(TerrainBoxesFromModel(m.get()).size());
    if (run.terrain_boxes >= 0 && boxes != run.terrain_boxes)
      throw Error("render: the model " + which + " has " +
                  std::to_string(boxes) + " terrain boxes, the run's " +
                  "summary.json " + std::to_string(run.terrain_boxes) +
                  ": another run's model?");
  }
  const double* row(size_t i) const { return run.log.row(i); }
  const char* Phase(size_t i) const { return run.log.phases[i].c_str(); }
};

void DrawBar(int done, int total, double elapsed) {
  DrawProgress("kubir render",
               total > 0 ? static_cast<double>(done) / total : 1.0,
               "frame %d / %d  %.1f fps", done, total,
               elapsed > 0 ? done / elapsed : 0.0);
}

}  // namespace

RunFolder ReadRunFolder(const std::string& run_dir) {
  RunFolder run;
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
    run.model = j.at("model").get<std::string>();
    if (j.contains("terrain") && j["terrain"].is_object() &&
        j["terrain"].contains("boxes"))
      run.terrain_boxes = j["terrain"]["boxes"].get<long>();
  } catch (const nlohmann::json::exception& e) {
    throw Error("'" + sum_path + "': " + e.what());
  }
  const std::string log_path = run_dir + "/log.csv";
  if (!std::ifstream(log_path)) {
    throw Error("run folder '" + run_dir + "': no log.csv");
  }
  // the model that ran, when the folder keeps it (runner/run_folder.h)
  if (std::ifstream(run_dir + "/model.mjb"))
    run.model_mjb = run_dir + "/model.mjb";
  run.log = ReadLog(log_path);
  run.log_path = log_path;
  if (run.log.rows() == 0) throw Error("'" + log_path + "': no samples");
  return run;
}

VideoStats RenderRun(const std::string& run_dir, const VideoSettings& settings,
                     int only_frame, std::vector<unsigned char>* frame) {
  Replay rp(run_dir);
  const size_t rows = rp.run.log.rows();
  std::vector<double> times(rows);
  for (size_t i = 0; i < rows; ++i) times[i] = rp.row(i)[rp.time_col];
  if (rows >= 2 && times[1] - times[0] > 1.0 / settings.fps + kFrameTimeSlack) {
    WarnFrameRepeats(times[1] - times[0], settings.fps);
  }
  const std::vector<int> frames = FrameSamples(times, settings.fps, times[0]);
  FrameSink sink(settings, only_frame < 0);
  sink.Begin(rp.m.get(), rp.run.log.columns);
  if (only_frame >= 0) {
    if (only_frame >= static_cast<int>(frames.size()))
      throw Error("render: frame " + std::to_string(only_frame) +
                  " is past the end of the run");
    const size_t i = frames[only_frame];
    sink.Frame(rp.m.get(), rp.row(i), rp.Phase(i), 1);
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
    sink.Frame(rp.m.get(), rp.row(i), rp.Phase(i), copies);
    k += copies;
    const auto now = Clock::now();
    if (settings.progress && now - last_draw > std::chrono::milliseconds(100)) {
      last_draw = now;
      DrawBar(k, total, Seconds(now - t0));
    }
  }
  sink.Close();
  if (settings.progress) {
    DrawBar(total, total, Seconds(Clock::now() - t0));
    std::fprintf(stderr, "\n");
  }
  return sink.stats();
}

void RenderStill(const std::string& run_dir, double t,
                 const std::string& png_path, const VideoSettings& settings) {
  Replay rp(run_dir);
  const size_t rows = rp.run.log.rows();
  size_t i = 0;
  while (i < rows && rp.row(i)[rp.time_col] < t - kFrameTimeSlack) ++i;
  if (i == rows) {
    throw Error("--png t=" + std::to_string(t) + ": past the end of the run (" +
                std::to_string(rp.row(rows - 1)[rp.time_col]) + " s)");
  }
  FrameSink sink(settings, false);
  sink.Begin(rp.m.get(), rp.run.log.columns);
  sink.Frame(rp.m.get(), rp.row(i), rp.Phase(i), 1);
  WritePng(png_path, sink.pixels().data(), settings.width, settings.height);
}

}  // namespace kubir::render
