#include "analytic/roll2link.h"

#include <algorithm>
#include <cmath>

#include "analytic/cubic.h"

namespace kubir::roll2link {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

// V is H with theta1 shifted by 90 deg (docs/ERRATA.md E5)
double Theta1H(Convention c, double theta1) {
  return c == Convention::kV ? theta1 + kHalfPi : theta1;
}

double AboutCom(double I, double m, double lc, InertiaReading r) {
  return r == InertiaReading::kAboutCom ? I : std::max(0.0, I - m * lc * lc);
}

}  // namespace

double Params::I1com() const { return AboutCom(I1, m1, lc1, reading); }
double Params::I2com() const { return AboutCom(I2, m2, lc2, reading); }

Eigen::Matrix2d InertiaMatrix(const Params& p, double theta2) {
  const double c2 = std::cos(theta2);
  const double I1 = p.I1com(), I2 = p.I2com();
  // eq 5.14 (correct as printed)
  const double d11 =
      p.m1 * p.lc1 * p.lc1 +
      p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2 * p.l1 * p.lc2 * c2) + I1 + I2;
  const double d12 = p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2) + I2;
  const double d22 = p.m2 * p.lc2 * p.lc2 + I2;
  Eigen::Matrix2d D;
  D << d11, d12, d12, d22;
  return D;
}

double CoriolisH(const Params& p, double theta2) {
  // eq 5.16
  return -p.m2 * p.l1 * p.lc2 * std::sin(theta2);
}

Eigen::Vector2d Gravity(const Params& p, Convention c,
                        const Eigen::Vector2d& q) {
  // eq 5.15 in H: phi1 = (m1 lc1 + m2 l1) g cos th1 + m2 lc2 g cos th12;
  // V follows by th1 -> th1 + 90 deg (cos -> -sin, E5)
  const double t1 = Theta1H(c, q[0]), t12 = t1 + q[1];
  const double phi2 = p.m2 * p.lc2 * p.g * std::cos(t12);
  const double phi1 = (p.m1 * p.lc1 + p.m2 * p.l1) * p.g * std::cos(t1) + phi2;
  return {phi1, phi2};
}

Eigen::Vector2d InverseDynamics(const Params& p, Convention c, const State& s) {
  const double h = CoriolisH(p, s.q[1]);
  const double w1 = s.qd[0], w2 = s.qd[1];
  // eq 5.17
  const Eigen::Vector2d coriolis(2 * h * w1 * w2 + h * w2 * w2, -h * w1 * w1);
  return InertiaMatrix(p, s.q[1]) * s.qdd + coriolis + Gravity(p, c, s.q);
}

ComKinematics Com(const Params& p, Convention c, const State& s) {
  // positions in H (E5): y = l cos, z = l sin; V by the shift
  const double t1 = Theta1H(c, s.q[0]), t12 = t1 + s.q[1];
  const double w1 = s.qd[0], w12 = s.qd[0] + s.qd[1];
  const double a1 = s.qdd[0], a12 = s.qdd[0] + s.qdd[1];
  const Eigen::Vector2d u1(std::cos(t1), std::sin(t1));     // link 1 direction
  const Eigen::Vector2d u12(std::cos(t12), std::sin(t12));  // link 2
  const Eigen::Vector2d n1(-u1.y(), u1.x()), n12(-u12.y(), u12.x());
  ComKinematics k;
  k.pos[0] = p.lc1 * u1;
  k.pos[1] = p.l1 * u1 + p.lc2 * u12;
  k.vel[0] = p.lc1 * w1 * n1;
  k.vel[1] = p.l1 * w1 * n1 + p.lc2 * w12 * n12;
  // E2, E3: tangential theta'' n and centripetal -theta'^2 u terms
  k.acc[0] = p.lc1 * (a1 * n1 - w1 * w1 * u1);
  k.acc[1] =
      p.l1 * (a1 * n1 - w1 * w1 * u1) + p.lc2 * (a12 * n12 - w12 * w12 * u12);
  return k;
}

zmp::Result Zmp(const Params& p, Convention c, const State& s) {
  const ComKinematics k = Com(p, c, s);
  std::vector<zmp::BodyState> bodies(2);
  const double mass[2] = {p.m1, p.m2};
  // T_x = I theta_abs'' (planar, principal axis: no w x Iw), E1, E4
  const double Tx[2] = {p.I1com() * s.qdd[0],
                        p.I2com() * (s.qdd[0] + s.qdd[1])};
  for (int i = 0; i < 2; ++i) {
    bodies[i].mass = mass[i];
    bodies[i].com = Eigen::Vector3d(0, k.pos[i].x(), p.h_a + k.pos[i].y());
    bodies[i].com_acc = Eigen::Vector3d(0, k.acc[i].x(), k.acc[i].y());
    bodies[i].T = Eigen::Vector3d(Tx[i], 0, 0);
  }
  return zmp::ModelZmp(bodies, p.g, 0.0);
}

std::vector<BenchmarkRow> Benchmark(const Params& p, Convention c,
                                    double theta2_final, double theta1_final) {
  // eq 5.19, t_f = 1 s, zero end velocities
  const cubic::Cubic c1(0.0, 1.0, 0.0, theta1_final);
  const cubic::Cubic c2(0.0, 1.0, 0.0, theta2_final);
  constexpr int kRows = 201;  // 0 .. 1 s step 0.005 s
  std::vector<BenchmarkRow> rows;
  rows.reserve(kRows);
  for (int k = 0; k < kRows; ++k) {
    const double t = k * 0.005;
    const cubic::Sample s1 = c1.At(t), s2 = c2.At(t);
    State s;
    s.q = {s1.pos, s2.pos};
    s.qd = {s1.vel, s2.vel};
    s.qdd = {s1.acc, s2.acc};
    const Eigen::Vector2d tau = InverseDynamics(p, c, s);
    const zmp::Result z = Zmp(p, c, s);
    rows.push_back({t, s.q[0], s.q[1], tau[0], tau[1], z.fz, z.p.y()});
  }
  return rows;
}

}  // namespace kubir::roll2link
