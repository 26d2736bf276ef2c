// `kubir report DIR` on a sweep folder (docs/SWEEPS.md): from DIR/sweep.json,
// a heat map of the outcome (recovered = completed without a fall) over each
// pair of axes, and the peak screw-motor ratios and the speed against each
// numeric axis, one curve per combination of the other axes; DIR/report.html
// with the plots in DIR/report/.
#ifndef KUBIR_REPORT_SWEEP_REPORT_H_
#define KUBIR_REPORT_SWEEP_REPORT_H_

#include <string>
#include <vector>

namespace kubir::report {

// one axis of a sweep as the report sees it: its values in order (sorted
// when all are numbers), and whether they are
struct SweepAxis {
  std::string path;
  std::vector<std::string> values;
  bool numeric = false;
};

// the axes of sweep.json's points, in the file's order
std::vector<SweepAxis> SweepAxes(const std::string& sweep_json_text);

// Writes DIR/report.html and its plots from DIR/sweep.json (an earlier
// report.html is removed first); returns the plot files made (names in
// DIR/report/). Throws kubir::Error naming the file when sweep.json is
// missing or damaged, or gnuplot fails.
std::vector<std::string> WriteSweepReport(const std::string& dir);

}  // namespace kubir::report

#endif  // KUBIR_REPORT_SWEEP_REPORT_H_
