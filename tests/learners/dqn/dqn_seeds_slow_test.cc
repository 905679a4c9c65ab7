// Slow (ctest label `slow`): the DQN family over ten seeds on P1 with its defaults, the
// measurement of learners/README.md as a test. Every run that returns a path returns a valid
// one; at least nine of ten converge (all thirty did when measured).
#include <gtest/gtest.h>

#include "geometry/world.h"
#include "learners/registry.h"
#include "maps/scene.h"
#include "support/exact_geometry.h"

namespace planbench::learners {
namespace {

TEST(DqnFamilySlow, NineOfTenSeedsConvergeOnP1AndEveryPathIsValid) {
  const auto scene = maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  method::Budget budget;
  budget.time_limit_s = 30;
  for (const auto& info : LearnerMethods()) {
    if (info.name == "q-learning" || info.name == "ddpg") continue;  // ddpg: ddpg_slow_test.cc
    int converged = 0;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      const auto r = info.make()->Solve(problem, budget, seed);
      converged += r.status == method::Status::kExact;
      if (r.path.empty()) continue;
      EXPECT_TRUE(problem.InGoal(r.path.back())) << info.name << " seed " << seed;
      for (size_t i = 0; i + 1 < r.path.size(); ++i) {
        EXPECT_TRUE(testing::ExactSegmentFree(r.path[i].position(), r.path[i + 1].position(),
                                              scene.robot.radius, scene.bounds, scene.obstacles))
            << info.name << " seed " << seed << " segment " << i;
      }
    }
    EXPECT_GE(converged, 9) << info.name;
  }
}

}  // namespace
}  // namespace planbench::learners
