// A pattern generator that is not shipped: the proof that a second
// generator is one file plus one factory line (generators.h AddGenerator,
// in the test that uses it). It holds the COM where the walk began, the
// feet on the plan's footprints (each landing at its step's single-support
// end) and the phase from the plan's times; it counts what the planner asks
// of it, through the same interface as the shipped ones.
#ifndef KUBIR_TESTS_WALK_TEST_GENERATOR_H_
#define KUBIR_TESTS_WALK_TEST_GENERATOR_H_

#include <memory>
#include <vector>

#include "../controllers/walk/footstep_plan.h"
#include "../controllers/walk/pattern_generator.h"

namespace kubir::walk::testing {

class HoldGait : public PatternGenerator {
 public:
  // the pelvis height it reports: a mark the test finds in the reference
  static constexpr double kPelvisMark = 0.777;

  explicit HoldGait(const GeneratorParams& p) : p_(p) {}
  static std::unique_ptr<PatternGenerator> Make(const GeneratorParams& p) {
    return std::make_unique<HoldGait>(p);
  }

  const char* name() const override { return "still_test"; }
  void Plan(const FootstepPlan& plan, const GeneratorStart& start) override {
    plan_ = plan;
    start_ = start;
    ++plans_;
  }
  void Replan(const FootstepPlan& plan, int from,
              const MeasuredState& now) override {
    plan_ = plan;
    replan_from_.push_back(from);
    (void)now;
  }
  void Sample(double t, Reference* out) override {
    out->com = start_.com;
    out->com_vel.setZero();
    out->com_acc.setZero();
    out->zmp = start_.com;
    out->pelvis_z = kPelvisMark;
    out->kind = t < plan_.walk_start() ? PhaseKind::kStart : PhaseKind::kStop;
    out->step = plan_.size();
    for (int i = 0; i < plan_.size(); ++i) {
      if (t >= plan_.SingleEnd(i)) continue;
      out->step = i;
      out->kind =
          t < plan_.SingleStart(i) ? PhaseKind::kDouble : PhaseKind::kSingle;
      out->stance = Other(plan_.step(i).side);
      break;
    }
    if (t < plan_.walk_start()) out->step = -1;
    const int before = out->step < 0 ? 0 : out->step;
    for (const Side s : kSides) {
      const Footprint f = plan_.FootBefore(before, s);
      out->foot[Index(s)] = Eigen::Vector3d(f.p.x(), f.p.y(), start_.sole_z);
      out->foot_yaw[Index(s)] = f.yaw;
    }
  }
  double end_time() const override { return plan_.end_time() + p_.stop_time; }

  int plans() const { return plans_; }
  const std::vector<int>& replan_from() const { return replan_from_; }

 private:
  GeneratorParams p_;
  FootstepPlan plan_;
  GeneratorStart start_;
  int plans_ = 0;
  std::vector<int> replan_from_;
};

}  // namespace kubir::walk::testing

#endif  // KUBIR_TESTS_WALK_TEST_GENERATOR_H_
