// Slow (ctest label `slow`): hrl-ddpg on the paper's scenes P1-P3 for fixed seeds, with its
// default low level (the built-in ddpg controller, trained with wall-touching starts so that it
// leaves P1-P3's starts: learners/README.md) and one scripted-low-level case as the ablation,
// and controller=train in an open room. Every run converges within its episode budget (not
// seconds: the outcome depends on the seed alone, not on the machine's load) and returns a
// driven trajectory that the FCL-independent exact check accepts, arcs included.
#include <gtest/gtest.h>

#include <cstdio>

#include "geometry/world.h"
#include "learners/hrl/hrl_method.h"
#include "maps/generator.h"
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
  method::Budget budget;
  budget.time_limit_s = 600;
  budget.max_episodes = 5000;
  for (const uint64_t seed : seeds) {
    HrlDdpgMethod method;
    for (const auto& [k, v] : set) ASSERT_EQ(method.params().Set(k, v), "") << k;
    ASSERT_EQ(method.Validate(), "");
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

const std::vector<std::pair<std::string, std::string>> kDefaults = {};
const std::vector<std::pair<std::string, std::string>> kM6 = {{"potential_field", "reward+init"}};

TEST(HrlDdpgSlow, ConvergesOnP1) { ExpectConvergesOn("P1", kDefaults, {1, 2, 3, 4, 5}); }
TEST(HrlDdpgSlow, ConvergesOnP2) { ExpectConvergesOn("P2", kDefaults, {1, 2, 3}); }
TEST(HrlDdpgSlow, ConvergesOnP3) { ExpectConvergesOn("P3", kDefaults, {1, 2, 3}); }
TEST(HrlDdpgSlow, ConvergesUnderM6OnP1ToP3) {
  for (const char* scene : {"P1", "P2", "P3"}) ExpectConvergesOn(scene, kM6, {1, 2});
}
// The ablation: the scripted turn-then-drive low level under the same high level.
TEST(HrlDdpgSlow, ConvergesOnP1ToP3WithTheScriptedLowLevel) {
  for (const char* scene : {"P1", "P2", "P3"}) {
    ExpectConvergesOn(scene, {{"low_level", "scripted"}}, {1, 2});
  }
}

// Method::Train to the held-out threshold: the controller trained on hops in the free space of
// two generated scenes (the generator's defaults) carries hrl-ddpg, unchanged (controller=FILE),
// to the goal on P1, which it never saw; the trajectory passes the exact arc check.
TEST(HrlDdpgSlow, TrainOnTwoGeneratedScenesGivesAControllerThatReachesTheGoalOnP1) {
  std::vector<maps::Scene> scenes;
  std::vector<geometry::Problem> problems;
  for (const uint64_t seed : {1, 2}) scenes.push_back(maps::GenerateRandomScene(seed, {}));
  for (const auto& scene : scenes) problems.push_back(scene.MakeProblem(scene.BuildWorld()));
  const std::string file = ::testing::TempDir() + "/hrl_slow_trained.controller";
  method::Budget budget;
  budget.time_limit_s = 600;
  budget.max_episodes = 30000;
  HrlDdpgMethod trainer;
  const auto trained = trainer.Train({&problems[0], &problems[1]}, budget, 1, file);
  ASSERT_EQ(trained.status, method::Status::kExact) << trained.note;
  EXPECT_GE(trained.extra.at("held_out_success"), 0.99);
  std::printf("[ train    ] %ld hops, %.1f s, held-out %.3f\n", trained.episodes.value_or(-1),
              trained.train_s, trained.extra.at("held_out_success"));
  ExpectConvergesOn("P1", {{"controller", file}}, {1, 2});
  std::remove(file.c_str());
}

// controller=train: a query without a controller trains one first (TrainHopController, until
// its held-out threshold) and counts that time in its planning time. An open 100 x 100 room
// with one box, start and goal off the walls.
TEST(HrlDdpgSlow, ControllerTrainTrainsOneInTheRunAndCountsItsTime) {
  geometry::Problem problem;
  problem.world = std::make_shared<geometry::World>(
      geometry::Bounds{0, 0, 100, 100}, 5.0,
      std::vector<geometry::Obstacle>{geometry::Box{35, 35, 65, 65}});
  problem.robot = {5.0, 8.0, 10.0};
  problem.start = {15, 15, 0};
  problem.goal = {85, 85};
  problem.goal_tolerance = 2.5;
  problem.lattice_spacing = 5.0;
  problem.scene_name = "open-room";
  HrlDdpgMethod method;
  ASSERT_EQ(method.params().Set("controller", "train"), "");
  ASSERT_EQ(method.Validate(), "");
  method::Budget budget;
  budget.time_limit_s = 600;
  budget.max_episodes = 2000;
  const auto r = method.Solve(problem, budget, 1);
  EXPECT_EQ(r.status, method::Status::kExact) << r.note;
  EXPECT_NE(r.note.find("controller trained in this run"), std::string::npos) << r.note;
  EXPECT_GT(r.extra.at("controller_train_s"), 0.0);
  EXPECT_GE(r.planning_time_s, r.extra.at("controller_train_s"));
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(testing::ExactTrajectoryCheck(r.path, problem.robot.radius, problem.world->bounds(),
                                          problem.world->obstacles()),
            "");
}

}  // namespace
}  // namespace planbench::learners
