// WalkPlanner's parameters (walk_planner.h): each part's own from its reader
// beside its params struct (footstep_plan.h, velocity_command.h,
// pattern_generator.h, walk_state.h, terrain_steps.h, step_adjust.h); here
// what binds them: the walk's mode, landing.replan, step_adjust.error_from
// and late_descent, stand_step.*
#include <stdexcept>
#include <string>
#include <vector>

#include "generators.h"
#include "params.h"
#include "walk_planner.h"

namespace kubir::walk {

void WalkPlanner::ReadParams(const Params& p) {
  generator_name_ = p.String("gait.generator", "cubic");
  sp_ = StepParams();
  ReadStepTiming(p, &sp_);
  footsteps_ = ReadFootsteps(p, sp_);
  ReadCommand(p);
  if (footsteps_.empty() && !command_mode_) ReadRegularWalk(p, &sp_);
  gp_ = ReadGeneratorParams(p, generator_name_);
  // the command looks as far ahead as the preview generator does
  if (generator_name_ == "preview") cmd_.lookahead_time = gp_.preview_time;
  std::string why;
  gen_ = MakeGenerator(generator_name_, gp_, &why);
  if (!gen_) p.Fail("gait.generator", why);
  touchdown_ = ReadTouchdownParams(p);
  replan_on_landing_ = p.Bool("landing.replan", false);
  terrain_ = ReadTerrainStepParams(p);
  ReadStepAdjust(p);
  ReadStandStep(p);
  nominal_ = {sp_, gp_, footsteps_, cmd_, stand_step_};
  time_scale_ = 1;
}

void WalkPlanner::SetTimeScale(double s) {
  const Nominal& n = nominal_;
  time_scale_ = s;
  sp_ = n.sp;
  gp_ = n.gp;
  footsteps_ = n.footsteps;
  cmd_ = n.cmd;
  stand_step_ = n.stand_step;
  for (double* t : {&sp_.ss_time, &sp_.ds_time, &gp_.start_time, &gp_.stop_time,
                    &cmd_.ss_time, &cmd_.ds_time, &stand_step_.ss_time,
                    &stand_step_.ds_time, &stand_step_.min_ss_time,
                    &stand_step_.min_ds_time}) {
    *t *= s;
  }
  for (PlannedStep& f : footsteps_) {
    f.ss_time *= s;
    f.ds_time *= s;
  }
  std::string why;
  gen_ = MakeGenerator(generator_name_, gp_, &why);
  // made from the same parameters at ReadParams already
  if (!gen_) throw std::runtime_error("gait.generator: " + why);
}

// gait.command: the schedule and its stepping limits (velocity_command.h)
void WalkPlanner::ReadCommand(const Params& p) {
  command_mode_ = false;
  cmd_ = CommandStepParams();
  const std::vector<CommandPoint> points = ReadCommandPoints(p);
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
  cmd_ = ReadCommandStepParams(p, sp_);
  first_swing_ = ReadFirstSwing(p);
}

// step_adjust.* (step_adjust.h), and what the planner does with it
void WalkPlanner::ReadStepAdjust(const Params& p) {
  adjust_params_ = ReadStepAdjustParams(p);
  // the capture-point error against the generator's plan (its COM and
  // rate) or against the stabilizer's pendulum, which leaves the plan
  // where its ZMP is clamped to the feet and is what the ankle follows
  const std::string from = p.String("step_adjust.error_from", "plan");
  if (from != "plan" && from != "pendulum") {
    p.Fail("step_adjust.error_from",
           "expected 'plan' or 'pendulum', got '" + from + "'");
  }
  adjust_from_plan_ = from == "plan";
  late_descent_ = adjust_params_.enabled
                      ? p.Double("step_adjust.late_descent", 0.1, 0, 1)
                      : 0;
}

// stand_step.*: steps from standing (needs step_adjust.enabled)
void WalkPlanner::ReadStandStep(const Params& p) {
  StandStepParams& s = stand_step_;
  s = StandStepParams();
  s.enabled = p.Bool("stand_step.enabled", s.enabled);
  if (s.enabled && !adjust_params_.enabled)
    p.Fail("stand_step.enabled", "needs step_adjust.enabled: true");
  s.threshold = p.Double("stand_step.threshold", s.threshold, 0, 0.5);
  s.ss_time = p.Double("stand_step.single_support_time", s.ss_time, 0.1, 2);
  s.ds_time = p.Double("stand_step.double_support_time", s.ds_time, 0.05, 2);
  s.lead_time = p.Double("stand_step.lead_time", s.lead_time, 0.05, 1);
  // the recovery steps' sole lift (a foot lifted 4 cm off a rolling
  // body comes down early and short: docs/WALKING.md, "Sideways")
  s.swing_height =
      p.Double("stand_step.swing_height", sp_.swing_height, 0, 0.15);
  // step timing: off unless a shortest time is set below its nominal
  s.min_ss_time =
      p.Double("stand_step.min_single_support_time", s.ss_time, 0.1, 2);
  if (s.min_ss_time > s.ss_time) {
    p.Fail("stand_step.min_single_support_time",
           "must be <= stand_step.single_support_time");
  }
  s.min_ds_time =
      p.Double("stand_step.min_double_support_time", s.ds_time, 0.05, 2);
  if (s.min_ds_time > s.ds_time) {
    p.Fail("stand_step.min_double_support_time",
           "must be <= stand_step.double_support_time");
  }
}

}  // namespace kubir::walk
