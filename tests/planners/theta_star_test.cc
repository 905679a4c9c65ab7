#include "planners/grid/theta_star.h"

#include <gtest/gtest.h>

#include "geometry/metrics.h"
#include "planner_test_util.h"
#include "planners/grid/astar.h"

namespace planbench::planners {
namespace {

using testing::ExactlyCollisionFree;
using testing::Load;
using testing::ReferenceLength;

TEST(ThetaStar, ComesWithinTwoPercentOfTheShortestPathOnThePaperScenes) {
  for (const char* name : {"P1", "P2", "P3"}) {
    const auto s = Load(name);
    ThetaStarMethod theta;
    const auto r = theta.Solve(s.problem, {}, 1);
    ASSERT_EQ(r.status, method::Status::kExact) << name;
    EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path)) << name;
    const double ratio = geometry::PathLength(r.path) / ReferenceLength(name);
    EXPECT_LT(ratio, 1.02) << name;
    // The goal tolerance (2.5) lets a path end short of the goal point, never by more.
    EXPECT_GT(ratio, 1.0 - 2.5 / ReferenceLength(name) - 1e-3) << name;
  }
}

TEST(ThetaStar, IsShorterAndStraighterThanLatticeAStar) {
  const auto s = Load("P2");
  ThetaStarMethod theta;
  AStarMethod astar;
  const auto t = theta.Solve(s.problem, {}, 1);
  const auto a = astar.Solve(s.problem, {}, 1);
  ASSERT_EQ(t.status, method::Status::kExact);
  ASSERT_EQ(a.status, method::Status::kExact);
  EXPECT_LT(geometry::PathLength(t.path), geometry::PathLength(a.path));
  EXPECT_LT(t.path.size(), a.path.size());
}

TEST(ThetaStar, OnTheScenesOwnLatticeItIsStillCollisionFree) {
  const auto s = Load("P3");
  ThetaStarMethod theta;
  ASSERT_EQ(theta.params().Set("resolution", "1"), "");
  const auto r = theta.Solve(s.problem, {}, 1);
  ASSERT_EQ(r.status, method::Status::kExact);
  EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path));
}

TEST(ThetaStar, ResolutionOutsideOneToSixteenIsRefusedByNameAndKeepsTheDefault) {
  ThetaStarMethod theta;
  EXPECT_NE(theta.params().Set("resolution", "17").find("resolution"), std::string::npos);
  EXPECT_EQ(theta.params().Values().at("resolution"), "2");
  ThetaStarOptions options;
  options.resolution = 0;
  EXPECT_NE(options.Validate().find("resolution"), std::string::npos);
}

TEST(ThetaStar, EnclosedGoalIsInfeasibleWithNoPath) {
  const auto s = testing::LoadEnclosed();
  ThetaStarMethod theta;
  const auto r = theta.Solve(s.problem, method::Budget{10.0}, 1);  // room to exhaust the lattice
  EXPECT_EQ(r.status, method::Status::kInfeasible);
  EXPECT_TRUE(r.path.empty());
}

}  // namespace
}  // namespace planbench::planners
