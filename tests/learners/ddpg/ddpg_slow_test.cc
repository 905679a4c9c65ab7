// Slow (ctest label `slow`): ddpg with its defaults on the paper's scenes P1-P3 for fixed seeds
// (learners/README.md, "ddpg: measured"). Every run converges within 3000 episodes and returns a
// driven trajectory that the FCL-independent exact check accepts, arcs included. The budget is
// episodes, not seconds (the time limit is far away), so the outcome depends on the seed alone,
// not on the machine's load.
#include <gtest/gtest.h>

#include "geometry/world.h"
#include "learners/ddpg/ddpg_method.h"
#include "maps/scene.h"
#include "support/exact_geometry.h"

namespace planbench::learners {
namespace {

void ExpectConvergesOn(const char* scene_name, std::initializer_list<uint64_t> seeds) {
  const auto scene =
      maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/" + scene_name + ".yaml");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  method::Budget budget;
  budget.time_limit_s = 600;
  budget.max_episodes = 3000;
  for (const uint64_t seed : seeds) {
    DdpgMethod method;
    const auto r = method.Solve(problem, budget, seed);
    EXPECT_EQ(r.status, method::Status::kExact) << scene_name << " seed " << seed << ": " << r.note;
    if (r.path.empty()) continue;
    EXPECT_TRUE(problem.InGoal(r.path.back())) << scene_name << " seed " << seed;
    EXPECT_EQ(
        testing::ExactTrajectoryCheck(r.path, scene.robot.radius, scene.bounds, scene.obstacles),
        "")
        << scene_name << " seed " << seed;
  }
}

TEST(DdpgSlow, ConvergesOnP1) { ExpectConvergesOn("P1", {1, 2, 3, 4, 5}); }
TEST(DdpgSlow, ConvergesOnP2) { ExpectConvergesOn("P2", {1, 2, 3, 4, 5}); }
TEST(DdpgSlow, ConvergesOnP3) { ExpectConvergesOn("P3", {1, 2, 3, 4, 5}); }

}  // namespace
}  // namespace planbench::learners
