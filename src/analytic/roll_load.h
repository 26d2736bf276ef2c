// Quasi-static load of the roll joints in single support (thesis §4.2,
// Fig 4.7; docs/ERRATA.md E12). Pure math: no MuJoCo.
//
// Frontal (y, z) plane, z up, ground at z = 0. A serial chain of four links,
// each turning about +x (right-handed: +theta turns +z toward -y):
//   joint 1  support ankle roll theta1, at (0, ankle_height)
//   link 1   support leg (mass m1), points UP from joint 1 to joint 2
//   joint 2  support waist roll theta2
//   link 2   the whole upper body (m2: pelvis, trunk, head, arms), COM UP
//            from joint 2; joint 3 sits on it (default: at joint 2)
//   joint 3  swing waist roll theta3
//   link 3   swing leg (m3), HANGS DOWN from joint 3 to joint 4
//   joint 4  swing ankle roll theta4
//   link 4   swing foot (m4), hangs down from joint 4
// Joint angles are relative: link i is tilted by theta1 + ... + theta_i.
// Link i: COM at distance l_i (the "lever") from joint i along the link,
// next joint at L_i along it and `lateral` across it (the hip width).
#ifndef KUBIR_ANALYTIC_ROLL_LOAD_H_
#define KUBIR_ANALYTIC_ROLL_LOAD_H_

#include <Eigen/Core>

namespace kubir::roll_load {

struct Link {
  double mass = 0;     // m_i [kg]
  double lever = 0;    // l_i: COM distance from joint i along the link [m]
  double length = 0;   // L_i: joint i to joint i+1 along the link [m]
  double lateral = 0;  // offset of joint i+1 across the link (+y at 0) [m]
  bool hangs = false;  // the link points down (-z) at zero angle
};

struct Chain {
  Link link[4];
  double g = 9.81;
  double ankle_height = 0;  // joint 1 above the sole [m]
};

// ASSUMED values (the model's, model/README.md): support leg 8 kg, COM 0.495 m
// up, 0.92 m ankle-to-waist (Table 5.1); upper body 70 kg, COM 0.30 m above the
// waist roll; swing leg 8 kg hanging, COM 0.425 m below the hip, 0.92 m long;
// swing foot 3 kg, COM 0.05 m below the ankle roll. Joints 2 and 3 coincide
// (lateral 0), as in the thesis's chain; set link[1].lateral to the hip
// width (0.20 m) for the real pelvis.
Chain DefaultChain();

// COM of link i and position of joint i (0-based) at the angles theta
Eigen::Vector2d ComPosition(const Chain& c, const Eigen::Vector4d& theta,
                            int i);
Eigen::Vector2d JointPosition(const Chain& c, const Eigen::Vector4d& theta,
                              int i);
// V = g sum m_i z_ci
double PotentialEnergy(const Chain& c, const Eigen::Vector4d& theta);

// TRUE quasi-static moment balance: the moment of gravity about joint k (about
// +x) of every outboard mass, with its horizontal distance from joint k,
//   tau_k = g sum_{i>=k} m_i (y_joint_k - y_com_i)   (= -dV/dtheta_k).
// Positive tau_k tends to increase theta_k; the actuator holds with -tau_k.
Eigen::Vector4d GravityLoad(const Chain& c, const Eigen::Vector4d& theta);

// The thesis's printed §4.2 form, one lever per mass, with g restored
// (the thesis writes masses in kgf):
//   tau_k = g sum_{i>=k} m_i l_i sin(theta_i)
Eigen::Vector4d PrintedLoad(const Chain& c, const Eigen::Vector4d& theta);

// Largest |tau_k| of both forms over the thesis's ranges (theta1, theta2 in
// 0–7 deg, theta3, theta4 in 0–9 deg) on a grid of `steps`+1 values per angle
struct Peaks {
  Eigen::Vector4d true_load = Eigen::Vector4d::Zero();
  Eigen::Vector4d printed_load = Eigen::Vector4d::Zero();
};
Peaks PeakLoads(const Chain& c, int steps = 7);

}  // namespace kubir::roll_load

#endif  // KUBIR_ANALYTIC_ROLL_LOAD_H_
