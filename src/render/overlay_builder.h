// Overlays of a frame from a log row: the same code live (kubir run
// --video) and in a replay (kubir render), so both draw the same overlays.
#ifndef KUBIR_RENDER_OVERLAY_BUILDER_H_
#define KUBIR_RENDER_OVERLAY_BUILDER_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "render/overlay.h"

namespace kubir::render {

// Fills an OverlayState from a log row (columns as named in the log) and
// the kinematics of that row's state (xpos / geom_xpos current).
class OverlayBuilder {
 public:
  // Throws kubir::Error if a balance column is missing.
  OverlayBuilder(const mjModel* m, const std::vector<std::string>& columns);
  void Fill(const mjModel* m, const mjData* d, const double* row,
            const char* phase, OverlayState* out) const;

 private:
  int time_ = -1, zmp_ = -1, cop_ = -1, com_ = -1;
  int contact_[2] = {-1, -1}, fz_[2] = {-1, -1};
  int sole_geom_[2] = {-1, -1};
  // the walk's footstep plan (sig_step<i>_side, _x, _y, _yaw; -1: not
  // logged) and the sole box it is drawn with: half size, centre ahead of
  // the sole point
  int step_[kMaxPlannedSteps] = {-1, -1, -1};
  double sole_half_[2] = {0, 0}, sole_centre_x_ = 0;
  // worst rated ratio: per actuator, column and divisor (ratio = |v| / div)
  struct Ratio {
    std::string name;
    int column;
    double divisor;
  };
  std::vector<Ratio> ratios_;
};

}  // namespace kubir::render

#endif  // KUBIR_RENDER_OVERLAY_BUILDER_H_
