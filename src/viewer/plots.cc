#include "viewer/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "log/log_reader.h"

namespace kubir::viewer {

namespace {

bool EndsWith(const std::string& s, const char* tail) {
  const size_t n = std::strlen(tail);
  return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
}

constexpr const char* kTitles[kPlotCount] = {
    "ZMP margin [cm]", "worst motor / rated", "fastest motor [rpm]",
    "hottest winding [C]"};
constexpr float kLineRgb[kPlotCount][3] = {{0.95f, 0.3f, 0.3f},
                                           {1.0f, 0.8f, 0.2f},
                                           {0.4f, 0.8f, 1.0f},
                                           {1.0f, 0.5f, 0.1f}};
constexpr double kCmPerM = 100;

}  // namespace

PlotSeries::PlotSeries(const std::vector<std::string>& columns) {
  time_ = FindColumn(columns, "time");
  margin_ = FindColumn(columns, "zmp_margin");
  for (size_t i = 0; i < columns.size(); ++i) {
    if (EndsWith(columns[i], "_motor_rpm")) rpm_.push_back(static_cast<int>(i));
    if (EndsWith(columns[i], "_winding_temp"))
      temp_.push_back(static_cast<int>(i));
  }
}

void PlotSeries::Clear() {
  t_.clear();
  for (auto& v : v_) v.clear();
}

void PlotSeries::Add(const double* row, double worst_ratio) {
  t_.push_back(time_ >= 0 ? row[time_] : static_cast<double>(t_.size()));
  v_[kZmpMargin].push_back(margin_ >= 0 ? kCmPerM * row[margin_] : NAN);
  v_[kMotorLoad].push_back(worst_ratio);
  double rpm = 0, temp = -INFINITY;
  for (int c : rpm_) rpm = std::max(rpm, std::fabs(row[c]));
  for (int c : temp_) temp = std::max(temp, row[c]);
  v_[kMotorSpeed].push_back(rpm_.empty() ? NAN : rpm);
  v_[kWindingTemp].push_back(temp_.empty() ? NAN : temp);
}

void PlotSeries::Fill(int plot, double t0, double t1, double cursor,
                      mjvFigure* fig) const {
  mjv_defaultFigure(fig);
  std::snprintf(fig->title, sizeof(fig->title), "%s", kTitles[plot]);
  std::snprintf(fig->xlabel, sizeof(fig->xlabel), "time [s]");
  fig->flg_extend = 1;
  fig->gridsize[0] = 3;
  fig->gridsize[1] = 3;
  fig->range[0][0] = t0;
  fig->range[0][1] = t1;
  for (int k = 0; k < 3; ++k) fig->linergb[0][k] = kLineRgb[plot][k];
  // the samples in [t0, t1], thinned to fit the figure's points
  const auto lo = std::lower_bound(t_.begin(), t_.end(), t0) - t_.begin();
  const auto hi = std::upper_bound(t_.begin(), t_.end(), t1) - t_.begin();
  const long n = hi - lo;
  const long stride = std::max<long>(1, (n + mjMAXLINEPNT - 1) / mjMAXLINEPNT);
  int p = 0;
  for (long i = lo; i < hi && p < mjMAXLINEPNT; i += stride) {
    const double v = v_[plot][i];
    if (!std::isfinite(v)) continue;
    fig->linedata[0][2 * p] = static_cast<float>(t_[i]);
    fig->linedata[0][2 * p + 1] = static_cast<float>(v);
    ++p;
  }
  fig->linepnt[0] = p;
  if (std::isfinite(cursor) && p > 0) {
    // the cursor: a vertical line over the plotted values' span
    float ymin = fig->linedata[0][1], ymax = ymin;
    for (int i = 0; i < p; ++i) {
      ymin = std::min(ymin, fig->linedata[0][2 * i + 1]);
      ymax = std::max(ymax, fig->linedata[0][2 * i + 1]);
    }
    const float c = static_cast<float>(cursor);
    const float line[4] = {c, ymin, c, ymax};
    std::copy(line, line + 4, fig->linedata[1]);
    fig->linepnt[1] = 2;
    fig->linergb[1][0] = fig->linergb[1][1] = fig->linergb[1][2] = 1.0f;
  }
}

bool CapturePoint(const double com_prev[3], const double com[3], double dt,
                  double ground_z, double out[2]) {
  constexpr double kGravity = 9.81;  // docs/CONVENTIONS.md [m/s^2]
  const double h = com[2] - ground_z;
  if (!(h > 0) || !(dt > 0)) return false;
  const double omega = std::sqrt(kGravity / h);
  for (int k = 0; k < 2; ++k)
    out[k] = com[k] + (com[k] - com_prev[k]) / dt / omega;
  return true;
}

}  // namespace kubir::viewer
