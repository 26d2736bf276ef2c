// The walk's planner (docs/WALKING.md, "Structure"): it owns the footstep
// plan, the pattern generator, the state machine, step adjustment, the
// velocity command and the walk's clock, and answers one question per
// control step: the reference motion at the state machine's plan time.
//   Replan(reason, ...): the plan changed from a footstep on (a measured
//     landing, a re-base at a moved touchdown, the command at a lift-off,
//     step adjustment); the generator follows.
//   Restart(...): a new walk from the feet where they stand (stand_step's
//     recovery steps, or a command walk starting again from standing).
//   Update(...): one control step: state machine, replans, reference.
// The plugin step (walk.cc) keeps IK, joint control, feed-forward and the
// log signals. No MuJoCo: the robot comes in as numbers (PlannerInput).
#ifndef KUBIR_CONTROLLERS_WALK_WALK_PLANNER_H_
#define KUBIR_CONTROLLERS_WALK_WALK_PLANNER_H_

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "footstep_plan.h"
#include "params.h"
#include "pattern_generator.h"
#include "sim/terrain_geoms.h"
#include "stabilizer.h"
#include "step_adjust.h"
#include "terrain_steps.h"
#include "velocity_command.h"
#include "walk_state.h"

namespace kubir {
class Signals;
}

namespace kubir::walk {

// stand_step.*: steps from standing (needs step_adjust.enabled)
struct StandStepParams {
  bool enabled = false;
  double threshold = 0.02;   // command beyond the feet that steps [m]
  double along_share = 0.3;  // lateral error below this share: along
  double ss_time = 0.5;      // the recovery steps' single support [s]
  double ds_time = 0.1;      // and double support [s]
  double lead_time = 0.05;   // from the trigger to the first double [s]
  // step timing (RecoveryTiming): the shortest single and double support
  double min_ss_time = 0.5, min_ds_time = 0.1;  // [s]
  double swing_height = 0.04;                   // the recovery steps' lift [m]
  bool timed() const { return min_ss_time < ss_time || min_ds_time < ds_time; }
};

// the robot as the planner reads it at one control step (world frame)
struct PlannerInput {
  double t = 0;                                   // sim time [s]
  double fz[2] = {0, 0};                          // feet normal forces [N]
  Footprint sole[2];                              // measured sole footprints
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  // measured COM ground point
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();  // CoP of all contacts
};

// what made the plan change (Replan)
enum class ReplanReason { kLanding, kRebase, kCommand, kAdjust };

class WalkPlanner {
 public:
  // every gait.*, landing.touchdown_force / max_late_time / replan,
  // terrain.*, step_adjust.* and stand_step.* parameter
  void ReadParams(const Params& p);

  // the walk begins: the initial footprints, the robot's start state, the
  // known terrain (none: flat floor) and the sole box; bad plans fail on p
  void Start(const Footprint feet[2], const GeneratorStart& start,
             std::vector<TerrainBox> ground, const SoleGeometry& sole,
             const Params& p);

  // one control step before the stabilizer: standing, a restart (stand_step
  // or the command), then the state machine (once), every replan and the
  // reference at the plan time.
  // `stab` is read for the capture point (its state of the last step) and
  // re-based at a moved touchdown.
  const Reference& Update(const PlannerInput& in, Stabilizer* stab);

  // the plan changed from step `from` on: the generator replans from `now`
  void Replan(ReplanReason why, int from, const MeasuredState& now);

  // A new walk from `feet` with `steps` at sim time `t` (stand_step's
  // recovery steps and the command's walk from standing alike): its own
  // plan, generator (the scenario's kind, on the terrain) and state
  // machine, from `com` and the reference's pelvis height (no pelvis drop),
  // on the walk's one clock (the generator holds until `t`, its start
  // phase `lead` long: stand_step.lead_time, or gait.start_time); the step
  // adjuster and the command's lift-off bookkeeping start again.
  void Restart(const Footprint feet[2], const std::vector<PlannedStep>& steps,
               const Eigen::Vector2d& com, double t, double lead);

  // Every phase's time of the walk x s (drive_plan.h): the single and
  // double support of the steps, of the command's steps and of stand_step's
  // recovery steps, the start and stop phases (not the initial hold); from
  // the scenario's times (s = 1: as read). Start plans with it; the
  // generator is made anew.
  void SetTimeScale(double s);
  double time_scale() const { return time_scale_; }
  // the drives' bound on a step adjustment's move (StepAdjustParams
  // max_move), from the next Start or Restart on
  void LimitAdjustMove(double max_move) { adjust_params_.max_move = max_move; }
  // the longest swing of the plan: from the foot's place before its step to
  // its landing [m]
  double LongestSwing() const;
  // the generator, for sampling the plan before the walk (the drive plan)
  PatternGenerator* mutable_generator() { return gen_.get(); }
  // Restarts so far (stand_step's, the command's), and the last one again
  // at time scale s (SetTimeScale(s) first): its steps' times and (the
  // command's) lead as at scale s, the generator's sample period dt (the
  // drive plan's prediction samples coarser)
  int restarts() const { return restarts_; }
  double restart_time() const { return last_restart_.t; }
  void RedoRestart(double s, double dt);

