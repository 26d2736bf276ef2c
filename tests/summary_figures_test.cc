// What summary.json claims, recomputed from log.csv and the model: every
// figure of a short walk (with a push that puts the model ZMP outside the
// feet while the contact CoP stays inside, and double and single support),
// a fall by a non-foot contact, and the control runs of the push tests (the
// same walks without the push do not fall).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "analytic/support_polygon.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/model_data.h"
#include "sim/mujoco_handles.h"
#include "test_util.h"

namespace kubir {
namespace {

using kubir::testing::Csv;
using kubir::testing::ReadCsv;
using nlohmann::json;

// the runner's "ZMP inside" threshold (runner.cc kZmpMargin, the issue's
// 1 cm)
constexpr double kInsideMargin = 0.01;
// sole corners from geom_xpos/geom_xmat here, from the foot's frame and the
// geom's offset in the probe: the same point by another rounding path [m]
constexpr double kGeometryRounding = 1e-9;
// d->time is a sum of timesteps, steps * dt a product: they differ by
// rounding, ~steps * 1e-16 s; far below one step [s]
constexpr double kTimeRounding = 1e-9;
// |tau| / (gear * rated) here against |actuator_force| / rated in the
// runner (qfrc_actuator = gear * actuator_force): one rounding apart
constexpr double kRatioRounding = 1e-12;
// the end state is up to one log period after the last row: the pelvis
// moves at most its largest logged speed times that gap; twice that covers
// the change of speed within one 5 ms period
constexpr double kEndSpeedFactor = 2.0;
// "outside" / "apart" only counts when it is more than this [m]: far from
// the rounding of either computation, so a mutant cannot hide in it
constexpr double kClearly = 0.01;

// walk_forward's first 4 s: start hold, lowering, the COM shift in double
// support, the first single support (2.5 to 3.0 s) and the next double
// support; a trunk push along +x during the swing (2.7 s) moves the model
// ZMP out of the support foot, where the contact CoP cannot follow
constexpr double kWalkDuration = 4.0;
const char kWalkPush[] =
    "disturbances:\n"
    "  - type: push\n"
    "    body: trunk\n"
    "    force: [250, 0, 0]\n"
    "    start: 2.7\n"
    "    duration: 0.1\n";

// walk_push's run in walk_scenarios_test (the push at 12.1 s; the
// balance-off walk falls at 15.4 s): the control runs go as long
constexpr double kPushTestDuration = 18.6;

std::string SourceDir() { return std::string(KUBIR_TEST_DIR) + "/.."; }

std::string ReadText(const std::string& path) {
  return kubir::testing::ReadFile(path);
}

// `text` with `from` replaced by `to`; a missing `from` is a test failure
std::string Replace(std::string text, const std::string& from,
                    const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "scenario text has no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// a scenario of the source tree, given as text
Scenario FromText(const std::string& text, const std::string& name) {
  return ParseScenario(text, name + " (summary_figures_test)",
                       SourceDir() + "/scenarios");
}

// one run into this test's own folder: what it returned and what it wrote
struct RunFiles {
  Scenario sc;
  std::string dir;
  RunSummary ret;
  json sum;
  Csv log;
};

RunFiles RunInto(const Scenario& sc, const std::string& folder,
                 double duration) {
  InstallMujocoHandlers();
  ClearMujocoWarnings();
  RunFiles f;
  f.sc = sc;
  f.dir = kubir::testing::TestOutDir("summary_test_out", folder);
  RunOptions opt;
  opt.out_dir = f.dir;
  opt.duration = duration;
  Runner runner(sc, opt);
  f.ret = runner.Run();
  std::ifstream(f.dir + "/summary.json") >> f.sum;
  f.log = ReadCsv(f.dir + "/log.csv");
  return f;
}

// The model with the logged state of one row set: kinematics and contacts
// (mj_fwdPosition), as the runner had them at that sample.
class Replay {
 public:
  explicit Replay(const Scenario& sc) : model_(LoadModel(sc.model)) {
    m_ = model_.get();
    if (sc.timestep > 0) m_->opt.timestep = sc.timestep;
    data_ = MakeData(m_);
    d_ = data_.get();
    const char* sides[2] = {"left", "right"};
    for (int s = 0; s < 2; ++s) {
      foot_[s] = RequireId(m_, mjOBJ_BODY, std::string(sides[s]) + "_foot");
      sole_[s] = RequireId(m_, mjOBJ_GEOM, std::string(sides[s]) + "_sole");
    }
    pelvis_ = RequireId(m_, mjOBJ_BODY, "pelvis");
  }
  const mjModel* m() const { return m_; }

  void Set(const Csv& log, size_t row) {
    for (int i = 0; i < m_->nq; ++i) {
      d_->qpos[i] = log.At(row, "qpos_" + std::to_string(i));
    }
    mj_fwdPosition(m_, d_);
  }
  double PelvisZ() const { return d_->xpos[3 * pelvis_ + 2]; }

  // the robot bodies other than the feet (and their children) that touch
  // the ground (body 0), by name
  std::set<std::string> NonFootGroundBodies() const {
    std::set<std::string> out;
    for (int i = 0; i < d_->ncon; ++i) {
      const int b1 = m_->geom_bodyid[d_->contact[i].geom1];
      const int b2 = m_->geom_bodyid[d_->contact[i].geom2];
      if ((b1 == 0) == (b2 == 0)) continue;
      const int b = b1 == 0 ? b2 : b1;
      bool foot = false;
      for (int p = b; p > 0; p = m_->body_parentid[p]) {
        foot = foot || p == foot_[0] || p == foot_[1];
      }
      if (!foot) out.insert(mj_id2name(m_, mjOBJ_BODY, b));
    }
    return out;
  }

  // the support polygon of the feet flagged in contact: the bottom corners
  // of their sole boxes in the ground plane, counter-clockwise
  int Polygon(bool left, bool right, Eigen::Vector2d* hull) const {
    Eigen::Vector2d pts[8];
    int n = 0;
    const bool down[2] = {left, right};
    for (int s = 0; s < 2; ++s) {
      if (!down[s]) continue;
      const int g = sole_[s];
      const mjtNum* size = m_->geom_size + 3 * g;
      const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, -1, 1};
      for (int c = 0; c < 4; ++c) {
        const mjtNum local[3] = {sx[c] * size[0], sy[c] * size[1], -size[2]};
        mjtNum w[3];
        mju_mulMatVec(w, d_->geom_xmat + 9 * g, local, 3, 3);
        pts[n++] = Eigen::Vector2d(d_->geom_xpos[3 * g] + w[0],
                                   d_->geom_xpos[3 * g + 1] + w[1]);
      }
    }
    return support::ConvexHull(pts, n, hull);
  }

 private:
  ModelPtr model_;
  DataPtr data_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int foot_[2] = {-1, -1}, sole_[2] = {-1, -1}, pelvis_ = -1;
};

// smallest signed distance of p from the lines of the counter-clockwise
// polygon's edges: p's margin when >= 0 (inside); when < 0 p is outside and
// at least that far from the polygon
double EdgeLineDistance(const Eigen::Vector2d& p, const Eigen::Vector2d* poly,
                        int n) {
  double worst = INFINITY;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = poly[i], e = poly[(i + 1) % n] - a;
    const Eigen::Vector2d r = p - a;
    worst = std::min(worst, (e.x() * r.y() - e.y() * r.x()) / e.norm());
  }
  return worst;
}

// what the balance columns of a run showed, counted from log.csv
struct BalanceCounts {
  std::int64_t single = 0, single_inside = 0;
  std::int64_t both = 0, both_inside = 0;
  int zmp_outside = 0;         // rows with the model ZMP clearly outside
  int zmp_outside_cop_in = 0;  // ... while the contact CoP is inside
  int zmp_cop_apart = 0;       // rows with ZMP and CoP clearly apart
};

// The logged zmp_margin of every row against the model ZMP's own distance
// from the support polygon recomputed from the logged qpos and contact
// flags; and the counts of the summary's balance figures.
BalanceCounts CheckBalanceColumns(const RunFiles& f) {
  Replay replay(f.sc);
  BalanceCounts c;
  int bad = 0;
  for (size_t r = 0; r < f.log.size(); ++r) {
    const double lc = f.log.At(r, "left_contact");
    const double rc = f.log.At(r, "right_contact");
    EXPECT_TRUE((lc == 0 || lc == 1) && (rc == 0 || rc == 1)) << "row " << r;
    const int feet = static_cast<int>(lc + rc);
    const double margin = f.log.At(r, "zmp_margin");
    const bool inside = margin >= kInsideMargin;
    if (feet == 1) {
      ++c.single;
      c.single_inside += inside;
    } else if (feet == 2) {
      ++c.both;
      c.both_inside += inside;
    }
    if (feet == 0) {
      // no polygon: nothing is inside it
      EXPECT_LT(margin, 0) << "row " << r;
      continue;
    }
    replay.Set(f.log, r);
    Eigen::Vector2d hull[8];
    const int n = replay.Polygon(lc == 1, rc == 1, hull);
    if (n < 3) {
      ADD_FAILURE() << "row " << r << ": a sole in contact is a rectangle";
      continue;
    }
    const Eigen::Vector2d zmp(f.log.At(r, "zmp_x"), f.log.At(r, "zmp_y"));
    const Eigen::Vector2d cop(f.log.At(r, "cop_x"), f.log.At(r, "cop_y"));
    const double zmp_d = EdgeLineDistance(zmp, hull, n);
    const double cop_d = EdgeLineDistance(cop, hull, n);
    // inside: the margin is that distance; outside: negative, and at least
    // as far as the most violated edge line
    const bool ok = zmp_d >= 0
                        ? std::fabs(margin - zmp_d) <= kGeometryRounding
                        : margin < 0 && margin <= zmp_d + kGeometryRounding;
    if (!ok && bad++ < 5) {
      ADD_FAILURE() << f.dir << " row " << r << " (t = " << f.log.At(r, "time")
                    << "): logged zmp_margin " << margin
                    << ", the model ZMP's own distance " << zmp_d
                    << " (the contact CoP's: " << cop_d << ")";
    }
    if (zmp_d < -kClearly) {
      ++c.zmp_outside;
      c.zmp_outside_cop_in += cop_d > 0;
    }
    c.zmp_cop_apart += (zmp - cop).norm() > kClearly;
  }
  EXPECT_EQ(bad, 0) << "rows whose zmp_margin is not the model ZMP's";
  return c;
}

// the fall rule recomputed on every row: pelvis height and non-foot ground
// contacts of the logged state
struct FallCheck {
  int first_row = -1;       // first row that meets the rule, -1 if none
  std::string reason_body;  // the non-foot body touching there, if any
  double pelvis_z = 0;      // there
};

FallCheck RecomputeFall(const RunFiles& f) {
  Replay replay(f.sc);
  FallCheck fc;
  for (size_t r = 0; r < f.log.size(); ++r) {
    replay.Set(f.log, r);
    const std::set<std::string> touching = replay.NonFootGroundBodies();
    if (replay.PelvisZ() < f.sc.fall_height || !touching.empty()) {
      fc.first_row = static_cast<int>(r);
      fc.pelvis_z = replay.PelvisZ();
      if (!touching.empty()) fc.reason_body = *touching.begin();
      break;
    }
  }
  return fc;
}

// Every figure of summary.json, recomputed from log.csv and the model; the
// balance counts into `counts`.
void ExpectSummaryFromLog(const RunFiles& f, BalanceCounts* counts) {
  const json& s = f.sum;
  const Csv& log = f.log;
  ASSERT_GT(log.size(), 1u);
  ASSERT_EQ(s.value("status", ""), "completed");
  Replay replay(f.sc);
  const mjModel* m = replay.m();
  const double dt = m->opt.timestep;
  const std::int64_t every = std::llround(f.sc.log_period / dt);
  const size_t last = log.size() - 1;
  const double t0 = log.At(0, "time");

  // counts and times: a row every `every` steps from step 0
  EXPECT_EQ(s["timestep"].get<double>(), dt);
  EXPECT_EQ(s["samples"].get<std::int64_t>(),
            static_cast<std::int64_t>(log.size()));
  const std::int64_t steps = s["steps"].get<std::int64_t>();
  EXPECT_EQ(static_cast<std::int64_t>(log.size()), (steps + every - 1) / every);
  EXPECT_NEAR(s["sim_time"].get<double>(), steps * dt, kTimeRounding);
  for (size_t r = 1; r < log.size(); ++r) {
    ASSERT_NEAR(log.At(r, "time") - t0, r * every * dt, kTimeRounding)
        << "row " << r;
  }

  // balance: single support and the ZMP inside, over the samples
  const BalanceCounts c = CheckBalanceColumns(f);
  *counts = c;
  EXPECT_EQ(s["single_support_time_s"].get<double>(), c.single * every * dt);
  if (c.single == 0) {
    EXPECT_TRUE(s["zmp_inside_fraction"].is_null());
  } else {
    EXPECT_EQ(s["zmp_inside_fraction"].get<double>(),
              static_cast<double>(c.single_inside) / c.single);
  }

  // the plan's single support (the controller's signal, when it has one)
  // and the model ZMP inside over it
  const int plan_col = FindColumn(log.header, "sig_planned_single_support");
  if (plan_col < 0) {
    EXPECT_TRUE(s["planned_single_support_time_s"].is_null());
    EXPECT_TRUE(s["zmp_inside_planned_single_support_fraction"].is_null());
  } else {
    std::int64_t planned = 0, planned_inside = 0;
    for (size_t r = 0; r < log.size(); ++r) {
      if (log.Num(r, plan_col) > 0.5) {
        ++planned;
        planned_inside += log.At(r, "zmp_margin") >= kInsideMargin;
      }
    }
    EXPECT_EQ(s["planned_single_support_time_s"].get<double>(),
              planned * every * dt);
    if (planned == 0) {
      EXPECT_TRUE(s["zmp_inside_planned_single_support_fraction"].is_null());
    } else {
      EXPECT_EQ(s["zmp_inside_planned_single_support_fraction"].get<double>(),
                static_cast<double>(planned_inside) / planned);
    }
  }

  // mean forward speed: pelvis x from the first lift-off (a row with one
  // foot down after one with two) to the last touchdown (two after one)
  int lift = -1, land = -1, feet_before = -1;
  for (size_t r = 0; r < log.size(); ++r) {
    const int feet = static_cast<int>(log.At(r, "left_contact") +
                                      log.At(r, "right_contact"));
    if (feet_before == 2 && feet == 1 && lift < 0) lift = static_cast<int>(r);
    if (feet_before == 1 && feet == 2) land = static_cast<int>(r);
    feet_before = feet;
  }
  if (lift >= 0 && land > lift) {
    EXPECT_EQ(s["mean_forward_speed_mps"].get<double>(),
              (log.At(land, "qpos_0") - log.At(lift, "qpos_0")) /
                  (log.At(land, "time") - log.At(lift, "time")));
  } else {
    EXPECT_TRUE(s["mean_forward_speed_mps"].is_null());
  }

  // distance: pelvis x (the free joint's qpos_0) from the first row to the
  // end state, up to one log period after the last row
  const double x_last = log.At(last, "qpos_0") - log.At(0, "qpos_0");
  double v_max = 0;
  for (size_t r = 0; r < log.size(); ++r) {
    v_max = std::max(v_max, std::fabs(log.At(r, "qvel_0")));
  }
  const double gap_time =
      t0 + s["sim_time"].get<double>() - log.At(last, "time");
  EXPECT_GT(gap_time, 0);
  EXPECT_LE(gap_time, every * dt + kTimeRounding);
  EXPECT_NEAR(s["distance_forward_m"].get<double>(), x_last,
              kEndSpeedFactor * v_max * gap_time + kTimeRounding);

  // the largest loop gap over the samples
  double gap = 0;
  for (size_t r = 0; r < log.size(); ++r) {
    gap = std::max(gap, log.At(r, "max_loop_gap"));
  }
  EXPECT_EQ(s["max_loop_gap_m"].get<double>(), gap);

  // per actuated joint: peak |tau| and peak demand / rated
  const json& joints = s["joints"];
  EXPECT_EQ(static_cast<int>(joints.size()), m->nu);
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = mj_id2name(m, mjOBJ_ACTUATOR, a);
    ASSERT_TRUE(joints.contains(name)) << name;
    const int tau = log.Col(name + "_tau");
    const int ratio = FindColumn(log.header, name + "_rated_ratio");
    const int rid =
        mj_name2id(m, mjOBJ_NUMERIC, ("rated_torque/" + name).c_str());
    const double rated = rid >= 0 ? m->numeric_data[m->numeric_adr[rid]] : 0;
    double peak_tau = 0, peak_ratio = 0;
    for (size_t r = 0; r < log.size(); ++r) {
      peak_tau = std::max(peak_tau, std::fabs(log.Num(r, tau)));
      if (ratio >= 0) peak_ratio = std::max(peak_ratio, log.Num(r, ratio));
    }
    EXPECT_EQ(joints[name]["peak_torque_nm"].get<double>(), peak_tau) << name;
    const double claimed = joints[name]["peak_rated_ratio"].get<double>();
    if (ratio >= 0) {
      // a screw joint: the logged motor demand / rated
      EXPECT_EQ(claimed, peak_ratio) << name;
    } else if (rated > 0) {
      // a direct joint: joint torque = gear * motor torque
      const double expect = peak_tau / (m->actuator_gear[6 * a] * rated);
      EXPECT_NEAR(claimed, expect, kRatioRounding * expect) << name;
    } else {
      EXPECT_EQ(claimed, 0.0) << name << " has no rating";
    }
  }

