// Four-bar ball-screw linkage of the leg pitch joints (thesis §3.4,
// Fig 3.4–3.6; spec §2). Pure math: no MuJoCo.
//
//  S ── a3 ── J     S: screw pivot on the proximal link, J: joint axis,
//   \        /      N: pin on the distal link's lever, |JN| = a4,
//    d      a4      nut at distance d from S along the screw, joined to N by a
//     \    /        bracket a2 at the fixed angle alpha to the screw axis
//    nut-a2-N       (pointing back to S); beta = angle S-J-N.
#ifndef KUBIR_ANALYTIC_FOURBAR_H_
#define KUBIR_ANALYTIC_FOURBAR_H_

namespace kubir::fourbar {

struct Geometry {
  double a2 = 0;     // nut-to-pin bracket length [m]
  double a3 = 0;     // joint-to-screw-pivot distance |JS| [m]
  double a4 = 0;     // joint-to-pin lever |JN| [m]
  double alpha = 0;  // fixed bracket angle at the nut [rad]
};

// screw length d(beta), eq 3.8 (correct as printed; + root)
double ScrewLength(const Geometry& g, double beta);

// moment arm dd/dbeta = a3 a4 sin(beta) / (d - a2 cos(alpha)); replaces the
// printed eq 3.18–3.19 (L = a4 cos psi, wrong; spec §6.2)
double MomentArm(const Geometry& g, double beta);

// joint angle from the screw length, eq 3.11: beta = acos((d^2 - A - C d)/B)
double BetaFromLength(const Geometry& g, double d);

// diagonal |SN| from the cosine law (the thesis prints l where l^2 is meant)
double Diagonal(const Geometry& g, double beta);

}  // namespace kubir::fourbar

#endif  // KUBIR_ANALYTIC_FOURBAR_H_
