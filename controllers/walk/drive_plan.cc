#include "drive_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "params.h"

namespace kubir::walk {

namespace {
// the use reported for a limit of zero or of the wrong sign (no drive gives
// anything that way; a torque limit only at a speed beyond no-load): far
// beyond any margin, still finite
constexpr double kNoEnvelopeUse = 1e6;

double UseOf(double demand, double limit, double margin) {
  if (demand == 0) return 0;
  if (demand * limit <= 0) return kNoEnvelopeUse;
  return demand / (margin * limit);
}
}  // namespace

DrivePlanParams ReadDrivePlanParams(const Params& p) {
  DrivePlanParams d;
  d.enabled = p.Bool("drive_plan.enabled", d.enabled);
  d.margin = p.Double("drive_plan.margin", d.margin, 0.1, 1);
  d.s_max = p.Double("drive_plan.s_max", d.s_max, 1, 20);
  d.sample = p.Double("drive_plan.sample", d.sample, 0.001, 0.05);
  d.tolerance = p.Double("drive_plan.tolerance", d.tolerance, 0.001, 0.5);
  return d;
}

EnvelopeUse SampleUse(const DriveLimitsView& at_speed, double w, double tau,
                      double margin) {
  EnvelopeUse u;
  u.speed = w;
  u.no_load_speed = at_speed.no_load_speed;
  u.torque = tau;
  u.torque_limit = tau >= 0 ? at_speed.ctrl_max : at_speed.ctrl_min;
  u.speed_use = UseOf(std::abs(w), at_speed.no_load_speed, margin);
  u.torque_use = UseOf(tau, u.torque_limit, margin);
  // beyond the no-load speed the DC line gives no torque in the motion's
  // direction: the sample is out by its speed, and counted by it (so the
  // use falls smoothly as the motion slows: the scale search's secant)
  if (u.torque_use == kNoEnvelopeUse && u.speed_use > 1) {
    u.torque_use = u.speed_use;
  }
  u.use = std::max(u.speed_use, u.torque_use);
  return u;
}

void PlanUse::Add(const EnvelopeUse& u, int actuator, double t) {
  ++samples;
  if (u.use > worst.use || worst.actuator < 0) {
    worst = u;
    worst.actuator = actuator;
    worst.t = t;
  }
  if (u.speed_use > worst_speed.speed_use || worst_speed.actuator < 0) {
    worst_speed = u;
    worst_speed.actuator = actuator;
    worst_speed.t = t;
  }
}

namespace {

// the least use the secant takes the logarithm of
constexpr double kLeastUse = 1e-9;

struct Probe {
  double s = 1;
  PlanUse use;
};

// The smallest s in (lo.s, s_max] whose metric(use) <= 1, given that lo's
// is > 1, to a relative tolerance: a secant on log(metric) against log(s)
// (the speeds' use falls about as 1 / s), aimed a little inside the
// envelope, kept within the bracket and halving it (in log s) at least
// every other probe. False when s_max does not fit either.
bool SmallestFitting(const std::function<PlanUse(double)>& eval,
                     const std::function<double(const PlanUse&)>& metric,
                     Probe lo, double s_max, double tol, Probe* hi) {
  const double aim = -0.25 * tol;  // log of the use aimed at
  bool have_hi = false;
  Probe last = lo;  // the probe before lo, for the secant without a hi
  bool have_last = false;
  bool bisected = false;
  double prev_width = HUGE_VAL;          // the bracket's log width before
  double guess = lo.s * metric(lo.use);  // use ~ 1 / s
  for (int iter = 0; iter < 64; ++iter) {
    const double upper = have_hi ? hi->s / (1 + tol) : s_max;
    const double lower = lo.s * (1 + tol);
    double g = std::clamp(guess, lower, std::max(lower, upper));
    if (have_hi) g = std::min(g, hi->s);
    Probe p{g, eval(g)};
    if (metric(p.use) <= 1) {
      *hi = p;
      have_hi = true;
    } else {
      if (!have_hi && g >= s_max) return false;
      last = lo;
      have_last = true;
      lo = p;
    }
    if (have_hi && hi->s <= lo.s * (1 + tol)) return true;
    // the next guess: the secant through the bracket (or the last two
    // probes below it) where the use is at `aim`; a bisection after a
    // secant that did not halve the bracket
    const Probe& pa = have_hi ? lo : last;
    const Probe& pb = have_hi ? *hi : lo;
    // (a use of 0, a plan that asks nothing, kept finite in the logarithm)
    const double la = std::log(std::max(kLeastUse, metric(pa.use)));
    const double lb = std::log(std::max(kLeastUse, metric(pb.use)));
    const double slope = (have_hi || have_last) && pb.s != pa.s
                             ? (lb - la) / std::log(pb.s / pa.s)
                             : 0;
    const double secant = slope < 0 ? pa.s * std::exp((aim - la) / slope) : 0;
    if (!have_hi) {
      guess = slope < 0 ? secant : 2 * lo.s;
      continue;
    }
    const double width = std::log(hi->s / lo.s);
    if (metric(hi->use) >= 1 - tol) {
      // hi is at the envelope's edge: the probe just below it closes the
      // bracket, unless that fits too
      guess = hi->s / (1 + tol);
    } else if (slope < 0 && (bisected || width <= 0.5 * prev_width)) {
      guess = secant;
      bisected = false;
    } else {
      guess = std::sqrt(lo.s * hi->s);
      bisected = true;
    }
    prev_width = width;
  }
  return have_hi;
}

}  // namespace

TimeScale FindTimeScale(const std::function<PlanUse(double)>& use_at,
                        const DrivePlanParams& p) {
  TimeScale out;
  // each scale planned once (both searches probe s_max)
  std::vector<std::pair<double, PlanUse>> known;
  auto eval = [&](double s) {
    for (const auto& [ks, ku] : known) {
      if (ks == s) return ku;
    }
    ++out.evaluations;
    known.emplace_back(s, use_at(s));
    return known.back().second;
  };
  const Probe one{1, eval(1)};
  if (one.use.fits()) {
    out.use = one.use;
    return out;
  }
  Probe hi;
  const auto whole = [](const PlanUse& u) { return u.worst.use; };
  if (SmallestFitting(eval, whole, one, p.s_max, p.tolerance, &hi)) {
    out.scale = hi.s;
    out.use = hi.use;
    return out;
  }
  // none fits: the smallest that brings the speeds within, else s_max
  out.feasible = false;
  const auto speeds = [](const PlanUse& u) { return u.worst_speed.speed_use; };
  if (speeds(one.use) <= 1) {
    out.speed_only = true;
    out.use = one.use;
    return out;
  }
  out.speed_only =
      SmallestFitting(eval, speeds, one, p.s_max, p.tolerance, &hi);
  out.scale = out.speed_only ? hi.s : p.s_max;
  out.use = out.speed_only ? hi.use : eval(p.s_max);
  return out;
}

std::string DescribeUse(const EnvelopeUse& u, const std::string& name,
                        double margin) {
  char buf[256];
  if (u.torque_bound()) {
    std::snprintf(buf, sizeof buf,
                  "%s torque %.3g N m against %.3g N m at %.0f rpm (%.2f of "
                  "the %.2f margin) at plan time %.2f s",
                  name.c_str(), u.torque, u.torque_limit, u.speed * 30 / M_PI,
                  u.torque_use * margin, margin, u.t);
  } else {
    std::snprintf(buf, sizeof buf,
                  "%s speed %.0f rpm against no-load %.0f rpm (%.2f of the "
                  "%.2f margin) at plan time %.2f s",
                  name.c_str(), std::abs(u.speed) * 30 / M_PI,
                  u.no_load_speed * 30 / M_PI, u.speed_use * margin, margin,
                  u.t);
  }
  return buf;
}

}  // namespace kubir::walk
