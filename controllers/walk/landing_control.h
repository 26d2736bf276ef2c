// Foot-force difference control (landing compliance, docs/WALKING.md): the
// leg-length difference dz_diff (left minus right, + raises the left sole)
// moves so that the measured split of the normal forces follows the planned
// one: all on the stance foot in single support, by the COM target's place
// between the feet in double support. Absorbs early or late touch-down and
// a tilted pelvis (a foot left hanging in double support). No MuJoCo.
#ifndef KUBIR_CONTROLLERS_WALK_LANDING_CONTROL_H_
#define KUBIR_CONTROLLERS_WALK_LANDING_CONTROL_H_

#include <Eigen/Core>
#include <algorithm>

#include "params.h"
#include "pattern_generator.h"
#include "side.h"
#include "sim/balance.h"

namespace kubir::walk {

class LandingControl {
 public:
  // a foot carries weight above this force [N]
  static constexpr double kLoadedFoot = 20.0;

  // landing.force_gain, relax_time, limit
  void Read(const Params& p) {
    gain_ = p.Double("landing.force_gain", gain_, 0, 1e-2);
    relax_ = p.Double("landing.relax_time", relax_, 0.01, 100);
    limit_ = p.Double("landing.limit", limit_, 0, 0.1);
  }
  void Reset() { dz_diff_ = 0; }

  // one step: the contact forces, the reference's feet, the support, the
  // stabilizer's COM target
  void Update(const BalanceState& b, const Reference& gs,
              const Support& support, const Eigen::Vector2d& com_target,
              double dt) {
    const double fl = b.feet[0].force.z(), fr = b.feet[1].force.z();
    const double total = fl + fr;
    if (!(gain_ > 0) || total < kLoadedFoot) return;
    double alpha = 0.5;  // left share
    if (support.single) {
      alpha = support.stance == Side::kLeft ? 1.0 : 0.0;
    } else {
      const Eigen::Vector2d a(gs.foot[0].x(), gs.foot[0].y());
      const Eigen::Vector2d c(gs.foot[1].x(), gs.foot[1].y());
      const Eigen::Vector2d ab = a - c;
      alpha = std::max(
          0.0, std::min(1.0, (com_target - c).dot(ab) / ab.squaredNorm()));
    }
    const double e = (fl - fr) - (2 * alpha - 1) * total;
    dz_diff_ += dt * (gain_ * e - dz_diff_ / relax_);
    dz_diff_ = std::max(-limit_, std::min(limit_, dz_diff_));
  }

  double dz_diff() const { return dz_diff_; }
  const double* dz_diff_ptr() const { return &dz_diff_; }

 private:
  double gain_ = 2e-4;   // leg-length rate per N of force-split error [m/(N s)]
  double relax_ = 0.3;   // return to equal legs [s]
  double limit_ = 0.01;  // largest leg-length difference [m]
  double dz_diff_ = 0;
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_LANDING_CONTROL_H_
