// The `kubir thesis` page (docs/THESIS.md): the thesis's figures of
// chapters 4 and 5 (printed, corrected, simulated) and its conclusions
// checked against a walk's motor demand, written as DIR/thesis.html with
// its data and plots in DIR/thesis/. The CLI (cli/thesis_cmd.cc) parses the
// options and runs the short walk when none is given.
#ifndef KUBIR_REPORT_THESIS_PAGE_H_
#define KUBIR_REPORT_THESIS_PAGE_H_

#include <cmath>
#include <string>
#include <vector>

namespace kubir::report {

struct MotorDemand {
  std::string motor, role;    // "knee", "support" / "swing"
  double rated = 0;           // motor rated torque [N m]
  std::vector<double> ratio;  // |motor torque| / rated, per sample
  double peak = 0, p95 = 0, median = 0;
};

// one motor group's speed and heat over a whole run (issue 25), the larger
// of its left and right drives each figure
struct DriveDemand {
  std::string motor;      // "knee", "thigh", "ankle_pitch", ...
  std::string catalogue;  // the catalogue motor (model/motors.csv)
  double supply_voltage = 0, no_load_rpm = 0;  // at the supply, R at 25 C
  double peak_rpm = 0, p95_rpm = 0;            // |motor speed|
  double rms_rated = 0;  // RMS shaft torque / rated (the thermal equivalent)
  double rated = 0;      // [N m]
  // dc_motor runs only, NaN otherwise: share of the steps at the voltage
  // line and at the current limit, peak winding temperature and its margin
  double voltage_fraction = NAN, current_fraction = NAN;
  double peak_winding_c = NAN, winding_margin_k = NAN;
};

struct DriveDemands {
  // true: the run's drives were dc_motor, the figures its summary.json's
  // `drives`; false: ideal drives, the speed the motors would need computed
  // from the log (motor rad = drive ratio x dof velocity) against their
  // no-load speed at the supply
  bool measured = false;
  std::vector<DriveDemand> motors;  // thigh, knee, ankle_pitch, ankle_roll,
                                    // waist_roll
};

// the speed and heat of the finished run `dir`'s leg motors
DriveDemands AnalyseDrives(const std::string& dir);

// one measured sentence for `d` ("the knee motor would need ..." / "...
// reached ..."), generated from its numbers
std::string DriveSentence(const DriveDemand& d, bool measured);

// a walk's motor demand in single support
struct WalkDemand {
  std::string dir, how;  // where, and whether given or run here
  std::string scenario;  // from its summary.json
  double duration = 0, single_support_s = 0;
  int single_samples = 0;
  bool fell = false;
  std::vector<MotorDemand> motors;
  DriveDemands drives;  // over the whole run
};

// throws naming --walk if `dir` is not a finished run (log.csv and
// summary.json)
void CheckWalkRun(const std::string& dir);

// the walk run when none is given (--walk): walk_forward_ideal's first two
// single supports (start 1.3 s, then per step 1.2 s double + 0.5 s single
// support)
struct ShortWalk {
  std::string scenario = "walk_forward_ideal";
  double duration = 5.0;  // [s]
};
// the page's words for where that walk came from
std::string ShortWalkHow(const ShortWalk& walk);

// the motor demand per motor in single support of the finished run `dir`
// (its log read by log/log_reader.h); `how` says where the run came from
WalkDemand AnalyseWalk(const std::string& dir, const std::string& how);

// gnuplot there, DIR (with its parents) and DIR/thesis made; an old page
// removed. Throws kubir::Error naming --out.
void PrepareThesisOut(const std::string& out);

// the figures' data, plots and DIR/thesis.html with the walk's demand `w`
void WriteThesisPage(const std::string& out, const WalkDemand& w);

}  // namespace kubir::report

#endif  // KUBIR_REPORT_THESIS_PAGE_H_
