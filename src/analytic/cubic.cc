#include "analytic/cubic.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace kubir::cubic {

namespace {

void CheckInterval(double t0, double tf) {
  if (!(tf > t0)) {
    throw std::invalid_argument(
        "cubic: need tf > t0, got t0 = " + std::to_string(t0) +
        ", tf = " + std::to_string(tf));
  }
}

void CheckWaypoints(const std::vector<double>& times, std::size_t n) {
  if (times.size() < 2 || n != times.size()) {
    throw std::invalid_argument(
        "cubic sequence: need >= 2 way-points and one value per time");
  }
  for (std::size_t k = 1; k < times.size(); ++k)
    CheckInterval(times[k - 1], times[k]);
}

}  // namespace

Cubic::Cubic(double t0, double tf, double theta0, double thetaf) {
  *this = Hermite(t0, tf, theta0, thetaf, 0.0, 0.0);
}

Cubic Cubic::Hermite(double t0, double tf, double theta0, double thetaf,
                     double v0, double vf) {
  CheckInterval(t0, tf);
  Cubic c;
  c.t0_ = t0;
  c.tf_ = tf;
  const double T = tf - t0;
  const double D = thetaf - theta0;
  // theta(t0)=theta0, theta'(t0)=v0, theta(tf)=thetaf, theta'(tf)=vf;
  // with v0 = vf = 0 this is eq 5.19: c2 = 3D/T^2, c3 = -2D/T^3
  c.c_[0] = theta0;
  c.c_[1] = v0;
  c.c_[2] = (3.0 * D - (2.0 * v0 + vf) * T) / (T * T);
  c.c_[3] = (-2.0 * D + (v0 + vf) * T) / (T * T * T);
  return c;
}

Sample Cubic::At(double t) const {
  // clamp: hold the end positions, at rest, outside [t0, tf]
  if (t < t0_) return {c_[0], 0.0, 0.0};
  const double T = tf_ - t0_;
  if (t > tf_) return {c_[0] + T * (c_[1] + T * (c_[2] + T * c_[3])), 0.0, 0.0};
  const double u = t - t0_;
  Sample s;
  s.pos = c_[0] + u * (c_[1] + u * (c_[2] + u * c_[3]));
  s.vel = c_[1] + u * (2.0 * c_[2] + 3.0 * u * c_[3]);
  s.acc = 2.0 * c_[2] + 6.0 * u * c_[3];
  return s;
}

CubicSequence::CubicSequence(const std::vector<double>& times,
                             const std::vector<double>& positions)
    : CubicSequence(times, positions, std::vector<double>(times.size(), 0.0)) {}

CubicSequence::CubicSequence(const std::vector<double>& times,
                             const std::vector<double>& positions,
                             const std::vector<double>& velocities) {
  CheckWaypoints(times, positions.size());
  if (velocities.size() != times.size()) {
    throw std::invalid_argument("cubic sequence: one velocity per way-point");
  }
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    segments_.push_back(Cubic::Hermite(times[k], times[k + 1], positions[k],
                                       positions[k + 1], velocities[k],
                                       velocities[k + 1]));
  }
}

Sample CubicSequence::At(double t) const {
  // before the first / after the last way-point: clamped by the end segments
  if (t < segments_.front().t0()) return segments_.front().At(t);
  if (t >= segments_.back().tf()) return segments_.back().At(t);
  // the segment whose [t0, tf) holds t
  const auto it =
      std::upper_bound(segments_.begin(), segments_.end(), t,
                       [](double v, const Cubic& c) { return v < c.tf(); });
  return it->At(t);
}

std::vector<double> ChordVelocities(const std::vector<double>& times,
                                    const std::vector<double>& positions) {
  CheckWaypoints(times, positions.size());
  const std::size_t n = times.size();
  std::vector<double> v(n, 0.0);
  // interior: slope of the chord between the two neighbours
  for (std::size_t k = 1; k + 1 < n; ++k) {
    v[k] =
        (positions[k + 1] - positions[k - 1]) / (times[k + 1] - times[k - 1]);
  }
  return v;
}

}  // namespace kubir::cubic