  // the fall: the rule on every logged state; a run that stops at its fall
  // ends within one log period after it
  const FallCheck fall = RecomputeFall(f);
  const bool fell = s["fell"].get<bool>();
  if (fall.first_row >= 0) {
    EXPECT_TRUE(fell) << "the rule holds at row " << fall.first_row
                      << " but the summary says no fall";
  }
  if (!fell) {
    EXPECT_TRUE(s["fall_time"].is_null());
    EXPECT_TRUE(s["fall_reason"].is_null());
    return;
  }
  const double t_fall = s["fall_time"].get<double>();
  // no row before the summary's fall meets the rule
  if (fall.first_row >= 0) {
    EXPECT_GE(log.At(fall.first_row, "time"), t_fall - kTimeRounding);
  }
  if (f.sc.stop_on_fall) {
    // the run ends with the step of the fall, within one period of a row
    EXPECT_NEAR(steps * dt, t_fall - t0 + dt, kTimeRounding);
    EXPECT_LE(log.At(last, "time"), t_fall + kTimeRounding);
  }
}

// the walk with a push: double and single support, the model ZMP out of
// the foot and the contact CoP in it
TEST(SummaryFigures, WalkWithPushEveryFigureFromTheLog) {
  const Scenario sc = FromText(
      ReadText(SourceDir() + "/scenarios/walk_forward_ideal.yaml") + kWalkPush,
      "walk_forward_push");
  const RunFiles f = RunInto(sc, "walk_push_figures", kWalkDuration);
  BalanceCounts c;
  ExpectSummaryFromLog(f, &c);
  EXPECT_EQ(f.ret.samples, f.sum["samples"].get<std::int64_t>());

  // the run can tell the mutants the review found from the real thing:
  // double support is no single support: both occur, with different
  // fractions of the ZMP inside
  EXPECT_GT(c.both, 0);
  EXPECT_GT(c.single, 0);
  EXPECT_NE(static_cast<double>(c.single_inside) / c.single,
            static_cast<double>(c.single_inside + c.both_inside) /
                (c.single + c.both));
  // the margin is signed, and the model ZMP's, not the contact CoP's
  EXPECT_GT(c.zmp_outside_cop_in, 0);
  EXPECT_GT(c.zmp_cop_apart, 0);
  EXPECT_LT(f.sum["zmp_inside_fraction"].get<double>(), 1.0);
  EXPECT_FALSE(f.sum["fell"].get<bool>()) << f.sum["fall_reason"];
  // the walk controller names its generator; walk_forward's default
  EXPECT_EQ(f.sum.value("generator", ""), "cubic");
}

