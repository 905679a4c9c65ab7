#include "learners/env/lattice_features.h"

#include <gtest/gtest.h>

#include "geometry/world.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

LatticeMdpOptions Mdp(int headings, int step = 1) {
  LatticeMdpOptions o;
  o.headings = headings;
  o.step = step;
  return o;
}

int Row(const LatticeFeatures& f, const std::string& name) {
  for (size_t i = 0; i < f.names().size(); ++i) {
    if (f.names()[i] == name) return static_cast<int>(i);
  }
  return -1;
}

TEST(LatticeFeatures, HaveTheDocumentedRows) {
  const auto problem = testing::SmallProblem();
  const LatticeMdp flat(problem, Mdp(1)), headed(problem, Mdp(8));
  EXPECT_EQ(LatticeFeatures(problem, flat, {}).size(), 11);
  EXPECT_EQ(LatticeFeatures(problem, headed, {}).size(), 19);
  FeatureOptions only_position;
  only_position.heading = only_position.rays = only_position.clearance = false;
  EXPECT_EQ(LatticeFeatures(problem, headed, only_position).size(), 2);
  FeatureOptions none = only_position;
  none.position = false;
  EXPECT_NE(none.Validate(), "");
}

TEST(LatticeFeatures, PositionIsScaledToPlusMinusOne) {
  const auto problem = testing::SmallProblem();
  const LatticeMdp mdp(problem, Mdp(1));
  const LatticeFeatures f(problem, mdp, {});
  const int s = mdp.start_state();  // (5, 5) in 50 x 50 bounds
  EXPECT_FLOAT_EQ(f.Of(s)(Row(f, "x")), -0.8f);
  EXPECT_FLOAT_EQ(f.Of(s)(Row(f, "y")), -0.8f);
}

// The small world's box covers lattice points 4..6; from (15, 25), i.e. (3, 5), the ray east
// is blocked at once, the ray north runs 3 moves free (to (3, 8)), the ray west ends at i = 1
// after 2 moves (i = 0 is off the valid lattice); ray_length 3.
TEST(LatticeFeatures, RaysCountFreeMovesAlongTheCompass) {
  const auto problem = testing::SmallProblem();
  const LatticeMdp mdp(problem, Mdp(1));
  const LatticeFeatures f(problem, mdp, {});
  const int s = mdp.State(mdp.lattice().Cell(3, 5), 0);
  ASSERT_TRUE(mdp.IsValid(s));
  EXPECT_FLOAT_EQ(f.Of(s)(Row(f, "ray0")), 0.0f);         // east: the box
  EXPECT_FLOAT_EQ(f.Of(s)(Row(f, "ray2")), 1.0f);         // north: 3 of 3
  EXPECT_FLOAT_EQ(f.Of(s)(Row(f, "ray4")), 2.0f / 3.0f);  // west: 2 of 3
  const float clearance = f.Of(s)(Row(f, "clearance"));
  EXPECT_GT(clearance, 0.0f);
  EXPECT_LT(clearance, 1.0f);
}

TEST(LatticeFeatures, WithHeadingsRaysTurnWithTheRobotAndTheHeadingIsOneHot) {
  const auto problem = testing::SmallProblem();
  const LatticeMdp mdp(problem, Mdp(8));
  const LatticeFeatures f(problem, mdp, {});
  const int cell = mdp.lattice().Cell(3, 5);
  const int facing_north = mdp.State(cell, 2), facing_east = mdp.State(cell, 0);
  EXPECT_FLOAT_EQ(f.Of(facing_north)(Row(f, "ray0")), 1.0f);  // forward = north: free
  EXPECT_FLOAT_EQ(f.Of(facing_east)(Row(f, "ray0")), 0.0f);   // forward = east: the box
  EXPECT_FLOAT_EQ(f.Of(facing_north)(Row(f, "ray6")), 0.0f);  // right of north = east
  for (int h = 0; h < 8; ++h) {
    EXPECT_FLOAT_EQ(f.Of(facing_north)(Row(f, "heading" + std::to_string(h))), h == 2 ? 1 : 0);
  }
}

TEST(LatticeFeatures, TheGoalEndsARayAsOpen) {
  const auto problem = testing::SmallProblem();
  const LatticeMdp mdp(problem, Mdp(1));
  const LatticeFeatures f(problem, mdp, {});
  const int below_goal = mdp.State(mdp.lattice().Cell(1, 8), 0);  // goal at (1, 9)
  EXPECT_FLOAT_EQ(f.Of(below_goal)(Row(f, "ray2")), 1.0f);
}

// What Validate checks before a run: the heading one-hot exists only with 8 headings, so it
// alone gives a network without headings no input.
TEST(FeatureNames, FollowTheOptionsAndTheHeadings) {
  FeatureOptions o;
  EXPECT_EQ(FeatureNames(o, 8).size(), 19u);
  EXPECT_EQ(FeatureNames(o, 1).size(), 11u);
  o.position = o.rays = o.clearance = false;
  EXPECT_EQ(FeatureNames(o, 8).front(), "heading0");
  EXPECT_TRUE(FeatureNames(o, 1).empty());
}

}  // namespace
}  // namespace planbench::learners
