// Issue 13's budgets for the lattice learners: an MDP that cannot be built within the budget is
// a timeout at once (its set-up forecast), not a run that overruns while building it.
#include <gtest/gtest.h>

#include <chrono>

#include "learners/common/lattice_learning.h"
#include "learners/dqn/dqn_method.h"
#include "learners/tabular/q_learning.h"
#include "maps/scene.h"

namespace planbench::learners {
namespace {

// P1 on a lattice of spacing 0.25: 800 x 800 points, whose swept tables take seconds to build.
geometry::Problem FineP1(std::shared_ptr<const geometry::World>* world) {
  const maps::Scene scene = maps::LoadScene(maps::ResolveScenePath("P1"));
  *world = scene.BuildWorld();
  geometry::Problem problem = scene.MakeProblem(*world);
  problem.lattice_spacing = 0.25;
  return problem;
}

TEST(LatticeBudget, TheForecastCoversEveryCellOfTheLattice) {
  std::shared_ptr<const geometry::World> world;
  geometry::Problem fine = FineP1(&world);
  const SetupForecast f = ForecastLatticeMdpSetup(fine, {});
  EXPECT_EQ(f.cells, 800L * 800L);
  EXPECT_GT(f.seconds, 0.0);
  geometry::Problem coarse = fine;
  coarse.lattice_spacing = 5.0;
  const SetupForecast c = ForecastLatticeMdpSetup(coarse, {});
  EXPECT_EQ(c.cells, 40L * 40L);
  EXPECT_GT(c.seconds, 0.0);
}

TEST(LatticeBudget, EveryLatticeLearnerReturnsATimeoutAtOnceWhenItsMdpWouldOverrun) {
  std::shared_ptr<const geometry::World> world;
  const geometry::Problem problem = FineP1(&world);
  method::Budget budget;
  budget.time_limit_s = 0.05;
  QLearningMethod q;
  DqnMethod dqn(DqnVariant::kDqn), pdqn(DqnVariant::kPdqn);
  for (method::Method* m : std::initializer_list<method::Method*>{&q, &dqn, &pdqn}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = m->Solve(problem, budget, 1);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, method::Status::kTimeout) << m->name();
    EXPECT_TRUE(r.path.empty()) << m->name();
    EXPECT_NE(r.note.find("would take about"), std::string::npos) << m->name() << ": " << r.note;
    EXPECT_LE(wall_s, budget.time_limit_s + 0.1) << m->name();
  }
}

TEST(LatticeBudget, ThePaperScenesAreNotRefused) {
  const maps::Scene scene = maps::LoadScene(maps::ResolveScenePath("P1"));
  const auto world = scene.BuildWorld();
  const geometry::Problem problem = scene.MakeProblem(world);
  method::Budget budget;
  budget.time_limit_s = 0.5;
  method::MethodResult result;
  EXPECT_FALSE(RefuseSetupOverBudget(problem, {}, budget, Clock::now(), &result));
  EXPECT_LT(result.extra["setup_forecast_s"], 0.1);
}

}  // namespace
}  // namespace planbench::learners
