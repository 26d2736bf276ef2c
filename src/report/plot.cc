// gnuplot scripts for the HTML pages (see plot.h)
#include "report/plot.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/error.h"

namespace kubir::report {

std::string GnuplotPreamble() {
  return "set datafile separator ','\n"
         "set terminal pngcairo size 1000,420 font 'sans,10' noenhanced\n"
         "set grid lc rgb '#dddddd'\nset key outside right top\n"
         "set border lc rgb '#555555'\n";
}

namespace {

// a gnuplot single-quoted string: a quote inside is written twice
std::string Quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

}  // namespace

std::string GnuplotPlots(const std::string& csv, const std::string& dir,
                         const std::vector<Plot>& plots) {
  std::ostringstream g;
  for (const Plot& p : plots) {
    g << "set output " << Quote(dir + "/" + p.file) << "\n";
    g << "set title " << Quote(p.title) << "\nset xlabel " << Quote(p.xlabel)
      << "\nset ylabel " << Quote(p.ylabel) << "\n";
    // back to the defaults, then this plot's own settings
    g << "set autoscale y\nunset arrow\nunset logscale y\n"
      << "set autoscale x\nunset label\nset xtics autofreq\nset ytics "
         "autofreq\n"
      << p.extra << "\n";
    if (p.equal_axes) g << "set size ratio -1\n";
    g << "plot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
      const Series& s = p.series[i];
      g << (i ? ", " : "") << Quote(s.csv.empty() ? csv : s.csv)
        << " using (column(" << Quote(s.xcol.empty() ? p.xcol : s.xcol)
        << ")):(column(" << Quote(s.col) << "))";
      if (!s.zcol.empty()) g << ":(column(" << Quote(s.zcol) << "))";
      g << " with " << s.style << " title " << Quote(s.title);
    }
    g << "\n";
    if (p.equal_axes) g << "set size noratio\n";
  }
  return g.str();
}

void CheckGnuplot(const std::string& who) {
  if (std::system("gnuplot --version >/dev/null 2>&1") != 0) {
    throw Error(who +
                ": cannot run gnuplot (is gnuplot installed? "
                "scripts/install-deps.sh installs it)");
  }
}

void RunGnuplot(const std::string& script_path, const std::string& script,
                const std::string& log_path, const std::string& who) {
  std::ofstream out(script_path);
  out << script;
  out.close();
  if (!out) throw Error(who + ": cannot write '" + script_path + "'");
  const std::string cmd = "gnuplot '" + script_path + "' 2>'" + log_path + "'";
  const int status = std::system(cmd.c_str());
  if (status == 0) return;
  // the shell's "not found" (127), else gnuplot's last message (the error
  // that stopped it)
  if (status == -1 || (WIFEXITED(status) && WEXITSTATUS(status) == 127)) {
    throw Error(who +
                ": cannot run gnuplot (is gnuplot installed? "
                "scripts/install-deps.sh installs it)");
  }
  std::ifstream log(log_path);
  std::string line, last;
  while (std::getline(log, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  throw Error(who + ": gnuplot failed on '" + script_path + "'" +
              (last.empty() ? std::string() : ": " + last) +
              " (its messages: '" + log_path + "')");
}

}  // namespace kubir::report
