// Issue 13's budgets for the lattice learners: an MDP that cannot be built within the budget is
// a timeout at once (its set-up forecast), not a run that overruns while building it.
#include <gtest/gtest.h>

#include <chrono>

#include "learners/a3c/a3c_method.h"
#include "learners/common/lattice_driver.h"
#include "learners/common/lattice_learning.h"
#include "learners/common/q_network_file.h"
#include "learners/dqn/dqn_method.h"
#include "learners/hrl/hrl_method.h"
#include "learners/hrl/option_table.h"
#include "learners/tabular/q_learning.h"
#include "learners/tabular/q_table.h"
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

// Method::CheckProblem: a policy file saved for P1's lattice (40 x 40) is refused, from its
// header alone, on P1 with spacing 2.5 (80 x 80), and taken on P1 itself; the lattice shape is
// the one the MDP builds.
TEST(LatticePolicyShape, EveryLatticeLearnerRefusesAPolicyOfAnotherLatticeInCheckProblem) {
  const maps::Scene scene = maps::LoadScene(maps::ResolveScenePath("P1"));
  const auto world = scene.BuildWorld();
  const geometry::Problem p1 = scene.MakeProblem(world);
  geometry::Problem finer = p1;
  finer.lattice_spacing = 2.5;
  const LatticeMdp mdp(p1, ConditionPreset(Condition::kM4).mdp);
  const PolicyShape m4 = LatticeShape(p1, mdp.options());
  EXPECT_EQ(m4, (PolicyShape{mdp.lattice().nx(), mdp.lattice().ny(), mdp.headings(),
                             mdp.num_actions(), mdp.lattice().step()}));
  EXPECT_EQ(LatticeShape(finer, mdp.options()).nx, 80);

  const std::string dir = ::testing::TempDir();
  QTableFile table;
  table.method = "q-learning";
  table.scene = p1.scene_name;
  table.shape = LatticeShape(p1, ConditionPreset(Condition::kM1).mdp);
  table.values.assign(table.shape.size(), 0.0);
  SaveQTable(dir + "/p1.qtable", table);
  QNetworkFile net;
  net.method = "dqn";
  net.scene = p1.scene_name;
  net.shape = m4;
  net.network = "3-2-1";
  net.parameters.assign(11, 0.0f);
  SaveQNetwork(dir + "/p1.qnet", net);
  net.method = "a3c";
  SaveQNetwork(dir + "/p1.a3c", net);
  OptionTableFile options;
  options.method = "hrl-ddpg";
  options.scene = p1.scene_name;
  options.shape = m4;
  options.goal = GoalKey(p1);
  options.values.assign(m4.size(), 0.0);
  SaveOptionTable(dir + "/p1.options", options);

  QLearningMethod q;
  DqnMethod dqn(DqnVariant::kDqn);
  A3cMethod a3c;
  HrlDdpgMethod hrl;
  ASSERT_EQ(q.params().Set("policy", dir + "/p1.qtable"), "");
  ASSERT_EQ(dqn.params().Set("policy", dir + "/p1.qnet"), "");
  ASSERT_EQ(a3c.params().Set("policy", dir + "/p1.a3c"), "");
  ASSERT_EQ(hrl.params().Set("low_level", "scripted"), "");
  ASSERT_EQ(hrl.params().Set("policy", dir + "/p1.options"), "");
  for (method::Method* m : std::initializer_list<method::Method*>{&q, &dqn, &a3c, &hrl}) {
    EXPECT_EQ(m->Validate(), "") << m->name();
    EXPECT_EQ(m->CheckProblem(p1), "") << m->name();
    const std::string bad = m->CheckProblem(finer);
    EXPECT_NE(bad.find("nx=80 ny=80"), std::string::npos) << m->name() << ": " << bad;
    EXPECT_NE(bad.find("nx=40 ny=40"), std::string::npos) << m->name() << ": " << bad;
  }
  // hrl-ddpg's table serves its own goal only.
  geometry::Problem moved = p1;
  moved.goal.x -= 5.0;
  EXPECT_NE(hrl.CheckProblem(moved).find("goal"), std::string::npos);
}

}  // namespace
}  // namespace planbench::learners
