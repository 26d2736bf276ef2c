// Model ZMP (eq 5.7, corrected +T_x; docs/ERRATA.md E1) vs the contact centre
// of pressure on the free-standing KUBIR (model/scene.xml, keyframe `stand`),
// feet flat in double support: a slow lateral sway (pelvis moved sideways by
// the PD targets of the hip and ankle roll joints) and a faster squat.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "analytic/cubic.h"
#include "sim/balance.h"
#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/model_stats.h"
#include "sim/mujoco_handles.h"

namespace kubir {
namespace {

// eq 5.7 evaluated on MuJoCo's own body accelerations is the ZMP of exactly
// the forces the contacts apply, so the two differ only by the contact
// points' depth below z = 0 (soft rubber pad, <= 0.5 mm) times
// F_horizontal / F_z (<= 0.02 in these slow motions): <= 10 um [m]
constexpr double kZmpCopTol = 1e-5;
// the feet must stay flat: no sole lifts, so the CoP is a contact CoP of
// both feet [N]
constexpr double kMinFootLoad = 50.0;

// one joint target: hinge angle, or screw length for a linkage joint
struct Servo {
  int actuator, qadr, vadr;
  double kp, kd, lo, hi;
  const LinkageLoop* loop = nullptr;
};

class Pd {
 public:
  Pd(const mjModel* m, const std::vector<LinkageLoop>& loops) : loops_(loops) {
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      Servo s;
      s.actuator = a;
      s.qadr = m->jnt_qposadr[j];
      s.vadr = m->jnt_dofadr[j];
      const bool slide = m->jnt_type[j] == mjJNT_SLIDE;
      const double gear = m->actuator_gear[6 * a];
      // joint-side stiffness ~2000 N m/rad, as tests/model_test_util.h
      s.kp = (slide ? 8.0e5 : 3000.0) / gear;
      s.kd = (slide ? 6.0e4 : 60.0) / gear;
      s.lo = m->actuator_ctrlrange[2 * a];
      s.hi = m->actuator_ctrlrange[2 * a + 1];
      for (const LinkageLoop& l : loops_) {
        if (l.actuator == a) s.loop = &l;
      }
      servos_.push_back(s);
    }
  }
  // target hinge angles by joint qpos address (all robot joints)
  void Apply(const mjModel* m, mjData* d, const std::vector<double>& target) {
    for (const Servo& s : servos_) {
      double ref;
      if (s.loop) {
        ref = ScrewLengthAt(*s.loop, target[m->jnt_qposadr[s.loop->hinge]]);
      } else {
        ref = target[s.qadr];
      }
      const double u = s.kp * (ref - d->qpos[s.qadr]) - s.kd * d->qvel[s.vadr];
      d->ctrl[s.actuator] = std::clamp(u, s.lo, s.hi);
    }
  }

 private:
  const std::vector<LinkageLoop>& loops_;
  std::vector<Servo> servos_;
};

int QAdr(const mjModel* m, const std::string& joint) {
  return m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint.c_str())];
}

// runs `duration` s with targets from `pose(m, t, stand)`; returns the worst
// |ZMP - CoP| over samples every 10 ms after the first 0.2 s
template <typename Pose>
double RunMotion(double duration, Pose pose, const char* what) {
  ModelPtr model = LoadModel(SourceDir() + "/model/scene.xml");
  const mjModel* m = model.get();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  ResetToKeyframe(m, d, "stand");
  const std::vector<LinkageLoop> loops = FindLinkageLoops(m);
  const std::vector<double> stand(d->qpos, d->qpos + m->nq);
  Pd pd(m, loops);
  BalanceProbe probe(m);
  BalanceState st;
  double worst = 0, y_min = 1e9, y_max = -1e9;
  const int steps = static_cast<int>(std::lround(duration / m->opt.timestep));
  const int every = static_cast<int>(std::lround(0.01 / m->opt.timestep));
  for (int k = 0; k < steps; ++k) {
    const std::vector<double> target = pose(m, d->time, stand);
    pd.Apply(m, d, target);
    if (k % every == 0 && d->time > 0.2) {
      mj_forward(m, d);
      probe.Evaluate(m, d, &st);
      EXPECT_FALSE(st.non_foot_ground_contact) << what << " t " << d->time;
      EXPECT_GT(st.feet[0].force.z(), kMinFootLoad) << what << " t " << d->time;
      EXPECT_GT(st.feet[1].force.z(), kMinFootLoad) << what << " t " << d->time;
      const double e = (st.zmp - st.cop).norm();
      worst = std::max(worst, e);
      y_min = std::min(y_min, st.zmp.y());
      y_max = std::max(y_max, st.zmp.y());
      EXPECT_LT(e, kZmpCopTol) << what << " t " << d->time;
    }
    mj_step(m, d);
  }
  EXPECT_EQ(WarningCount(d), 0);
  std::printf("%s: worst |ZMP - CoP| %.3g m (ZMP y from %.4f to %.4f m)\n",
              what, worst, y_min, y_max);
  return worst;
}

TEST(CompareZmp, SlowSway) {
  InstallMujocoHandlers();
  // both legs tilt by phi about x, pelvis level, feet flat: waist roll +phi,
  // ankle roll -phi; phi = 0.04 rad sin(2 pi t / 2 s) (pelvis +-4 cm) after a
  // 0.5 s ramp
  RunMotion(
      3.0,
      [](const mjModel* m, double t, const std::vector<double>& stand) {
        std::vector<double> q = stand;
        const double ramp = std::min(1.0, t / 0.5);
        const double phi = 0.04 * ramp * std::sin(2 * M_PI * t / 2.0);
        for (const std::string s : {"left", "right"}) {
          q[QAdr(m, s + "_waist_roll")] += phi;
          q[QAdr(m, s + "_ankle_roll")] -= phi;
        }
        return q;
      },
      "slow sway");
}

TEST(CompareZmp, FasterSquat) {
  InstallMujocoHandlers();
  // knees 24 -> 50 deg, hips and ankles -12 -> -25 deg in 0.6 s and back
  RunMotion(
      1.8,
      [](const mjModel* m, double t, const std::vector<double>& stand) {
        static const cubic::CubicSequence s({0.2, 0.8, 1.4}, {0.0, 1.0, 0.0});
        std::vector<double> q = stand;
        const double a = s.At(t).pos;
        for (const std::string side : {"left", "right"}) {
          q[QAdr(m, side + "_knee")] += a * 26 * M_PI / 180;
          q[QAdr(m, side + "_thigh")] -= a * 13 * M_PI / 180;
          q[QAdr(m, side + "_ankle_pitch")] -= a * 13 * M_PI / 180;
        }
        return q;
      },
      "faster squat");
}

}  // namespace
}  // namespace kubir
