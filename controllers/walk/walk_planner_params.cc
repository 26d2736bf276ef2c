// WalkPlanner's parameters (walk_planner.h): gait.*, landing.touchdown_force,
// landing.max_late_time, landing.replan, terrain.*, step_adjust.*,
// stand_step.*
#include <string>
#include <vector>

#include "walk_planner.h"

namespace kubir::walk {

namespace {
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

void WalkPlanner::ReadParams(const Params& p) { ReadGait(p); }

void WalkPlanner::ReadGait(const Params& p) {
  generator_name_ = p.String("gait.generator", "cubic");
  StepParams& st = sp_;
  st.swing_height = p.Double("gait.swing_height", 0.04, 0.0, 0.15);
  st.ss_time = p.Double("gait.single_support_time", 0.5, 0.1, 10);
  st.ds_time = p.Double("gait.double_support_time", 1.2, 0.05, 10);
  ReadFootsteps(p);
  ReadCommand(p);
  if (footsteps_.empty() && !command_mode_) {
    st.steps = p.Int("gait.steps", 10);
    if (st.steps < 0 || st.steps > 200) {
      p.Fail("gait.steps", "expected 0..200");
    }
    st.step_length = p.Double("gait.step_length", 0.2, -0.3, 0.3);
    st.step_width = p.Double("gait.step_width", 0.20, 0.12, 0.4);
    st.turn = kDegToRad * p.Double("gait.turn_deg", 0, -30, 30);
    const std::string first = p.String("gait.first_swing", "right");
    if (first != "right" && first != "left") {
      p.Fail("gait.first_swing",
             "expected 'left' or 'right', got '" + first + "'");
    }
    st.first_swing_right = first == "right";
  }
  GeneratorParams& g = gp_;
  g.start_hold = p.Double("gait.start_hold", 0.3, 0, 10);
  g.start_time = p.Double("gait.start_time", 1.0, 0.05, 10);
  g.stop_time = p.Double("gait.stop_time", 0.8, 0.05, 10);
  g.pelvis_drop = p.Double("gait.pelvis_drop", 0.03, 0, 0.2);
  g.com_shift = p.Double("gait.com_shift", 1.0, 0, 1.5);
  g.swing_lift_frac = p.Double("gait.swing_lift_fraction", 0.05, 0, 0.45);
  g.ss_com_advance = p.Double("gait.ss_com_advance", 0.0, 0, 1);
  g.ds_hermite2 = p.String("gait.com_profile", "hermite2") == "hermite2";
  if (!g.ds_hermite2 && p.String("gait.com_profile", "") != "cubic") {
    p.Fail("gait.com_profile", "expected 'hermite2' or 'cubic'");
  }
  const std::string& generator = generator_name_;
  if (generator == "preview") {
    g.preview_time = p.Double("gait.preview_time", g.preview_time, 0.01, 5);
    cmd_.lookahead_time = g.preview_time;
    g.preview_q = p.Double("gait.preview_q", g.preview_q, 1e-12, 1e12);
    g.preview_r = p.Double("gait.preview_r", g.preview_r, 1e-12, 1e12);
  }
  std::string why;
  gen_ = MakeGenerator(generator, g, &why);
  if (!gen_) p.Fail("gait.generator", why);
  touchdown_.force = p.Double("landing.touchdown_force", 60, 1, 2000);
  touchdown_.max_late = p.Double("landing.max_late_time", 0.3, 0, 2);
  replan_on_landing_ = p.Bool("landing.replan", false);
  terrain_.clearance = p.Double("terrain.clearance", 0.05, 0, 0.3);
  terrain_.lift = p.Double("terrain.lift_fraction", 0.25, 0.05, 0.45);
  terrain_.reach = p.Double("terrain.edge_reach", 0.0, 0, 0.3);
  terrain_.step_down_share = p.Double("terrain.step_down_share", 0, 0, 1);
  terrain_.keep_footholds = p.Bool("terrain.keep_footholds", false);
  ReadStepAdjust(p);
}

// step_adjust.*: off by default (the walks log as before)
void WalkPlanner::ReadStepAdjust(const Params& p) {
  StepAdjustParams& a = adjust_params_;
  a.enabled = p.Bool("step_adjust.enabled", false);
  a.threshold = p.Double("step_adjust.threshold", a.threshold, 0, 0.5);
  a.max_forward = p.Double("step_adjust.max_forward", a.max_forward, 0, 0.6);
  a.max_backward = p.Double("step_adjust.max_backward", a.max_backward, 0, 0.6);
  // 0.18 m: the soles (0.16 m wide) 2 cm apart; less lets them touch
  a.min_width = p.Double("step_adjust.min_width", a.min_width, 0.18, 0.6);
  a.max_width = p.Double("step_adjust.max_width", a.max_width, 0.18, 0.6);
  if (a.max_width < a.min_width)
    p.Fail("step_adjust.max_width", "must be >= step_adjust.min_width");
  a.max_reach = p.Double("step_adjust.max_reach", a.max_reach, 0.18, 0.6);
  if (a.max_reach < a.min_width)
    p.Fail("step_adjust.max_reach", "must be >= step_adjust.min_width");
  a.latest_swing = p.Double("step_adjust.latest_swing", a.latest_swing, 0, 1);
  a.gain = p.Double("step_adjust.gain", a.gain, 0, 2);
  a.single_only = p.Bool("step_adjust.single_support_only", a.single_only);
  a.rebase = p.Bool("step_adjust.rebase", a.rebase);
  // the capture-point error against the generator's plan (its COM and
  // rate) or against the stabilizer's pendulum, which leaves the plan
  // where its ZMP is clamped to the feet and is what the ankle follows
  const std::string from = p.String("step_adjust.error_from", "plan");
  if (from != "plan" && from != "pendulum") {
    p.Fail("step_adjust.error_from",
           "expected 'plan' or 'pendulum', got '" + from + "'");
  }
  adjust_from_plan_ = from == "plan";
  late_descent_ =
      a.enabled ? p.Double("step_adjust.late_descent", 0.1, 0, 1) : 0;
  // stand_step.*: steps from standing (needs step_adjust.enabled)
  stand_step_.enabled = p.Bool("stand_step.enabled", false);
  if (stand_step_.enabled && !a.enabled)
    p.Fail("stand_step.enabled", "needs step_adjust.enabled: true");
  stand_step_.threshold =
      p.Double("stand_step.threshold", stand_step_.threshold, 0, 0.5);
  stand_step_.ss_time =
      p.Double("stand_step.single_support_time", stand_step_.ss_time, 0.1, 2);
  stand_step_.ds_time =
      p.Double("stand_step.double_support_time", stand_step_.ds_time, 0.05, 2);
  stand_step_.lead_time =
      p.Double("stand_step.lead_time", stand_step_.lead_time, 0.05, 1);
  // the recovery steps' sole lift (a foot lifted 4 cm off a rolling
  // body comes down early and short: docs/WALKING.md, "Sideways")
  stand_step_.swing_height =
      p.Double("stand_step.swing_height", sp_.swing_height, 0, 0.15);
  // step timing: off unless a shortest time is set below its nominal
  stand_step_.min_ss_time = p.Double("stand_step.min_single_support_time",
                                     stand_step_.ss_time, 0.1, 2);
  if (stand_step_.min_ss_time > stand_step_.ss_time) {
    p.Fail("stand_step.min_single_support_time",
           "must be <= stand_step.single_support_time");
  }
  stand_step_.min_ds_time = p.Double("stand_step.min_double_support_time",
                                     stand_step_.ds_time, 0.05, 2);
  if (stand_step_.min_ds_time > stand_step_.ds_time) {
    p.Fail("stand_step.min_double_support_time",
           "must be <= stand_step.double_support_time");
  }
}

// gait.footsteps: a list of maps (flattened to gait.footsteps.<i>.<field>),
// poses in the start frame; scenarios/README.md has the schema
void WalkPlanner::ReadFootsteps(const Params& p) {
  footsteps_.clear();
  if (p.Has("gait.footsteps")) {
    p.Fail("gait.footsteps", "expected a list of maps (side, x, y, ...)");
  }
  for (int i = 0;; ++i) {
    const std::string pre = "gait.footsteps." + std::to_string(i) + ".";
    bool any = false;
    for (const auto& kv : p.values()) any |= kv.first.rfind(pre, 0) == 0;
    if (!any) break;
    if (i == 0) {
      // the regular walk's parameters have no meaning beside a list
      for (const char* k :
           {"steps", "step_length", "step_width", "turn_deg", "first_swing"}) {
        const std::string key = std::string("gait.") + k;
        if (p.Has(key)) p.Fail(key, "not used with gait.footsteps");
      }
    }
    PlannedStep f;
    const std::string side = p.String(pre + "side", "");
    if (side != "left" && side != "right") {
      p.Fail(pre + "side", "expected 'left' or 'right', got '" + side + "'");
    }
    f.side = side == "left" ? Side::kLeft : Side::kRight;
    f.pose.p.x() = p.Double(pre + "x", 0, -100, 100);
    f.pose.p.y() = p.Double(pre + "y", 0, -100, 100);
    f.pose.yaw = kDegToRad * p.Double(pre + "yaw_deg", 0, -180, 180);
    f.height = p.Double(pre + "height", sp_.swing_height, 0.0, 0.15);
    f.ss_time = p.Double(pre + "single_support_time", sp_.ss_time, 0.1, 10);
    f.ds_time = p.Double(pre + "double_support_time", sp_.ds_time, 0.05, 10);
    footsteps_.push_back(f);
  }
}

// gait.command: a list of maps (flattened to gait.command.<i>.<field>), the
// commanded velocities in time (velocity_command.h, scenarios/README.md)
void WalkPlanner::ReadCommand(const Params& p) {
  command_mode_ = false;
  cmd_ = CommandStepParams();
  if (p.Has("gait.command")) {
    p.Fail("gait.command", "expected a list of maps (t, vx, vy, ...)");
  }
  std::vector<CommandPoint> points;
  for (int i = 0;; ++i) {
    const std::string pre = "gait.command." + std::to_string(i) + ".";
    std::string any;  // one of the item's keys, for its line
    for (const auto& kv : p.values()) {
      if (any.empty() && kv.first.rfind(pre, 0) == 0) any = kv.first;
    }
    if (any.empty()) break;
    CommandPoint c;
    if (!p.Has(pre + "t")) {
      p.Fail(any, "this item has no 't' (its start time, required)");
    }
    c.t = p.Double(pre + "t", 0, 0, 3600);
    if (i > 0 && !(c.t > points.back().t)) {
      p.Fail(pre + "t",
             "must be later than gait.command." + std::to_string(i - 1) + ".t");
    }
    c.v.vx = p.Double(pre + "vx", 0, -1, 1);
    c.v.vy = p.Double(pre + "vy", 0, -0.5, 0.5);
    c.v.wz = kDegToRad * p.Double(pre + "yaw_rate_deg", 0, -90, 90);
    c.ramp = p.Double(pre + "ramp", 0, 0, 3600);
    points.push_back(c);
  }
  if (points.empty()) return;
  command_mode_ = true;
  if (!footsteps_.empty()) {
    p.Fail("gait.command.0.t", "not used with gait.footsteps");
  }
  // footsteps come from the command: a walk's own parameters mean nothing
  for (const char* k : {"steps", "step_length", "turn_deg"}) {
    const std::string key = std::string("gait.") + k;
    if (p.Has(key)) p.Fail(key, "not used with gait.command");
  }
  int bad = -1;
  const std::string why = CommandSchedule::Check(points, &bad);
  if (!why.empty()) p.Fail("gait.command." + std::to_string(bad) + ".t", why);
  command_ = CommandSchedule(points);
  CommandStepParams& c = cmd_;
  c.step_width = p.Double("gait.step_width", 0.20, 0.12, 0.4);
  c.max_forward = p.Double("gait.max_step_length", c.max_forward, 0, 0.3);
  c.max_backward = p.Double("gait.max_back_step", c.max_backward, 0, 0.3);
  c.max_side = p.Double("gait.max_side_step", c.max_side, 0, 0.2);
  c.max_turn = kDegToRad * p.Double("gait.max_turn_deg", 20, 0, 45);
  c.clearance = p.Double("gait.sole_clearance", c.clearance, 0, 0.1);
  c.swing_height = sp_.swing_height;
  c.ss_time = sp_.ss_time;
  c.ds_time = sp_.ds_time;
  const std::string first = p.String("gait.first_swing", "right");
  if (first != "right" && first != "left") {
    p.Fail("gait.first_swing",
           "expected 'left' or 'right', got '" + first + "'");
  }
  first_swing_ = first == "right" ? Side::kRight : Side::kLeft;
}

}  // namespace kubir::walk
