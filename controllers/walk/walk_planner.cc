#include "walk_planner.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include "controller.h"
#include "generators.h"

namespace kubir::walk {

using Eigen::Vector2d;

void WalkPlanner::Start(const Footprint feet[2], const GeneratorStart& start,
                        std::vector<TerrainBox> ground,
                        const SoleGeometry& sole, const Params& p) {
  cmd_.sole_centre_x = sole.centre_x;
  cmd_.sole_half_length = sole.half[0];
  cmd_.sole_half_width = sole.half[1];
  planned_from_ = -1;
  walks_ = 1;
  plan_ = FirstPlan(feet);
  int bad_step = -1;
  const std::string bad = plan_.Check(&bad_step);
  if (!bad.empty()) {
    p.Fail(footsteps_.empty()
               ? std::string(command_mode_ ? "gait.command" : "gait.step_width")
               : "gait.footsteps." + std::to_string(bad_step) + ".side",
           bad);
  }
  start_ = start;
  // known terrain (the model's terrain_* geoms): footholds, pelvis level,
  // swing apex and sole tilt from it (terrain_steps.h)
  ground_ = std::move(ground);
  on_terrain_ = !ground_.empty();
  gen_ = OnTerrain(std::move(gen_));
  try {
    gen_->Plan(plan_, start);
  } catch (const std::exception& e) {
    p.Fail("gait.generator", e.what());
  }
  fsm_.Reset(&plan_, touchdown_);
  adjust_.Reset(adjust_params_);
  stand_steps_ = 0;
  rebases_ = 0;
}

// the footstep plan: the scenario's list (in the start frame), the
// command's first footsteps (velocity_command.h) or the regular walk of
// the step parameters
FootstepPlan WalkPlanner::FirstPlan(const Footprint feet[2]) const {
  if (command_mode_) {
    // the command in force when the walk begins (at its time as read: the
    // drive plan's slower start does not wait into another command)
    const VelocityCommand v = command_.At(nominal_.gp.walk_start());
    return FootstepPlan(
        feet, gp_.walk_start(),
        CommandStepper(cmd_).Plan(
            feet, CommandStepper::FirstSwing(v, first_swing_), v));
  }
  if (footsteps_.empty()) {
    return FootstepPlan::FromParams(sp_, feet, gp_.walk_start());
  }
  const double yaw = 0.5 * (feet[0].yaw + feet[1].yaw);
  const Vector2d mid = 0.5 * (feet[0].p + feet[1].p);
  const Eigen::Matrix2d rot = RotZ(yaw).topLeftCorner<2, 2>();
  std::vector<PlannedStep> steps = footsteps_;
  for (PlannedStep& f : steps) {
    f.pose.p = mid + rot * f.pose.p;
    f.pose.yaw += yaw;
  }
  return FootstepPlan(feet, gp_.walk_start(), steps);
}

const Reference& WalkPlanner::Update(const PlannerInput& in, Stabilizer* stab) {
  const double local = StepStateMachine(in, *stab);
  ReplanOnLanding(in, stab);
  if (command_mode_) PlanFromCommand(in.t, in);
  AdjustSteps(local, in, *stab);
  if (!fsm_.single_support()) delay_at_liftoff_ = fsm_.delay();
  gen_->Sample(local, &ref_);
  planned_single_ = ref_.single_support() ? 1 : 0;
  PublishSteps();
  return ref_;
}

// the plan as it now stands (replanned, landed, adjusted), from the state
// machine's step on: the footsteps the overlays draw
void WalkPlanner::PublishSteps() {
  for (int i = 0; i < kPublishedSteps; ++i) {
    double* s = step_sig_[i];
    const int k = fsm_.step() + i;
    if (k < 0 || k >= plan_.size()) {
      s[0] = s[1] = s[2] = s[3] = 0;
      continue;
    }
    const PlannedStep& step = plan_.step(k);
    s[0] = step.side == Side::kLeft ? 1 : -1;
    s[1] = step.pose.p.x();
    s[2] = step.pose.p.y();
    s[3] = step.pose.yaw;
  }
}

// the walk's state from the feet's normal forces, stepped once per control
// step; standing, a new walk may start first (StartFromStanding). Returns
// the plan time: the walk's one clock, sim time less the state machine's
// late waits (every walk from standing goes on on it: Restart)
double WalkPlanner::StepStateMachine(const PlannerInput& in,
                                     const Stabilizer& stab) {
  const double t = in.t;
  if (fsm_.step() >= plan_.size()) StartFromStanding(in, stab);
  const double local = fsm_.Step(t, in.fz);
  plan_time_ = local;
  plan_delay_ = fsm_.delay();
  touchdown_offset_ = fsm_.last_touchdown_offset();
  return local;
}

// Every planned step taken: stand_step's recovery steps when the capture
// point leaves the feet, else a command walk when one is commanded
void WalkPlanner::StartFromStanding(const PlannerInput& in,
                                    const Stabilizer& stab) {
  if (stand_step_.enabled && StandStep(in, stab)) return;
  if (command_mode_) StartOnCommand(in.t);
}

void WalkPlanner::ReplanOnLanding(const PlannerInput& in, Stabilizer* stab) {
  const int k = fsm_.landed_step();
  if (replan_on_landing_ && k >= 0) {
    // the footsteps from the measured landing on (FootstepPlan::Land)
    Footprint landed = in.sole[Index(plan_.step(k).side)];
    // the measured heading next to the planned one (a walk that turns
    // past +-180 deg keeps its headings continuous)
    const double planned = plan_.step(k).pose.yaw;
    landed.yaw = planned + std::remainder(landed.yaw - planned, 2 * M_PI);
    plan_.Land(k, landed);
    Replan(ReplanReason::kLanding, k, Measured(in));
  }
  if (adjust_params_.rebase && k >= 0 && adjust_.Moved(k)) {
    // a moved step came down: the reference restarts from the robot
    // (step_adjust.h `rebase`)
    MeasuredState now = Measured(in);
    now.com_vel = stab->com_vel_meas();
    now.rebase = true;
    now.zmp = in.cop;
    Replan(ReplanReason::kRebase, k, now);
    stab->Rebase(now.com);
  }
}

// step adjustment (step_adjust.h): the capture-point error of the last
// step (measured against the generator's plan, or the stabilizer's
// pendulum: step_adjust.error_from) moves the current footstep (after
// the command's replan, which would undo it)
void WalkPlanner::AdjustSteps(double local, const PlannerInput& in,
                              const Stabilizer& stab) {
  const Vector2d xi_ref = adjust_from_plan_
                              ? Vector2d(ref_.com + ref_.com_vel / stab.omega())
                              : stab.xi_ref();
  const int adjusted = adjust_.Update(
      local, fsm_.step(), stab.xi_meas() - xi_ref, stab.omega(), &plan_);
  if (adjusted >= 0) Replan(ReplanReason::kAdjust, adjusted, Measured(in));
}

void WalkPlanner::Replan(ReplanReason why, int from, const MeasuredState& now) {
  gen_->Replan(plan_, from, now);
  if (why == ReplanReason::kRebase) ++rebases_;
}

// Standing (every planned step taken): when the capture-point command
// lies beyond the support region (the feet) by more than
// stand_step.threshold, a new plan from now: the foot on the side
// the capture point went (the less loaded one for a push along the feet)
// steps, in place as planned and moved by the step adjustment, then the
// other foot closes beside it; a new generator from the reference's
// state, at the pelvis height it had (no start phase motion).
// True when it stepped.
bool WalkPlanner::StandStep(const PlannerInput& in, const Stabilizer& stab) {
  // the ankles cannot take the capture-point command: it is beyond the
  // support region by more than the threshold
  if (!(stab.zmp_excess().norm() > stand_step_.threshold)) return false;
  const Vector2d e = stab.xi_meas() - stab.xi_ref();
  const Footprint feet[2] = {in.sole[0], in.sole[1]};
  const double yaw = 0.5 * (feet[0].yaw + feet[1].yaw);
  const double lateral = Vector2d(-std::sin(yaw), std::cos(yaw)).dot(e);
  Side first = lateral >= 0 ? Side::kLeft : Side::kRight;
  if (std::abs(lateral) < stand_step_.along_share * e.norm()) {
    first = in.fz[0] < in.fz[1] ? Side::kLeft : Side::kRight;
  }
  std::vector<PlannedStep> steps(2);
  const Side sides[2] = {first, Other(first)};
  const StepTiming timing = RecoveryTiming(feet, first, e, stab);
  for (int k = 0; k < 2; ++k) {
    steps[k].side = sides[k];
    steps[k].pose = feet[Index(sides[k])];
    steps[k].height = stand_step_.swing_height;
    steps[k].ss_time = timing.ss_time;
    steps[k].ds_time = timing.ds_time;
  }
  Restart(feet, steps, stab.com_target(), in.t, stand_step_.lead_time);
  ++stand_steps_;
  return true;
}

// The recovery steps' double and single support: stand_step's
// double_support_time and single_support_time, or with a shortest one
// (min_*) below them, shortened until the capture point (running along
// the error `e` from the foot that stays) is still within the stepping
// foot's reach at the touchdown (step_adjust.h RecoveryTiming;
// docs/WALKING.md, "Step timing")
StepTiming WalkPlanner::RecoveryTiming(const Footprint feet[2], Side first,
                                       const Vector2d& e,
                                       const Stabilizer& stab) const {
  const StepTiming nominal{stand_step_.ds_time, stand_step_.ss_time};
  if (!stand_step_.timed() || !(e.norm() > 0)) return nominal;
  const Vector2d dir = e.normalized();
  const Footprint& stance = feet[Index(Other(first))];
  const double d0 = (stab.xi_meas() - stance.p).dot(dir);
  const double reach = ReachAlong(adjust_params_, first, stance, dir);
  return walk::RecoveryTiming(
      d0, reach, stab.omega(), stand_step_.lead_time, nominal,
      {stand_step_.min_ds_time, stand_step_.min_ss_time});
}

void WalkPlanner::Restart(const Footprint feet[2],
                          const std::vector<PlannedStep>& steps,
                          const Vector2d& com, double t, double lead) {
  ++restarts_;
  last_restart_.feet[0] = feet[0];
  last_restart_.feet[1] = feet[1];
  last_restart_.steps = steps;
  last_restart_.com = com;
  last_restart_.t = t;
  last_restart_.lead = lead;
  last_restart_.scale = time_scale_;
  last_restart_.lead_scaled = false;  // the command's: set after this
  Begin(feet, steps, com, t, lead, start_.dt);
}

void WalkPlanner::RedoRestart(double s, double dt) {
  const RestartArgs& r = last_restart_;
  const double k = s / r.scale;
  std::vector<PlannedStep> steps = r.steps;
  for (PlannedStep& f : steps) {
    f.ss_time *= k;
    f.ds_time *= k;
  }
  Begin(r.feet, steps, r.com, r.t, r.lead_scaled ? r.lead * k : r.lead, dt);
}

void WalkPlanner::Begin(const Footprint feet[2],
                        const std::vector<PlannedStep>& steps,
                        const Vector2d& com, double t, double lead, double dt) {
  // the walk's clock goes on: the new walk holds until now, then `lead`
  // to its first double support
  GeneratorParams g = gp_;
  g.start_hold = t;
  g.start_time = lead;
  g.pelvis_drop = 0;
  std::string why_not;
  auto gen = MakeGenerator(generator_name_, g, &why_not);
  // refused at Start already if it could be
  if (!gen) throw std::runtime_error("gait.generator: " + why_not);
  gen_ = OnTerrain(std::move(gen));
  plan_ = FootstepPlan(feet, g.walk_start(), steps);
  GeneratorStart start = start_;
  start.com = com;
  start.pelvis_z = ref_.pelvis_z;
  start.dt = dt;
  gen_->Plan(plan_, start);
  fsm_.Reset(&plan_, touchdown_);
  adjust_.Reset(adjust_params_);
  planned_from_ = -1;
}

// Standing after a walk and commanded to move: a new walk from the feet
// where they stand (Restart; the pelvis already at walking height,
// `gait.start_time` before the first double support).
void WalkPlanner::StartOnCommand(double t) {
  if (fsm_.state() != PhaseKind::kStop) return;
  if (t - fsm_.delay() < gen_->end_time()) return;
  const VelocityCommand v = command_.At(t);
  if (v.IsZero()) return;
  const Footprint feet[2] = {plan_.FootBefore(plan_.size(), Side::kLeft),
                             plan_.FootBefore(plan_.size(), Side::kRight)};
  Restart(feet,
          CommandStepper(cmd_).Plan(
              feet, CommandStepper::FirstSwing(v, first_swing_), v),
          ref_.com, t, gp_.start_time);
  last_restart_.lead_scaled = true;
  ++walks_;
}

// Walking on command, at each lift-off: the footsteps after the swing
// that begins, from the command in force (it is taken to hold). A zero
// command plans the closing step, or none, and the walk ends standing.
void WalkPlanner::PlanFromCommand(double t, const PlannerInput& in) {
  if (!fsm_.single_support() || fsm_.step() == planned_from_) return;
  const int k = fsm_.step();
  planned_from_ = k;
  const Footprint feet[2] = {plan_.FootBefore(k + 1, Side::kLeft),
                             plan_.FootBefore(k + 1, Side::kRight)};
  const Side next = Other(plan_.step(k).side);
  plan_.Replan(k + 1, CommandStepper(cmd_).Plan(feet, next, command_.At(t)));
  Replan(ReplanReason::kCommand, k + 1, Measured(in));
}

// `gen` on the known terrain (terrain_steps.h) when the model has one
std::unique_ptr<PatternGenerator> WalkPlanner::OnTerrain(
    std::unique_ptr<PatternGenerator> gen) const {
  if (!on_terrain_ || !gen) return gen;
  return std::make_unique<TerrainGait>(std::move(gen), ground_, terrain_);
}

// the measured state a replan starts from: the COM over the ground
MeasuredState WalkPlanner::Measured(const PlannerInput& in) {
  MeasuredState now;
  now.com = in.com;
  return now;
}

void WalkPlanner::LogCommand(double t) {
  if (!command_mode_) return;
  const VelocityCommand v = command_.At(t);
  cmd_sig_[0] = v.vx;
  cmd_sig_[1] = v.vy;
  cmd_sig_[2] = v.wz;
}

void WalkPlanner::RegisterSignals(Signals* s) const {
  s->Add("plan_time", &plan_time_);
  s->Add("plan_delay", &plan_delay_);
  s->Add("touchdown_offset", &touchdown_offset_);
  // the runner's planned single-support figures (summary.json)
  s->Add("planned_single_support", &planned_single_,
         SignalRole::kPlannedSingleSupport);
  if (command_mode_) {
    s->Add("cmd_vx", &cmd_sig_[0]);
    s->Add("cmd_vy", &cmd_sig_[1]);
    s->Add("cmd_yaw_rate", &cmd_sig_[2]);
  }
  if (adjust_params_.enabled) {
    // only with step adjustment on: the other walks' logs stay as they were
    s->Add("step_adjust_x", &adjust_.offset()[0]);
    s->Add("step_adjust_y", &adjust_.offset()[1]);
    s->Add("capture_error_x", &adjust_.error()[0]);
    s->Add("capture_error_y", &adjust_.error()[1]);
  }
  // the footstep plan ahead (the overlays' footstep plan)
  static const char* const kFields[4] = {"side", "x", "y", "yaw"};
  for (int i = 0; i < kPublishedSteps; ++i) {
    for (int f = 0; f < 4; ++f) {
      s->Add("step" + std::to_string(i) + "_" + kFields[f], &step_sig_[i][f]);
    }
  }
}

double WalkPlanner::LongestSwing() const {
  double longest = 0;
  for (int k = 0; k < plan_.size(); ++k) {
    const PlannedStep& s = plan_.step(k);
    longest =
        std::max(longest, (s.pose.p - plan_.FootBefore(k, s.side).p).norm());
  }
  return longest;
}

void WalkPlanner::SummaryHead(
    std::vector<std::pair<std::string, std::string>>* e) const {
  e->emplace_back("generator", std::string("\"") + gen_->name() + "\"");
}

void WalkPlanner::SummaryTail(
    std::vector<std::pair<std::string, std::string>>* e) const {
  if (command_mode_) e->emplace_back("command_walks", std::to_string(walks_));
  if (!adjust_params_.enabled) return;
  e->emplace_back("step_adjust_steps",
                  std::to_string(adjust_.adjusted_steps()));
  e->emplace_back("step_adjust_clamped_steps",
                  std::to_string(adjust_.clamped_steps()));
  e->emplace_back("stand_step_triggers", std::to_string(stand_steps_));
  e->emplace_back("step_adjust_rebases", std::to_string(rebases_));
  if (adjust_params_.max_move >= 0) {
    e->emplace_back("step_adjust_drive_limited_steps",
                    std::to_string(adjust_.drive_limited_steps()));
  }
}

}  // namespace kubir::walk
