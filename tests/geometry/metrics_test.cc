#include "geometry/metrics.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "geometry/world.h"

namespace planbench::geometry {
namespace {

TEST(Metrics, LengthStepsAndCornerOfAnLShape) {
  const Path path{{0, 0, 0}, {3, 0, 0}, {3, 4, 0}};
  EXPECT_DOUBLE_EQ(PathLength(path), 7.0);
  EXPECT_EQ(PathSteps(path), 2);
  EXPECT_NEAR(TotalCorner(path), kPi / 2, 1e-15);
}

TEST(Metrics, ZigZagAddsAbsoluteTurns) {
  // Up-right, down-right, up-right: two turns of 90 degrees each, opposite signs.
  const Path path{{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}};
  EXPECT_NEAR(PathLength(path), 3 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(TotalCorner(path), kPi, 1e-12);
}

TEST(Metrics, ReversalIsAHalfTurnAndZeroLengthSegmentsAreSkipped) {
  const Path path{{0, 0, 0}, {2, 0, 0}, {2, 0, 1.0}, {1, 0, 0}};
  EXPECT_NEAR(TotalCorner(path), kPi, 1e-12);
  EXPECT_DOUBLE_EQ(PathLength(path), 3.0);
  EXPECT_EQ(PathSteps(path), 3);
}

TEST(Metrics, StraightAndDegeneratePaths) {
  EXPECT_EQ(TotalCorner({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}, {5, 5, 0}}), 0.0);
  EXPECT_EQ(PathLength({}), 0.0);
  EXPECT_EQ(PathSteps({}), 0);
  EXPECT_EQ(PathSteps({{1, 1, 0}}), 0);
  EXPECT_EQ(TotalCorner({{1, 1, 0}}), 0.0);
}

TEST(Metrics, ClearanceAndCollisionFreedom) {
  const World world({0, 0, 100, 100}, 2.0, {Box{40, 40, 60, 60}});
  const Path around{{10, 30, 0}, {90, 30, 0}};
  EXPECT_TRUE(IsCollisionFree(world, around));
  EXPECT_NEAR(MinClearance(world, around), 8.0, 1e-9);  // 10 below the box, minus the radius
  const Path through{{10, 50, 0}, {90, 50, 0}};
  EXPECT_FALSE(IsCollisionFree(world, through));
  EXPECT_LT(MinClearance(world, through), 0.0);
  EXPECT_FALSE(IsCollisionFree(world, {}));
  // Touching the bounds is allowed and says nothing about obstacles: the bounds do not count.
  const Path along_wall{{2, 2, 0}, {2, 30, 0}};
  EXPECT_TRUE(IsCollisionFree(world, along_wall));
  EXPECT_NEAR(MinClearance(world, along_wall), std::hypot(38.0, 10.0) - 2.0, 1e-9);
}

TEST(Metrics, ASolutionPathStartsAtTheStartEndsInTheGoalAndIsCollisionFree) {
  const auto world = std::make_shared<const World>(Bounds{0, 0, 100, 100}, 2.0,
                                                   std::vector<Obstacle>{Box{40, 40, 60, 60}});
  Problem problem;
  problem.world = world;
  problem.start = {10, 30, 0};
  problem.goal = {90, 30};
  problem.goal_tolerance = 1.0;
  EXPECT_TRUE(CheckSolutionPath(problem, {{10, 30, 0}, {90, 30, 0}}).valid());
  const auto late = CheckSolutionPath(problem, {{11, 30, 0}, {90, 30, 0}});
  EXPECT_FALSE(late.starts_at_start);
  EXPECT_TRUE(late.reaches_goal && late.collision_free);
  EXPECT_FALSE(late.valid());
  const auto short_of_goal = CheckSolutionPath(problem, {{10, 30, 0}, {85, 30, 0}});
  EXPECT_FALSE(short_of_goal.reaches_goal);
  EXPECT_FALSE(short_of_goal.valid());
  const auto through = CheckSolutionPath(problem, {{10, 30, 0}, {50, 50, 0}, {90, 30, 0}});
  EXPECT_TRUE(through.starts_at_start && through.reaches_goal);
  EXPECT_FALSE(through.collision_free);
  const auto empty = CheckSolutionPath(problem, {});
  EXPECT_FALSE(empty.starts_at_start || empty.reaches_goal || empty.collision_free);
}

TEST(Metrics, SegmentHeadingsFollowTheSegments) {
  Path path{{0, 0, 9}, {1, 0, 9}, {1, 1, 9}, {1, 1, 9}};
  AssignSegmentHeadings(path);
  EXPECT_DOUBLE_EQ(path[0].theta, 0.0);
  EXPECT_DOUBLE_EQ(path[1].theta, kPi / 2);
  EXPECT_DOUBLE_EQ(path[2].theta, kPi / 2);
  EXPECT_DOUBLE_EQ(path[3].theta, kPi / 2);
}

}  // namespace
}  // namespace planbench::geometry
