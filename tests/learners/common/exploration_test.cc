#include "learners/common/exploration.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numeric>

namespace planbench::learners {
namespace {

TEST(Boltzmann, ProbabilitiesSumToOneAndFollowEq22) {
  const double q[3] = {0.0, std::log(2.0), std::log(4.0)};
  double p[3];
  BoltzmannProbabilities(q, 3, 1.0, p);
  EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-12);
  EXPECT_NEAR(p[0], 1.0 / 7, 1e-12);
  EXPECT_NEAR(p[1], 2.0 / 7, 1e-12);
  EXPECT_NEAR(p[2], 4.0 / 7, 1e-12);
  // Temperature 2 halves the exponents: weights 1, sqrt 2, 2.
  BoltzmannProbabilities(q, 3, 2.0, p);
  const double z = 1 + std::sqrt(2.0) + 2;
  EXPECT_NEAR(p[1], std::sqrt(2.0) / z, 1e-12);
}

TEST(Boltzmann, ZeroTemperatureIsGreedyWithTiesShared) {
  const double q[4] = {1.0, 3.0, 3.0, -5.0};
  double p[4];
  BoltzmannProbabilities(q, 4, 0.0, p);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[1], 0.5);
  EXPECT_EQ(p[2], 0.5);
  EXPECT_EQ(p[3], 0.0);
  BoltzmannProbabilities(q, 4, 1e-6, p);  // the limit, approached
  EXPECT_NEAR(p[1], 0.5, 1e-12);
  EXPECT_NEAR(p[0], 0.0, 1e-12);
}

TEST(Boltzmann, HighTemperatureIsUniform) {
  const double q[4] = {1.0, 3.0, 3.0, -5.0};
  double p[4];
  BoltzmannProbabilities(q, 4, 1e9, p);
  for (double v : p) EXPECT_NEAR(v, 0.25, 1e-8);
}

TEST(Boltzmann, LargeValuesDoNotOverflow) {
  const double q[2] = {1e6, 1e6 - 1.0};
  double p[2];
  BoltzmannProbabilities(q, 2, 1.0, p);
  EXPECT_NEAR(p[0], 1.0 / (1.0 + std::exp(-1.0)), 1e-12);
  EXPECT_TRUE(std::isfinite(p[1]));
}

TEST(Boltzmann, SampledFrequenciesMatchTheProbabilities) {
  Rng rng(7);
  const double q[3] = {0.0, std::log(2.0), std::log(4.0)};
  std::array<int, 3> count{};
  const int n = 70000;
  for (int i = 0; i < n; ++i) ++count[BoltzmannAction(q, 3, 1.0, rng)];
  EXPECT_NEAR(count[0] / double(n), 1.0 / 7, 0.01);
  EXPECT_NEAR(count[2] / double(n), 4.0 / 7, 0.01);
}

TEST(EpsilonGreedy, ZeroEpsilonIsGreedyAndOneIsUniform) {
  Rng rng(3);
  const double q[4] = {0.0, 2.0, 1.0, -1.0};
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(EpsilonGreedyAction(q, 4, 0.0, rng), 1);
  std::array<int, 4> count{};
  for (int i = 0; i < 40000; ++i) ++count[EpsilonGreedyAction(q, 4, 1.0, rng)];
  for (int c : count) EXPECT_NEAR(c / 40000.0, 0.25, 0.015);
}

TEST(ArgMax, GreedyRolloutsBreakTiesByLowestIndexTrainingAtRandom) {
  const double q[4] = {0.0, 5.0, 5.0, 5.0};
  EXPECT_EQ(ArgMax(q, 4), 1);
  Rng rng(11);
  std::array<int, 4> count{};
  for (int i = 0; i < 30000; ++i) ++count[ArgMaxRandomTies(q, 4, rng)];
  EXPECT_EQ(count[0], 0);
  for (int a = 1; a < 4; ++a) EXPECT_NEAR(count[a] / 30000.0, 1.0 / 3, 0.015);
}

TEST(Schedule, ShapesHitTheirEndPoints) {
  Schedule linear{Schedule::Shape::kLinear, 1.0, 0.1, 10.0};
  EXPECT_DOUBLE_EQ(linear.At(0), 1.0);
  EXPECT_DOUBLE_EQ(linear.At(5), 0.55);
  EXPECT_DOUBLE_EQ(linear.At(10), 0.1);
  EXPECT_DOUBLE_EQ(linear.At(1000), 0.1);
  Schedule exponential{Schedule::Shape::kExponential, 1.0, 0.0, 20.0};
  EXPECT_DOUBLE_EQ(exponential.At(0), 1.0);
  EXPECT_NEAR(exponential.At(20), std::exp(-1.0), 1e-12);
  EXPECT_LT(exponential.At(200), 1e-4);
  Schedule constant{Schedule::Shape::kConstant, 0.3, 0.0, 1.0};
  EXPECT_EQ(constant.At(99), 0.3);
  EXPECT_NE(Schedule({Schedule::Shape::kLinear, 1, 0, 0}).Validate(), "");
}

TEST(ExplorationPolicy, FollowsItsScheduleEpisodeByEpisode) {
  ExplorationOptions o;
  o.kind = ExplorationOptions::Kind::kBoltzmann;
  o.temperature = {Schedule::Shape::kLinear, 2.0, 0.0, 4.0};
  ExplorationPolicy policy(o);
  EXPECT_EQ(policy.value(), 2.0);
  policy.BeginEpisode(2);
  EXPECT_EQ(policy.value(), 1.0);
  policy.BeginEpisode(9);
  EXPECT_EQ(policy.value(), 0.0);
  Rng rng(1);
  const double q[3] = {0.0, 1.0, 0.5};
  EXPECT_EQ(policy.Select(q, 3, rng), 1);  // temperature 0: greedy
  ExplorationOptions bad;
  bad.epsilon.start = 1.5;
  EXPECT_NE(bad.Validate(), "");
}

}  // namespace
}  // namespace planbench::learners
