// A test-only controller plugin with a known optimum: it holds nothing (ctrl
// 0) and writes to summary.json `bowl`: f, an analytic function of its
// parameters x and y with its minimum f = 0 at (x0, y0) inside the box the
// optimisation test searches, and g = x + y (a constraint's figure). kubir
// optimize's known-optimum tests (tests/optimize_*_test.cc) minimise f.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "controller.h"

namespace {

class TestBowl : public kubir::Controller {
 public:
  void Reset(const kubir::ControllerSetup& s) override {
    const double x = s.params->Double("x", 0);
    const double y = s.params->Double("y", 0);
    const double x0 = s.params->Double("x0", 0.3);
    const double y0 = s.params->Double("y0", -0.2);
    // a tilted bowl: positive definite (eigenvalues of [[1, .5], [.5, 4]])
    const double a = x - x0, b = y - y0;
    f_ = a * a + 4 * b * b + a * b;
    g_ = x + y;
  }
  void Step(const mjModel* m, mjData* d,
            const kubir::StepContext& ctx) override {
    (void)ctx;
    for (int i = 0; i < m->nu; ++i) d->ctrl[i] = 0;
  }
  void SummaryEntries(std::vector<std::pair<std::string, std::string>>* entries)
      const override {
    char buf[128];
    std::snprintf(buf, sizeof buf, "{\"f\": %.17g, \"g\": %.17g}", f_, g_);
    entries->emplace_back("bowl", buf);
  }

 private:
  double f_ = 0, g_ = 0;
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(TestBowl)
