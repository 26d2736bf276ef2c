// Walking on known terrain (given, not sensed; docs/TERRAIN.md): a pattern
// generator that wraps the `cubic` or `preview` one and puts its motion on
// the ground the model holds (its `terrain_*` box geoms, sim/terrain_geoms.h):
//  - each footprint takes its height and surface normal from the terrain
//    under its sole point;
//  - the pelvis height follows the support: it moves (eq 5.19) from the
//    level of the previous stance foot to that of step k's stance foot, up
//    in step k's single support (the trailing leg is in the air), down in
//    the double support before it (the leading leg reaches its lower foot),
//    beside the cart-table model's horizontal COM (whose height stays the
//    pendulum's constant); with `step_down_share` a swing that lands lower
//    than its stance takes the pelvis down in its own single support, so
//    that the swing leg reaches its lower foot;
//  - the swing foot lifts straight up to an apex where its tilted sole's
//    lowest corner is `clearance` above the highest ground under the sole's
//    path (start, end and every edge in between), moves across at the
//    apex, and comes straight down:
//    [0, lift]: up, [lift, 1 - lift]: across (eq 5.19), [1 - lift, 1]: down;
//  - the sole's orientation follows the surface normal (ankle pitch and
//    roll), turning from the start's to the end's during the swing.
// Without terrain geoms the walk controller does not use it. Plain Eigen.
#ifndef KUBIR_CONTROLLERS_WALK_TERRAIN_STEPS_H_
#define KUBIR_CONTROLLERS_WALK_TERRAIN_STEPS_H_

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "analytic/terrain_surface.h"
#include "leg_ik.h"
#include "pattern_generator.h"

namespace kubir {
class Params;  // params.h
}

namespace kubir::walk {

struct TerrainStepParams {
  double clearance = 0.05;   // sole above the highest ground on its path [m]
  double lift = 0.25;        // fraction of the swing spent going up (down)
  double toe = 0.17;         // sole box ahead of the sole point [m]
  double heel = 0.09;        // sole box behind the sole point [m]
  double half_width = 0.08;  // sole box half width [m]
  // the path's ground is searched this far beyond the heel and the toe: a
  // riser just ahead of the landing toe (or behind the lifting heel) counts
  double reach = 0.0;
  double spacing = 0.01;  // sampling of the ground along the path [m]
  // a swing that lands lower than its stance foot takes the pelvis this
  // share of the way down to the landing's level in its own single support
  // (the stance knee bends) so that the swing leg reaches its lower foot;
  // the rest in the double support after it, as for any lower stance
  double step_down_share = 0;
  // a replan from step `from` (a measured landing, landing.replan) keeps the
  // later footholds where they were planned (KeptFootholds)
  bool keep_footholds = false;
};

// terrain.clearance, lift_fraction, edge_reach, step_down_share,
// keep_footholds
TerrainStepParams ReadTerrainStepParams(const Params& p);

class TerrainGait : public PatternGenerator {
 public:
  TerrainGait(std::unique_ptr<PatternGenerator> inner,
              std::vector<TerrainBox> boxes, const TerrainStepParams& p);
  const char* name() const override { return inner_->name(); }
  void Plan(const FootstepPlan& plan, const GeneratorStart& start) override;
  void Replan(const FootstepPlan& plan, int from,
              const MeasuredState& now) override;
  void Sample(double t, Reference* out) override;
  double end_time() const override { return inner_->end_time(); }

  // the ground under a footprint: the normal under its sole point, the
  // sole point's height raised until no corner of the sole (tilted onto
  // that normal) is below the ground under it (a sole across an edge or a
  // kink rests on it instead of cutting into it)
  SurfacePoint Ground(const Footprint& f) const;
  // `plan` with the steps after `from` put back where the current plan has
  // them (the footholds chosen for the terrain), step `from` and the times
  // as `plan` has them; `plan` itself when the two plans differ in size or
  // `from` is outside them. FootstepPlan::Land moves every later step by the
  // landing error: on a 15 deg ramp that error is 6 mm short per step and
  // adds up (6 cm at the top, a heel off the ramp's edge: docs/TERRAIN.md)
  FootstepPlan KeptFootholds(const FootstepPlan& plan, int from) const;
  // step i's swing apex (sole point height) [m]
  double apex(int i) const { return steps_[i].apex; }

 private:
  struct StepGround {
    SurfacePoint from, to;  // under the swing foot's start and end
    double apex = 0;        // the swing's sole height while across
    double level = 0;       // the stance foot's ground (pelvis follows it)
    double low = 0;  // the pelvis's level at the end of the single support
  };
  void Survey();
  // how far the lowest corner of a sole of heading `yaw` tilted onto a
  // surface of normal `n` lies below its sole point [m] (0 on level ground)
  double SoleDrop(double yaw, const Eigen::Vector3d& n) const;
  double LevelAt(double t) const;

  std::unique_ptr<PatternGenerator> inner_;
  std::vector<TerrainBox> boxes_;
  TerrainStepParams p_;
  FootstepPlan plan_;
  GeneratorStart start_;
  double level0_ = 0, level_end_ = 0;  // ground before / after the walk
  std::vector<StepGround> steps_;
};

// Leg IK for a sole on a surface of normal `n` (pelvis-yaw frame): the
// ankle is put above the tilted sole point and the ankle pitch and roll turn
// the sole onto the surface. n = +z is LegInverse itself, bit for bit.
bool LegInverseOnSurface(const LegDims& g, Side side,
                         const Eigen::Vector3d& sole, double yaw,
                         const Eigen::Vector3d& n, LegAngles* q,
                         double knee_min);

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_TERRAIN_STEPS_H_
