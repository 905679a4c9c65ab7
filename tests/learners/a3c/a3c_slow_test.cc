// a3c learns each of the paper's scenes with one worker (deterministic) and fixed seeds, within
// the episodes of outcome_cases.h (at least twice the largest count of seeds 1-30: 5000 on P2
// and P3, the budget of experiments/learners.yaml; 10000 on P1, whose counts have a long tail):
// the shared convergence rule holds and the greedy path is collision-free and reaches the goal.
// Label `slow` (about 10 s); the fast P1 case is in a3c_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "maps/scene.h"
#include "outcome_cases.h"
#include "support/exact_geometry.h"

namespace planbench::learners {
namespace {

void ExpectConverges(const std::string& name, uint64_t seed) {
  const maps::Scene scene =
      maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/" + name + ".yaml");
  const geometry::Problem problem = scene.MakeProblem(scene.BuildWorld());
  const testing::OutcomeCase& c = testing::FindOutcomeCase("a3c/" + name);
  const auto r = testing::MakeOutcomeMethod(c)->Solve(problem, testing::OutcomeBudget(c), seed);
  ASSERT_EQ(r.status, method::Status::kExact) << name << " seed " << seed << ": " << r.note;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_LE(std::hypot(r.path.back().x - problem.goal.x, r.path.back().y - problem.goal.y),
            problem.goal_tolerance + 1e-9);
  for (size_t i = 0; i + 1 < r.path.size(); ++i) {
    EXPECT_TRUE(testing::ExactSegmentFree(r.path[i].position(), r.path[i + 1].position(),
                                          scene.robot.radius, scene.bounds, scene.obstacles))
        << name << " segment " << i;
  }
}

TEST(A3cScenes, ConvergesOnP1WithOneWorker) {
  for (uint64_t seed : {1, 3}) ExpectConverges("P1", seed);
}
TEST(A3cScenes, ConvergesOnP2WithOneWorker) {
  for (uint64_t seed : testing::FindOutcomeCase("a3c/P2").seeds) ExpectConverges("P2", seed);
}
TEST(A3cScenes, ConvergesOnP3WithOneWorker) {
  for (uint64_t seed : testing::FindOutcomeCase("a3c/P3").seeds) ExpectConverges("P3", seed);
}

}  // namespace
}  // namespace planbench::learners
