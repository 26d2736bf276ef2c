// summary.json `walk`: the cruise speed of a walk (analytic/cruise.h),
// computed once at the end of the run from the logged samples' time, pelvis
// x (qpos_0) and feet's contacts (left_contact, right_contact), the columns
// scripts/capability.py reads from log.csv. An observer: it reads the rows
// the log gets and changes nothing of the run.
#ifndef KUBIR_RUNNER_CRUISE_OBSERVER_H_
#define KUBIR_RUNNER_CRUISE_OBSERVER_H_

#include <string>
#include <vector>

#include "runner/runner.h"

namespace kubir {

class CruiseObserver : public RunObserver {
 public:
  void Begin(const mjModel* m, const mjData* d,
             const std::vector<std::string>& columns,
             const Controller* controller) override;
  void Sample(const mjModel* m, const mjData* d, const double* row,
              const BalanceState& balance, const char* phase) override;
  // adds ("walk", {...}); null figures when there is no cruise
  void Finish(RunSummary* summary) override;

 private:
  int time_ = -1, x_ = -1, left_ = -1, right_ = -1;  // columns
  std::vector<double> t_, px_;
  std::vector<int> feet_;
};

}  // namespace kubir

#endif  // KUBIR_RUNNER_CRUISE_OBSERVER_H_
