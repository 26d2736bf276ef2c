// kubir report RUN_DIR [--compare OTHER_RUN]: plots (gnuplot) and an HTML
// page for a finished run, made from its log.csv and summary.json; with
// --compare, a second run's figures and curves beside it. A run that failed
// or was interrupted, or whose log is damaged or empty, gets no report: one
// error naming why, exit 1, and no report.html left in its folder.
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "analytic/motor_load.h"
#include "cli/registry.h"
#include "log/log_reader.h"
#include "log/log_writer.h"
#include "report/optimize_report.h"
#include "report/page.h"
#include "report/plot.h"
#include "report/sweep_report.h"
#include "sim/mujoco_handles.h"
#include "sweep/sweep_run.h"

namespace kubir::cli {

namespace {

using report::Cell;
using report::Plot;
using report::Series;

bool Has(const std::vector<std::string>& cols, const std::string& c) {
  return std::find(cols.begin(), cols.end(), c) != cols.end();
}

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

// a summary value as text (not escaped): "–" if absent
std::string Text(const nlohmann::json& v, const char* fmt = "%.4g") {
  if (v.is_null()) return "–";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number()) return report::Format(v.get<double>(), fmt);
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// the same as a table cell's html
std::string Num(const nlohmann::json& v, const char* fmt = "%.4g") {
  return report::Escape(Text(v, fmt));
}

// a finished run: its folder, summary.json and log.csv's columns
struct Run {
  std::string dir, csv, name;
  nlohmann::json sum;
  std::vector<std::string> cols;
};

// throws naming the folder if it is not a finished run: no summary, a
// failed or interrupted run (its reason from summary.json), a log that is
// damaged or cut inside a row, a log without samples, or a log and summary
// that do not agree on the sample count
Run ReadRun(const std::string& run_dir, const std::string& what) {
  Run r;
  r.dir = run_dir;
  r.csv = run_dir + "/log.csv";
  const std::string sum_path = run_dir + "/summary.json";
  const std::string who = "report: " + what + "'" + run_dir + "'";
  const std::string none = "; no report written";
  if (!Exists(sum_path)) {
    throw Error(who +
                " is not a finished run (needs log.csv and summary.json)");
  }
  try {
    std::ifstream(sum_path) >> r.sum;
  } catch (const std::exception& e) {
    throw Error("report: '" + sum_path + "': " + e.what());
  }
  if (!r.sum.is_object()) {
    throw Error("report: '" + sum_path + "': not a JSON object");
  }
  // only a completed run has figures to report (fell or not)
  const nlohmann::json status = r.sum.value("status", nlohmann::json());
  if (status != "completed") {
    const nlohmann::json error = r.sum.value("error", nlohmann::json());
    throw Error(who + " holds no finished run: summary.json 'status' is " +
                status.dump() + " (" +
                (error.is_string() ? error.get<std::string>()
                                   : std::string("no reason given")) +
                ")" + none);
  }
  if (!Exists(r.csv)) {
    throw Error(who +
                " is not a finished run (needs log.csv and summary.json)");
  }
  LogTable log;
  try {
    log = ReadLog(r.csv);
  } catch (const Error& e) {
    throw Error(who + ": log.csv is damaged: " + e.what() + none);
  }
  if (log.rows() == 0) {
    throw Error(who + ": '" + r.csv +
                "' has a header and no samples: nothing to plot" + none);
  }
  const nlohmann::json samples = r.sum.value("samples", nlohmann::json());
  if (samples.is_number_integer() &&
      samples.get<long long>() != static_cast<long long>(log.rows())) {
    throw Error(who + ": '" + r.csv + "' has " + std::to_string(log.rows()) +
                " rows, summary.json 'samples' says " + samples.dump() +
                " (not the same run?)" + none);
  }
  r.cols = log.columns;
  if (log.has_phase) r.cols.push_back(kPhaseColumn);
  r.name = Text(r.sum.value("scenario", nlohmann::json()));
  return r;
}

const char kMarginRange[] =
    "set yrange [-0.05:0.15]\nset arrow 1 from graph 0, first 0.01 to graph "
    "1, first 0.01 nohead lc rgb 'red' dt 2";

// the top view: pelvis, model ZMP and contact CoP, each against its own x
Plot TopView(const Run& run) {
  const bool zmp = Has(run.cols, "zmp_x");
  Plot p{"path.png",
         std::string("Top view: pelvis path") +
             (zmp ? ", model ZMP and contact CoP" : ""),
         "y [m]",
         {{"qpos_1", "pelvis", "", "lines lw 2", "qpos_0"}}};
  if (zmp) {
    p.series.push_back({"zmp_y", "model ZMP", "", "lines lw 1", "zmp_x"});
    p.series.push_back({"cop_y", "contact CoP", "", "lines lw 1", "cop_x"});
  }
  p.xlabel = "x [m]";
  p.equal_axes = true;
  return p;
}

// the plots a reader wants first: where it went, balance, motor load
std::vector<Plot> TimePlots(const Run& run) {
  const std::vector<std::string>& cols = run.cols;
  std::vector<Plot> plots;
  if (Has(cols, "zmp_x")) {
    for (const char* axis : {"y", "x"}) {
      const std::string k = axis;
      Plot p{"balance_" + k + ".png",
             std::string(k == "y" ? "Lateral" : "Forward") +
                 " balance: COM, model ZMP, contact CoP",
             k + " [m]",
             {{"com_" + k, "COM"},
              {"zmp_" + k, "model ZMP (eq 5.7)"},
              {"cop_" + k, "contact CoP"}},
             "unset arrow"};
      // a controller that logs its balance loop (walk): its command beside
      if (Has(cols, "sig_zmp_dcm_" + k)) {
        p.series.push_back(
            {"sig_zmp_dcm_" + k, "ZMP commanded by the balance loop"});
      }
      if (Has(cols, "sig_com_target_" + k)) {
        p.series.push_back(
            {"sig_com_target_" + k, "COM target (pendulum reference)"});
      }
      plots.push_back(p);
    }
    plots.push_back({"zmp_margin.png",
                     "Model ZMP distance inside the support polygon",
                     "margin [m]",
                     {{"zmp_margin", "ZMP margin"}},
                     kMarginRange});
  }
  Plot ratio{"rated_ratio.png",
             "Screw motors: demand / rated torque (eq 4.4, Table 2.1)",
             "|motor torque| / rated",
             {},
             "set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead lc "
             "rgb 'red' dt 2"};
  Plot torque{
      "leg_torque.png", "Leg joint torques", "torque [N m]", {}, "unset arrow"};
  Plot screw{"screw_force.png",
             "Ball-screw axial forces",
             "force [N]",
             {},
             "unset arrow"};
  for (const char* side : {"left", "right"}) {
    for (const char* j :
         {"thigh", "knee", "ankle_pitch", "waist_roll", "ankle_roll"}) {
      const std::string n = std::string(side) + "_" + j;
      if (Has(cols, n + "_rated_ratio")) {
        ratio.series.push_back({n + "_rated_ratio", n});
        screw.series.push_back({n + "_screw_f", n});
      }
      if (Has(cols, n + "_tau")) torque.series.push_back({n + "_tau", n});
    }
  }
  if (!ratio.series.empty()) plots.push_back(ratio);
  if (!screw.series.empty()) plots.push_back(screw);
  if (!torque.series.empty()) plots.push_back(torque);
  if (Has(cols, "max_loop_gap")) {
    plots.push_back({"loop_gap.png",
                     "Largest four-bar loop gap",
                     "gap [m]",
                     {{"max_loop_gap", "max loop gap"}},
                     "unset arrow\nset logscale y"});
  }
  return plots;
}

// the torque-speed plane's density: the share of the log's samples in each
// of kPlaneBins x kPlaneBins cells over [-x, x] rpm x [-y, y] N m (points
// outside go to the edge cells), every cell written (`with image` needs the
// full grid), to `csv` as rpm,torque_nm,share
constexpr int kPlaneBins = 60;
void WritePlaneDensity(const LogTable& log, int c_rpm, int c_current, double kM,
                       double x, double y, const std::string& csv) {
  std::vector<double> share(kPlaneBins * kPlaneBins, 0);
  const auto bin = [](double v, double half) {
    const int b =
        static_cast<int>(std::floor((v + half) / (2 * half) * kPlaneBins));
    return std::clamp(b, 0, kPlaneBins - 1);
  };
  for (size_t k = 0; k < log.rows(); ++k) {
    const double* r = log.row(k);
    share[bin(kM * r[c_current], y) * kPlaneBins + bin(r[c_rpm], x)] +=
        1.0 / static_cast<double>(log.rows());
  }
  std::ofstream f(csv);
  f << "rpm,torque_nm,share\n";
  for (int j = 0; j < kPlaneBins; ++j) {
    for (int i = 0; i < kPlaneBins; ++i) {
      f << -x + (i + 0.5) * 2 * x / kPlaneBins << ","
        << -y + (j + 0.5) * 2 * y / kPlaneBins << ","
        << share[j * kPlaneBins + i] << "\n";
    }
  }
  if (!f) throw Error("report: cannot write '" + csv + "'");
}

// a DC drive's envelope on the torque-speed plane [-x, x] rpm x [-y, y] N m
// as gnuplot arrows, from its summary.json joint `v`: the motoring and
// braking lines of the supply U at 25 C (torque kM (+-U - n / kn) / R,
// falling with speed, drawn where they are inside the plot: torque +-y at
// kn (u -+ y R / kM)) in red, the current limit kM I_lim in orange, the rated
// torque in green (dashed)
std::string EnvelopeLines(const nlohmann::json& v, double x, double y,
                          double lw) {
  const double kM = v["kM_nm_per_a"], kn = v["kn_rpm_per_v"],
               R = v["resistance_ohm"], U = v["supply_voltage_v"],
               I = v["current_limit_a"], M = v["rated_torque_nm"];
  std::ostringstream e;
  for (double u : {U, -U}) {
    const double a = std::max(-x, kn * (u - y * R / kM)),
                 b = std::min(x, kn * (u + y * R / kM));
    if (a >= b) continue;
    e << "set arrow from " << a << "," << kM * (u - a / kn) / R << " to " << b
      << "," << kM * (u - b / kn) / R << " nohead lc rgb 'red' lw " << lw
      << " front\n";
  }
  for (const auto& [t, style] :
       {std::pair<double, const char*>{kM * I, "lc rgb 'orange'"},
        {M, "lc rgb 'dark-green' dt 2"}}) {
    for (double w : {t, -t}) {
      e << "set arrow from " << -x << "," << w << " to " << x << "," << w
        << " nohead " << style << " lw " << lw << " front\n";
    }
  }
  return e.str();
}

// with dc_motor drives (summary.json `drives`): per motor group (the left
// side's) the torque-speed plane, motor torque kM I [N m at the shaft]
// against motor speed [rpm], the run's operating points as a density (share
// of the samples per cell), the motoring and braking voltage lines at 25 C,
// the current limit and the rated torque; then winding temperature and
// electrical power over time. The density files go to `img`.
std::vector<Plot> DrivePlots(const Run& run, const LogTable& log,
                             const std::string& img) {
  std::vector<Plot> plots;
  const nlohmann::json d = run.sum.value("drives", nlohmann::json());
  if (!d.is_object() || d.value("model", "") != "dc_motor") return plots;
  const nlohmann::json& joints = d["joints"];
  Plot temp{"drive_temp.png",
            "Drives: winding temperature",
            "winding [C]",
            {},
            "unset arrow"};
  Plot power{"drive_power.png",
             "Drives: electrical power U I",
             "power [W]",
             {},
             "unset arrow"};
  for (const char* j : {"knee", "ankle_pitch", "thigh", "waist_roll",
                        "waist_yaw", "ankle_roll"}) {
    const std::string n = std::string("left_") + j;
    if (!joints.contains(n) || !joints[n].contains("kM_nm_per_a") ||
        !Has(run.cols, n + "_current"))
      continue;
    const nlohmann::json& v = joints[n];
    const double kM = v["kM_nm_per_a"], kn = v["kn_rpm_per_v"],
                 U = v["supply_voltage_v"], I = v["current_limit_a"];
    const double n0 = kn * U, x = 1.3 * n0, y = 1.3 * kM * I;
    const std::string csv = img + "/drive_plane_" + j + ".csv";
    WritePlaneDensity(log, log.Require(n + "_motor_rpm"),
                      log.Require(n + "_current"), kM, x, y, csv);
    std::ostringstream e;
    e << "unset arrow\nset xrange [" << -x << ":" << x << "]\n"
      << "set yrange [" << -y << ":" << y << "]\n"
      << "set palette defined (0 'white', 1 '#9ecae1', 2 '#08306b')\n"
      << "set cbrange [0:*]\nset cblabel 'share of the samples'\n";
    e << EnvelopeLines(v, x, y, 1.5);
    Plot p{"drive_plane_" + std::string(j) + ".png",
           n + " " + Text(v["motor"]) + " " + report::Format(U, "%g") +
               " V: voltage lines (red), current limit (orange), rated "
               "(green)",
           "motor torque kM I [N m]",
           {{"torque_nm", "operating points (share per cell)", csv, "image",
             "rpm", "share"}},
           e.str()};
    p.xlabel = "motor speed [rpm]";
    plots.push_back(p);
    temp.series.push_back({n + "_winding_temp", n});
    power.series.push_back({n + "_power", n});
  }
  if (!temp.series.empty()) {
    plots.push_back(temp);
    plots.push_back(power);
  }
  return plots;
}

// the leg-pitch drive groups whose two motors share one torque-speed
// figure (EnvelopePlots)
constexpr const char* kLegPitchGroups[] = {"thigh", "knee", "ankle_pitch"};

// one side's operating points for EnvelopePlots: every sample's cell of a
// kPointGrid x kPointGrid grid over the plot [-x, x] x [-y, y] is drawn
// once, at the first sample in it (so a long log's extremes all show while
// the file stays small), to `csv` as rpm,torque_nm
constexpr int kPointGrid = 500;
size_t WriteOperatingPoints(const LogTable& log, int c_rpm, int c_current,
                            double kM, double x, double y,
                            const std::string& csv) {
  std::vector<char> seen(kPointGrid * kPointGrid, 0);
  const auto cell = [](double v, double half) {
    const int b =
        static_cast<int>(std::floor((v + half) / (2 * half) * kPointGrid));
    return std::clamp(b, 0, kPointGrid - 1);
  };
  std::ofstream f(csv);
  f << "rpm,torque_nm\n";
  f.precision(17);  // round-trip: the points are the log's own
  size_t written = 0;
  for (size_t k = 0; k < log.rows(); ++k) {
    const double* r = log.row(k);
    const double rpm = r[c_rpm], torque = kM * r[c_current];
    char& s = seen[cell(torque, y) * kPointGrid + cell(rpm, x)];
    if (s) continue;
    s = 1;
    f << rpm << "," << torque << "\n";
    ++written;
  }
  if (!f) throw Error("report: cannot write '" + csv + "'");
  return written;
}

// why a run has no leg-pitch torque-speed figures ("" if it has them)
std::string NoEnvelopeReason(const Run& run) {
  const nlohmann::json d = run.sum.value("drives", nlohmann::json());
  const std::string model =
      d.is_object() ? d.value("model", std::string("none"))
                    : std::string("none (no drives in summary.json)");
  if (model != "dc_motor") {
    return "this run's drives are '" + model +
           "' (summary.json drives.model): an ideal drive has no motor "
           "speed, current or voltage line to plot; run it with `drives: "
           "dc_motor` (the default)";
  }
  for (const char* g : kLegPitchGroups) {
    for (const char* side : {"left_", "right_"}) {
      const std::string n = side + std::string(g);
      if (d["joints"].contains(n) && d["joints"][n].contains("kM_nm_per_a") &&
          Has(run.cols, n + "_motor_rpm") && Has(run.cols, n + "_current"))
        return "";
    }
  }
  return "no leg-pitch joint (thigh, knee, ankle pitch) has a DC motor with "
         "its _motor_rpm and _current columns in log.csv";
}

// with dc_motor drives, per leg-pitch group (thigh, knee, ankle pitch) one
// figure of both sides' motors on the torque-speed plane: the run's
// operating points (log.csv `_motor_rpm` against kM `_current`, the motor's
// torque at the shaft) against the drive's envelope from summary.json: the
// lines of the supply voltage U at 25 C (torque kM (+-U - n / kn) / R: from
// the no-load speed kn U to the stall torque kM U / R, motoring and
// braking), the current limit kM I_lim, the rated (continuous) torque, and
// the speed limits at the shaft where the drive has them (the gearhead's
// input, the RV's or Harmonic Drive's input x the gearhead ratio)
std::vector<Plot> EnvelopePlots(const Run& run, const LogTable& log,
                                const std::string& img) {
  std::vector<Plot> plots;
  if (!NoEnvelopeReason(run).empty()) return plots;
  const nlohmann::json& joints = run.sum["drives"]["joints"];
  for (const char* g : kLegPitchGroups) {
    std::vector<std::string> sides;
    for (const char* side : {"left_", "right_"}) {
      const std::string n = side + std::string(g);
      if (joints.contains(n) && joints[n].contains("kM_nm_per_a") &&
          Has(run.cols, n + "_motor_rpm") && Has(run.cols, n + "_current"))
        sides.push_back(n);
    }
    if (sides.empty()) continue;
    // the envelope is the first side's (drive_overrides act on a group,
    // both sides alike)
    const nlohmann::json& v = joints[sides[0]];
    const double kM = v["kM_nm_per_a"], kn = v["kn_rpm_per_v"],
                 R = v["resistance_ohm"], U = v["supply_voltage_v"],
                 I = v["current_limit_a"], M = v["rated_torque_nm"];
    const double n_in = v.value("max_input_speed_rpm", 0.0),
                 n_red = v.value("reducer_max_motor_speed_rpm", 0.0);
    // the plot: every limit and every sample inside, with a margin
    constexpr double kMargin = 1.15;
    double x = std::max({kn * U, n_in, n_red}), y = kM * I;
    for (const std::string& n : sides) {
      const int c_rpm = log.Require(n + "_motor_rpm"),
                c_cur = log.Require(n + "_current");
      const double kMs = joints[n]["kM_nm_per_a"];
      for (size_t k = 0; k < log.rows(); ++k) {
        x = std::max(x, std::fabs(log.row(k)[c_rpm]));
        y = std::max(y, std::fabs(kMs * log.row(k)[c_cur]));
      }
    }
    x *= kMargin;
    y *= kMargin;
    std::ostringstream e;
    e << "unset arrow\nset xrange [" << -x << ":" << x << "]\n"
      << "set yrange [" << -y << ":" << y << "]\n";
    e << EnvelopeLines(v, x, y, 2);
    std::string limits;
    for (const auto& [n, what, colour] :
         {std::tuple<double, const char*, const char*>{
              n_in, "gearhead input limit", "purple"},
          {n_red, "reducer input limit", "brown"}}) {
      if (n <= 0) continue;
      for (double w : {n, -n}) {
        e << "set arrow from " << w << "," << -y << " to " << w << "," << y
          << " nohead lc rgb '" << colour << "' dt 4 lw 1.5 front\n";
      }
      limits += std::string("; ") + what + " " + report::Format(n, "%.0f") +
                " rpm (" + colour + ")";
    }
    // the envelope's figures in a label inside the plot (the title holds
    // only what the figure is)
    const std::string line1 = report::Format(U, "%g") +
                              " V line at 25 C (red): no-load " +
                              report::Format(kn * U, "%.0f") + " rpm, stall " +
                              report::Format(kM * U / R, "%.3g") + " N m",
                      line2 =
                          "current limit " + report::Format(kM * I, "%.3g") +
                          " N m (orange); rated " + report::Format(M, "%.3g") +
                          " N m (green)" + limits;
    e << "set style textbox opaque noborder\n"
      << "set label 1 " << report::GnuplotString(line1)
      << " at graph 0.01, graph 0.96 left front boxed\n"
      << "set label 2 " << report::GnuplotString(line2)
      << " at graph 0.01, graph 0.90 left front boxed\n";
    Plot p{"drive_envelope_" + std::string(g) + ".png",
           std::string(g) + " motors " + Text(v["motor"]) + " at " +
               report::Format(U, "%g") +
               " V, both sides: operating points against the envelope",
           "motor torque kM I [N m]",
           {},
           e.str()};
    for (const std::string& n : sides) {
      const std::string csv = img + "/drive_envelope_" + n + ".csv";
      WriteOperatingPoints(log, log.Require(n + "_motor_rpm"),
                           log.Require(n + "_current"),
                           joints[n]["kM_nm_per_a"], x, y, csv);
      p.series.push_back({"torque_nm", n, csv,
                          n.rfind("left_", 0) == 0
                              ? "points pt 7 ps 0.3 lc rgb '#1f77b4'"
                              : "points pt 7 ps 0.3 lc rgb '#d62728'",
                          "rpm"});
    }
    p.xlabel = "motor speed [rpm]";
    plots.push_back(p);
  }
  return plots;
}

// the same columns of both runs, in one plot each
std::vector<Plot> ComparedPlots(const Run& a, const Run& b) {
  struct Compared {
    const char *col, *file, *title, *ylabel, *extra;
  };
  const Compared want[] = {
      {"zmp_margin", "compare_zmp_margin.png",
       "Model ZMP distance inside the support polygon", "margin [m]",
       kMarginRange},
      {"com_y", "compare_com_y.png", "Lateral COM", "y [m]", ""},
      {"zmp_y", "compare_zmp_y.png", "Lateral model ZMP (eq 5.7)", "y [m]",
       "set yrange [-0.3:0.3]"}};
  std::vector<Plot> compared;
  for (const Compared& c : want) {
    const std::string col = c.col, file = c.file, title = c.title;
    if (!Has(a.cols, col) || !Has(b.cols, col)) continue;
    compared.push_back(Plot{file,
                            title + ": " + a.name + " and " + b.name,
                            c.ylabel,
                            {{col, a.name}, {col, b.name, b.csv}},
                            c.extra});
  }
  return compared;
}

// the run's figures: outcome, video, summary table
void SummarySection(const Run& run, report::Page* page) {
  const nlohmann::json& sum = run.sum;
  const bool fell = sum.value("fell", false);
  page->Paragraph(fell ? "Fell at t = " + Num(sum["fall_time"]) + " s (" +
                             Num(sum.value("fall_reason", nlohmann::json())) +
                             ")"
                       : std::string("Completed without a fall"),
                  fell ? "bad" : "ok");
  for (const char* v : {"video.mp4", "walk.mp4"}) {
    if (Exists(run.dir + "/" + v)) {
      page->Raw("<video src='" + std::string(v) +
                "' controls width='960'></video>");
      break;
    }
  }
  const std::pair<const char*, const char*> keys[] = {
      {"sim_time", "simulated time [s]"},
      {"distance_forward_m", "forward distance [m]"},
      {"generator", "pattern generator"},
      {"mean_forward_speed_mps",
       "mean forward speed, first lift-off to last touchdown [m/s]"},
      {"single_support_time_s",
       "single-support time (one foot in contact) [s]"},
      {"zmp_inside_fraction", "single support with model ZMP ≥ 1 cm inside"},
      {"planned_single_support_time_s", "planned single-support time [s]"},
      {"zmp_inside_planned_single_support_fraction",
       "planned single support with model ZMP ≥ 1 cm inside"},
      {"max_loop_gap_m", "largest loop gap [m]"},
      {"realtime_factor", "real-time factor"},
      {"sim_steps_per_s", "steps per wall second"},
      {"seed", "seed"}};
  std::vector<std::vector<Cell>> rows;
  for (const auto& [key, label] : keys) {
    if (sum.contains(key)) rows.push_back({{label}, {Num(sum[key])}});
  }
  rows.push_back({{"MuJoCo warnings"},
                  {sum.value("warnings", nlohmann::json::array()).empty()
                       ? "none"
                       : Num(sum["warnings"])}});
  page->Table({"figure", "value"}, rows);
}

// the compared run, side by side: a table, then the overlaid curves
void ComparedSection(const Run& a, const Run& b,
                     const std::vector<Plot>& compared, report::Page* page) {
  page->Raw("<h2>Compared with " + report::Escape(b.name) + " (" +
            report::Escape(b.dir) + ")</h2>");
  const std::pair<const char*, const char*> keys[] = {
      {"fell", "fell"},
      {"fall_time", "fall time [s]"},
      {"distance_forward_m", "forward distance [m]"},
      {"mean_forward_speed_mps", "mean forward speed [m/s]"},
      {"zmp_inside_fraction", "single support with model ZMP ≥ 1 cm inside"},
      {"zmp_inside_planned_single_support_fraction",
       "planned single support with model ZMP ≥ 1 cm inside"},
      {"max_loop_gap_m", "largest loop gap [m]"}};
  std::vector<std::vector<Cell>> rows;
  for (const auto& [key, label] : keys) {
    rows.push_back({{label},
                    {Num(a.sum.value(key, nlohmann::json()))},
                    {Num(b.sum.value(key, nlohmann::json()))}});
  }
  page->Table({"figure", a.name, b.name}, rows);
  for (const Plot& p : compared) {
    page->Heading(3, p.title);
    page->Image("report/" + p.file);
  }
}

// motor sizing: the thesis's question (§4.1), per joint
void MotorSection(const Run& run, report::Page* page) {
  const nlohmann::json& joints = run.sum["joints"];
  page->Heading(2, "Motor demand against rating");
  page->Paragraph(
      "Peak |motor torque| / rated torque per joint (Table 2.1/2.2); for the "
      "screw joints the motor torque follows eq 4.4 from the screw force. "
      "Above 1 the motor is over its continuous rating.");
  std::vector<std::pair<double, std::string>> order;
  for (const auto& [name, v] : joints.items()) {
    order.push_back({v.value("peak_rated_ratio", 0.0), name});
  }
  std::sort(order.rbegin(), order.rend());
  std::vector<std::vector<Cell>> rows;
  for (const auto& [ratio, name] : order) {
    const nlohmann::json& v = joints[name];
    rows.push_back(
        {{report::Escape(name)},
         {Num(v["peak_torque_nm"])},
         {Num(v["peak_rated_ratio"], "%.3f"), ratio > 1 ? "bad" : ""}});
  }
  page->Table({"joint", "peak |torque| [N m]", "peak demand / rated"}, rows);
  if (run.sum.contains("model_overrides")) {
    // the ratings and leads above are the overridden ones
    page->Paragraph(
        "This run's model was changed by the scenario's model_overrides "
        "(ratings, ctrl ranges, screw leads, masses; summary.json lists each "
        "changed actuator): " +
        report::Escape(run.sum["model_overrides"]
                           .value("motors", nlohmann::json::object())
                           .dump()) +
        ", body mass x " +
        Num(run.sum["model_overrides"].value("body_mass_scale",
                                             nlohmann::json(1.0))) +
        ". The check below is the model's own lead.");
  }
  const motor_load::ScrewDrive drive;
  page->Paragraph(
      "Eq 4.4 check: 1000 N of screw force needs " +
      report::Format(motor_load::MotorTorque(drive, 1000.0), "%.7f") +
      " N m at the motor (lead 2 mm, η 0.9, A = 1/5.8).");
}

// a sweep folder (DIR/points.json): its table rebuilt from the run folders,
// then the heat maps and figures against the axes
void MakeSweepReport(const std::string& dir, const std::string& compare_dir) {
  if (!compare_dir.empty())
    throw Error("report: '" + dir +
                "' is a sweep folder: --compare takes two run folders");
  CollectSweep(dir);
  const std::vector<std::string> plots = report::WriteSweepReport(dir);
  std::fprintf(stderr,
               "kubir report: wrote %s/report.html (sweep, %zu plots)\n",
               dir.c_str(), plots.size());
}

void MakeReport(const std::string& run_dir, const std::string& compare_dir) {
  // an optimisation folder (DIR/optimize.json, docs/OPTIMIZE.md)
  if (report::IsOptimizeFolder(run_dir)) {
    if (!compare_dir.empty())
      throw Error("report: '" + run_dir +
                  "' is an optimisation folder: --compare takes two run "
                  "folders");
    const std::vector<std::string> plots = report::WriteOptimizeReport(run_dir);
    std::fprintf(stderr,
                 "kubir report: wrote %s/report.html (optimisation, %zu "
                 "plots)\n",
                 run_dir.c_str(), plots.size());
    return;
  }
  if (Exists(run_dir + "/points.json")) {
    MakeSweepReport(run_dir, compare_dir);
    return;
  }
  // an earlier report in this folder goes first: a report that fails leaves
  // none, never an old one that looks new (the page is written under a
  // temporary name and renamed at the end)
  const std::string out = run_dir + "/report.html";
  if (std::remove(out.c_str()) != 0 && errno != ENOENT) {
    throw Error("report: cannot remove the earlier '" + out +
                "': " + std::strerror(errno));
  }

  // the run (and the compared one)
  const Run run = ReadRun(run_dir, "");
  const bool compare = !compare_dir.empty();
  const Run other = compare ? ReadRun(compare_dir, "--compare ") : Run{};
  const std::string img = run_dir + "/report";
  mkdir(img.c_str(), 0755);

  // the plots
  std::vector<Plot> plots = TimePlots(run);
  plots.insert(plots.begin(), TopView(run));
  // the drives' figures read the whole log (once: a 10-minute log is
  // 120 000 rows)
  const nlohmann::json drives = run.sum.value("drives", nlohmann::json());
  const LogTable log =
      drives.is_object() && drives.value("model", "") == "dc_motor"
          ? ReadLog(run.csv)
          : LogTable{};
  for (const Plot& p : DrivePlots(run, log, img)) plots.push_back(p);
  const std::string no_envelope = NoEnvelopeReason(run);
  const std::vector<Plot> envelope =
      no_envelope.empty() ? EnvelopePlots(run, log, img) : std::vector<Plot>{};
  const std::vector<Plot> compared =
      compare ? ComparedPlots(run, other) : std::vector<Plot>{};
  report::RunGnuplot(img + "/plots.gp",
                     report::GnuplotPreamble() +
                         report::GnuplotPlots(run.csv, img, plots) +
                         report::GnuplotPlots(run.csv, img, envelope) +
                         report::GnuplotPlots(run.csv, img, compared),
                     img + "/gnuplot.log", "report");

  // the page: summary, compared run, motor table, plots
  report::Page page("KUBIR-Sim: " + run.name, "KUBIR-Sim run: " + run.name);
  SummarySection(run, &page);
  if (compare) ComparedSection(run, other, compared, &page);
  if (run.sum.contains("joints")) MotorSection(run, &page);
  page.Heading(2, "Leg-pitch drives on their torque-speed planes");
  if (envelope.empty()) {
    page.Paragraph(
        "No torque-speed figures: " + report::Escape(no_envelope) + ".", "bad");
  } else {
    page.Paragraph(
        "Each figure: both sides' motors of one leg-pitch drive group, every "
        "logged sample (motor speed, motor torque kM I at the shaft; one "
        "point per occupied cell of a " +
        std::to_string(kPointGrid) + " × " + std::to_string(kPointGrid) +
        " grid over the plot) against the drive's envelope. Outside the red "
        "lines the supply cannot drive the current; outside the orange ones "
        "the amplifier limits it.");
  }
  for (const Plot& p : envelope) {
    page.Heading(3, p.title);
    page.Image("report/" + p.file);
  }
  for (const Plot& p : plots) {
    page.Heading(2, p.file == "path.png" ? "Top view" : p.title);
    page.Image("report/" + p.file);
  }
  page.Write(out,
             "Made by <code>kubir report</code> from log.csv and "
             "summary.json.",
             "report");
  std::fprintf(stderr, "kubir report: wrote %s (%zu plots)\n", out.c_str(),
               plots.size() + envelope.size() + compared.size());
}

void Register(CLI::App& app) {
  auto run_dir = std::make_shared<std::string>();
  auto compare_dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "report",
      "Plots and an HTML page (report.html) for a completed run folder, or "
      "for a sweep folder (heat maps over its axes); a failed or interrupted "
      "run, or a damaged or empty log, is refused (exit 1) and leaves no "
      "report.html");
  cmd->add_option("RUN_DIR", *run_dir,
                  "Folder written by `kubir run` (or `kubir sweep --out`)")
      ->required();
  cmd->add_option("--compare", *compare_dir,
                  "Another finished run to set beside it (e.g. the same walk "
                  "with the balance loop off): a table and overlaid plots");
  cmd->callback([run_dir, compare_dir] { MakeReport(*run_dir, *compare_dir); });
}

}  // namespace

KUBIR_CLI_COMMAND(40, Register);

}  // namespace kubir::cli
