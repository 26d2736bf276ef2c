// Where the walk ended against where it began, for summary.json's
// `walk_end`: the pelvis position, and the heading turned (unwrapped) of the
// pelvis and of the feet's mean. Plain numbers in, no MuJoCo.
#ifndef KUBIR_CONTROLLERS_WALK_WALK_TRACK_H_
#define KUBIR_CONTROLLERS_WALK_WALK_TRACK_H_

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <string>

namespace kubir::walk {

class WalkTrack {
 public:
  // the pelvis ground point and heading, the feet's mean heading at the start
  void Start(const Eigen::Vector2d& pelvis, double yaw, double feet_yaw) {
    pelvis_start_ = pelvis;
    pelvis_end_ = pelvis;
    yaw_start_ = yaw;
    yaw_turned_ = 0;
    feet_yaw_start_ = feet_yaw;
    feet_yaw_turned_ = 0;
  }
  // one step: the pelvis ground point and heading, both soles' headings
  void Update(const Eigen::Vector2d& pelvis, double yaw, const double fy[2]) {
    pelvis_end_ = pelvis;
    yaw_turned_ += std::remainder(yaw - (yaw_start_ + yaw_turned_), 2 * M_PI);
    // the mean of the two headings, by the half of their (wrapped) difference
    const double feet = fy[1] + 0.5 * std::remainder(fy[0] - fy[1], 2 * M_PI);
    feet_yaw_turned_ +=
        std::remainder(feet - (feet_yaw_start_ + feet_yaw_turned_), 2 * M_PI);
  }
  // summary.json's walk_end (JSON)
  std::string Json() const {
    constexpr double kDegToRad = M_PI / 180.0;
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "{\"pelvis_start_m\": [%.4f, %.4f], \"pelvis_end_m\": "
                  "[%.4f, %.4f], \"offset_m\": %.4f, \"pelvis_turned_deg\": "
                  "%.2f, \"feet_turned_deg\": %.2f}",
                  pelvis_start_.x(), pelvis_start_.y(), pelvis_end_.x(),
                  pelvis_end_.y(), (pelvis_end_ - pelvis_start_).norm(),
                  yaw_turned_ / kDegToRad, feet_yaw_turned_ / kDegToRad);
    return buf;
  }

 private:
  Eigen::Vector2d pelvis_start_ = Eigen::Vector2d::Zero(),
                  pelvis_end_ = Eigen::Vector2d::Zero();
  double yaw_start_ = 0, yaw_turned_ = 0;
  double feet_yaw_start_ = 0, feet_yaw_turned_ = 0;
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_WALK_TRACK_H_
