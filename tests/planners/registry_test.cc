// Every registered planner against the claims: it solves P1, P2 and P3 with a path that
// the exact (FCL-independent) geometry finds collision-free, and an enclosed goal gets no path.
#include "planners/registry.h"

#include <gtest/gtest.h>

#include <set>

#include "geometry/metrics.h"
#include "planner_test_util.h"
#include "support/sanitizers.h"

namespace planbench::planners {
namespace {

using testing::ExactlyCollisionFree;
using testing::Load;

TEST(PlannerRegistry, NamesAreUniqueAndBuildTheirMethod) {
  std::set<std::string> names;
  for (const auto& info : PlannerMethods()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_FALSE(info.summary.empty()) << info.name;
    const auto method = info.make();
    ASSERT_NE(method, nullptr);
    EXPECT_EQ(method->name(), info.name);
    const auto c = method->capabilities();
    EXPECT_FALSE(c.learns) << info.name;
    if (c.anytime) {
      EXPECT_TRUE(c.optimizing) << info.name;
    }
  }
  for (const char* required : {"astar", "theta-star", "rrt", "rrt-connect", "rrt-star",
                               "informed-rrt-star", "prm-star", "bit-star", "sst"}) {
    EXPECT_EQ(names.count(required), 1u) << required;
  }
}

// Deterministic searches ignore the seed; one run per scene says all.
bool Deterministic(const std::string& name) { return name == "astar" || name == "theta-star"; }

// The default run checks the first solution of anytime planners, with a budget that leaves room
// for a loaded machine: the same seed draws the same samples whatever the budget, so this is the
// solution a 1 s run starts from. That they solve within 1 s, and how well, is checked by
// PlannersSlow.LengthRatiosOverThirtySeedsWithAOneSecondBudget (ctest -L slow).
TEST(Planners, EverySeedOfEveryMethodSolvesThePaperScenesCollisionFree) {
  method::Budget budget;
  budget.time_limit_s = 5.0;
  for (const char* scene : {"P1", "P2", "P3"}) {
    const auto s = Load(scene);
    for (const auto& info : PlannerMethods()) {
      // dwa is a local, reactive planner (the closed loop's baseline among movers): it can be
      // trapped on a static scene, as on P1, and is tested on its own (DwaStatic below).
      if (info.make()->capabilities().acts_step_by_step) continue;
      for (uint64_t seed = 1; seed <= (Deterministic(info.name) ? 1u : 10u); ++seed) {
        auto method = info.make();
        if (method->params().Has("stop_on_first_solution")) {
          ASSERT_EQ(method->params().Set("stop_on_first_solution", "true"), "");
        }
        const auto r = method->Solve(s.problem, budget, seed);
        ASSERT_EQ(r.status, method::Status::kExact)
            << info.name << " on " << scene << " seed " << seed << ": " << r.note;
        EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path))
            << info.name << " on " << scene << " seed " << seed;
        ASSERT_TRUE(r.convergence_time_s.has_value()) << info.name;
        EXPECT_LE(*r.convergence_time_s, r.planning_time_s) << info.name;
      }
    }
  }
}

TEST(Planners, AnytimePlannersImproveOverTheBudgetAndReportTheirProgress) {
  for (const char* scene : {"P1", "P3"}) {
    const auto s = Load(scene);
    for (const auto& info : PlannerMethods()) {
      auto method = info.make();
      if (!method->capabilities().anytime) continue;
      // Control-based planning finds its first solution later (P3: up to ~0.9 s on a loaded
      // machine).
      method::Budget budget;
      budget.time_limit_s =
          (method->capabilities().kinematic ? 2.0 : 0.6) * testing::kWallClockScale;
      const auto r = method->Solve(s.problem, budget, 7);
      ASSERT_EQ(r.status, method::Status::kExact) << info.name << " on " << scene;
      EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path)) << info.name << " on " << scene;
      EXPECT_GE(r.planning_time_s, budget.time_limit_s) << info.name << " stops early";
      EXPECT_LE(r.planning_time_s, budget.time_limit_s + 0.1 * testing::kWallClockScale)
          << info.name;
      ASSERT_FALSE(r.progress.empty()) << info.name;
      for (size_t i = 1; i < r.progress.size(); ++i) {
        EXPECT_GT(r.progress[i].time_s, r.progress[i - 1].time_s) << info.name;
        EXPECT_LT(r.progress[i].best_cost, r.progress[i - 1].best_cost) << info.name;
      }
      EXPECT_DOUBLE_EQ(*r.convergence_time_s, r.progress.front().time_s) << info.name;
      EXPECT_DOUBLE_EQ(*r.last_improvement_s, r.progress.back().time_s) << info.name;
      if (!method->capabilities().kinematic) {
        // Geometric planners: the objective is the returned path's length.
        EXPECT_NEAR(r.progress.back().best_cost, geometry::PathLength(r.path), 1e-9) << info.name;
      }
    }
  }
}

TEST(Planners, EnclosedGoalGivesNoPathAndANonExactStatusForEveryMethod) {
  const auto s = testing::LoadEnclosed();
  method::Budget budget;
  budget.time_limit_s = 0.2;
  for (const auto& info : PlannerMethods()) {
    auto method = info.make();
    const auto r = method->Solve(s.problem, budget, 3);
    // The contract: an unreachable goal is infeasible (proven) or a timeout, never a solution.
    EXPECT_TRUE(r.status == method::Status::kInfeasible || r.status == method::Status::kTimeout)
        << info.name << ": " << method::ToString(r.status);
    EXPECT_TRUE(r.path.empty()) << info.name << ": " << r.path.size() << " poses";
    EXPECT_LE(r.planning_time_s, budget.time_limit_s + 0.1) << info.name;
  }
}

TEST(DwaStatic, ReachesTheGoalOfP2AndEndsATrappedRunOnItsSimulatedTimeWithNoPath) {
  method::Budget budget;
  budget.time_limit_s = 30.0;
  std::unique_ptr<method::Method> method;
  for (const auto& info : PlannerMethods()) {
    if (info.name == "dwa") method = info.make();
  }
  ASSERT_TRUE(method);
  const auto p2 = Load("P2");
  const auto solved = method->Solve(p2.problem, budget, 1);
  ASSERT_EQ(solved.status, method::Status::kExact) << solved.note;
  EXPECT_TRUE(ExactlyCollisionFree(p2.problem, solved.path));
  // On P1 it is trapped in front of a wall (a local minimum of its objective): the run ends at
  // max_sim_time_s of its own loop, the same on any machine, as a timeout without a path.
  ASSERT_EQ(method->params().Set("max_sim_time_s", "60"), "");
  const auto trapped = method->Solve(Load("P1").problem, budget, 1);
  EXPECT_EQ(trapped.status, method::Status::kTimeout);
  EXPECT_EQ(trapped.stopped_by, "simulated_time");
  EXPECT_TRUE(trapped.path.empty());
  EXPECT_EQ(trapped.extra.at("path_steps"), 600.0);
}

TEST(Planners, InvalidStartIsReportedAsSuch) {
  auto s = Load("P1");
  s.problem.start = {60.0, 47.0, 0.0};  // inside the first box
  for (const auto& info : PlannerMethods()) {
    auto method = info.make();
    const auto r = method->Solve(s.problem, {}, 1);
    EXPECT_EQ(r.status, method::Status::kInvalidStart) << info.name;
    EXPECT_TRUE(r.path.empty()) << info.name;
  }
}

}  // namespace
}  // namespace planbench::planners
