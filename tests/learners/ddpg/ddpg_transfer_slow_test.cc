// Slow (ctest label `slow`): ddpg trained across scenes (Method::Train) on twelve generated
// 50 x 50 scenes for a fixed budget of episodes, seeds 1-3, then run unchanged on ten held-out
// ones (learners/README.md, "ddpg across scenes"). Every held-out trajectory passes the exact
// check, whether or not it reaches the goal, and most reach it.
#include <gtest/gtest.h>

#include <cstdio>

#include "ddpg_transfer.h"
#include "geometry/world.h"
#include "learners/ddpg/ddpg_method.h"
#include "support/exact_geometry.h"

namespace planbench::learners {
namespace {

// Trains on scenes 1..`scenes` with `seed`, returns how many of the held-out scenes 101-110 the
// saved policy reaches the goal on.
int HeldOutGoals(uint64_t scenes, uint64_t seed) {
  std::vector<std::unique_ptr<testing::Generated>> train;
  std::vector<const geometry::Problem*> problems;
  for (uint64_t s = 1; s <= scenes; ++s) {
    train.push_back(std::make_unique<testing::Generated>(s));
    problems.push_back(&train.back()->problem);
  }
  const std::string file = ::testing::TempDir() + "ddpg_transfer.txt";
  DdpgMethod method;
  method::Budget budget;
  budget.time_limit_s = 1200;
  budget.max_episodes = 3000;
  const auto trained = method.Train(problems, budget, seed, file);
  EXPECT_EQ(trained.status, method::Status::kExact) << trained.note;
  int reached = 0;
  for (uint64_t s = 101; s <= 110; ++s) {
    const testing::Generated held_out(s);
    const DriveRollout r = testing::RolloutOfPolicy(file, held_out.problem);
    reached += r.reached_goal;
    EXPECT_EQ(testing::ExactTrajectoryCheck(r.path, held_out.problem.robot.radius,
                                            held_out.problem.world->bounds(),
                                            held_out.problem.world->obstacles()),
              "")
        << "scene " << s;
  }
  std::printf(
      "[ transfer ] seed %llu, %llu training scenes: %ld episodes, %.1f s; held-out %d of 10\n",
      static_cast<unsigned long long>(seed), static_cast<unsigned long long>(scenes),
      *trained.episodes, trained.train_s, reached);
  std::remove(file.c_str());
  return reached;
}

TEST(DdpgTransferSlow, APolicyTrainedOnTwelveScenesDrivesHeldOutScenes) {
  int reached = 0;
  for (const uint64_t seed : {1, 2, 3}) reached += HeldOutGoals(12, seed);
  // Measured: 9 + 8 + 10 = 27 of 30 (with six training scenes: 7 + 8 + 8 = 23).
  EXPECT_GE(reached, 25);
}

}  // namespace
}  // namespace planbench::learners
