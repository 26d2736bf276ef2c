// The `cubic` pattern generator: the thesis's gait. A timeline of phases
// (start, then per footstep a double and a single support, then stop) whose
// key poses are joined by cubic segments (thesis eq 5.19; multi-segment form
// of analytic/cubic.h): the COM stops over the stance foot in every double
// support. Position, rate and acceleration are all closed form. Planned in
// the world frame; no MuJoCo. Unit-tested in tests/walk_gait_test.cc.
#ifndef KUBIR_CONTROLLERS_WALK_GAIT_H_
#define KUBIR_CONTROLLERS_WALK_GAIT_H_

#include <Eigen/Core>
#include <vector>

#include "analytic/cubic.h"
#include "footstep_plan.h"
#include "pattern_generator.h"
#include "side.h"

namespace kubir::walk {

struct Phase {
  PhaseKind kind = PhaseKind::kStart;
  double t0 = 0, tf = 0;
  // single support: the stance foot; double support: the foot the COM moves
  // over (the stance foot of the next single support)
  Side stance = Side::kLeft;
  int step = -1;  // footstep index (-1 start, plan size in the stop)
  int lift = -1;  // index into the lift profiles (single support)
  Eigen::Vector2d com0 = Eigen::Vector2d::Zero(),
                  com1 = Eigen::Vector2d::Zero();
  Footprint feet[2];          // both footprints as the phase begins
  Footprint swing_to;         // single support: where the swing foot lands
  double yaw0 = 0, yaw1 = 0;  // pelvis heading from -> to
};

class CubicGait : public PatternGenerator {
 public:
  explicit CubicGait(const GeneratorParams& p) : p_(p) {}

  const char* name() const override { return "cubic"; }
  void Plan(const FootstepPlan& plan, const GeneratorStart& start) override;
  // the cubic gait is a function of the plan alone: the phases are rebuilt,
  // and those before step `from` come out as they were
  void Replan(const FootstepPlan& plan, int from,
              const MeasuredState& now) override;
  void Sample(double t, Reference* out) override { At(t, out); }
  double end_time() const override {
    return phases_.empty() ? 0 : phases_.back().tf;
  }

  // the motion at time t (clamped past the end); does not allocate
  void At(double t, Reference* out) const;
  const std::vector<Phase>& phases() const { return phases_; }

 private:
  void AddStep(const FootstepPlan& plan, int i, Footprint feet[2],
               Eigen::Vector2d* c, double* yaw);

  GeneratorParams p_;
  GeneratorStart start_;
  std::vector<Phase> phases_;
  // swing-foot lift of each phase (single support only): 0 -> h -> 0 in two
  // eq 5.19 segments (the multi-segment form, zero rate at each way-point)
  std::vector<cubic::CubicSequence> lift_;
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_GAIT_H_
