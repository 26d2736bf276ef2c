#include "runner/cruise_observer.h"

#include <nlohmann/json.hpp>

#include "analytic/cruise.h"

namespace kubir {

void CruiseObserver::Begin(const mjModel* m, const mjData* d,
                           const std::vector<std::string>& columns,
                           const Controller* controller) {
  (void)m, (void)d, (void)controller;
  time_ = x_ = left_ = right_ = -1;
  t_.clear();
  px_.clear();
  feet_.clear();
  for (size_t i = 0; i < columns.size(); ++i) {
    const int k = static_cast<int>(i);
    if (columns[i] == "time") time_ = k;
    if (columns[i] == "qpos_0") x_ = k;
    if (columns[i] == "left_contact") left_ = k;
    if (columns[i] == "right_contact") right_ = k;
  }
}

void CruiseObserver::Sample(const mjModel* m, const mjData* d,
                            const double* row, const BalanceState& balance,
                            const char* phase) {
  (void)m, (void)d, (void)balance, (void)phase;
  if (time_ < 0 || x_ < 0 || left_ < 0 || right_ < 0) return;
  t_.push_back(row[time_]);
  px_.push_back(row[x_]);
  feet_.push_back((row[left_] > 0.5 ? 1 : 0) + (row[right_] > 0.5 ? 1 : 0));
}

void CruiseObserver::Finish(RunSummary* summary) {
  using nlohmann::json;
  const Cruise c = FindCruise(t_, px_, feet_);
  const auto num = [&](double v) { return c.found ? json(v) : json(nullptr); };
  const json j{{"cruise_speed_mps", num(c.speed)},
               {"cruise_distance_m", num(c.distance)},
               {"cruise_start_s", num(c.t0)},
               {"cruise_end_s", num(c.t1)},
               {"lift_offs", c.lift_offs}};
  summary->extra.emplace_back("walk", j.dump());
}

}  // namespace kubir
