#include "learners/env/lattice_mdp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_world.h"

namespace planbench::learners {
namespace {

using planbench::testing::SmallProblem;
constexpr double kEps = 1e-9;

// Only the term under test: no base reward, no costs.
LatticeMdpOptions Bare(int actions = 4, int step = 1, int headings = 1) {
  LatticeMdpOptions o;
  o.actions = actions;
  o.step = step;
  o.headings = headings;
  o.reward.base = BaseReward::kSparse;
  o.reward.progress_gain = 0;
  o.reward.collision_penalty = 0;
  o.reward.distance_cost = 0;
  o.reward.step_cost = 0;
  o.reward.goal_reward = 0;
  return o;
}

int CellOf(const LatticeMdp& mdp, int i, int j) { return mdp.lattice().Cell(i, j); }

TEST(LatticeMdp, FourCompassActionsMoveOneUnitAndCollideAtTheBounds) {
  const auto problem = SmallProblem();
  const LatticeMdp mdp(problem, Bare());
  const int s = mdp.start_state();
  ASSERT_EQ(s, CellOf(mdp, 1, 1));
  EXPECT_EQ(mdp.num_states(), 100);
  EXPECT_EQ(mdp.num_valid_states(), 81 - 9);  // i, j in 1..9 minus the 3 x 3 box
  // 0 = E, 1 = N, 2 = W, 3 = S.
  EXPECT_EQ(mdp.Step(s, 0).next, CellOf(mdp, 2, 1));
  EXPECT_EQ(mdp.Step(s, 0).outcome, LatticeMdp::kMoved);
  EXPECT_EQ(mdp.Step(s, 1).next, CellOf(mdp, 1, 2));
  EXPECT_EQ(mdp.Step(s, 2).outcome, LatticeMdp::kCollision);
  EXPECT_EQ(mdp.Step(s, 2).next, -1);
  EXPECT_EQ(mdp.Step(s, 3).outcome, LatticeMdp::kCollision);
}

TEST(LatticeMdp, AMoveIntoTheBoxCollides) {
  const auto problem = SmallProblem();
  const LatticeMdp mdp(problem, Bare());
  EXPECT_EQ(mdp.Step(CellOf(mdp, 3, 5), 0).outcome, LatticeMdp::kCollision);  // E into (4, 5)
  EXPECT_EQ(mdp.Step(CellOf(mdp, 3, 5), 1).next, CellOf(mdp, 3, 6));          // N along its side
}

TEST(LatticeMdp, StepThreeJumpsAndStopsInTheGoal) {
  const auto problem = SmallProblem();
  const LatticeMdp mdp(problem, Bare(4, 3));
  EXPECT_EQ(mdp.Step(mdp.start_state(), 1).next, CellOf(mdp, 1, 4));
  // From (1, 7) north passes (1, 8) and stops in the goal (1, 9) after two units.
  const auto& t = mdp.Step(CellOf(mdp, 1, 7), 1);
  EXPECT_EQ(t.outcome, LatticeMdp::kGoal);
  EXPECT_EQ(t.next, CellOf(mdp, 1, 9));
  // From (2, 3) east would cross the box at (4..6, 3)? No: j = 3 is clear; (5, 3) lands.
  EXPECT_EQ(mdp.Step(CellOf(mdp, 2, 3), 0).next, CellOf(mdp, 5, 3));
  // From (2, 5) east runs into the box: the whole move fails.
  EXPECT_EQ(mdp.Step(CellOf(mdp, 2, 5), 0).outcome, LatticeMdp::kCollision);
  EXPECT_TRUE(mdp.GoalReachable());
}

TEST(LatticeMdp, EightActionsIncludeTheDiagonals) {
  const auto problem = SmallProblem();
  const LatticeMdp mdp(problem, Bare(8));
  EXPECT_EQ(mdp.Step(mdp.start_state(), 1).next, CellOf(mdp, 2, 2));          // NE
  EXPECT_EQ(mdp.Step(mdp.start_state(), 7).outcome, LatticeMdp::kCollision);  // SE
  EXPECT_EQ(mdp.ShortestMoves(), 8);
}

TEST(LatticeMdp, HeadingsMakeTheActionsRelative) {
  const auto problem = SmallProblem(0.0);  // facing east: heading 0
  const LatticeMdp mdp(problem, Bare(4, 1, 8));
  const int s = mdp.start_state();
  ASSERT_EQ(mdp.Cell(s), CellOf(mdp, 1, 1));
  ASSERT_EQ(mdp.Heading(s), 0);
  EXPECT_EQ(mdp.num_states(), 800);
  // forward, left 45, right 45, reverse.
  EXPECT_EQ(mdp.Step(s, 0).next, mdp.State(CellOf(mdp, 2, 1), 0));
  EXPECT_EQ(mdp.Step(s, 1).next, mdp.State(CellOf(mdp, 2, 2), 1));
  EXPECT_EQ(mdp.Step(s, 2).outcome, LatticeMdp::kCollision);  // SE leaves the bounds
  EXPECT_EQ(mdp.Step(s, 3).outcome, LatticeMdp::kCollision);  // reverse: W leaves the bounds
  // Facing north at (1, 2), reverse goes south and keeps the new heading.
  const int north = mdp.State(CellOf(mdp, 1, 2), 2);
  EXPECT_EQ(mdp.Step(north, 3).next, mdp.State(CellOf(mdp, 1, 1), 6));
  EXPECT_NEAR(mdp.StatePose(north).theta, geometry::kPi / 2, kEps);
}

TEST(LatticeMdp, EightRelativeActionsTurnUpTo135DegreesPlusReverse) {
  const auto problem = SmallProblem(0.0);
  const LatticeMdp mdp(problem, Bare(8, 1, 8));
  const int s = mdp.State(CellOf(mdp, 2, 2), 0);  // facing east in the open
  // forward, +45, -45, +90, -90, +135, -135, reverse.
  const int expected_heading[8] = {0, 1, 7, 2, 6, 3, 5, 4};
  for (int a = 0; a < 8; ++a) {
    EXPECT_EQ(mdp.NextHeading(s, a), expected_heading[a]) << a;
    const int d = expected_heading[a];
    EXPECT_EQ(mdp.Step(s, a).next,
              mdp.State(CellOf(mdp, 2 + maps::Lattice::kDx[d], 2 + maps::Lattice::kDy[d]), d))
        << a;
  }
}

TEST(LatticeMdp, StartHeadingIsTheNearestCompassDirection) {
  const auto problem = SmallProblem(geometry::kPi / 2 - 0.1);
  const LatticeMdp mdp(problem, Bare(4, 1, 8));
  EXPECT_EQ(mdp.Heading(mdp.start_state()), 2);
}

TEST(LatticeMdp, ProgressRewardAndDistanceCostByHand) {
  const auto problem = SmallProblem();
  LatticeMdpOptions o = Bare();
  o.reward.base = BaseReward::kProgress;
  o.reward.progress_gain = 1.0;
  o.reward.distance_cost = 1.0;
  o.reward.collision_penalty = 200.0;
  o.reward.step_cost = 0.5;
  const LatticeMdp mdp(problem, o);
  const int s = mdp.start_state();
  // N: distance to the goal 8 -> 7 lattice units, one unit moved.
  EXPECT_NEAR(mdp.Step(s, 1).reward, -0.5 - 1.0 + 1.0, kEps);
  // E: 8 -> sqrt(65).
  EXPECT_NEAR(mdp.Step(s, 0).reward, -0.5 - 1.0 + (8.0 - std::sqrt(65.0)), kEps);
  // W collides: step cost, the intended unit, the penalty; no progress.
  EXPECT_NEAR(mdp.Step(s, 2).reward, -0.5 - 1.0 - 200.0, kEps);
}

TEST(LatticeMdp, DiagonalUnitsAreTheLongestMove) {
  const auto problem = SmallProblem();
  LatticeMdpOptions o = Bare(8);
  o.reward.base = BaseReward::kProgress;
  o.reward.progress_gain = 1.0;
  o.reward.distance_cost = 1.0;
  const LatticeMdp mdp(problem, o);
  const int s = mdp.start_state();
  const double r2 = std::sqrt(2.0);
  // NE: a whole longest move; progress 8 - sqrt(50) lattice units = (8 - sqrt 50) / sqrt 2 moves.
  EXPECT_NEAR(mdp.Step(s, 1).reward, -1.0 + (8.0 - std::sqrt(50.0)) / r2, kEps);
  // N: 1 / sqrt 2 of a move, and as much progress: free.
  EXPECT_NEAR(mdp.Step(s, 2).reward, 0.0, kEps);
}

TEST(LatticeMdp, AMoveThroughTheGoalIsChargedTheDistanceItMoved) {
  const auto problem = SmallProblem();
  LatticeMdpOptions o = Bare(4, 3);
  o.reward.distance_cost = 3.0;  // one lattice unit costs 1
  o.reward.goal_reward = 10.0;
  const LatticeMdp mdp(problem, o);
  EXPECT_NEAR(mdp.Step(CellOf(mdp, 1, 7), 1).reward, 10.0 - 2.0, kEps);
  EXPECT_NEAR(mdp.Step(CellOf(mdp, 1, 4), 1).reward, -3.0, kEps);
}

TEST(LatticeMdp, DiscreteRewardRanksTheActions) {
  const auto problem = SmallProblem();
  LatticeMdpOptions o = Bare();
  o.reward.base = BaseReward::kDiscrete;
  const LatticeMdp mdp(problem, o);
  const int s = mdp.start_state();
  EXPECT_EQ(mdp.Step(s, 1).reward, 1.0);   // N: the most progress
  EXPECT_EQ(mdp.Step(s, 0).reward, 0.0);   // E: in between
  EXPECT_EQ(mdp.Step(s, 2).reward, -1.0);  // W collides: worst
  EXPECT_EQ(mdp.Step(s, 3).reward, -1.0);  // S collides: worst
  // In the open at (8, 2), N and W both come sqrt(98) -> sqrt(85) closer (tied best), E and S
  // both go sqrt(98) -> sqrt(113) away (tied worst).
  const int open = CellOf(mdp, 8, 2);
  EXPECT_EQ(mdp.Step(open, 1).reward, 1.0);
  EXPECT_EQ(mdp.Step(open, 2).reward, 1.0);
  EXPECT_EQ(mdp.Step(open, 0).reward, -1.0);
  EXPECT_EQ(mdp.Step(open, 3).reward, -1.0);
}

}  // namespace
}  // namespace planbench::learners