// walk_preview's start and first steps: the plan's single supports are
// the preview walk's own times, which the contact-based figure is not (a
// foot lands early and the plan's single support runs on)
constexpr double kPreviewDuration = 3.0;
// walk_preview.yaml: the first double support starts at 1.3 s, then 0.15 s
// double and 0.65 s single support per step [s]
constexpr double kPreviewWalkStart = 1.3, kPreviewDouble = 0.15,
                 kPreviewSingle = 0.65;
// a plan boundary falls on a row within the rounding of the sampled time:
// one row either way at each end of a single support [rows]
constexpr int kBoundaryRows = 1;
TEST(SummaryFigures, PreviewWalkPlannedSingleSupport) {
  const Scenario sc =
      FromText(ReadText(SourceDir() + "/scenarios/walk_preview_ideal.yaml"),
               "walk_preview_ideal");
  const RunFiles f = RunInto(sc, "walk_preview_figures", kPreviewDuration);
  BalanceCounts c;
  ExpectSummaryFromLog(f, &c);
  EXPECT_EQ(f.sum.value("generator", ""), "preview");
  ASSERT_FALSE(f.sum["fell"].get<bool>()) << f.sum["fall_reason"];
  // the single supports of the plan up to 3 s: [1.45, 2.1), [2.25, 2.9)
  double want = 0;
  int boundaries = 0;
  for (double t0 = kPreviewWalkStart + kPreviewDouble; t0 < kPreviewDuration;
       t0 += kPreviewDouble + kPreviewSingle) {
    want += std::min(kPreviewSingle, kPreviewDuration - t0);
    boundaries += 2;
  }
  EXPECT_NEAR(f.sum["planned_single_support_time_s"].get<double>(), want,
              boundaries * kBoundaryRows * f.sc.log_period + kTimeRounding);
  // the contact-based time is another figure
  EXPECT_NE(f.sum["planned_single_support_time_s"].get<double>(),
            f.sum["single_support_time_s"].get<double>());
  // first lift-off to last touchdown: the robot walks forward
  EXPECT_GT(f.sum["mean_forward_speed_mps"].get<double>(), 0.0);
}

