#include "analytic/fourbar.h"

#include <cmath>

namespace kubir::fourbar {

namespace {

// eq 3.8 coefficients: A = a3^2 + a4^2 - a2^2, B = -2 a3 a4, C = 2 a2 cos(alpha)
struct Coefficients {
  double A, B, C;
};

Coefficients Coeffs(const Geometry& g) {
  return {g.a3 * g.a3 + g.a4 * g.a4 - g.a2 * g.a2, -2.0 * g.a3 * g.a4,
          2.0 * g.a2 * std::cos(g.alpha)};
}

}  // namespace

double Diagonal(const Geometry& g, double beta) {
  return std::sqrt(g.a3 * g.a3 + g.a4 * g.a4 -
                   2.0 * g.a3 * g.a4 * std::cos(beta));
}

double ScrewLength(const Geometry& g, double beta) {
  // eq 3.8: d = (C + sqrt(C^2 + 4(A + B cos beta))) / 2
  const Coefficients k = Coeffs(g);
  return 0.5 * (k.C + std::sqrt(k.C * k.C + 4.0 * (k.A + k.B * std::cos(beta))));
}

double MomentArm(const Geometry& g, double beta) {
  // virtual work: tau = F dd/dbeta (spec §2, ERRATA §3)
  const double d = ScrewLength(g, beta);
  return g.a3 * g.a4 * std::sin(beta) / (d - g.a2 * std::cos(g.alpha));
}

double BetaFromLength(const Geometry& g, double d) {
  // eq 3.11
  const Coefficients k = Coeffs(g);
  return std::acos((d * d - k.A - k.C * d) / k.B);
}

}  // namespace kubir::fourbar
