// COM-ZMP regulator of the walk controller's balance loop (docs/WALKING.md).
//
// The gait (gait.h) plans the COM ground point c_p(t) by cubic segments; it
// knows nothing of the ZMP that motion needs. The regulator turns the plan
// into the COM target the leg IK follows, c(t), through the linear inverted
// pendulum (LIPM), c'' = w^2 (c - p), w = sqrt(g / z_c), with the ZMP p as
// its input:
//
//   p* = p_p + kp (c - c_p) + kd (c' - c_p')      (track the plan)
//   p  = clamp(p*, support region shrunk by a margin)
//   c'' = w^2 (c - p)
//
// with p_p = c_p - c_p''/w^2 the ZMP the plan implies and xi = c + c'/w the
// divergent component (capture point). Without the clamp the tracking
// error e = c - c_p obeys
//   e'' + w^2 kd e' + w^2 (kp - 1) e = 0,
// stable for kp > 1, kd > 0, and zero when it starts at zero: a feasible plan
// passes through unchanged. Where the plan asks for a ZMP outside the feet
// (too fast a COM transfer), the clamp keeps the commanded ZMP inside and the
// COM leaves the plan instead (lags, or overshoots), then returns to it.
//
// The regulator is the reference side of the balance loop: its COM state and
// ZMP are what the robot's measured capture point is made to track
// (stabilizer.h, Stabilizer::Update); it does not itself look at the robot.
//
// Plain Eigen, no MuJoCo: unit-tested in tests/walk_com_zmp_test.cc.
#ifndef KUBIR_CONTROLLERS_WALK_COM_ZMP_H_
#define KUBIR_CONTROLLERS_WALK_COM_ZMP_H_

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace kubir::walk {

// A convex polygon in the ground plane (counter-clockwise, at most 8 corners).
class ConvexRegion {
 public:
  static constexpr int kMax = 8;

  // the convex hull of the given points (gift wrapping; n <= kMax)
  void SetHull(const Eigen::Vector2d* pts, int n) {
    size_ = 0;
    if (n <= 0) return;
    int start = 0;
    for (int i = 1; i < n; ++i) {
      if (pts[i].x() < pts[start].x() ||
          (pts[i].x() == pts[start].x() && pts[i].y() < pts[start].y())) {
        start = i;
      }
    }
    int cur = start;
    do {
      corner_[size_++] = pts[cur];
      int next = (cur + 1) % n;
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d a = pts[next] - pts[cur], b = pts[i] - pts[cur];
        const double cross = a.x() * b.y() - a.y() * b.x();
        // i is clockwise of cur->next, or collinear and farther: take it
        if (cross < 0 || (cross == 0 && b.squaredNorm() > a.squaredNorm()))
          next = i;
      }
      cur = next;
    } while (cur != start && size_ < kMax);
  }

  // a foot sole rectangle: centre, heading, half-length and half-width
  static void Rectangle(const Eigen::Vector2d& c, double yaw, double hx,
                        double hy, Eigen::Vector2d out[4]) {
    const Eigen::Vector2d ex(std::cos(yaw), std::sin(yaw)), ey(-ex.y(), ex.x());
    out[0] = c + hx * ex + hy * ey;
    out[1] = c - hx * ex + hy * ey;
    out[2] = c - hx * ex - hy * ey;
    out[3] = c + hx * ex - hy * ey;
  }

  // signed distance of p inside the region (< 0 outside; for an outside
  // point, minus the distance to the nearest edge line)
  double Margin(const Eigen::Vector2d& p) const {
    double best = 1e30;
    for (int i = 0; i < size_; ++i) best = std::min(best, EdgeDistance(i, p));
    return size_ >= 3 ? best : -1e30;
  }

  // the nearest point of the region to p (p itself when inside)
  Eigen::Vector2d Clamp(const Eigen::Vector2d& p) const {
    if (size_ == 0) return p;
    if (size_ >= 3 && Margin(p) >= 0) return p;
    Eigen::Vector2d best = corner_[0];
    double best_d2 = 1e300;
    for (int i = 0; i < size_; ++i) {
      const Eigen::Vector2d a = corner_[i], b = corner_[(i + 1) % size_];
      const Eigen::Vector2d ab = b - a;
      const double len2 = ab.squaredNorm();
      const double s =
          len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const Eigen::Vector2d q = a + s * ab;
      const double d2 = (p - q).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = q;
      }
    }
    return best;
  }

  int size() const { return size_; }
  const Eigen::Vector2d& corner(int i) const { return corner_[i]; }

 private:
  // distance of p inside edge i (left of the counter-clockwise edge)
  double EdgeDistance(int i, const Eigen::Vector2d& p) const {
    const Eigen::Vector2d a = corner_[i], b = corner_[(i + 1) % size_];
    const Eigen::Vector2d ab = b - a;
    const double len = ab.norm();
    if (len <= 0) return 1e30;
    return (ab.x() * (p.y() - a.y()) - ab.y() * (p.x() - a.x())) / len;
  }

  std::array<Eigen::Vector2d, kMax> corner_{};
  int size_ = 0;
};

struct ComZmpGains {
  double kp = 2.4;  // plan COM position gain (> 1) [-]
  double kd = 0.7;  // plan COM velocity gain [s]
};

// inputs of one regulator step (world frame, ground plane)
struct ComZmpInput {
  Eigen::Vector2d plan_c, plan_v,
      plan_a;  // planned COM point, rate, acceleration
};

class ComZmpRegulator {
 public:
  // w = sqrt(g / z_c); the target starts on the plan, at rest relative to it
  void Reset(double omega, const Eigen::Vector2d& c, const Eigen::Vector2d& v) {
    omega_ = omega;
    c_ = c;
    v_ = v;
    p_ = c;
    wanted_ = c;
  }

  // one step of dt; region: where the ZMP may go (already shrunk by the
  // margin); returns the COM target
  const Eigen::Vector2d& Step(double dt, const ComZmpInput& in,
                              const ComZmpGains& g,
                              const ConvexRegion& region) {
    const double w2 = omega_ * omega_;
    const Eigen::Vector2d p_plan = in.plan_c - in.plan_a / w2;
    Eigen::Vector2d p =
        p_plan + g.kp * (c_ - in.plan_c) + g.kd * (v_ - in.plan_v);
    wanted_ = p;
    p_ = region.Clamp(p);
    const Eigen::Vector2d a = w2 * (c_ - p_);
    v_ += dt * a;
    c_ += dt * v_;
    return c_;
  }

  const Eigen::Vector2d& com() const { return c_; }
  const Eigen::Vector2d& vel() const { return v_; }
  const Eigen::Vector2d& zmp() const { return p_; }  // commanded (clamped)
  const Eigen::Vector2d& wanted_zmp() const {
    return wanted_;
  }  // before the clamp
  double omega() const { return omega_; }

 private:
  double omega_ = 3.4;
  Eigen::Vector2d c_ = Eigen::Vector2d::Zero(), v_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_ = Eigen::Vector2d::Zero(),
                  wanted_ = Eigen::Vector2d::Zero();
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_COM_ZMP_H_
