#include "analytic/roll_load.h"

#include <cmath>

namespace kubir::roll_load {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// rotation about +x in the (y, z) plane
Eigen::Vector2d Rotate(double phi, const Eigen::Vector2d& v) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// unit vector along link i at zero angle
Eigen::Vector2d Along(const Link& l) { return {0.0, l.hangs ? -1.0 : 1.0}; }

// absolute tilt of link i: theta1 + ... + theta_i
double Tilt(const Eigen::Vector4d& theta, int i) {
  return theta.head(i + 1).sum();
}

}  // namespace

Chain DefaultChain() {
  Chain c;
  c.link[0] = {8.0, 0.495, 0.92, 0.0, false};
  c.link[1] = {70.0, 0.30, 0.0, 0.0, false};
  c.link[2] = {8.0, 0.425, 0.92, 0.0, true};
  c.link[3] = {3.0, 0.05, 0.0, 0.0, true};
  return c;
}

Eigen::Vector2d JointPosition(const Chain& c, const Eigen::Vector4d& theta,
                              int i) {
  Eigen::Vector2d p(0.0, c.ankle_height);
  for (int k = 0; k < i; ++k) {
    const Link& l = c.link[k];
    const Eigen::Vector2d a = Along(l);
    // along the link by L, then across it by `lateral`
    p += Rotate(Tilt(theta, k),
                l.length * a + l.lateral * Eigen::Vector2d(1, 0));
  }
  return p;
}

Eigen::Vector2d ComPosition(const Chain& c, const Eigen::Vector4d& theta,
                            int i) {
  return JointPosition(c, theta, i) +
         Rotate(Tilt(theta, i), c.link[i].lever * Along(c.link[i]));
}

double PotentialEnergy(const Chain& c, const Eigen::Vector4d& theta) {
  double v = 0;
  for (int i = 0; i < 4; ++i)
    v += c.g * c.link[i].mass * ComPosition(c, theta, i).y();
  return v;
}

Eigen::Vector4d GravityLoad(const Chain& c, const Eigen::Vector4d& theta) {
  Eigen::Vector4d tau = Eigen::Vector4d::Zero();
  for (int k = 0; k < 4; ++k) {
    const double yk = JointPosition(c, theta, k).x();
    // every outboard mass, at its own horizontal distance from joint k
    for (int i = k; i < 4; ++i) {
      tau[k] += c.g * c.link[i].mass * (yk - ComPosition(c, theta, i).x());
    }
  }
  return tau;
}

Eigen::Vector4d PrintedLoad(const Chain& c, const Eigen::Vector4d& theta) {
  // §4.2 as printed (g restored): tau_k = g sum_{i>=k} m_i l_i sin(theta_i)
  Eigen::Vector4d tau = Eigen::Vector4d::Zero();
  for (int k = 0; k < 4; ++k) {
    for (int i = k; i < 4; ++i) {
      tau[k] += c.g * c.link[i].mass * c.link[i].lever * std::sin(theta[i]);
    }
  }
  return tau;
}

Peaks PeakLoads(const Chain& c, int steps) {
  if (steps < 1) steps = 1;
  const double top[4] = {7 * kDeg, 7 * kDeg, 9 * kDeg, 9 * kDeg};
  Peaks p;
  Eigen::Vector4d theta;
  for (int a = 0; a <= steps; ++a) {
    for (int b = 0; b <= steps; ++b) {
      for (int e = 0; e <= steps; ++e) {
        for (int f = 0; f <= steps; ++f) {
          const int idx[4] = {a, b, e, f};
          for (int k = 0; k < 4; ++k) theta[k] = top[k] * idx[k] / steps;
          p.true_load = p.true_load.cwiseMax(GravityLoad(c, theta).cwiseAbs());
          p.printed_load =
              p.printed_load.cwiseMax(PrintedLoad(c, theta).cwiseAbs());
        }
      }
    }
  }
  return p;
}

}  // namespace kubir::roll_load
