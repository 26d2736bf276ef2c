// Cubic joint trajectories (thesis eq 5.18–5.19, general form of
// docs/ERRATA.md E7). Pure math: no MuJoCo.
#ifndef KUBIR_ANALYTIC_CUBIC_H_
#define KUBIR_ANALYTIC_CUBIC_H_

#include <vector>

namespace kubir::cubic {

// position, velocity and acceleration at one instant
struct Sample {
  double pos = 0;  // theta [rad or m]
  double vel = 0;  // theta' [/s]
  double acc = 0;  // theta'' [/s^2]
};

// One cubic segment theta(t) on [t0, tf]. Outside the interval the segment is
// clamped: it holds its end position with zero velocity and acceleration.
class Cubic {
 public:
  // eq 5.19, general form (E7): zero end velocities,
  //   theta(t) = theta0 + 3 D s^2 - 2 D s^3,  s = (t - t0)/(tf - t0),
  //   D = thetaf - theta0.  Requires tf > t0.
  Cubic(double t0, double tf, double theta0, double thetaf);

  // Hermite cubic with given end velocities v0, vf (for walking segments that
  // must not stop at each way-point). v0 = vf = 0 is eq 5.19.
  static Cubic Hermite(double t0, double tf, double theta0, double thetaf,
                       double v0, double vf);

  Sample At(double t) const;
  double Position(double t) const { return At(t).pos; }
  double Velocity(double t) const { return At(t).vel; }
  double Acceleration(double t) const { return At(t).acc; }

  double t0() const { return t0_; }
  double tf() const { return tf_; }

 private:
  Cubic() = default;
  double t0_ = 0, tf_ = 1;
  // theta(t0 + u) = c_[0] + c_[1] u + c_[2] u^2 + c_[3] u^3
  double c_[4] = {0, 0, 0, 0};
};

// Piecewise cubic through way-points (t_k, theta_k), k = 0..n-1, times
// strictly increasing. Clamped outside [t_0, t_{n-1}].
class CubicSequence {
 public:
  // every segment is eq 5.19: the trajectory stops at each way-point
  CubicSequence(const std::vector<double>& times,
                const std::vector<double>& positions);
  // Hermite segments with the given velocity at each way-point (C1)
  CubicSequence(const std::vector<double>& times,
                const std::vector<double>& positions,
                const std::vector<double>& velocities);

  Sample At(double t) const;
  int segments() const { return static_cast<int>(segments_.size()); }
  const Cubic& segment(int i) const { return segments_[i]; }

 private:
  std::vector<Cubic> segments_;
};

// Way-point velocities for a smooth pass (Catmull–Rom: the slope of the
// neighbouring chord; zero at the two ends), to feed the Hermite sequence.
std::vector<double> ChordVelocities(const std::vector<double>& times,
                                    const std::vector<double>& positions);

}  // namespace kubir::cubic

#endif  // KUBIR_ANALYTIC_CUBIC_H_
