// The `preview` pattern generator: the COM by ZMP preview control on the
// cart-table model (preview_control.h, Kajita et al. 2003), the ZMP
// reference at the stance foot's centre in single support and moving
// between the feet in double support; the feet, pelvis height and heading
// as in the cubic gait (gait.h), whose timeline it shares. No MuJoCo.
#ifndef KUBIR_CONTROLLERS_WALK_PREVIEW_GAIT_H_
#define KUBIR_CONTROLLERS_WALK_PREVIEW_GAIT_H_

#include <memory>

#include "footstep_plan.h"
#include "gait.h"
#include "pattern_generator.h"
#include "preview_control.h"

namespace kubir::walk {

class PreviewGait : public PatternGenerator {
 public:
  explicit PreviewGait(const GeneratorParams& p) : p_(p), feet_(p) {}

  const char* name() const override { return "preview"; }
  void Plan(const FootstepPlan& plan, const GeneratorStart& start) override;
  // rebuilds the ZMP reference from the new plan; the servo keeps its state
  // (the COM goes on from where it is)
  void Replan(const FootstepPlan& plan, int from,
              const MeasuredState& now) override;
  // steps the servo up to t (one sample per control step)
  void Sample(double t, Reference* out) override;
  double end_time() const override { return feet_.end_time(); }

 private:
  ZmpPlan MakeZmpPlan(const FootstepPlan& plan) const;

  GeneratorParams p_;
  GeneratorStart start_;
  CubicGait feet_;  // feet, pelvis, heading and phases
  std::unique_ptr<PreviewGenerator> servo_;
  std::unique_ptr<ZmpReference> zmp_;
  // after a re-base at the touchdown of step rebased_step_ (MeasuredState
  // rebase): the ZMP reference leaves the support before it from
  // rebased_zmp_, the measured ZMP the cart started on, not from that
  // support's centre (which the robot has already left)
  int rebased_step_ = -1;
  Eigen::Vector2d rebased_zmp_ = Eigen::Vector2d::Zero();
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_PREVIEW_GAIT_H_
