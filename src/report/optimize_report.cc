#include "report/optimize_report.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "report/page.h"
#include "report/plot.h"
#include "sim/error.h"

namespace kubir::report {

namespace {

using nlohmann::json;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("report: cannot read '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// history.csv's rows as cells (quoted cells as optimize_run.cc writes them)
std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  const std::string text = ReadText(path);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      row.push_back(cell);
      rows.push_back(row);
      row.clear();
      cell.clear();
    } else {
      cell += c;
    }
    any = true;
  }
  if (quoted || (any && text.back() != '\n'))
    throw Error("report: '" + path + "' is cut inside a row");
  return rows;
}

bool Number(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(*v);
}

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

bool IsOptimizeFolder(const std::string& dir) {
  struct stat st;
  return stat((dir + "/optimize.json").c_str(), &st) == 0;
}

std::vector<std::string> WriteOptimizeReport(const std::string& dir) {
  const std::string out = dir + "/report.html";
  if (std::remove(out.c_str()) != 0 && errno != ENOENT)
    throw Error("report: cannot remove the earlier '" + out +
                "': " + std::strerror(errno));
  json d;
  try {
    d = json::parse(ReadText(dir + "/optimize.json"));
  } catch (const json::exception& e) {
    throw Error("report: '" + dir + "/optimize.json' is damaged: " + e.what());
  }
  const std::vector<std::vector<std::string>> rows =
      ReadCsv(dir + "/history.csv");
  if (rows.size() < 2)
    throw Error("report: '" + dir + "/history.csv' has no evaluations");
  const std::vector<std::string>& head = rows[0];
  const auto col = [&](const std::string& name) -> size_t {
    for (size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    throw Error("report: '" + dir + "/history.csv' has no column '" + name +
                "'");
  };
  const json& vars = d.at("variables");
  const json& cons = d.at("constraints");
  const std::string key = d.at("objective").at("key");
  const bool maximize = d.at("objective").at("goal") == "max";
  const size_t c_gen = col("generation"), c_obj = col(key),
               c_feas = col("feasible");
  std::vector<size_t> c_var, c_con;
  for (const json& v : vars) c_var.push_back(col(v.at("path")));
  for (const json& c : cons)
    c_con.push_back(col("margin " + c.at("label").get<std::string>()));

  // the plotted table: per evaluation its number, generation, objective
  // (feasible / not), best so far, each variable (a choice as its index)
  // split by feasibility, each margin
  CheckGnuplot("report");
  const std::string img = dir + "/report";
  if (mkdir(img.c_str(), 0755) != 0 && errno != EEXIST)
    throw Error("report: cannot create '" + img + "': " + std::strerror(errno));
  std::ostringstream csv;
  csv << "evaluation,generation,feasible_objective,infeasible_objective,best";
  for (size_t k = 0; k < vars.size(); ++k)
    csv << ",v" << k << "_ok,v" << k << "_no";
  for (size_t k = 0; k < cons.size(); ++k) csv << ",m" << k;
  csv << "\n";
  bool have_best = false;
  double best = 0;
  int feasible = 0, best_row = -1;
  for (size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& row = rows[r];
    if (row.size() != head.size())
      throw Error("report: '" + dir + "/history.csv' row " +
                  std::to_string(r + 1) + " has " + std::to_string(row.size()) +
                  " cells, the header " + std::to_string(head.size()));
    const bool ok = row[c_feas] == "true";
    double obj = 0;
    const bool has_obj = Number(row[c_obj], &obj);
    if (ok && has_obj) {
      ++feasible;
      if (!have_best || (maximize ? obj > best : obj < best)) {
        best = obj;
        best_row = static_cast<int>(r);
      }
      have_best = true;
    }
    csv << r - 1 << "," << row[c_gen] << ","
        << (ok && has_obj ? Num(obj) : "NaN") << ","
        << (!ok && has_obj ? Num(obj) : "NaN") << ","
        << (have_best ? Num(best) : "NaN");
    for (size_t k = 0; k < vars.size(); ++k) {
      double v = 0;
      const std::string& cell = row[c_var[k]];
      if (vars[k].at("kind") == "choice") {
        const json& ch = vars[k].at("choices");
        v = -1;
        for (size_t i = 0; i < ch.size(); ++i)
          if (ch[i].get<std::string>() == cell) v = static_cast<double>(i);
      } else if (!Number(cell, &v)) {
        v = NAN;
      }
      csv << "," << (ok ? Num(v) : "NaN") << "," << (ok ? "NaN" : Num(v));
    }
    for (size_t k = 0; k < cons.size(); ++k) {
      double m = 0;
      csv << "," << (Number(row[c_con[k]], &m) ? Num(m) : "NaN");
    }
    csv << "\n";
  }
  const std::string data = img + "/optimize.csv";
  {
    std::ofstream o(data);
    o << csv.str();
    if (!o) throw Error("report: cannot write '" + data + "'");
  }

  std::vector<Plot> plots;
  {
    Plot p;
    p.file = "convergence.png";
    p.title = "Convergence: " + key + " (" + (maximize ? "max" : "min") + ")";
    p.ylabel = key;
    p.xcol = "evaluation";
    p.xlabel = "evaluation (in generation order)";
    p.series = {
        {"feasible_objective", "feasible", "", "points pt 7 ps 0.8"},
        {"infeasible_objective", "infeasible", "", "points pt 2 ps 0.8"},
        {"best", "best feasible so far", "", "steps lw 2"}};
    plots.push_back(p);
  }
  for (size_t k = 0; k < vars.size(); ++k) {
    Plot p;
    p.file = "variable" + std::to_string(k) + ".png";
    const std::string path = vars[k].at("path");
    p.title = path + " over the generations";
    // tied paths: the first names the axis
    const std::string first = path.substr(0, path.find(" & "));
    const std::string more = first.size() < path.size() ? " & ..." : "";
    p.ylabel = first + more +
               (vars[k].at("kind") == "choice" ? " (choice index)" : "");
    p.xcol = "generation";
    p.xlabel = "generation";
    const std::string v = "v" + std::to_string(k);
    p.series = {{v + "_ok", "feasible", "", "points pt 7 ps 0.8"},
                {v + "_no", "infeasible", "", "points pt 2 ps 0.8"}};
    if (vars[k].at("kind") != "choice")
      p.extra = "set yrange [" + Num(vars[k].at("min").get<double>()) + ":" +
                Num(vars[k].at("max").get<double>()) + "]";
    plots.push_back(p);
  }
  for (size_t k = 0; k < cons.size(); ++k) {
    Plot p;
    p.file = "margin" + std::to_string(k) + ".png";
    p.title = "Margin of " + cons[k].at("label").get<std::string>() +
              " (>= 0 passes)";
    p.ylabel = "margin";
    p.xcol = "generation";
    p.xlabel = "generation";
    p.series = {{"m" + std::to_string(k), "margin", "", "points pt 7 ps 0.8"}};
    p.extra = "set arrow from graph 0, first 0 to graph 1, first 0 nohead";
    plots.push_back(p);
  }
  for (Plot& p : plots)
    for (Series& s : p.series) s.csv = data;
  RunGnuplot(img + "/plots.gp",
             GnuplotPreamble() + GnuplotPlots(data, img, plots),
             img + "/gnuplot.log", "report");

  const std::string name = d.value("name", std::string("optimisation"));
  Page page("KUBIR-Sim optimisation: " + name,
            "KUBIR-Sim optimisation: " + name);
  const json& al = d.at("algorithm");
  page.Paragraph(Escape(std::to_string(rows.size() - 1) + " evaluations (" +
                        al.at("name").get<std::string>() + ", population " +
                        std::to_string(al.at("population").get<int>()) + ", " +
                        std::to_string(al.at("generations").get<int>()) +
                        " generations after the initial one, seed " +
                        std::to_string(al.at("seed").get<unsigned>()) + "), " +
                        std::to_string(feasible) + " feasible."));
  if (best_row > 0) {
    std::vector<std::string> h = {"generation", "index"};
    std::vector<Cell> r = {{Escape(rows[best_row][c_gen])},
                           {Escape(rows[best_row][col("index")])}};
    for (size_t k = 0; k < vars.size(); ++k) {
      h.push_back(vars[k].at("path"));
      r.push_back({Escape(rows[best_row][c_var[k]])});
    }
    h.push_back(key);
    r.push_back({Escape(rows[best_row][c_obj]), "ok"});
    for (size_t k = 0; k < cons.size(); ++k) {
      h.push_back("margin " + cons[k].at("label").get<std::string>());
      r.push_back({Escape(rows[best_row][c_con[k]])});
    }
    h.push_back("run");
    r.push_back({Escape(rows[best_row][col("run")])});
    page.Heading(2, "The best feasible design (DIR/best/)");
    page.Table(h, {r});
  } else {
    page.Paragraph("No feasible design.", "bad");
  }
  for (const Plot& p : plots) {
    page.Heading(2, p.title);
    page.Image("report/" + p.file);
  }
  page.Write(out,
             "Made by <code>kubir report</code> from optimize.json and "
             "history.csv.",
             "report");
  std::vector<std::string> files;
  for (const Plot& p : plots) files.push_back(p.file);
  return files;
}

}  // namespace kubir::report
