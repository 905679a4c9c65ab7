#include "learners/common/convergence.h"

#include <gtest/gtest.h>

namespace planbench::learners {
namespace {

const std::vector<int64_t> kPathA = {1, 2, 3};
const std::vector<int64_t> kPathB = {1, 4, 3};

TEST(Convergence, KEqualGoalReachingRolloutsConvergeAtTheFirstOfThem) {
  ConvergenceMonitor m({3});
  EXPECT_FALSE(m.Observe(1, 0.1, false, {}));
  EXPECT_FALSE(m.Observe(2, 0.2, true, kPathA));
  EXPECT_FALSE(m.Observe(3, 0.3, true, kPathA));
  EXPECT_FALSE(m.converged());
  EXPECT_TRUE(m.Observe(4, 0.4, true, kPathA));
  EXPECT_EQ(m.convergence_episode(), 2);
  EXPECT_DOUBLE_EQ(*m.convergence_time_s(), 0.2);
  EXPECT_EQ(*m.first_goal_episode(), 2);
  EXPECT_NE(m.Summary().find("converged at episode 2"), std::string::npos);
}

TEST(Convergence, AChangedPathRestartsTheRun) {
  ConvergenceMonitor m({3});
  m.Observe(1, 0.1, true, kPathA);
  m.Observe(2, 0.2, true, kPathA);
  m.Observe(3, 0.3, true, kPathB);  // a new path: run of 1 starting here
  EXPECT_EQ(m.current_run(), 1);
  m.Observe(4, 0.4, true, kPathB);
  EXPECT_TRUE(m.Observe(5, 0.5, true, kPathB));
  EXPECT_EQ(m.convergence_episode(), 3);
  EXPECT_EQ(m.longest_run(), 3);
}

TEST(Convergence, AFailedRolloutRestartsTheRunEvenOnTheSamePath) {
  ConvergenceMonitor m({2});
  m.Observe(1, 0.1, true, kPathA);
  m.Observe(2, 0.2, false, kPathA);
  EXPECT_EQ(m.current_run(), 0);
  EXPECT_FALSE(m.converged());
  m.Observe(3, 0.3, true, kPathA);
  EXPECT_TRUE(m.Observe(4, 0.4, true, kPathA));
  EXPECT_EQ(m.convergence_episode(), 3);
}

TEST(Convergence, NotConvergedReportsHowFarItGot) {
  ConvergenceMonitor m({20});
  EXPECT_FALSE(m.convergence_episode().has_value());
  m.Observe(1, 0.1, false, {});
  EXPECT_NE(m.Summary().find("never reached the goal"), std::string::npos);
  for (long e = 2; e <= 6; ++e) m.Observe(e, 0.1 * e, true, kPathA);
  EXPECT_FALSE(m.converged());
  EXPECT_EQ(m.longest_run(), 5);
  const std::string s = m.Summary();
  EXPECT_NE(s.find("not converged after 6 episodes"), std::string::npos) << s;
  EXPECT_NE(s.find("first reached the goal at episode 2"), std::string::npos) << s;
}

TEST(Convergence, OnceConvergedItStaysConverged) {
  ConvergenceMonitor m({1});
  EXPECT_TRUE(m.Observe(1, 0.1, true, kPathA));
  EXPECT_TRUE(m.Observe(2, 0.2, false, {}));
  EXPECT_EQ(m.convergence_episode(), 1);
  EXPECT_NE(ConvergenceOptions{0}.Validate(), "");
}

}  // namespace
}  // namespace planbench::learners
