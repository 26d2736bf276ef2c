// The data of the thesis's figures of chapters 4 and 5, each three ways
// where the thesis allows: its printed equation, the corrected one
// (src/analytic), and the simulation (MuJoCo, the rigs and holds of the
// compare_*_test suites). `kubir thesis` plots these tables; the worst
// differences are measured here, over the plotted samples.
#ifndef KUBIR_COMPARE_THESIS_FIGURES_H_
#define KUBIR_COMPARE_THESIS_FIGURES_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace kubir::thesis {

// numbers under named columns, one row per sample
struct Table {
  std::vector<std::string> cols;
  std::vector<std::vector<double>> rows;

  void Add(const std::vector<double>& row) { rows.push_back(row); }
  int Col(const std::string& name) const;  // -1 if absent
  // CSV with a header row, numbers in shortest round-trip form; throws
  // kubir::Error naming the file
  void WriteCsv(const std::string& path) const;
};

// Fig 4.4–4.6 (§4.1): one pitch joint of the support leg (left), swept over
// 5–95 % of its range with every other joint at 0, the support foot fixed
// flat, at rest. Columns: beta_deg, q_deg, arm (dd/dq [m/rad]), carried_kg;
// screw force [N] f_printed (eq 4.1–4.3: the thesis's weight at one lever),
// f_corrected (7-link tree gravity / dd/dq), f_sim (linkage model hold),
// f_rigid (rigid-variant hold torque / dd/dq), f_lumped (the tree with the
// linkage parts frozen into their links / dd/dq); motor torque [N m] (eq 4.4)
// motor_printed, motor_corrected, motor_sim; rated.
struct PitchLoad {
  std::string figure, joint, name;  // "4.5", "left_knee", "knee"
  double thesis_kgf = 0;            // M_i of eq 4.1–4.3
  double lever = 0;                 // L_i1 of the printed form [m]
  double rated = 0;                 // rated motor torque [N m]
  double carried_kg = 0;            // the model's mass above the joint
  Table table;
  double worst_rigid_rel = 0;     // |tau_rigid - tau_tree| / max |tau_tree|
  double worst_linkage_nm = 0;    // max |f_sim - f_corrected| * arm [N m]
  double worst_lumped_nm = 0;     // max |f_sim - f_lumped| * arm [N m]
  double worst_printed_nm = 0;    // max |f_printed - f_sim| * arm [N m]
  double peak_ratio_printed = 0;  // max |motor| / rated
  double peak_ratio_corrected = 0;
  double peak_ratio_sim = 0;
};
std::vector<PitchLoad> PitchLoads(int samples);

// Fig 4.8–4.11 (§4.2): the roll chain of roll_load::DefaultChain() along
// theta1 = theta2 = 7 deg * s, theta3 = theta4 = 9 deg * s, s in 0..1.
// Columns: s, theta1_deg..theta4_deg, printed1..4, true1..4, sim1..4 [N m]
// (the actuator's holding torque, -tau of roll_load.h).
struct RollLoads {
  Table table;
  double worst_true_rel = 0;  // sim vs true over the path and a 5^4 grid
  Eigen::Vector4d worst_printed = Eigen::Vector4d::Zero();  // |printed-sim|
  Eigen::Vector4d peak_true = Eigen::Vector4d::Zero();      // over the grid
  Eigen::Vector4d peak_printed = Eigen::Vector4d::Zero();
  int grid_poses = 0;
};
RollLoads RollLoadFigures(int samples);

// Fig 5.6–5.8: the two-link roll benchmark (Table 5.1, theta1 0 -> 10 deg,
// theta2 0 -> -10 deg in 1 s) in one convention, on model/bench/roll2link.xml
// every 5 ms. Columns: t; tau1, tau2 (eq 5.17 on the prescribed cubic);
// tau1_id, tau2_id (mj_inverse); tau1_fwd, tau2_fwd (actuator force of a
// forward run tracking it); tau1_on_sim, tau2_on_sim (eq 5.17 on the
// forward run's state); theta1_sim, theta1d_sim, theta1dd_sim (the forward
// run's theta1 [rad, /s, /s^2]); zmp (eq 5.7 corrected), zmp_sim (from the
// reaction at the ankle), zmp_printed (eq 5.20 as printed) [m].
struct Roll2LinkFigure {
  std::string convention;  // "H" or "V"
  Table table;
  double worst_id_rel = 0, worst_fwd_rel = 0;  // over the samples
  double worst_zmp = 0;                        // |zmp_sim - zmp| [m]
  double worst_zmp_printed = 0;                // |zmp_printed - zmp_sim|
  double worst_track = 0;                      // |theta - theta_sim| [rad]
};
Roll2LinkFigure Roll2LinkFigures(const std::string& convention);

// Fig 5.3–5.5: the eq 5.19 cubic 0 -> 10 deg in 1 s, printed (t_f = 1 s
// form) and general (docs/ERRATA.md E7), beside theta1 of the forward run of a
// Roll2LinkFigure. Columns: t, pos_printed, pos, pos_sim, vel_printed, vel,
// vel_sim, acc_printed, acc, acc_sim [deg, deg/s, deg/s^2].
struct CubicFigure {
  Table table;
  double worst_printed = 0;  // |printed - general| over pos, vel, acc
  double worst_sim_pos = 0, worst_sim_vel = 0, worst_sim_acc = 0;
};
CubicFigure CubicFigures(const Roll2LinkFigure& tracked);

}  // namespace kubir::thesis

#endif  // KUBIR_COMPARE_THESIS_FIGURES_H_
