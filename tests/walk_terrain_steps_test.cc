// The walk on known terrain (controllers/walk/terrain_steps.h): footholds at
// the ground's height, the swing sole above every edge on its path by the
// clearance, the pelvis following the stance level, the sole turned onto a
// slope by the leg IK; on no terrain the wrapper changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "../controllers/walk/footstep_plan.h"
#include "../controllers/walk/gait.h"
#include "../controllers/walk/terrain_steps.h"

namespace kubir::walk {
namespace {

// closed-form positions: rounding only [m]
constexpr double kGeomTol = 1e-12;
// the IK's forward check of a tilted sole: rounding of the trigonometry
constexpr double kIkTol = 1e-9;
// plan-time sampling of the swing [s]
constexpr double kDt = 0.001;

// a 0.15 m step whose riser is at x = 0.35 (the first tread of stairs_up)
TerrainBox Step() {
  TerrainBox b;
  b.center = Eigen::Vector3d(0.35 + 0.5, 0, 0.05);
  b.half = Eigen::Vector3d(0.5, 1.0, 0.1);
  return b;
}

struct Walk {
  FootstepPlan plan;
  std::unique_ptr<TerrainGait> gait;
};

// both feet from x = x0 to x = x1 over Step(), the right foot first, the
// soles starting at height sole_z
Walk TwoSteps(double x0, double x1, double sole_z, const TerrainStepParams& p) {
  Footprint feet[2];
  feet[0].p = Eigen::Vector2d(x0, 0.1);
  feet[1].p = Eigen::Vector2d(x0, -0.1);
  std::vector<PlannedStep> steps(2);
  steps[0].side = Side::kRight;
  steps[0].pose.p = Eigen::Vector2d(x1, -0.1);
  steps[1].side = Side::kLeft;
  steps[1].pose.p = Eigen::Vector2d(x1, 0.1);
  Walk w;
  GeneratorParams g;
  w.plan = FootstepPlan(feet, g.walk_start(), steps);
  w.gait = std::make_unique<TerrainGait>(std::make_unique<CubicGait>(g),
                                         std::vector<TerrainBox>{Step()}, p);
  GeneratorStart st;
  st.pelvis_z = 0.97;
  st.sole_z = sole_z;
  w.gait->Plan(w.plan, st);
  return w;
}

// from the floor at x = 0 up onto Step() at x = 0.46
Walk StepUp(const TerrainStepParams& p) { return TwoSteps(0.0, 0.46, 0.0, p); }

TEST(TerrainSteps, FootholdsApexAndPelvisLevel) {
  TerrainStepParams p;
  Walk w = StepUp(p);
  // the apex: the step's top + clearance (the path crosses the edge)
  EXPECT_NEAR(w.gait->apex(0), 0.15 + p.clearance, kGeomTol);
  Reference r;
  // while the sole moves across, it is at the apex; at every instant it is
  // above the ground under its whole length
  double lowest_across = 1;
  for (double t = w.plan.SingleStart(0); t < w.plan.SingleEnd(0); t += kDt) {
    w.gait->Sample(t, &r);
    const Eigen::Vector3d& sw = r.foot[Index(Side::kRight)];
    if (sw.x() > kGeomTol && sw.x() < 0.46 - kGeomTol)
      lowest_across = std::min(lowest_across, sw.z());
    const double under =
        MaxHeightAlong({Step()}, {sw.x() - p.heel, sw.y()},
                       {sw.x() + p.toe, sw.y()}, p.half_width, p.spacing);
    EXPECT_GE(sw.z(), under - kGeomTol) << t;
    // the stance foot stays on the floor, the pelvis at its level
    EXPECT_NEAR(r.foot[Index(Side::kLeft)].z(), 0, kGeomTol);
    EXPECT_NEAR(r.pelvis_z, 0.97 - GeneratorParams{}.pelvis_drop, kGeomTol);
  }
  EXPECT_GE(lowest_across, 0.15 + p.clearance - kGeomTol);
  // landed: on the tread
  w.gait->Sample(w.plan.SingleEnd(0) + 1e-9, &r);
  EXPECT_NEAR(r.foot[Index(Side::kRight)].z(), 0.15, kGeomTol);
  // the pelvis rises to the tread's level in the single support on it
  // (step 1: the left foot follows), not before
  w.gait->Sample(w.plan.SingleStart(1), &r);
  EXPECT_NEAR(r.pelvis_z, 0.97 - GeneratorParams{}.pelvis_drop, kGeomTol);
  w.gait->Sample(w.plan.SingleEnd(1), &r);
  EXPECT_NEAR(r.pelvis_z, 0.97 - GeneratorParams{}.pelvis_drop + 0.15,
              kGeomTol);
  EXPECT_NEAR(r.foot[Index(Side::kRight)].z(), 0.15, kGeomTol);
}

// the step of Step() walked down: from x = 1.0 on its top to x = 1.46 on
// the floor (the heel 11 cm past its edge at x = 1.35)
Walk StepDown(const TerrainStepParams& p) {
  return TwoSteps(1.0, 1.46, 0.15, p);
}

// step_down_share = 1: the pelvis goes down the step's 0.15 m in the
// leading foot's single support (0: in the double support after it); both
// are down by the trailing foot's single support
TEST(TerrainSteps, StepDownShareLowersThePelvisInTheSwing) {
  TerrainStepParams p0, p1;
  p1.step_down_share = 1;
  Walk w0 = StepDown(p0), w1 = StepDown(p1);
  Reference r0, r1;
  const auto drop = [&](double t) {
    w0.gait->Sample(t, &r0);
    w1.gait->Sample(t, &r1);
    return r1.pelvis_z - r0.pelvis_z;
  };
  EXPECT_NEAR(drop(w1.plan.SingleStart(0)), 0, kGeomTol);
  const double mid =
      drop(0.5 * (w1.plan.SingleStart(0) + w1.plan.SingleEnd(0)));
  EXPECT_LT(mid, -kGeomTol);
  EXPECT_GT(mid, -0.15 + kGeomTol);
  EXPECT_NEAR(drop(w1.plan.SingleEnd(0)), -0.15, kGeomTol);
  EXPECT_NEAR(drop(w1.plan.SingleStart(1)), 0, kGeomTol);
  // share 0: still at the top's level when the leading foot lands
  w0.gait->Sample(w0.plan.SingleEnd(0), &r0);
  w0.gait->Sample(w0.plan.SingleStart(0), &r1);
  EXPECT_NEAR(r0.pelvis_z, r1.pelvis_z, kGeomTol);
  // the swing lands on the floor either way
  w1.gait->Sample(w1.plan.SingleEnd(0) + 1e-9, &r1);
  EXPECT_NEAR(r1.foot[Index(Side::kRight)].z(), 0, kGeomTol);
}

// four steps of 0.2 m on the floor under a far-off box (terrain present,
// the ground flat where the feet go)
Walk FourSteps(const TerrainStepParams& p) {
  Footprint feet[2];
  feet[0].p = Eigen::Vector2d(0.0, 0.1);
  feet[1].p = Eigen::Vector2d(0.0, -0.1);
  std::vector<PlannedStep> steps(4);
  for (int i = 0; i < 4; ++i) {
    steps[i].side = i % 2 ? Side::kLeft : Side::kRight;
    steps[i].pose.p = Eigen::Vector2d(0.2 * (i + 1), i % 2 ? 0.1 : -0.1);
  }
  TerrainBox far;
  far.center = Eigen::Vector3d(10, 0, 0.05);
  far.half = Eigen::Vector3d(0.5, 1.0, 0.1);
  Walk w;
  GeneratorParams g;
  w.plan = FootstepPlan(feet, g.walk_start(), steps);
  w.gait = std::make_unique<TerrainGait>(std::make_unique<CubicGait>(g),
                                         std::vector<TerrainBox>{far}, p);
  GeneratorStart st;
  st.pelvis_z = 0.97;
  w.gait->Plan(w.plan, st);
  return w;
}

TEST(TerrainSteps, KeptFootholdsUndoTheLandingShift) {
  // step 1 lands 3 cm short: Land moves steps 2 and 3 back with it
  constexpr double kShort = 0.03;
  for (const bool keep : {false, true}) {
    TerrainStepParams p;
    p.keep_footholds = keep;
    Walk w = FourSteps(p);
    FootstepPlan landed = w.plan;
    Footprint at = landed.step(1).pose;
    at.p.x() -= kShort;
    ASSERT_TRUE(landed.Land(1, at));
    const FootstepPlan kept = w.gait->KeptFootholds(landed, 1);
    ASSERT_EQ(kept.size(), 4);
    EXPECT_NEAR((kept.step(1).pose.p - at.p).norm(), 0, kGeomTol);
    for (int k = 2; k < 4; ++k) {
      EXPECT_NEAR((kept.step(k).pose.p - w.plan.step(k).pose.p).norm(), 0,
                  kGeomTol);
    }
    for (int k = 0; k <= 4; ++k)
      EXPECT_EQ(kept.DoubleStart(k), w.plan.DoubleStart(k));
    // Replan uses them only with keep_footholds: step 2's swing ends on
    // its planned foothold, or 3 cm short with the shift
    w.gait->Replan(landed, 1, MeasuredState());
    Reference r;
    w.gait->Sample(w.plan.SingleEnd(2) - 1e-9, &r);
    const double x = r.foot[Index(Side::kRight)].x();
    EXPECT_NEAR(x, keep ? 0.6 : 0.6 - kShort, 1e-6) << keep;
  }
  // a plan of another size (or a step outside it) comes back unchanged
  TerrainStepParams p;
  Walk w = FourSteps(p);
  FootstepPlan other = w.plan;
  other.Replan(2, {});
  EXPECT_EQ(w.gait->KeptFootholds(other, 1).size(), 2);
  EXPECT_EQ(w.gait->KeptFootholds(w.plan, 4).size(), 4);
}

// a ramp rising at 15 degrees along +x from x = 0 (slope_up's), 3 m long
TerrainBox Ramp(double th) {
  const double c = std::cos(th), s = std::sin(th);
  TerrainBox r;
  r.rot << c, 0, -s, 0, 1, 0, s, 0, c;
  r.half = Eigen::Vector3d(1.5, 1.0, 0.1);
  r.center = Eigen::Vector3d(1.5 * c, 0, 1.5 * s) - 0.1 * r.rot.col(2);
  return r;
}

// up the ramp: the sole's lowest corner (the heel, below the tilted sole
// point) clears the highest ground on the path by the clearance, and the
// apex is no higher (the toe, which rises away from the ramp, needs none)
TEST(TerrainSteps, SlopeApexClearsTheLowestCorner) {
  const double th = 15 * M_PI / 180;
  TerrainStepParams p;
  Footprint feet[2];
  feet[0].p = Eigen::Vector2d(0.5, 0.1);
  feet[1].p = Eigen::Vector2d(0.5, -0.1);
  std::vector<PlannedStep> steps(1);
  steps[0].side = Side::kRight;
  steps[0].pose.p = Eigen::Vector2d(0.7, -0.1);
  GeneratorParams g;
  const FootstepPlan plan(feet, g.walk_start(), steps);
  const std::vector<TerrainBox> boxes = {Ramp(th)};
  TerrainGait gait(std::make_unique<CubicGait>(g), boxes, p);
  GeneratorStart st;
  st.pelvis_z = 0.97;
  st.sole_z = 0.5 * std::tan(th);
  gait.Plan(plan, st);
  const double highest =
      MaxHeightAlong(boxes, {0.5 - p.heel, -0.1}, {0.7 + p.toe, -0.1},
                     p.half_width, p.spacing);
  const double heel_drop = p.heel * std::tan(th);
  EXPECT_NEAR(gait.apex(0) - heel_drop, highest + p.clearance, kGeomTol);
  // on level ground there is no drop: the apex of StepUp() is unchanged
  EXPECT_NEAR(StepUp(p).gait->apex(0), 0.15 + p.clearance, kGeomTol);
}

TEST(TerrainSteps, SoleTurnedOntoTheSurface) {
  LegDims g;
  const double th = 15 * M_PI / 180;
  const Eigen::Vector3d n(-std::sin(th), 0, std::cos(th));  // rising along x
  const Eigen::Vector3d sole(0.05, 0.1, -0.9);
  LegAngles q;
  ASSERT_TRUE(LegInverseOnSurface(g, Side::kLeft, sole, 0, n, &q, 0.1));
  Eigen::Vector3d at;
  Eigen::Matrix3d rot;
  LegForward(g, Side::kLeft, q, &at, &rot);
  EXPECT_NEAR((at - sole).norm(), 0, kIkTol);
  EXPECT_NEAR((rot.col(2) - n).norm(), 0, kIkTol);
  // +z: LegInverse itself
  LegAngles flat, same;
  LegInverse(g, Side::kLeft, sole, 0.1, &flat, 0.1);
  LegInverseOnSurface(g, Side::kLeft, sole, 0.1, Eigen::Vector3d::UnitZ(),
                      &same, 0.1);
  EXPECT_EQ(flat.knee, same.knee);
  EXPECT_EQ(flat.ankle_pitch, same.ankle_pitch);
}

}  // namespace
}  // namespace kubir::walk
