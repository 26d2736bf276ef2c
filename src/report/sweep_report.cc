// The sweep report (see sweep_report.h)
#include "report/sweep_report.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "report/page.h"
#include "report/plot.h"
#include "sim/error.h"

namespace kubir::report {

namespace {

using json = nlohmann::json;

// one curve per combination of the other axes up to this many; beyond,
// every point in one cloud (a legend of dozens of curves helps no one)
constexpr size_t kMaxCurves = 8;
// heat maps: the first pairs of axes only
constexpr size_t kMaxHeatMaps = 3;

bool ParseNumber(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(*v);
}

// the last key of a path: "controller.params.gait.step_length" ->
// "step_length", "disturbances[0].force" -> "force"
std::string Short(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string s = dot == std::string::npos ? path : path.substr(dot + 1);
  const size_t br = s.find('[');
  return br == std::string::npos || br == 0 ? s : s.substr(0, br);
}

// one point of sweep.json, as the report reads it
struct Point {
  int index = 0;
  std::vector<std::string> values;  // per axis
  bool completed = false, fell = false;
  std::map<std::string, double> fig;  // numeric figures present
};

double FigureOr(const Point& p, const std::string& key, double dflt) {
  const auto it = p.fig.find(key);
  return it == p.fig.end() ? dflt : it->second;
}

// an outcome against one axis: a figure of the point (the larger of the two
// sides for a joint kind)
struct Outcome {
  std::string key, title, ylabel;
  bool ratio;  // a demand / rated figure: the rating drawn at 1
};

double OutcomeOf(const Point& p, const Outcome& o, bool* has) {
  if (!o.ratio) {
    *has = p.fig.count(o.key) > 0;
    return FigureOr(p, o.key, NAN);
  }
  // "knee" -> peak_ratio_*, "p95:knee" -> p95_ratio_*
  const bool p95 = o.key.rfind("p95:", 0) == 0;
  const std::string stat = p95 ? "p95_ratio_" : "peak_ratio_";
  const std::string joint = p95 ? o.key.substr(4) : o.key;
  const std::string l = stat + "left_" + joint, r = stat + "right_" + joint;
  *has = p.fig.count(l) || p.fig.count(r);
  return std::max(FigureOr(p, l, 0), FigureOr(p, r, 0));
}

// an outcome's key as a file and column name ("p95:knee" -> "p95_knee")
std::string Slug(std::string key) {
  std::replace(key.begin(), key.end(), ':', '_');
  return key;
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw Error("report: cannot write '" + path + "'");
}

std::vector<Point> ReadPoints(const json& j, size_t n_axes) {
  std::vector<Point> pts;
  const std::vector<std::string> axes = j["axes"];
  for (const json& r : j["points"]) {
    Point p;
    p.index = r.value("index", 0);
    for (size_t k = 0; k < n_axes; ++k) {
      const json& v = r["values"];
      p.values.push_back(v.contains(axes[k]) && v[axes[k]].is_string()
                             ? v[axes[k]].get<std::string>()
                             : "");
    }
    p.completed = r.value("status", "") == "completed";
    p.fell = r.contains("fell") && r["fell"].is_boolean() && r["fell"];
    for (auto it = r.begin(); it != r.end(); ++it)
      if (it->is_number() && it.key() != "index")
        p.fig[it.key()] = it->get<double>();
    pts.push_back(std::move(p));
  }
  return pts;
}

json ReadSweepJson(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw Error("report: '" + path +
                "' not found (run `kubir sweep collect` on the folder)");
  std::stringstream s;
  s << in.rdbuf();
  const json j = json::parse(s.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("axes") ||
      !j["axes"].is_array() || !j.contains("points") || !j["points"].is_array())
    throw Error("report: '" + path +
                "' is damaged (run `kubir sweep collect` on the folder)");
  return j;
}

// the heat map of `recovered` over axes a (x) and b (y): the fraction of a
// cell's completed points that did not fall, over the other axes' values
Plot HeatMap(const std::vector<SweepAxis>& axes, const std::vector<Point>& pts,
             size_t a, size_t b, const std::string& dir,
             const std::string& file) {
  const SweepAxis &xa = axes[a], &ya = axes[b];
  std::map<std::pair<size_t, size_t>, std::pair<int, int>> cell;  // ok, all
  for (const Point& p : pts) {
    if (!p.completed) continue;
    const size_t xi =
        std::find(xa.values.begin(), xa.values.end(), p.values[a]) -
        xa.values.begin();
    const size_t yi =
        std::find(ya.values.begin(), ya.values.end(), p.values[b]) -
        ya.values.begin();
    auto& c = cell[{xi, yi}];
    c.first += p.fell ? 0 : 1;
    c.second += 1;
  }
  std::string csv = "x,y,recovered,n\n", labels;
  int label = 1;
  for (const auto& [xy, c] : cell) {
    const double f = static_cast<double>(c.first) / c.second;
    csv += std::to_string(xy.first) + "," + std::to_string(xy.second) + "," +
           Num(f) + "," + std::to_string(c.second) + "\n";
    labels += "set label " + std::to_string(label++) + " " +
              GnuplotString(c.second == 1 ? (c.first ? "ok" : "fell")
                                          : std::to_string(c.first) + "/" +
                                                std::to_string(c.second)) +
              " at " + std::to_string(xy.first) + "," +
              std::to_string(xy.second) + " center front\n";
  }
  const std::string data = dir + "/" + file + ".csv";
  WriteText(data, csv);
  auto tics = [](const SweepAxis& ax) {
    std::string t = "(";
    for (size_t i = 0; i < ax.values.size(); ++i)
      t += (i ? ", " : "") + GnuplotString(ax.values[i]) + " " +
           std::to_string(i);
    return t + ")";
  };
  Plot p;
  p.file = file + ".png";
  p.title = "Recovered (completed without a fall) over " + Short(xa.path) +
            " x " + Short(ya.path) +
            (axes.size() > 2 ? ": recovered / points over the other axes" : "");
  p.xcol = "x";
  p.xlabel = xa.path;
  p.ylabel = ya.path;
  p.series.push_back({"y", "", data, "image", "", "recovered"});
  p.extra = "set xrange [-0.5:" + std::to_string(xa.values.size()) +
            "-0.5]\nset yrange [-0.5:" + std::to_string(ya.values.size()) +
            "-0.5]\nset xtics " + tics(xa) + "\nset ytics " + tics(ya) +
            "\nset cbrange [0:1]\nset cblabel 'recovered fraction'\n"
            "set palette defined (0 '#d73027', 0.5 '#fee08b', 1 '#1a9850')\n" +
            labels;
  return p;
}

// the outcomes against numeric axis a: one curve per combination of the
// other axes (or one cloud), the fallen points marked
std::vector<Plot> AgainstAxis(const std::vector<SweepAxis>& axes,
                              const std::vector<Point>& pts, size_t a,
                              const std::string& dir) {
  const Outcome outcomes[] = {
      {"knee", "Peak knee motor demand / rated", "peak |motor| / rated", true},
      {"thigh", "Peak thigh motor demand / rated", "peak |motor| / rated",
       true},
      {"ankle_pitch", "Peak ankle-pitch motor demand / rated",
       "peak |motor| / rated", true},
      {"p95:knee", "Knee motor demand / rated, 95th percentile of the run",
       "95th pct |motor| / rated", true},
      {"p95:thigh", "Thigh motor demand / rated, 95th percentile of the run",
       "95th pct |motor| / rated", true},
      {"p95:ankle_pitch",
       "Ankle-pitch motor demand / rated, 95th percentile of the run",
       "95th pct |motor| / rated", true},
      {"speed_mps", "Mean forward speed", "speed [m/s]", false}};
  // the combinations of the other axes' values, in first-seen order
  std::vector<std::string> combos;
  std::vector<size_t> combo_of(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    std::string c;
    for (size_t k = 0; k < axes.size(); ++k)
      if (k != a)
        c += (c.empty() ? "" : ", ") + Short(axes[k].path) + " = " +
             pts[i].values[k];
    const auto it = std::find(combos.begin(), combos.end(), c);
    combo_of[i] = it - combos.begin();
    if (it == combos.end()) combos.push_back(c);
  }
  const bool curves = combos.size() <= kMaxCurves;
  const size_t n_series = curves ? combos.size() : 1;
  // one CSV per curve, sorted by x; the fallen points in one more
  std::vector<std::vector<std::pair<double, std::string>>> rows(n_series);
  std::vector<std::pair<double, std::string>> fell_rows;
  std::vector<bool> has(std::size(outcomes), false);
  for (size_t i = 0; i < pts.size(); ++i) {
    const Point& p = pts[i];
    double x;
    if (!p.completed || !ParseNumber(p.values[a], &x)) continue;
    std::string line = Num(x);
    for (size_t o = 0; o < std::size(outcomes); ++o) {
      bool h = false;
      line += "," + Num(OutcomeOf(p, outcomes[o], &h));
      if (h) has[o] = true;
    }
    rows[curves ? combo_of[i] : 0].push_back({x, line});
    if (p.fell) fell_rows.push_back({x, line});
  }
  std::string header = "x";
  for (const Outcome& o : outcomes) header += "," + Slug(o.key);
  header += "\n";
  const std::string stem = "axis" + std::to_string(a);
  std::vector<std::string> files;
  auto write = [&](std::vector<std::pair<double, std::string>> r,
                   const std::string& name) {
    std::sort(r.begin(), r.end());
    std::string text = header;
    for (const auto& [x, line] : r) text += line + "\n";
    const std::string path = dir + "/" + name;
    WriteText(path, text);
    return path;
  };
  for (size_t s = 0; s < n_series; ++s)
    files.push_back(write(rows[s], stem + "_" + std::to_string(s) + ".csv"));
  const std::string fell_csv = write(fell_rows, stem + "_fell.csv");

  std::vector<Plot> plots;
  for (size_t o = 0; o < std::size(outcomes); ++o) {
    if (!has[o]) continue;
    const Outcome& oc = outcomes[o];
    Plot p;
    p.file = stem + "_" + Slug(oc.key) + ".png";
    p.title = oc.title + " against " + Short(axes[a].path);
    p.ylabel = oc.ylabel;
    p.xcol = "x";
    p.xlabel = axes[a].path;
    if (oc.ratio) {
      // from 0, the rating (1) always in view
      double top = 1;
      for (const Point& pt : pts) {
        bool h = false;
        const double v = OutcomeOf(pt, oc, &h);
        if (pt.completed && h && std::isfinite(v)) top = std::max(top, v);
      }
      p.extra = "set yrange [0:" + Num(1.08 * top) +
                "]\nset arrow 1 from graph 0, first 1 to graph 1, first 1 "
                "nohead lc rgb 'red' dt 2";
    }
    for (size_t s = 0; s < n_series; ++s) {
      const std::string title = !curves             ? "every point"
                                : combos[s].empty() ? Short(axes[a].path)
                                                    : combos[s];
      p.series.push_back({Slug(oc.key), title, files[s],
                          curves ? "linespoints lw 1.5 pt 7" : "points pt 7"});
    }
    if (!fell_rows.empty())
      p.series.push_back({Slug(oc.key), "fell (run ended at the fall)",
                          fell_csv, "points pt 2 ps 2 lw 2 lc rgb 'black'"});
    plots.push_back(p);
  }
  return plots;
}

}  // namespace

std::vector<SweepAxis> SweepAxes(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  std::vector<SweepAxis> axes;
  if (j.is_discarded() || !j.contains("axes") || !j.contains("points"))
    return axes;
  for (const json& a : j["axes"]) axes.push_back({a.get<std::string>(), {}});
  for (const Point& p : ReadPoints(j, axes.size()))
    for (size_t k = 0; k < axes.size(); ++k)
      if (std::find(axes[k].values.begin(), axes[k].values.end(),
                    p.values[k]) == axes[k].values.end())
        axes[k].values.push_back(p.values[k]);
  for (SweepAxis& a : axes) {
    double v;
    a.numeric =
        !a.values.empty() &&
        std::all_of(a.values.begin(), a.values.end(),
                    [&](const std::string& s) { return ParseNumber(s, &v); });
    if (a.numeric)
      std::sort(a.values.begin(), a.values.end(),
                [](const std::string& x, const std::string& y) {
                  return std::strtod(x.c_str(), nullptr) <
                         std::strtod(y.c_str(), nullptr);
                });
  }
  return axes;
}

std::vector<std::string> WriteSweepReport(const std::string& dir) {
  const std::string out = dir + "/report.html";
  if (std::remove(out.c_str()) != 0 && errno != ENOENT)
    throw Error("report: cannot remove the earlier '" + out +
                "': " + std::strerror(errno));
  const std::string path = dir + "/sweep.json";
  const json j = ReadSweepJson(path);
  std::string text;
  {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const std::vector<SweepAxis> axes = SweepAxes(text);
  const std::vector<Point> pts = ReadPoints(j, axes.size());
  if (pts.empty()) throw Error("report: '" + path + "' has no points");
  CheckGnuplot("report");
  const std::string img = dir + "/report";
  if (mkdir(img.c_str(), 0755) != 0 && errno != EEXIST)
    throw Error("report: cannot create '" + img + "': " + std::strerror(errno));

  // the plots: heat maps over pairs of axes, outcomes against each axis
  std::vector<Plot> heat, lines;
  for (size_t a = 0; a < axes.size(); ++a)
    for (size_t b = a + 1; b < axes.size() && heat.size() < kMaxHeatMaps; ++b)
      heat.push_back(HeatMap(axes, pts, a, b, img,
                             "heat" + std::to_string(a) + std::to_string(b)));
  for (size_t a = 0; a < axes.size(); ++a) {
    if (!axes[a].numeric || axes[a].values.size() < 2) continue;
    for (Plot& p : AgainstAxis(axes, pts, a, img)) lines.push_back(p);
  }
  std::vector<Plot> all = heat;
  all.insert(all.end(), lines.begin(), lines.end());
  RunGnuplot(img + "/plots.gp", GnuplotPreamble() + GnuplotPlots("", img, all),
             img + "/gnuplot.log", "report");

  // the page
  const std::string name = j.value("sweep", std::string("sweep"));
  int completed = 0, fell = 0;
  for (const Point& p : pts) {
    completed += p.completed;
    fell += p.completed && p.fell;
  }
  Page page("KUBIR-Sim sweep: " + name, "KUBIR-Sim sweep: " + name);
  page.Paragraph(
      Escape(std::to_string(pts.size()) + " points (" + j.value("mode", "") +
             " of " + std::to_string(axes.size()) +
             " axes): " + std::to_string(completed) + " completed, of which " +
             std::to_string(fell) + " fell; " +
             std::to_string(pts.size() - completed) + " not complete."),
      completed == static_cast<int>(pts.size()) ? "ok" : "bad");
  std::vector<std::string> header = {"point"};
  for (const SweepAxis& a : axes) header.push_back(Short(a.path));
  for (const char* h :
       {"status", "fell", "speed [m/s]", "peak knee", "peak thigh",
        "peak ankle pitch", "p95 knee", "p95 thigh", "p95 ankle pitch"})
    header.push_back(h);
  std::vector<std::vector<Cell>> rows;
  for (const Point& p : pts) {
    std::vector<Cell> r = {{std::to_string(p.index)}};
    for (const std::string& v : p.values) r.push_back({Escape(v)});
    r.push_back({Escape(j["points"][rows.size()].value("status", "")),
                 p.completed ? "" : "bad"});
    r.push_back(
        {p.completed ? (p.fell ? "yes" : "no") : "–", p.fell ? "bad" : ""});
    r.push_back(
        {p.fig.count("speed_mps") ? Format(p.fig.at("speed_mps")) : "–"});
    for (const char* k : {"knee", "thigh", "ankle_pitch", "p95:knee",
                          "p95:thigh", "p95:ankle_pitch"}) {
      bool h = false;
      const double v = OutcomeOf(p, {k, "", "", true}, &h);
      r.push_back({h ? Format(v, "%.3f") : "–", v > 1 ? "bad" : ""});
    }
    rows.push_back(r);
  }
  page.Paragraph(
      "Screw motors' demand |motor| / rated (eq 4.4, Table 2.1), the larger "
      "of the two sides, over the logged samples of the run (to the fall "
      "when it fell): the peak (4 is the ctrl limit, rated x peak_factor; "
      "touch-down impacts reach it) and the 95th percentile. Above 1 the "
      "motor is over its rating.");
  page.Table(header, rows);
  for (const Plot& p : heat) {
    page.Heading(2, p.title);
    page.Image("report/" + p.file);
  }
  for (const Plot& p : lines) {
    page.Heading(2, p.title);
    page.Image("report/" + p.file);
  }
  page.Write(out,
             "Made by <code>kubir report</code> from sweep.json (axes: " +
                 Escape(std::to_string(axes.size())) + ").",
             "report");
  std::vector<std::string> files;
  for (const Plot& p : all) files.push_back(p.file);
  return files;
}

}  // namespace kubir::report
