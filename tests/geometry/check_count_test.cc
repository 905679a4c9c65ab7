#include "geometry/check_count.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "geometry/world.h"

namespace planbench::geometry {
namespace {

World OneBox() { return World({0, 0, 100, 100}, 2.0, {Obstacle{Box{40, 40, 60, 60}}}); }

TEST(CollisionChecks, EachValidityQueryCountsOnceAndOtherQueriesNotAtAll) {
  const World world = OneBox();
  const DiffDriveModel model(10.0);
  uint64_t before = CollisionChecks();
  EXPECT_TRUE(world.IsValid(Vec2{10, 10}));
  EXPECT_EQ(CollisionChecks() - before, 1u);
  before = CollisionChecks();
  EXPECT_FALSE(world.IsMotionValid({10, 50, 0}, {90, 50, 0}));
  EXPECT_EQ(CollisionChecks() - before, 1u) << "its end poses are not counted again";
  before = CollisionChecks();
  world.IsArcValid({10, 10, 0}, {1.0, 1.2}, 2.0, model);
  EXPECT_EQ(CollisionChecks() - before, 1u);
  before = CollisionChecks();
  world.Clearance(Vec2{10, 10});
  world.RayCast({10, 10}, 0.0, 50.0);
  EXPECT_EQ(CollisionChecks() - before, 0u) << "clearance and range sensing are not checks";
}

TEST(CollisionChecks, CountsEveryThreadsChecksAndKeepsThoseOfThreadsThatEnded) {
  const World world = OneBox();
  const uint64_t before = CollisionChecks();
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&world] {
      for (int i = 0; i < 1000; ++i) world.IsValid(Vec2{10.0 + 0.01 * i, 10.0});
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(CollisionChecks() - before, 4000u);
}

}  // namespace
}  // namespace planbench::geometry