// A push on the standing robot's trunk tips it sideways; with the pelvis
// height rule set low (0.1 m), the first thing the rule sees is a body
// other than a foot on the ground while the pelvis is still high.
TEST(SummaryFigures, FallByANonFootContactNamesTheBody) {
  std::string text = ReadText(SourceDir() + "/scenarios/stand.yaml");
  text = Replace(text, "duration: 5.0", "duration: 3.0");
  text = Replace(text, "pelvis_min_height: 0.6", "pelvis_min_height: 0.1");
  // every step logged: the fall's own state is a row
  text = Replace(text, "log_period: 0.005", "log_period: 0.001");
  text +=
      "disturbances:\n"
      "  - type: push\n"
      "    body: trunk\n"
      "    force: [0, 400, 0]\n"
      "    start: 0.2\n"
      "    duration: 0.3\n";
  const Scenario sc = FromText(text, "stand_tipped");
  const RunFiles f = RunInto(sc, "stand_non_foot_fall", -1);
  BalanceCounts c;
  ExpectSummaryFromLog(f, &c);
  ASSERT_TRUE(f.sum["fell"].get<bool>());
  const FallCheck fall = RecomputeFall(f);
  ASSERT_GE(fall.first_row, 0);
  ASSERT_FALSE(fall.reason_body.empty())
      << "the pelvis fell below 0.1 m before any other body touched";
  const std::string reason = f.sum["fall_reason"].get<std::string>();
  EXPECT_NE(reason.find("'" + fall.reason_body + "'"), std::string::npos)
      << reason << " (the log shows '" << fall.reason_body << "' touching)";
  EXPECT_EQ(reason.find("pelvis below"), std::string::npos) << reason;
  EXPECT_GT(fall.pelvis_z, f.sc.fall_height + kClearly)
      << "not a fall by height";
}