  // the state of the last Update
  const Reference& reference() const { return ref_; }
  const WalkStateMachine& state() const { return fsm_; }
  const PatternGenerator& generator() const { return *gen_; }
  const FootstepPlan& plan() const { return plan_; }
  bool on_terrain() const { return on_terrain_; }
  bool command_mode() const { return command_mode_; }
  const StepAdjustParams& adjust_params() const { return adjust_params_; }
  // step_adjust.late_descent: how far a late swing foot has gone on down
  // since its swing began (0: off) [m]
  bool late_descent_on() const { return late_descent_ > 0; }
  double late_drop() const {
    return late_descent_ * (fsm_.delay() - delay_at_liftoff_);
  }
  // the command's velocity signals at sim time t (command mode only)
  void LogCommand(double t);
  // plan_time ... step adjustment's signals, in the log's column order
  void RegisterSignals(Signals* s) const;
  // generator, then (after the caller's) command walks and step-adjust
  // counts for summary.json
  void SummaryHead(std::vector<std::pair<std::string, std::string>>* e) const;
  void SummaryTail(std::vector<std::pair<std::string, std::string>>* e) const;

 private:
  void ReadStepAdjust(const Params& p);
  void ReadStandStep(const Params& p);
  void ReadCommand(const Params& p);
  FootstepPlan FirstPlan(const Footprint feet[2]) const;
  std::unique_ptr<PatternGenerator> OnTerrain(
      std::unique_ptr<PatternGenerator> gen) const;
  double StepStateMachine(const PlannerInput& in, const Stabilizer& stab);
  void ReplanOnLanding(const PlannerInput& in, Stabilizer* stab);
  void StartFromStanding(const PlannerInput& in, const Stabilizer& stab);
  bool StandStep(const PlannerInput& in, const Stabilizer& stab);
  StepTiming RecoveryTiming(const Footprint feet[2], Side first,
                            const Eigen::Vector2d& e,
                            const Stabilizer& stab) const;
  void StartOnCommand(double t);
  // Restart's new walk (its generator's sample period dt)
  void Begin(const Footprint feet[2], const std::vector<PlannedStep>& steps,
             const Eigen::Vector2d& com, double t, double lead, double dt);
  void PlanFromCommand(double t, const PlannerInput& in);
  void AdjustSteps(double local, const PlannerInput& in,
                   const Stabilizer& stab);
  static MeasuredState Measured(const PlannerInput& in);
  void PublishSteps();

  StepParams sp_;
  GeneratorParams gp_;
  // the times as read (SetTimeScale scales from them), and the scale
  struct Nominal {
    StepParams sp;
    GeneratorParams gp;
    std::vector<PlannedStep> footsteps;
    CommandStepParams cmd;
    StandStepParams stand_step;
  } nominal_;
  double time_scale_ = 1;
  // the last Restart's arguments, the scale its times were made at, and
  // whether its lead is the (scaled) start phase
  struct RestartArgs {
    Footprint feet[2];
    std::vector<PlannedStep> steps;
    Eigen::Vector2d com = Eigen::Vector2d::Zero();
    double t = 0, lead = 0, scale = 1;
    bool lead_scaled = false;
  } last_restart_;
  int restarts_ = 0;
  std::vector<PlannedStep> footsteps_;  // gait.footsteps, if given
  FootstepPlan plan_;
  // walking on command (gait.command): the schedule, the stepping limits
  bool command_mode_ = false;
  CommandSchedule command_;
  CommandStepParams cmd_;
  Side first_swing_ = Side::kRight;
  std::string generator_name_;
  GeneratorStart start_;
  int planned_from_ = -1;  // the lift-off the footsteps were last planned at
  int walks_ = 1;          // walks from standing so far
  std::unique_ptr<PatternGenerator> gen_;
  TouchdownParams touchdown_;
  WalkStateMachine fsm_;
  StepAdjustParams adjust_params_;
  StepAdjuster adjust_;
  StandStepParams stand_step_;
  int stand_steps_ = 0;            // stand_step triggers so far
  int rebases_ = 0;                // re-based references at moved touchdowns
  bool adjust_from_plan_ = false;  // step_adjust.error_from: plan
  // step_adjust.late_descent [m/s] (0: off), and the state machine's total
  // late wait when the current swing began
  double late_descent_ = 0, delay_at_liftoff_ = 0;
  TerrainStepParams terrain_;       // terrain.* (terrain_steps.h)
  bool on_terrain_ = false;         // the model has terrain_* geoms
  std::vector<TerrainBox> ground_;  // those geoms
  // the footsteps after a touchdown move by its landing error
  bool replan_on_landing_ = false;
  Reference ref_;
  // signal mirrors
  double plan_time_ = 0, plan_delay_ = 0, touchdown_offset_ = 0;
  double planned_single_ = 0;  // 1 in the plan's single support, else 0
  double cmd_sig_[3] = {0, 0, 0};
  // the next footsteps from the state machine's step on (step<i>_*):
  // side (+1 left, -1 right, 0: no such step), sole point x, y, heading
  static constexpr int kPublishedSteps = 3;
  double step_sig_[kPublishedSteps][4] = {};
};

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_WALK_PLANNER_H_
