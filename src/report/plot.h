// Plots with gnuplot for the HTML pages of `kubir report` and `kubir
// thesis`: curves are columns of CSV files (read by header name), written
// as one gnuplot script and rendered to PNG.
#ifndef KUBIR_REPORT_PLOT_H_
#define KUBIR_REPORT_PLOT_H_

#include <string>
#include <vector>

namespace kubir::report {

// one curve: column `col` against the plot's x column (or its own `xcol`),
// from the script's default CSV unless `csv` names another file
struct Series {
  std::string col, title, csv = "";
  std::string style = "lines lw 1.5";  // gnuplot `with` clause
  std::string xcol = "";               // empty: the plot's
  std::string zcol = "";  // a third column (`with image`: the colour)
};

// one PNG: `extra` holds extra gnuplot commands (reference lines, ranges)
struct Plot {
  std::string file, title, ylabel;
  std::vector<Series> series;
  std::string extra = "";
  std::string xcol = "time", xlabel = "time [s]";
  bool equal_axes = false;  // one unit is as long on x as on y (top views)
};

// THE way text enters a gnuplot script (titles, labels, tics, file names,
// sweep values): a double-quoted gnuplot string with every character that
// gnuplot could read as syntax (quotes, backslash, backtick, '$', '@', ';',
// line breaks, control characters) written as an octal escape; throws
// kubir::Error on a NUL character
std::string GnuplotString(const std::string& s);

// a file name for `plot` or `set output`: GnuplotString of the path, a
// relative one prefixed with "./" (gnuplot runs "<cmd" and "|cmd")
std::string GnuplotFile(const std::string& path);

// the script's preamble (separator, terminal, grid, key)
std::string GnuplotPreamble();

// the plots into `dir`, each starting from gnuplot's defaults (a range or
// reference line set for one plot must not carry over to the next)
std::string GnuplotPlots(const std::string& csv, const std::string& dir,
                         const std::vector<Plot>& plots);

// throws kubir::Error if gnuplot cannot be run (before any work is done)
void CheckGnuplot(const std::string& who);

// writes `script` to `script_path` and runs gnuplot on it, its messages in
// `log_path`; throws kubir::Error naming the log if gnuplot is missing or
// fails
void RunGnuplot(const std::string& script_path, const std::string& script,
                const std::string& log_path, const std::string& who);

}  // namespace kubir::report

#endif  // KUBIR_REPORT_PLOT_H_