// The push tests' control (WalkScenarios.PushFallsWithoutBalance): the
// same walk, balance loop off, without the push, for as long, does not
// fall, so the fall there is the push's. (With the loop on, walk_push
// without its push is walk_forward, which WalkScenarios.WalkForwardFull runs
// for 24 s and asserts does not fall.)
std::string WithoutPush(const std::string& text) {
  const size_t from = text.find("disturbances:");
  const size_t to = text.find("outputs:");
  EXPECT_TRUE(from != std::string::npos && to != std::string::npos &&
              from < to);
  if (from == std::string::npos || to == std::string::npos) return text;
  return text.substr(0, from) + text.substr(to);
}

TEST(SummaryFigures, PushControlWithoutBalanceDoesNotFall) {
  std::string text =
      WithoutPush(ReadText(SourceDir() + "/scenarios/walk_push_ideal.yaml"));
  text = Replace(text, "enabled: true", "enabled: false");
  const RunFiles f = RunInto(FromText(text, "walk_push_no_push_no_balance"),
                             "push_control_balance_off", kPushTestDuration);
  EXPECT_TRUE(f.sc.pushes.empty());
  EXPECT_FALSE(f.sum["fell"].get<bool>()) << f.sum["fall_reason"];
  EXPECT_NEAR(f.sum["sim_time"].get<double>(), kPushTestDuration,
              kTimeRounding);
}

}  // namespace
}  // namespace kubir
