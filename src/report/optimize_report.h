// `kubir report DIR` on an optimisation folder (docs/OPTIMIZE.md): from
// DIR/optimize.json and DIR/history.csv, the convergence (each evaluation's
// objective and the best feasible so far), each variable over the
// generations and each constraint's margin; DIR/report.html with the plots
// in DIR/report/.
#ifndef KUBIR_REPORT_OPTIMIZE_REPORT_H_
#define KUBIR_REPORT_OPTIMIZE_REPORT_H_

#include <string>
#include <vector>

namespace kubir::report {

// true when DIR is an optimisation folder (it holds optimize.json)
bool IsOptimizeFolder(const std::string& dir);

// Writes DIR/report.html and its plots (an earlier report.html is removed
// first); returns the plot files made (names in DIR/report/). Throws
// kubir::Error naming the file when optimize.json or history.csv is missing
// or damaged, or gnuplot fails.
std::vector<std::string> WriteOptimizeReport(const std::string& dir);

}  // namespace kubir::report

#endif  // KUBIR_REPORT_OPTIMIZE_REPORT_H_
