#include "learners/common/lattice_learning.h"

#include <gtest/gtest.h>

#include <string>

#include "geometry/metrics.h"
#include "maps/scene.h"
#include "outcome_cases.h"

namespace planbench::learners {
namespace {

// Every learning-curve sample carries the greedy rollout's length, none while it misses the
// goal; after convergence the greedy path is the returned one, so the last sample's length is
// the record's path length (P1's start lies on a lattice point: no offset to add).
TEST(LatticeLearning, EveryLearningCurveSampleCarriesTheGreedyPathLength) {
  const maps::Scene scene = maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  const geometry::Problem problem = scene.MakeProblem(scene.BuildWorld());
  const testing::OutcomeCase& c = testing::FindOutcomeCase("q-learning/defaults/P1");
  const auto r =
      testing::MakeOutcomeMethod(c)->Solve(problem, testing::OutcomeBudget(c), c.seeds.at(0));
  ASSERT_EQ(r.status, method::Status::kExact) << r.note;
  ASSERT_FALSE(r.learning_curve.empty());
  EXPECT_FALSE(r.learning_curve.front().greedy_length.has_value())
      << "an untrained greedy policy does not find P1's goal";
  ASSERT_TRUE(r.learning_curve.back().greedy_length.has_value());
  EXPECT_NEAR(*r.learning_curve.back().greedy_length, geometry::PathLength(r.path), 1e-9);
  for (const auto& e : r.learning_curve) {
    if (e.greedy_length) {
      EXPECT_GT(*e.greedy_length, 0.0) << "episode " << e.episode;
    }
  }
}

}  // namespace
}  // namespace planbench::learners
