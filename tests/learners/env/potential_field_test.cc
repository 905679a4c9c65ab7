#include "learners/env/potential_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learners/env/lattice_mdp.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

using planbench::testing::SmallProblem;
constexpr double kEps = 1e-9;
const double kDiagonal = 50.0 * std::sqrt(2.0);

TEST(PotentialField, AttractiveTermIsEq24InDiagonalUnits) {
  const auto problem = SmallProblem();
  PotentialFieldOptions o;
  o.attractive_gain = 2.0;
  o.repulsive_gain = 0.0;
  const PotentialField field(problem, o);
  EXPECT_NEAR(field.Attractive({5, 45}), 0.0, kEps);
  EXPECT_NEAR(field.Attractive({5, 5}), 0.5 * 2.0 * std::pow(40.0 / kDiagonal, 2), kEps);
  EXPECT_EQ(field.Repulsive({15, 25}), 0.0);
}

TEST(PotentialField, RepulsiveTermActsNearObstaclesAndIsClampedInside) {
  const auto problem = SmallProblem();
  PotentialFieldOptions o;
  o.repulsive_gain = 1.0;
  o.repulsive_range = 2.0;
  const PotentialField field(problem, o);
  // (15, 25): 5 from the box, disc radius 2: clearance 3 = 0.6 lattice units.
  EXPECT_NEAR(field.Repulsive({15, 25}), 0.5 * std::pow(1 / 0.6 - 1 / 2.0, 2), 1e-6);
  // (5, 25): the box is 15 away (clearance 2.6 lattice units): out of range.
  EXPECT_EQ(field.Repulsive({5, 25}), 0.0);
  // Inside the box, or across the bounds: the clamp at rho = 0.25.
  const double clamp = 0.5 * std::pow(1 / 0.25 - 1 / 2.0, 2);
  EXPECT_NEAR(field.Repulsive({25, 25}), clamp, kEps);
  EXPECT_NEAR(field.Repulsive({0, 25}), clamp, kEps);
  // Touching the bounds is a valid pose (the start and goal of the paper lie there): no clamp.
  EXPECT_EQ(field.Repulsive({2, 45}), 0.0);
}

LatticeMdpOptions FieldOnly(FieldUse use) {
  LatticeMdpOptions o;
  o.reward.base = BaseReward::kSparse;
  o.reward.collision_penalty = o.reward.distance_cost = o.reward.step_cost = 0;
  o.field.repulsive_gain = 0.0;
  o.field_use = use;
  o.field_reward_gain = -2.0;
  o.shaping_gain = 3.0;
  o.init_gain = 4.0;
  o.discount = 0.9;
  return o;
}

double Uatt(double x, double y) {
  return 0.5 * (std::pow(x - 5, 2) + std::pow(y - 45, 2)) / (kDiagonal * kDiagonal);
}

TEST(LatticeMdpField, LiteralRewardTermIsJTimesUAfterTheMove) {
  const auto problem = SmallProblem();
  const LatticeMdp mdp(problem, FieldOnly({true, false, false}));
  const int s = mdp.start_state();
  EXPECT_NEAR(mdp.Step(s, 1).reward, -2.0 * Uatt(5, 10), kEps);  // N to (5, 10)
  EXPECT_NEAR(mdp.Step(s, 2).reward, -2.0 * Uatt(5, 5), kEps);   // W collides: stays at (5, 5)
}

TEST(LatticeMdpField, ShapingIsGammaPhiNextMinusPhiWithZeroAtTerminals) {
  const auto problem = SmallProblem();
  const LatticeMdp mdp(problem, FieldOnly({false, true, false}));
  const int s = mdp.start_state();
  const double phi_s = -3.0 * Uatt(5, 5);
  EXPECT_NEAR(mdp.Step(s, 1).reward, 0.9 * (-3.0 * Uatt(5, 10)) - phi_s, kEps);
  EXPECT_NEAR(mdp.Step(s, 2).reward, -phi_s, kEps);  // collision: terminal, Phi = 0
  const int below_goal = mdp.lattice().Cell(1, 8);
  EXPECT_NEAR(mdp.Step(below_goal, 1).reward, 3.0 * Uatt(5, 40), kEps);  // goal: terminal
}

TEST(LatticeMdpField, InitialQIsMinusGainTimesUAtTheIntendedLanding) {
  const auto problem = SmallProblem();
  LatticeMdpOptions o = FieldOnly({false, false, true});
  o.q_init = 1.0;
  const LatticeMdp mdp(problem, o);
  const auto q = mdp.InitialQ();
  const int s = mdp.start_state();
  EXPECT_NEAR(q[s * 4 + 1], 1.0 - 4.0 * Uatt(5, 10), kEps);
  EXPECT_NEAR(q[s * 4 + 2], 1.0 - 4.0 * Uatt(0, 5), kEps);  // intended even though it collides
  // Without the init use, every value is q_init.
  o.field_use = {};
  const auto flat = LatticeMdp(problem, o).InitialQ();
  for (double v : flat) EXPECT_EQ(v, 1.0);
}

TEST(LatticeMdpField, RepulsionMakesTheInitialValueOfACollidingMoveLow) {
  const auto problem = SmallProblem();
  LatticeMdpOptions o = FieldOnly({false, false, true});
  o.field.repulsive_gain = 1.0;
  const LatticeMdp mdp(problem, o);
  const auto q = mdp.InitialQ();
  const int beside_box = mdp.lattice().Cell(3, 5);
  const double into_box = q[beside_box * 4 + 0], along_box = q[beside_box * 4 + 1];
  EXPECT_LT(into_box, along_box - 10.0);
}

}  // namespace
}  // namespace planbench::learners
