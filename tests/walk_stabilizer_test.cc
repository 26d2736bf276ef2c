// The walk's stabilizer (controllers/walk/stabilizer.h) branch by branch:
// the capture-point (DCM) feedback's sign on x and y, the clamp of the
// commanded ZMP to the support region on each side (single support on
// either foot, double support), the excess beyond it and where it goes
// (waist roll, COM target), the waist roll's sign and limit, the measured
// velocity's filter, the ankle CoP's direction and when the ankle acts,
// the re-base at a moved touchdown, a margin wider than the sole, and
// every balance.* parameter at its bounds.
// Each check is one a flipped sign or bound in stabilizer.cc would fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "../controllers/walk/stabilizer.h"
#include "params_test_util.h"

namespace kubir::walk {
namespace {

using Eigen::Vector2d;

// the stabilizer's arithmetic is a few sums and products: rounding only [m]
constexpr double kTol = 1e-12;
// w = sqrt(9.81 / 1.0): the pendulum of a 1 m COM height [1/s]
const double kOmega = std::sqrt(9.81);
constexpr double kDt = 0.001;  // the control sample [s]
// the feet: sole points 0.1 m either side of the origin, heading +x
const Vector2d kFoot[2] = {Vector2d(0, 0.1), Vector2d(0, -0.1)};

StabilizerGains Gains() {
  StabilizerGains g;
  g.vel_filter_tc = kDt;  // the filter passes the raw rate: one step's lag
  g.dcm_gain = 2.0;       // k != 1: a flipped k term moves p the other way
  return g;
}

Reference RestingOn(const Vector2d& com, Support support) {
  Reference r;
  r.com = com;
  r.zmp = com;
  r.kind = support.single ? PhaseKind::kSingle : PhaseKind::kDouble;
  r.stance = support.stance;
  for (int i = 0; i < 2; ++i)
    r.foot[i] = Eigen::Vector3d(kFoot[i].x(), kFoot[i].y(), 0);
  return r;
}

// the sole centre of foot i (SoleGeometry's default: 4 cm ahead)
Vector2d SoleCentre(int i) {
  return kFoot[i] + Vector2d(SoleGeometry().centre_x, 0);
}

// the reference at rest over `centre`; the robot's COM held at centre + d
// for two samples (the first gives the step's rate, the second rests): its
// capture point is centre + d, the reference's is centre
Stabilizer HeldOff(const StabilizerGains& g, const Vector2d& centre,
                   const Vector2d& d, Support support, double trunk_roll = 0) {
  Stabilizer s;
  s.Configure(g, SoleGeometry());
  s.Reset(kOmega, centre);
  const Reference ref = RestingOn(centre, support);
  s.Update(kDt, centre + d, trunk_roll, ref, support);
  s.Update(kDt, centre + d, trunk_roll, ref, support);
  return s;
}

const Support kLeftStance{true, Side::kLeft};
const Support kRightStance{true, Side::kRight};
const Support kDouble{false, Side::kLeft};

TEST(Stabilizer, CaptureErrorMovesTheZmpAlongItOnEachAxis) {
  // p = xi_ref + (1 + k)(xi - xi_ref) at rest: the ZMP goes beyond the
  // capture point, the side it errs on, on x and on y
  const double e = 0.01;
  const Vector2d cases[4] = {{e, 0}, {-e, 0}, {0, e}, {0, -e}};
  const Vector2d c = SoleCentre(0);
  for (const Vector2d& d : cases) {
    const Stabilizer s = HeldOff(Gains(), c, d, kLeftStance);
    EXPECT_NEAR((s.xi_meas() - (c + d)).norm(), 0, kTol) << d.transpose();
    EXPECT_NEAR((s.xi_ref() - c).norm(), 0, kTol) << d.transpose();
    const Vector2d want = c + (1 + Gains().dcm_gain) * d;
    EXPECT_NEAR((s.zmp_dcm() - want).norm(), 0, kTol) << d.transpose();
    EXPECT_NEAR(s.zmp_excess().norm(), 0, kTol) << d.transpose();
  }
}

TEST(Stabilizer, ReferenceRateFeedsForward) {
  // the reference accelerating (the plan's COM off the regulator's) while
  // the robot stays put: p = xi - xi_ref'/w + k (xi - xi_ref) with
  // xi_ref' = v + w (c - p_cmd) and xi_ref = c + v/w, that is
  // p = p_cmd + (1 + k)(xi - xi_ref), the reference's rate fed forward
  const StabilizerGains g = Gains();
  Stabilizer s;
  s.Configure(g, SoleGeometry());
  const Vector2d c = SoleCentre(0);
  s.Reset(kOmega, c);
  const Reference ref = RestingOn(c + Vector2d(0.01, 0.005), kLeftStance);
  for (int k = 0; k < 2; ++k) s.Update(kDt, c, 0, ref, kLeftStance);
  // the reference is moving: its rate's term is not zero
  ASSERT_GT((s.com_target() - s.zmp_cmd()).norm(), 1e-3);
  ASSERT_GT((s.xi_meas() - s.xi_ref()).norm(), 1e-6);
  const Vector2d want =
      s.zmp_cmd() + (1 + g.dcm_gain) * (s.xi_meas() - s.xi_ref());
  EXPECT_NEAR((s.zmp_dcm() - want).norm(), 0, kTol);
}

struct ClampCase {
  Support support;
  Vector2d dir;  // the capture-point error's direction
  int foot;      // the foot whose sole edge bounds it
  int axis;      // 0 along, 1 across
  double sign;   // which edge
  const char* what;
};

TEST(Stabilizer, CommandClampedToTheSupportOnEachSide) {
  const StabilizerGains g = Gains();
  const SoleGeometry sole;
  const double half[2] = {sole.half[0] - g.zmp_margin,
                          sole.half[1] - g.zmp_margin};
  const double big = 0.3;  // far beyond any sole edge [m]
  const std::vector<ClampCase> cases = {
      {kLeftStance, {1, 0}, 0, 0, 1, "left stance, front"},
      {kLeftStance, {-1, 0}, 0, 0, -1, "left stance, back"},
      {kLeftStance, {0, 1}, 0, 1, 1, "left stance, outer"},
      {kLeftStance, {0, -1}, 0, 1, -1, "left stance, inner"},
      {kRightStance, {0, 1}, 1, 1, 1, "right stance, inner"},
      {kRightStance, {0, -1}, 1, 1, -1, "right stance, outer"},
      {kDouble, {0, 1}, 0, 1, 1, "double support, left edge"},
      {kDouble, {0, -1}, 1, 1, -1, "double support, right edge"},
  };
  for (const ClampCase& k : cases) {
    const Vector2d c = k.support.single ? SoleCentre(Index(k.support.stance))
                                        : 0.5 * (SoleCentre(0) + SoleCentre(1));
    const Stabilizer s = HeldOff(g, c, big * k.dir, k.support);
    // on the edge: the sole centre plus the shrunk half-size on that axis
    const double edge = SoleCentre(k.foot)[k.axis] + k.sign * half[k.axis];
    EXPECT_NEAR(s.zmp_dcm()[k.axis], edge, kTol) << k.what;
    EXPECT_NEAR(s.zmp_dcm()[1 - k.axis], c[1 - k.axis], kTol) << k.what;
    // the excess: the unclamped command beyond the edge, pointing out
    const Vector2d p = c + (1 + g.dcm_gain) * big * k.dir;
    EXPECT_NEAR((s.zmp_excess() - (p - s.zmp_dcm())).norm(), 0, kTol) << k.what;
    EXPECT_GT(k.sign * s.zmp_excess()[k.axis], 0.1) << k.what;
  }
}

TEST(Stabilizer, WaistRollLevelsTheTrunkWithinItsLimit) {
  const StabilizerGains g = Gains();
  const Vector2d c = SoleCentre(0);
  struct Case {
    double trunk_roll, want;
  };
  const double small = 0.5 * g.waist_limit / g.roll_kp;
  const Case cases[4] = {{small, g.roll_kp * small},
                         {-small, -g.roll_kp * small},
                         {1.0, g.waist_limit},
                         {-1.0, -g.waist_limit}};
  for (const Case& k : cases) {
    const Stabilizer s =
        HeldOff(g, c, Vector2d::Zero(), kLeftStance, k.trunk_roll);
    EXPECT_NEAR(s.roll_offset(), k.want, kTol) << k.trunk_roll;
  }
}

TEST(Stabilizer, LateralExcessGoesToTheWaistAndTheComTarget) {
  // roll_kp 0: the waist takes only the excess, along the heading's left
  StabilizerGains g = Gains();
  g.roll_kp = 0;
  g.waist_limit = 10;  // out of the way [rad]
  g.waist_excess_gain = 0.5;
  StabilizerGains g0 = g;
  g0.com_excess_gain = 0;
  g.com_excess_gain = 0.25;
  const Vector2d c = SoleCentre(0);
  for (const double sign : {1.0, -1.0}) {
    const Vector2d d(0, sign * 0.3);
    const Stabilizer s = HeldOff(g, c, d, kLeftStance);
    const Stabilizer s0 = HeldOff(g0, c, d, kLeftStance);
    ASSERT_GT(sign * s.zmp_excess().y(), 0.1);
    EXPECT_NEAR(s.roll_offset(), g.waist_excess_gain * s.zmp_excess().y(),
                kTol);
    EXPECT_NEAR(
        (s.com_target() - s0.com_target() - g.com_excess_gain * s.zmp_excess())
            .norm(),
        0, kTol);
  }
}

TEST(Stabilizer, VelocityFilterStepIsBounded) {
  // the low-pass moves by min(1, dt / tc) of the raw rate's change; the
  // measured capture point uses the filtered rate
  const Vector2d c = SoleCentre(0), d(0.001, -0.002);
  for (const double tc : {0.5 * kDt, 4 * kDt}) {
    StabilizerGains g = Gains();
    g.vel_filter_tc = tc;
    Stabilizer s;
    s.Configure(g, SoleGeometry());
    s.Reset(kOmega, c);
    s.Update(kDt, c + d, 0, RestingOn(c, kLeftStance), kLeftStance);
    const Vector2d want = std::min(1.0, kDt / tc) * d / kDt;
    EXPECT_NEAR((s.com_vel_meas() - want).norm(), 0, kTol) << tc;
    // the measured capture point leads the COM by its rate: xi = c + v/w
    const Vector2d xi = c + d + want / kOmega;
    EXPECT_NEAR((s.xi_meas() - xi).norm(), 0, kTol) << tc;
  }
}

TEST(Stabilizer, DisabledPassesTheReferenceThrough) {
  StabilizerGains g = Gains();
  g.enabled = false;
  const Vector2d c = SoleCentre(0), d(0.0, 0.3);
  const Stabilizer s = HeldOff(g, c, d, kLeftStance, 1.0);
  EXPECT_NEAR((s.com_target() - c).norm(), 0, kTol);
  EXPECT_NEAR((s.zmp_cmd() - c).norm(), 0, kTol);
  EXPECT_EQ(s.zmp_excess().norm(), 0);
  EXPECT_EQ(s.roll_offset(), 0);
}

TEST(Stabilizer, PlanReferenceClampsThePlansZmp) {
  // balance.reference plan: the generator's COM is the target and its ZMP,
  // clamped to the stance sole, the commanded one
  StabilizerGains g = Gains();
  g.pendulum_reference = false;
  const SoleGeometry sole;
  const Vector2d c = SoleCentre(0);
  Stabilizer s;
  s.Configure(g, sole);
  s.Reset(kOmega, c);
  Reference ref = RestingOn(c + Vector2d(0.01, 0), kLeftStance);
  ref.zmp = c + Vector2d(0, 0.3);  // beyond the outer edge
  s.Update(kDt, c, 0, ref, kLeftStance);
  EXPECT_NEAR((s.com_target() - ref.com).norm(), 0, kTol);
  EXPECT_NEAR((s.zmp_ref() - ref.zmp).norm(), 0, kTol);
  const Vector2d edge = c + Vector2d(0, sole.half[1] - g.zmp_margin);
  EXPECT_NEAR((s.zmp_cmd() - edge).norm(), 0, kTol);
}

// measured contacts: each foot's CoP at its sole centre, the total CoP at
// `cop`; foot loads in N
BalanceState Contacts(const Vector2d& cop, double fz_left, double fz_right) {
  BalanceState b;
  b.cop = cop;
  const double fz[2] = {fz_left, fz_right};
  for (int i = 0; i < 2; ++i) {
    b.feet[i].cop = SoleCentre(i);
    b.feet[i].force = Eigen::Vector3d(0, 0, fz[i]);
  }
  return b;
}

TEST(Stabilizer, AnkleCopMovesTowardTheCommandWhenTheFootActs) {
  const Vector2d c = SoleCentre(0), d(0.01, -0.01);
  struct Case {
    const char* what;
    Support support;
    bool double_support, ankle_pitch, enabled;
    double fz;  // the foot's load [N]
    Side side;
    bool acts;
  };
  const Case cases[] = {
      {"stance, loaded", kLeftStance, true, true, true, 300, Side::kLeft, true},
      {"stance, 21 N", kLeftStance, true, true, true, 21, Side::kLeft, true},
      {"stance, 19 N", kLeftStance, true, true, true, 19, Side::kLeft, false},
      {"swing", kLeftStance, true, true, true, 300, Side::kRight, false},
      {"double, on", kDouble, true, true, true, 300, Side::kRight, true},
      {"double, off", kDouble, false, true, true, 300, Side::kRight, false},
      {"disabled", kLeftStance, true, true, false, 300, Side::kLeft, false},
  };
  for (const Case& k : cases) {
    StabilizerGains g = Gains();
    g.double_support = k.double_support;
    g.ankle_pitch = k.ankle_pitch;
    g.enabled = k.enabled;
    const Stabilizer s = HeldOff(g, c, d, k.support);
    const Reference ref = RestingOn(c, k.support);
    // the measured total CoP at the capture point's ground point
    const BalanceState b = Contacts(c, k.fz, k.fz);
    const int i = Index(k.side);
    const Vector2d got = s.AnkleCop(b, ref, k.support, k.side);
    const Vector2d want =
        k.acts ? Vector2d(SoleCentre(i) + g.ankle_share * (s.zmp_dcm() - c))
               : SoleCentre(i);
    EXPECT_NEAR((got - want).norm(), 0, kTol) << k.what;
  }
}

TEST(Stabilizer, AnkleCopLateralOnlyWithoutPitch) {
  // ankle_pitch off: only the component across the foot (its heading's
  // left) of the ZMP error reaches the CoP; the foot turned by 0.3 rad
  StabilizerGains g = Gains();
  g.ankle_pitch = false;
  const Vector2d c = SoleCentre(0), d(0.01, 0.005);
  const Stabilizer s = HeldOff(g, c, d, kLeftStance);
  Reference ref = RestingOn(c, kLeftStance);
  ref.foot_yaw[0] = 0.3;
  const BalanceState b = Contacts(c, 300, 0);
  const Vector2d ey(-std::sin(0.3), std::cos(0.3));
  const Vector2d dz = s.zmp_dcm() - c;
  const Vector2d want = SoleCentre(0) + g.ankle_share * ey * ey.dot(dz);
  const Vector2d got = s.AnkleCop(b, ref, kLeftStance, Side::kLeft);
  EXPECT_NEAR((got - want).norm(), 0, kTol);
  EXPECT_GT((dz - ey * ey.dot(dz)).norm(), 1e-3);  // the dropped part counts
}

TEST(Stabilizer, RebaseRestartsTheReferenceFromTheMovingRobot) {
  // the robot moving at v = d / dt (the filter passes the raw rate): after
  // Rebase(com) both capture points are com + v / w and the target is com;
  // one step on, with the robot and the plan going on at v, the reference
  // pendulum has gone along (started at +v): the capture-point error stays
  // far below the 2 v / w a reversed rate would leave
  const Vector2d c = SoleCentre(0), d(0.0004, -0.0002);
  const Vector2d v = d / kDt;
  Stabilizer s;
  s.Configure(Gains(), SoleGeometry());
  s.Reset(kOmega, c);
  Reference ref = RestingOn(c, kLeftStance);
  s.Update(kDt, c + d, 0, ref, kLeftStance);
  ASSERT_NEAR((s.com_vel_meas() - v).norm(), 0, kTol);
  s.Rebase(c + d);
  const Vector2d xi = c + d + v / kOmega;
  EXPECT_NEAR((s.com_target() - (c + d)).norm(), 0, kTol);
  EXPECT_NEAR((s.xi_meas() - xi).norm(), 0, kTol);
  EXPECT_NEAR((s.xi_ref() - xi).norm(), 0, kTol);
  ref.com = c + 2 * d;
  ref.com_vel = v;
  ref.zmp = ref.com;
  s.Update(kDt, c + 2 * d, 0, ref, kLeftStance);
  EXPECT_NEAR((s.xi_meas() - (c + 2 * d + v / kOmega)).norm(), 0, kTol);
  // one step's change of the pendulum's rate, against 2 v / w reversed
  const double kOneStep = 0.05 * 2 * v.norm() / kOmega;  // [m]
  EXPECT_LT((s.xi_meas() - s.xi_ref()).norm(), kOneStep);
}

TEST(Stabilizer, MarginWiderThanTheSoleLeavesItsCentre) {
  // a margin beyond the sole's half-width: the region shrinks to the
  // sole's centre line (not a negative, flipped rectangle), so the command
  // stays on the centre across the foot
  StabilizerGains g = Gains();
  g.zmp_margin = 0.05;
  SoleGeometry sole;
  sole.half[1] = 0.03;
  const Vector2d c = SoleCentre(0);
  for (const double sign : {1.0, -1.0}) {
    Stabilizer s;
    s.Configure(g, sole);
    s.Reset(kOmega, c);
    const Reference ref = RestingOn(c, kLeftStance);
    const Vector2d off(0, sign * 0.01);
    for (int k = 0; k < 2; ++k) s.Update(kDt, c + off, 0, ref, kLeftStance);
    EXPECT_NEAR(s.zmp_dcm().y(), c.y(), kTol) << sign;
    EXPECT_GT(sign * s.zmp_excess().y(), 0.01) << sign;
  }
}

// one balance.* number: its bounds and where it lands (scale: the field
// per unit of the parameter)
struct GainBound {
  const char* key;
  double lo, hi;
  bool lo_open;  // the lower bound itself is refused (a strict > check)
  std::function<double(const StabilizerGains&)> field;
  double scale;
};

TEST(Stabilizer, EveryGainReadWithinItsBounds) {
  const double deg = M_PI / 180;
  const std::vector<GainBound> cases = {
      {"com_kp", 1, 100, true, [](auto& g) { return g.reg.kp; }, 1},
      {"com_kd", 0, 10, true, [](auto& g) { return g.reg.kd; }, 1},
      {"zmp_margin", 0, 0.07, false, [](auto& g) { return g.zmp_margin; }, 1},
      {"velocity_filter_tc", 0.001, 1, false,
       [](auto& g) { return g.vel_filter_tc; }, 1},
      {"capture_gain", 0, 20, false, [](auto& g) { return g.dcm_gain; }, 1},
      {"ankle_share", 0, 1, false, [](auto& g) { return g.ankle_share; }, 1},
      {"roll_kp", 0, 5, false, [](auto& g) { return g.roll_kp; }, 1},
      {"waist_limit_deg", 0, 20, false, [](auto& g) { return g.waist_limit; },
       deg},
      {"waist_excess_gain", -50, 50, false,
       [](auto& g) { return g.waist_excess_gain; }, 1},
      {"com_excess_gain", -2, 2, false,
       [](auto& g) { return g.com_excess_gain; }, 1},
  };
  // just outside a bound: a part in a million of the range
  for (const GainBound& b : cases) {
    const std::string key = std::string("balance.") + b.key;
    const double out = 1e-6 * (b.hi - b.lo);
    auto read = [&](double v) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", v);  // every digit
      return ReadStabilizerGains(kubir::testing::ParamsOf({{key, text}}));
    };
    auto refused = [&](double v) {
      try {
        read(v);
      } catch (const std::exception& e) {
        return std::string(e.what()).find("'controller.params." + key + "'") !=
               std::string::npos;
      }
      return false;
    };
    EXPECT_NEAR(b.field(read(b.hi)), b.scale * b.hi, kTol) << key;
    EXPECT_TRUE(refused(b.hi + out)) << key;
    EXPECT_TRUE(refused(b.lo - out)) << key;
    EXPECT_EQ(refused(b.lo), b.lo_open) << key;
    if (!b.lo_open) {
      EXPECT_NEAR(b.field(read(b.lo)), b.scale * b.lo, kTol) << key;
    }
    // a value inside, off the default: it lands in its own field
    const double mid = b.lo + 0.37 * (b.hi - b.lo);
    EXPECT_NEAR(b.field(read(mid)), b.scale * mid, kTol) << key;
  }
}

TEST(Stabilizer, ReferenceAndSwitchesRead) {
  using kubir::testing::ParamsOf;
  EXPECT_TRUE(ReadStabilizerGains(ParamsOf({})).pendulum_reference);
  EXPECT_FALSE(ReadStabilizerGains(ParamsOf({{"balance.reference", "plan"}}))
                   .pendulum_reference);
  EXPECT_THROW(
      ReadStabilizerGains(ParamsOf({{"balance.reference", "pendulums"}})),
      std::exception);
  const StabilizerGains off =
      ReadStabilizerGains(ParamsOf({{"balance.enabled", "false"},
                                    {"balance.ankle_pitch", "false"},
                                    {"balance.double_support", "false"}}));
  EXPECT_FALSE(off.enabled);
  EXPECT_FALSE(off.ankle_pitch);
  EXPECT_FALSE(off.double_support);
  const StabilizerGains on = ReadStabilizerGains(ParamsOf({}));
  EXPECT_TRUE(on.enabled && on.ankle_pitch && on.double_support);
}

}  // namespace
}  // namespace kubir::walk
