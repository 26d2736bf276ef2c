// kubir report RUN_DIR [--compare OTHER_RUN]: plots (gnuplot) and an HTML
// page for a finished run, made from its log.csv and summary.json; with
// --compare, a second run's figures and curves beside it.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analytic/motor_load.h"
#include "cli/registry.h"
#include "sim/mujoco_handles.h"

namespace kubir::cli {

namespace {

std::vector<std::string> ReadHeader(const std::string& csv) {
  std::ifstream in(csv);
  if (!in) throw Error("report: cannot read '" + csv + "'");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) cols.push_back(c);
  if (cols.empty() || cols[0] != "time") {
    throw Error("report: '" + csv + "' does not start with a 'time' column");
  }
  return cols;
}

bool Has(const std::vector<std::string>& cols, const std::string& c) {
  return std::find(cols.begin(), cols.end(), c) != cols.end();
}

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

std::string Html(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

std::string Num(const nlohmann::json& v, const char* fmt = "%.4g") {
  if (v.is_null()) return "–";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number()) {
    char b[64];
    std::snprintf(b, sizeof(b), fmt, v.get<double>());
    return b;
  }
  if (v.is_string()) return Html(v.get<std::string>());
  return Html(v.dump());
}

// one gnuplot plot: `series` are (column, title) pairs against time
// one curve: a column against the plot's x column, from the report's
// log.csv unless `csv` names another run's
struct Series {
  std::string col, title, csv = "";
};

struct Plot {
  std::string file, title, ylabel;
  std::vector<Series> series;
  std::string extra =
      "";  // extra gnuplot commands (reference lines, log scale)
  std::string xcol = "time", xlabel = "time [s]";
};

std::string GnuplotScript(const std::string& csv, const std::string& dir,
                          const std::vector<Plot>& plots) {
  std::ostringstream g;
  g << "set datafile separator ','\n"
       "set terminal pngcairo size 1000,420 font 'sans,10' noenhanced\n"
       "set grid lc rgb '#dddddd'\nset key outside right top\n"
       "set border lc rgb '#555555'\n";
  for (const Plot& p : plots) {
    g << "set output '" << dir << "/" << p.file << "'\n";
    g << "set title '" << p.title << "'\nset xlabel '" << p.xlabel
      << "'\nset ylabel '" << p.ylabel << "'\n";
    // each plot starts from the defaults: a range or line set for one
    // plot must not carry over to the next
    g << "set autoscale y\nunset arrow\nunset logscale y\n" << p.extra << "\n";
    g << "plot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
      const Series& s = p.series[i];
      g << (i ? ", " : "") << "'" << (s.csv.empty() ? csv : s.csv)
        << "' using (column('" << p.xcol << "')):(column('" << s.col
        << "')) with lines lw 1.5 title '" << s.title << "'";
    }
    g << "\n";
  }
  return g.str();
}

// a finished run folder's summary.json (throws naming the folder otherwise)
nlohmann::json ReadRun(const std::string& run_dir, const std::string& what) {
  const std::string sum_path = run_dir + "/summary.json";
  if (!Exists(run_dir + "/log.csv") || !Exists(sum_path)) {
    throw Error("report: " + what + "'" + run_dir +
                "' is not a finished run (needs log.csv and summary.json)");
  }
  nlohmann::json sum;
  try {
    std::ifstream(sum_path) >> sum;
  } catch (const std::exception& e) {
    throw Error("report: '" + sum_path + "': " + e.what());
  }
  return sum;
}

