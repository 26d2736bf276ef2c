#include "analytic/zmp.h"

namespace kubir::zmp {

Result ModelZmp(const std::vector<BodyState>& bodies, double g,
                double ground_z) {
  double num_x = 0, num_y = 0, den = 0;
  for (const BodyState& b : bodies) {
    const double w = b.mass * (b.com_acc.z() + g);
    const double h = b.com.z() - ground_z;
    // eq 5.7 (x printed right; y with +T_x, erratum 5-1)
    num_x += w * b.com.x() - b.mass * b.com_acc.x() * h - b.T.y();
    num_y += w * b.com.y() - b.mass * b.com_acc.y() * h + b.T.x();
    den += w;
  }
  Result r;
  r.fz = den;
  r.p = Eigen::Vector2d(num_x / den, num_y / den);
  return r;
}

}  // namespace kubir::zmp
