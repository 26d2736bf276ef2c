// Tolerances of the simulation-vs-analytic comparisons, shared by the
// compare_*_test suites and `kubir thesis` (which plots the same
// comparisons and checks them with the same bounds). Each with its reason.
#ifndef KUBIR_COMPARE_TOLERANCES_H_
#define KUBIR_COMPARE_TOLERANCES_H_

namespace kubir::tolerance {

// --- two-link roll benchmark (compare_roll2link_test, Fig 5.6–5.8) ---
// inverse dynamics: the same rigid-body equations on both sides, round-off
inline constexpr double kRoll2LinkInverseRel = 1e-9;
// forward tracking, analytic tau on the simulated state: the forward solve
// (Cholesky of a 2x2 M) and round-off only
inline constexpr double kRoll2LinkForwardRel = 1e-6;
// ZMP from the base reaction vs eq 5.7: round-off on y = tau1 / F_z [m]
inline constexpr double kRoll2LinkZmp = 1e-9;

// --- roll-joint load (compare_roll_load_test, Fig 4.8–4.11) ---
// the same statics two ways: round-off only (relative to the largest torque)
inline constexpr double kRollLoadTrueRel = 1e-9;

// --- sagittal tree and screw forces (compare_sagittal_test, Fig 4.4–4.6) ---
// rigid variant: the same rigid-body dynamics two ways; what is left is
// round-off and the J' qvel central difference (~1e-10)
inline constexpr double kSagittalRigidRel = 1e-6;
// Linkage model with its real housings (0.9 kg) and nuts (0.15 kg), 6.3 kg
// in all, vs the rigid tree, which lacks them: compared as the joint torque
// equivalent |F_sim - F_ana| dd/dq. Bound: their weight, 6.3 kg * 9.81 =
// 62 N, at up to 0.15 m horizontal lever from a joint, as in the sagittal
// test's motion (measured there 7.4 N m) [N m]
inline constexpr double kMissingLinkageTorque = 6.3 * 9.81 * 0.15;
// the same tree with each housing and nut frozen into the link that carries
// it: what is left is their own motion relative to that link, bounded by six
// loops x (housing 0.9 kg * g * 0.08 m COM * sin 5 deg of pivot travel + nut
// 0.15 kg * g * 0.05 m of slide travel) = 0.81 N m (measured 0.36) [N m]
inline constexpr double kLumpedLinkageTorque =
    6 * (0.9 * 9.81 * 0.08 * 0.0872 + 0.15 * 9.81 * 0.05);

}  // namespace kubir::tolerance

#endif  // KUBIR_COMPARE_TOLERANCES_H_
