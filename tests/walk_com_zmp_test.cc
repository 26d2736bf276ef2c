// The walk controller's COM-ZMP regulator (controllers/walk/com_zmp.h):
// the support-region geometry, and the pendulum reference it generates.
#include <gtest/gtest.h>

#include <cmath>

#include "../controllers/walk/com_zmp.h"

namespace kubir::walk {
namespace {

using Eigen::Vector2d;

// geometry is closed form: rounding only [m]
constexpr double kGeomTolerance = 1e-12;
// a feasible plan passes through the regulator up to the semi-implicit
// Euler error of 1 ms steps: of order dt * peak COM speed (0.05 m/s) [m]
constexpr double kEulerLag = 1e-4;
// after a clamped transfer the pendulum error decays as exp(-4 t): 5 s later
// it is below 1e-8 m of the 0.1 m move; allow Euler's O(dt) offset [m, m/s]
constexpr double kSettled = 1e-4;
// the clamped ZMP may sit on the region's edge, not past it [m]
constexpr double kEdgeTolerance = 1e-12;
// the middle between two turned feet 0.2 m apart lies 0.107 m inside their
// hull (6 of the 8 corners); it is outside either foot alone, so a hull that
// lost a foot or a corner fails a 4 cm bound [m]
constexpr double kHullMiddleInside = 0.04;
// a clamped transfer visibly leaves the plan: more than 1 cm (the plan asks
// for a ZMP 0.21 m behind the start, the region allows 2 cm) [m]
constexpr double kClampedDeparture = 0.01;
// w for a 0.85 m pendulum [1/s]
const double kOmega = std::sqrt(9.81 / 0.85);

ConvexRegion Foot(const Vector2d& c, double yaw, double hx, double hy) {
  Vector2d pts[4];
  ConvexRegion::Rectangle(c, yaw, hx, hy, pts);
  ConvexRegion r;
  r.SetHull(pts, 4);
  return r;
}

TEST(ConvexRegion, RectangleMarginAndClamp) {
  const ConvexRegion r = Foot(Vector2d(0.04, 0.1), 0.0, 0.11, 0.06);
  ASSERT_EQ(r.size(), 4);
  EXPECT_NEAR(r.Margin(Vector2d(0.04, 0.1)), 0.06, kGeomTolerance);
  EXPECT_NEAR(r.Margin(Vector2d(0.04, 0.19)), -0.03, kGeomTolerance);
  const Vector2d in(0.05, 0.12);
  EXPECT_EQ(r.Clamp(in), in);
  const Vector2d out = r.Clamp(Vector2d(0.04, 0.3));
  EXPECT_NEAR(out.x(), 0.04, kGeomTolerance);
  EXPECT_NEAR(out.y(), 0.16, kGeomTolerance);
  // past a corner: the corner
  const Vector2d corner = r.Clamp(Vector2d(1.0, 1.0));
  EXPECT_NEAR(corner.x(), 0.15, kGeomTolerance);
  EXPECT_NEAR(corner.y(), 0.16, kGeomTolerance);
}

TEST(ConvexRegion, HullOfTwoTurnedFeet) {
  Vector2d pts[8];
  ConvexRegion::Rectangle(Vector2d(0, 0.1), 0.3, 0.1, 0.05, pts);
  ConvexRegion::Rectangle(Vector2d(0.15, -0.1), -0.2, 0.1, 0.05, pts + 4);
  ConvexRegion r;
  r.SetHull(pts, 8);
  ASSERT_GE(r.size(), 4);
  // every input point inside or on the hull, the midpoint well inside
  for (const Vector2d& p : pts) EXPECT_GE(r.Margin(p), -kEdgeTolerance);
  EXPECT_GT(r.Margin(Vector2d(0.075, 0.0)), kHullMiddleInside);
  // counter-clockwise: positive area
  double area = 0;
  for (int i = 0; i < r.size(); ++i) {
    const Vector2d a = r.corner(i), b = r.corner((i + 1) % r.size());
    area += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_GT(area, 0);
}

// the plan: a rest-to-rest eq 5.19 move of D in T along y
struct Plan {
  double D, T;
  void At(double t, Vector2d* c, Vector2d* v, Vector2d* a) const {
    const double s = std::clamp(t / T, 0.0, 1.0);
    const bool moving = t > 0 && t < T;
    *c = Vector2d(0, D * (3 * s * s - 2 * s * s * s));
    *v = Vector2d(0, moving ? D * (6 * s - 6 * s * s) / T : 0.0);
    *a = Vector2d(0, moving ? D * (6 - 12 * s) / (T * T) : 0.0);
  }
};

TEST(ComZmpRegulator, FeasiblePlanPassesThrough) {
  const Plan plan{0.05, 1.5};
  const ConvexRegion region = Foot(Vector2d(0, 0.05), 0, 0.3, 0.3);
  ComZmpRegulator reg;
  reg.Reset(kOmega, Vector2d::Zero(), Vector2d::Zero());
  const ComZmpGains g;
  const double dt = 1e-3;
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    ComZmpInput in;
    const double t = i * dt;
    plan.At(t, &in.plan_c, &in.plan_v, &in.plan_a);
    reg.Step(dt, in, g, region);
    Vector2d c, v, a;
    plan.At(t + dt, &c, &v, &a);
    worst = std::max(worst, (reg.com() - c).norm());
  }
  EXPECT_LT(worst, kEulerLag);
  // and the regulator did follow a moving plan (not a stuck state)
  EXPECT_NEAR(reg.com().y(), 0.05, kEulerLag);
}

TEST(ComZmpRegulator, ClampKeepsZmpInsideAndSettles) {
  // a transfer too fast for the region: the plan implies a ZMP 6D/(w T)^2
  // past the end point, the region allows 2 cm
  const Plan plan{0.10, 0.5};
  const ConvexRegion region =
      Foot(Vector2d(0, 0.05), 0, 0.2, 0.07);  // y in [-0.02, 0.12]
  ComZmpRegulator reg;
  reg.Reset(kOmega, Vector2d::Zero(), Vector2d::Zero());
  const ComZmpGains g;
  const double dt = 1e-3;
  bool clamped = false;
  double departure = 0;
  for (int i = 0; i < 6000; ++i) {
    ComZmpInput in;
    plan.At(i * dt, &in.plan_c, &in.plan_v, &in.plan_a);
    reg.Step(dt, in, g, region);
    EXPECT_GE(region.Margin(reg.zmp()), -kEdgeTolerance) << "t = " << i * dt;
    clamped |= (reg.wanted_zmp() - reg.zmp()).norm() > 1e-6;
    departure = std::max(departure, std::abs(reg.com().y() - in.plan_c.y()));
  }
  EXPECT_TRUE(clamped);
  // the COM leaves the plan instead (here it lags: the start is clamped)
  // and comes back to it
  EXPECT_GT(departure, kClampedDeparture);
  EXPECT_NEAR(reg.com().y(), 0.10, kSettled);
  EXPECT_NEAR(reg.vel().y(), 0.0, kSettled);
}

}  // namespace
}  // namespace kubir::walk
