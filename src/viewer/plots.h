// The viewer's live plots (mjr_figure): ZMP margin, the worst motor's load
// against its rating and, with the drive model, the fastest motor's speed
// and the hottest winding, per logged sample. The series are kept here and
// written into mjvFigure structs (plain data, no OpenGL), with a vertical
// cursor at the time shown (the replay's shared time cursor).
// Unit-tested in tests/viewer_plots_test.cc.
#ifndef KUBIR_VIEWER_PLOTS_H_
#define KUBIR_VIEWER_PLOTS_H_

#include <mujoco/mujoco.h>

#include <cstddef>
#include <string>
#include <vector>

namespace kubir::viewer {

enum Plot { kZmpMargin, kMotorLoad, kMotorSpeed, kWindingTemp, kPlotCount };

// the time window the live plots show [s]
inline constexpr double kLiveWindow = 10;

class PlotSeries {
 public:
  // columns as in log.csv; the drive plots exist when the log has the
  // drive columns (*_motor_rpm, *_winding_temp)
  explicit PlotSeries(const std::vector<std::string>& columns);

  // one sample: the log row and the worst motor / rated ratio (NaN: none)
  void Add(const double* row, double worst_ratio);
  void Clear();

  bool has_drives() const { return !rpm_.empty(); }
  int plots() const { return has_drives() ? kPlotCount : kMotorSpeed; }
  size_t size() const { return t_.size(); }
  double time(size_t i) const { return t_[i]; }
  double value(int plot, size_t i) const { return v_[plot][i]; }

  // Fills `fig` with plot `plot` over [t0, t1] (at most mjMAXLINEPNT
  // points, evenly thinned) and a cursor line at `cursor` (NaN: none).
  void Fill(int plot, double t0, double t1, double cursor,
            mjvFigure* fig) const;

 private:
  int time_ = -1, margin_ = -1;
  std::vector<int> rpm_, temp_;  // per actuated joint with a drive
  std::vector<double> t_;
  std::vector<double> v_[kPlotCount];
};

// The instantaneous capture point the viewer draws: xi = c + c' / omega,
// omega = sqrt(g / h) (the linear inverted pendulum), h the COM's height
// above ground_z, c' from two COM samples dt apart (the log's period).
// False (out untouched) when h <= 0 or dt <= 0.
bool CapturePoint(const double com_prev[3], const double com[3], double dt,
                  double ground_z, double out[2]);

}  // namespace kubir::viewer

#endif  // KUBIR_VIEWER_PLOTS_H_
