// Slow (ctest label `slow`): ddpg trained across scenes (Method::Train) on six generated 50 x 50
// scenes for a fixed budget of episodes, then run unchanged on ten held-out ones
// (learners/README.md, "ddpg across scenes"). Every held-out trajectory passes the exact check,
// whether or not it reaches the goal, and most reach it.
#include <gtest/gtest.h>

#include <cstdio>

#include "ddpg_transfer.h"
#include "geometry/world.h"
#include "learners/ddpg/ddpg_method.h"
#include "support/exact_geometry.h"

namespace planbench::learners {
namespace {

TEST(DdpgTransferSlow, APolicyTrainedOnSixScenesDrivesHeldOutScenes) {
  std::vector<std::unique_ptr<testing::Generated>> train;
  std::vector<const geometry::Problem*> problems;
  for (uint64_t s = 1; s <= 6; ++s) {
    train.push_back(std::make_unique<testing::Generated>(s));
    problems.push_back(&train.back()->problem);
  }
  const std::string file = ::testing::TempDir() + "ddpg_transfer.txt";
  DdpgMethod method;
  geometry::Budget budget;
  budget.time_limit_s = 1200;
  budget.max_episodes = 3000;
  const auto trained = method.Train(problems, budget, 1, file);
  std::printf("[ train    ] %s, %ld episodes, %.1f s\n", trained.note.c_str(), *trained.episodes,
              trained.train_s);
  int reached = 0, collided = 0;
  for (uint64_t s = 101; s <= 110; ++s) {
    const testing::Generated held_out(s);
    const DriveRollout r = testing::RolloutOfPolicy(file, held_out.problem);
    reached += r.reached_goal;
    collided += r.collided;
    EXPECT_EQ(testing::ExactTrajectoryCheck(r.path, held_out.problem.robot.radius,
                                            held_out.problem.world->bounds(),
                                            held_out.problem.world->obstacles()),
              "")
        << "scene " << s;
  }
  std::printf("[ held-out ] %d of 10 reached the goal, %d collided\n", reached, collided);
  // Measured: 7 of 10 (seed 1, 355 episodes until the rule held on all six; 3 collide).
  EXPECT_GE(reached, 6);
  std::remove(file.c_str());
}

}  // namespace
}  // namespace planbench::learners