void MakeReport(const std::string& run_dir, const std::string& compare_dir) {
  const std::string csv = run_dir + "/log.csv";
  const nlohmann::json sum = ReadRun(run_dir, "");
  const std::vector<std::string> cols = ReadHeader(csv);
  nlohmann::json other = nlohmann::json::object();
  std::vector<std::string> other_cols;
  if (!compare_dir.empty()) {
    other = ReadRun(compare_dir, "--compare ");
    other_cols = ReadHeader(compare_dir + "/log.csv");
  }
  const std::string img = run_dir + "/report";
  mkdir(img.c_str(), 0755);

  // the plots a reader wants first: where it went, balance, motor load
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
                     "set yrange [-0.05:0.15]\nset arrow 1 from graph 0, first "
                     "0.01 to graph 1, first 0.01 nohead lc rgb 'red' dt 2"});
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
  // the top view first: pelvis, model ZMP and contact CoP, each against its own
  // x
  const bool zmp = Has(cols, "zmp_x");
  std::string script =
      GnuplotScript(csv, img, {}) + "set output '" + img +
      "/path.png'\n"
      "set title 'Top view: pelvis path" +
      std::string(zmp ? ", model ZMP and contact CoP" : "") +
      "'\nset xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\nplot '" +
      csv +
      "' using (column('qpos_0')):(column('qpos_1')) with lines lw 2 title "
      "'pelvis'" +
      (zmp ? ", '' using (column('zmp_x')):(column('zmp_y')) with lines lw 1 "
             "title 'model ZMP',"
             " '' using (column('cop_x')):(column('cop_y')) with lines lw 1 "
             "title 'contact CoP'"
           : "") +
      "\nset size noratio\n";
  script += GnuplotScript(csv, img, plots);
  plots.insert(plots.begin(), Plot{"path.png", "Top view", "", {}, ""});
  // the same columns of the compared run, in one plot each
  std::vector<Plot> compared;
  const std::string name_a = Num(sum.value("scenario", nlohmann::json()));
  const std::string name_b = Num(other.value("scenario", nlohmann::json()));
  if (!compare_dir.empty()) {
    const std::string csv_b = compare_dir + "/log.csv";
    struct Compared {
      const char *col, *file, *title, *ylabel, *extra;
    };
    const Compared want[] = {
        {"zmp_margin", "compare_zmp_margin.png",
         "Model ZMP distance inside the support polygon", "margin [m]",
         "set yrange [-0.05:0.15]\nset arrow 1 from graph 0, first 0.01 to "
         "graph 1, first 0.01 nohead lc rgb 'red' dt 2"},
        {"com_y", "compare_com_y.png", "Lateral COM", "y [m]", ""},
        {"zmp_y", "compare_zmp_y.png", "Lateral model ZMP (eq 5.7)", "y [m]",
         "set yrange [-0.3:0.3]"}};
    for (const Compared& c : want) {
      const std::string col = c.col, file = c.file, title = c.title;
      if (!Has(cols, col) || !Has(other_cols, col)) continue;
      compared.push_back(Plot{file,
                              title + ": " + name_a + " and " + name_b,
                              c.ylabel,
                              {{col, name_a}, {col, name_b, csv_b}},
                              c.extra});
    }
    script += GnuplotScript(csv, img, compared);
  }
  const std::string gp = img + "/plots.gp";
  std::ofstream(gp) << script;
  const std::string cmd = "gnuplot '" + gp + "' 2>'" + img + "/gnuplot.log'";
  if (std::system(cmd.c_str()) != 0) {
    throw Error("report: gnuplot failed (is gnuplot installed?), see '" + img +
                "/gnuplot.log'");
  }

  // the page
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset='utf-8'><title>KUBIR-Sim: "
    << Num(sum.value("scenario", nlohmann::json()))
    << "</title><style>"
       "body{font-family:sans-serif;max-width:1060px;margin:2em "
       "auto;color:#222}"
       "table{border-collapse:collapse;margin:1em 0}td,th{padding:3px "
       "10px;border-bottom:1px solid #ddd;text-align:right}"
       "td:first-child,th:first-child{text-align:left}.bad{color:#b00;font-"
       "weight:bold}.ok{color:#070}"
       "img{max-width:100%;border:1px solid #eee;margin:6px "
       "0}</style></head><body>";
  h << "<h1>KUBIR-Sim run: " << Num(sum.value("scenario", nlohmann::json()))
    << "</h1>";
  const bool fell = sum.value("fell", false);
  h << "<p class='" << (fell ? "bad" : "ok") << "'>"
    << (fell ? "Fell at t = " + Num(sum["fall_time"]) + " s (" +
                   Num(sum.value("fall_reason", nlohmann::json())) + ")"
             : std::string("Completed without a fall"))
    << "</p>";
  for (const char* v : {"video.mp4", "walk.mp4"}) {
    if (Exists(run_dir + "/" + v)) {
      h << "<video src='" << v << "' controls width='960'></video>";
      break;
    }
  }
  h << "<table><tr><th>figure</th><th>value</th></tr>";
  const std::pair<const char*, const char*> rows[] = {
      {"sim_time", "simulated time [s]"},
      {"distance_forward_m", "forward distance [m]"},
      {"single_support_time_s", "single-support time [s]"},
      {"zmp_inside_fraction", "single support with model ZMP ≥ 1 cm inside"},
      {"max_loop_gap_m", "largest loop gap [m]"},
      {"realtime_factor", "real-time factor"},
      {"sim_steps_per_s", "steps per wall second"},
      {"seed", "seed"}};
  for (const auto& [key, label] : rows) {
    if (sum.contains(key))
      h << "<tr><td>" << label << "</td><td>" << Num(sum[key]) << "</td></tr>";
  }
  h << "<tr><td>MuJoCo warnings</td><td>"
    << (sum.value("warnings", nlohmann::json::array()).empty()
            ? "none"
            : Num(sum["warnings"]))
    << "</td></tr></table>";

  // the compared run, side by side
  if (!compare_dir.empty()) {
    h << "<h2>Compared with " << Html(name_b) << " (" << Html(compare_dir)
      << ")</h2><table><tr><th>figure</th><th>" << Html(name_a) << "</th><th>"
      << Html(name_b) << "</th></tr>";
    const std::pair<const char*, const char*> crows[] = {
        {"fell", "fell"},
        {"fall_time", "fall time [s]"},
        {"distance_forward_m", "forward distance [m]"},
        {"zmp_inside_fraction", "single support with model ZMP ≥ 1 cm inside"},
        {"max_loop_gap_m", "largest loop gap [m]"}};
    for (const auto& [key, label] : crows) {
      h << "<tr><td>" << label << "</td><td>"
        << Num(sum.value(key, nlohmann::json())) << "</td><td>"
        << Num(other.value(key, nlohmann::json())) << "</td></tr>";
    }
    h << "</table>";
    for (const Plot& p : compared) {
      h << "<h3>" << Html(p.title) << "</h3><img src='report/" << p.file
        << "'>";
    }
  }

  // motor sizing: the thesis's question (§4.1), per joint
  if (sum.contains("joints")) {
    h << "<h2>Motor demand against rating</h2><p>Peak |motor torque| / rated "
         "torque per joint (Table 2.1/2.2); for the screw joints the motor "
         "torque follows eq 4.4 from the screw force. Above 1 the motor is "
         "over its continuous rating.</p><table><tr><th>joint</th><th>peak "
         "|torque| [N m]</th><th>peak demand / rated</th></tr>";
    std::vector<std::pair<double, std::string>> order;
    for (const auto& [name, v] : sum["joints"].items()) {
      order.push_back({v.value("peak_rated_ratio", 0.0), name});
    }
    std::sort(order.rbegin(), order.rend());
    for (const auto& [ratio, name] : order) {
      const auto& v = sum["joints"][name];
      h << "<tr><td>" << Html(name) << "</td><td>" << Num(v["peak_torque_nm"])
        << "</td><td class='" << (ratio > 1 ? "bad" : "") << "'>"
        << Num(v["peak_rated_ratio"], "%.3f") << "</td></tr>";
    }
    h << "</table>";
    const motor_load::ScrewDrive drive;
    h << "<p>Eq 4.4 check: 1000 N of screw force needs "
      << Num(nlohmann::json(motor_load::MotorTorque(drive, 1000.0)), "%.7f")
      << " N m at the motor (lead 2 mm, η 0.9, A = 1/5.8).</p>";
  }
  for (const Plot& p : plots) {
    h << "<h2>" << Html(p.title) << "</h2><img src='report/" << p.file << "'>";
  }
  h << "<p style='color:#888'>Made by <code>kubir report</code> from log.csv "
       "and "
       "summary.json.</p></body></html>\n";
  const std::string out = run_dir + "/report.html";
  std::ofstream(out + ".partial") << h.str();
  if (std::rename((out + ".partial").c_str(), out.c_str()) != 0) {
    throw Error("report: cannot write '" + out + "'");
  }
  std::fprintf(stderr, "kubir report: wrote %s (%zu plots)\n", out.c_str(),
               plots.size() + compared.size());
}

void Register(CLI::App& app) {
  auto run_dir = std::make_shared<std::string>();
  auto compare_dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "report",
      "Plots and an HTML page (report.html) for a finished run folder");
  cmd->add_option("RUN_DIR", *run_dir, "Folder written by `kubir run`")
      ->required();
  cmd->add_option("--compare", *compare_dir,
                  "Another finished run to set beside it (e.g. the same walk "
                  "with the balance loop off): a table and overlaid plots");
  cmd->callback([run_dir, compare_dir] { MakeReport(*run_dir, *compare_dir); });
}

}  // namespace

KUBIR_CLI_COMMAND(40, Register);

}  // namespace kubir::cli
