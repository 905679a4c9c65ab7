#include "geometry/problem.h"

#include <gtest/gtest.h>

namespace planbench::geometry {
namespace {

TEST(Problem, InGoalUsesTheTolerance) {
  Problem p;
  p.goal = {10, 10};
  p.goal_tolerance = 2.5;
  EXPECT_TRUE(p.InGoal({12.5, 10, 0}));
  EXPECT_FALSE(p.InGoal({12.6, 10, 0}));
}

}  // namespace
}  // namespace planbench::geometry
