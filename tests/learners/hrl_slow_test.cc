// Slow (ctest label `slow`): hrl-ddpg on the paper's scenes P1-P3 for fixed seeds, with the
// scripted low level (the ablation that needs no trained controller). Every run converges
// within its episode budget (not seconds: the outcome depends on the seed alone, not on the
// machine's load) and returns a driven trajectory that the FCL-independent exact check
// accepts, arcs included.
#include <gtest/gtest.h>

#include "geometry/world.h"
#include "learners/hrl/hrl_method.h"
#include "maps/scene.h"
#include "support/exact_geometry.h"

namespace planbench::learners {
namespace {

void ExpectConvergesOn(const char* scene_name,
                       const std::vector<std::pair<std::string, std::string>>& set,
                       std::initializer_list<uint64_t> seeds) {
  const auto scene =
      maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/" + scene_name + ".yaml");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  geometry::Budget budget;
  budget.time_limit_s = 600;
  budget.max_episodes = 5000;
  for (const uint64_t seed : seeds) {
    HrlDdpgMethod method;
    for (const auto& [k, v] : set) ASSERT_EQ(method.params().Set(k, v), "") << k;
    ASSERT_EQ(method.Validate(), "");
    const auto r = method.Solve(problem, budget, seed);
    EXPECT_EQ(r.status, geometry::Status::kExact)
        << scene_name << " seed " << seed << ": " << r.note;
    if (r.path.empty()) continue;
    EXPECT_TRUE(problem.InGoal(r.path.back())) << scene_name << " seed " << seed;
    EXPECT_EQ(
        testing::ExactTrajectoryCheck(r.path, scene.robot.radius, scene.bounds, scene.obstacles),
        "")
        << scene_name << " seed " << seed;
  }
}

const std::vector<std::pair<std::string, std::string>> kScripted = {{"low_level", "scripted"}};
const std::vector<std::pair<std::string, std::string>> kScriptedM6 = {
    {"low_level", "scripted"}, {"potential_field", "reward+init"}};

TEST(HrlDdpgSlow, ConvergesOnP1) { ExpectConvergesOn("P1", kScripted, {1, 2, 3, 4, 5}); }
TEST(HrlDdpgSlow, ConvergesOnP2) { ExpectConvergesOn("P2", kScripted, {1, 2, 3}); }
TEST(HrlDdpgSlow, ConvergesOnP3) { ExpectConvergesOn("P3", kScripted, {1, 2, 3}); }
TEST(HrlDdpgSlow, ConvergesUnderM6OnP1ToP3) {
  for (const char* scene : {"P1", "P2", "P3"}) ExpectConvergesOn(scene, kScriptedM6, {1, 2});
}

}  // namespace
}  // namespace planbench::learners
