// gnuplot scripts for the HTML pages (see plot.h)
#include "report/plot.h"

#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/error.h"
#include "sim/process.h"

namespace kubir::report {

std::string GnuplotPreamble() {
  return "set datafile separator ','\n"
         "set terminal pngcairo size 1000,420 font 'sans,10' noenhanced\n"
         "set grid lc rgb '#dddddd'\nset key outside right top\n"
         "set border lc rgb '#555555'\n";
}

std::string GnuplotString(const std::string& s) {
  // a double-quoted string in which every character but letters, digits
  // and a few inert marks is an octal escape: no quote, backslash, backtick
  // (command substitution), '@' (macro), '$' or line break reaches
  // gnuplot's own parser as itself (bytes >= 0x80, i.e. UTF-8, pass as they
  // are); NUL would end the string inside gnuplot, so it is refused
  static const char* kInert = " ,.-_+=:/()[]%!?^*~<>|{}";
  std::string o = "\"";
  for (const char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u == 0)
      throw Error("gnuplot text '" + s.substr(0, s.find('\0')) +
                  "...' holds a NUL character");
    if (std::isalnum(u) || u >= 0x80 || std::strchr(kInert, c) != nullptr) {
      o += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", u);
      o += buf;
    }
  }
  return o + "\"";
}

std::string GnuplotFile(const std::string& path) {
  // "<cmd" (data) and "|cmd" (output) would be commands, "-", "+" and "~"
  // special: a relative name always starts with "./"
  return GnuplotString(!path.empty() && path[0] == '/' ? path : "./" + path);
}

std::string GnuplotPlots(const std::string& csv, const std::string& dir,
                         const std::vector<Plot>& plots) {
  std::ostringstream g;
  for (const Plot& p : plots) {
    g << "set output " << GnuplotFile(dir + "/" + p.file) << "\n";
    g << "set title " << GnuplotString(p.title) << "\nset xlabel "
      << GnuplotString(p.xlabel) << "\nset ylabel " << GnuplotString(p.ylabel)
      << "\n";
    // back to the defaults, then this plot's own settings
    g << "set autoscale y\nunset arrow\nunset logscale y\n"
      << "set autoscale x\nunset label\nset xtics autofreq\nset ytics "
         "autofreq\n"
      << p.extra << "\n";
    if (p.equal_axes) g << "set size ratio -1\n";
    g << "plot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
      const Series& s = p.series[i];
      g << (i ? ", " : "") << GnuplotFile(s.csv.empty() ? csv : s.csv)
        << " using (column(" << GnuplotString(s.xcol.empty() ? p.xcol : s.xcol)
        << ")):(column(" << GnuplotString(s.col) << "))";
      if (!s.zcol.empty()) g << ":(column(" << GnuplotString(s.zcol) << "))";
      g << " with " << s.style << " title " << GnuplotString(s.title);
    }
    g << "\n";
    if (p.equal_axes) g << "set size noratio\n";
  }
  return g.str();
}

void CheckGnuplot(const std::string& who) {
  if (FindOnPath("gnuplot").empty()) {
    throw Error(who +
                ": cannot run gnuplot (is gnuplot installed? "
                "scripts/install-deps.sh installs it)");
  }
}

void RunGnuplot(const std::string& script_path, const std::string& script,
                const std::string& log_path, const std::string& who) {
  CheckGnuplot(who);
  std::ofstream out(script_path);
  out << script;
  out.close();
  if (!out) throw Error(who + ": cannot write '" + script_path + "'");
  // no shell, and no file name on gnuplot's command line either (it would
  // run one that starts with '<'): the script is its standard input, its
  // messages go to the log
  ProcessIo io;
  io.stdin_path = script_path;
  io.stdout_path = "/dev/null";
  io.stderr_path = log_path;
  ProcessEnd end;
  try {
    end = RunProcess({"gnuplot"}, io);
  } catch (const Error& e) {
    throw Error(who + ": " + e.what());
  }
  if (end.interrupted_by != 0)
    throw Error(who + ": interrupted by " + SignalName(end.interrupted_by) +
                " while gnuplot ran (it was stopped; nothing was written)");
  if (end.ok()) return;
  // gnuplot's last message (the error that stopped it)
  std::ifstream log(log_path);
  std::string line, last;
  while (std::getline(log, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  const std::string how =
      end.signal ? "was killed by " + SignalName(end.signal) : "failed";
  throw Error(who + ": gnuplot " + how + " on '" + script_path + "'" +
              (last.empty() ? std::string() : ": " + last) +
              " (its messages: '" + log_path + "')");
}

}  // namespace kubir::report
