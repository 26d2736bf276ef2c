// The walk planner (controllers/walk/walk_planner.h) on made-up forces, with
// a generator that is not shipped (walk_test_generator.h): one factory line
// (AddGenerator) and the planner runs it through the same interface.
#include "../controllers/walk/walk_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "../controllers/walk/generators.h"
#include "params_test_util.h"
#include "walk_test_generator.h"

namespace kubir::walk {
namespace {

using Eigen::Vector2d;

constexpr double kDt = 0.001;       // control step [s]
constexpr double kLoaded = 400;     // a foot's normal force on the floor [N]
constexpr double kComHeight = 0.8;  // the pendulum's length [m]

Params MakeParams(const std::map<std::string, std::string>& kv) {
  return kubir::testing::ParamsOf(kv, "walk_planner_test");
}

struct Walker {
  WalkPlanner planner;
  Stabilizer stab;
  PlannerInput in;

  explicit Walker(const Params& p) {
    planner.ReadParams(p);
    Footprint feet[2];
    feet[Index(Side::kLeft)].p = Vector2d(0, 0.1);
    feet[Index(Side::kRight)].p = Vector2d(0, -0.1);
    GeneratorStart start;
    start.com = Vector2d(0.02, 0);
    start.com_height = kComHeight;
    start.dt = kDt;
    planner.Start(feet, start, {}, SoleGeometry{}, p);
    stab.Configure(StabilizerGains{}, SoleGeometry{});
    stab.Reset(std::sqrt(kGravity / kComHeight), start.com);
    // both feet loaded all along: each swing lands at its planned end
    in.fz[0] = in.fz[1] = kLoaded;
    in.sole[0] = feet[0];
    in.sole[1] = feet[1];
    in.com = start.com;
  }
};

TEST(WalkPlanner, RunsAGeneratorThatIsNotShipped) {
  AddGenerator("still_test", testing::HoldGait::Make);
  const Params p = MakeParams({{"gait.generator", "still_test"},
                               {"gait.steps", "2"},
                               {"landing.replan", "true"}});
  Walker w(p);
  const auto* gen =
      dynamic_cast<const testing::HoldGait*>(&w.planner.generator());
  ASSERT_NE(gen, nullptr);
  EXPECT_EQ(gen->plans(), 1);
  EXPECT_STREQ(gen->name(), "still_test");
  const double end = gen->end_time();
  ASSERT_GT(end, 0);
  int singles = 0;
  bool was_single = false;
  for (long k = 0; k * kDt < end + 0.5; ++k) {
    w.in.t = k * kDt;
    const Reference& r = w.planner.Update(w.in, &w.stab);
    ASSERT_EQ(r.pelvis_z, testing::HoldGait::kPelvisMark) << "t " << w.in.t;
    const bool single = w.planner.state().single_support();
    singles += single && !was_single;
    was_single = single;
  }
  // two steps and the closing one, each landed (landing.replan): the
  // generator replanned from each
  EXPECT_EQ(singles, 3);
  EXPECT_EQ(gen->replan_from(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(w.planner.state().state(), PhaseKind::kStop);
}

// A command walk that stops and is commanded again starts a new walk from
// standing (Restart, as stand_step's) on the walk's one clock: the new plan
// begins its start phase at the restart's sim time, its first double
// support gait.start_time later, and the state machine, stepped once in
// that control step, is in its start phase.
TEST(WalkPlanner, AWalkFromStandingGoesOnOnTheOneClock) {
  AddGenerator("still_test", testing::HoldGait::Make);
  const Params p = MakeParams({{"gait.generator", "still_test"},
                               {"gait.start_time", "0.5"},
                               {"gait.command.0.t", "0"},
                               {"gait.command.0.vx", "0.1"},
                               {"gait.command.1.t", "1.5"},
                               {"gait.command.1.vx", "0"},
                               {"gait.command.2.t", "8"},
                               {"gait.command.2.vx", "0.1"}});
  Walker w(p);
  const double first_start = w.planner.plan().walk_start();
  double restart = -1;
  for (long k = 0; k * kDt < 12 && restart < 0; ++k) {
    w.in.t = k * kDt;
    w.planner.Update(w.in, &w.stab);
    if (w.planner.plan().walk_start() != first_start) {
      restart = w.in.t;
      EXPECT_EQ(w.planner.state().state(), PhaseKind::kStart);
      // the one clock: no clock of its own from 0
      EXPECT_DOUBLE_EQ(w.planner.plan().walk_start(), restart + 0.5);
    }
  }
  // not before the command comes back, nor long after it
  EXPECT_GE(restart, 8.0);
  EXPECT_LT(restart, 8.0 + 10 * kDt);
  const auto* gen =
      dynamic_cast<const testing::HoldGait*>(&w.planner.generator());
  ASSERT_NE(gen, nullptr);
  EXPECT_EQ(gen->plans(), 1);  // a new generator, planned once
}

TEST(WalkPlanner, UnknownGeneratorNamesTheShippedOnes) {
  const Params p = MakeParams({{"gait.generator", "mpc"}});
  WalkPlanner planner;
  try {
    planner.ReadParams(p);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gait.generator"), std::string::npos) << what;
    EXPECT_NE(what.find("'cubic' or 'preview'"), std::string::npos) << what;
    EXPECT_NE(what.find("'mpc'"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace kubir::walk
