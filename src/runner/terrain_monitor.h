// What a run on terrain measured (summary.json's `terrain`): the parts
// echoed, the height climbed, the stance-foot slip of every loaded stance
// and the contacts that are faults on terrain: any robot geom but a sole
// touching the ground, and a sole touching it with a side face (a toe or
// heel stub on a step edge). Fed the logged samples by the runner.
#ifndef KUBIR_RUNNER_TERRAIN_MONITOR_H_
#define KUBIR_RUNNER_TERRAIN_MONITOR_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/balance.h"
#include "sim/terrain.h"

namespace kubir {

// a foot is loaded (in stance) above this normal force: a quarter of
// KUBIR's 902 N weight, so a foot touching down or lifting off is not
// counted while it carries little
inline constexpr double kStanceLoadForce = 200;
// a sole contact this far above the sole's bottom face (in the sole's
// frame) is on a side face: a stub; the bottom face's contacts sit within
// the penetration of it (~1 mm)
inline constexpr double kSoleFaceTolerance = 0.005;

class TerrainMonitor {
 public:
  // the model's feet (`left_foot`/`right_foot` with `left_sole`/`right_sole`
  // geoms and sites); `ok()` is false without them
  explicit TerrainMonitor(const mjModel* m);
  bool ok() const { return ok_; }
  // the state the run starts from (after mj_forward)
  void Start(const mjModel* m, const mjData* d);
  // one logged sample: contacts and foot positions of d, foot loads of bal
  void Sample(const mjModel* m, const mjData* d, const BalanceState& bal,
              double t);
  // summary.json's `terrain` (JSON), with the end state d (kinematics done);
  // its box count is the model's terrain geoms
  std::string Json(const mjModel* m, const mjData* d,
                   const Terrain& terrain) const;

  // the largest slip of each stance, finished or (loaded at the end) so far
  std::vector<double> stance_slips() const;
  double max_slip() const;
  int non_sole_samples() const { return non_sole_samples_; }
  int stub_samples() const { return stub_samples_; }

 private:
  bool ok_ = false;
  int foot_[2] = {-1, -1}, sole_geom_[2] = {-1, -1}, sole_site_[2] = {-1, -1};
  int pelvis_ = -1;
  double sole_z0_ = 0, pelvis_z0_ = 0;
  // the stance in progress per foot: where its sole point was at load
  bool loaded_[2] = {false, false};
  Eigen::Vector2d at_load_[2];
  double slip_now_[2] = {0, 0};
  std::vector<double> slips_;  // each finished stance's largest slip [m]
  int non_sole_samples_ = 0, stub_samples_ = 0;
  std::string first_fault_;
};

}  // namespace kubir

#endif  // KUBIR_RUNNER_TERRAIN_MONITOR_H_
