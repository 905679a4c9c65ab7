#include "learners/common/continuous_log.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <set>
#include <string>

namespace planbench::learners {
namespace {

std::set<std::string> Keys(const std::map<std::string, double>& extra) {
  std::set<std::string> keys;
  for (const auto& [k, v] : extra) keys.insert(k);
  return keys;
}

DriveEpisode Episode(long steps, bool goal, bool collided) {
  DriveEpisode e;
  e.return_ = static_cast<double>(steps);
  e.steps = steps;
  e.reached_goal = goal;
  e.collided = collided;
  return e;
}

const method::Clock::time_point kNoDeadline = method::Clock::now() + std::chrono::hours(1);

// The keys ddpg's Solve filled before the log was shared, less its agent's own (env_steps,
// gradient_steps, final_noise_sigma, recent_critic_loss).
TEST(ContinuousTrainingLog, FillsASolvesCurveCountersAndKeys) {
  TrajectoryConvergenceOptions rule;
  rule.window = 2;
  rule.eval_interval = 2;
  ContinuousTrainingLog log(rule, /*max_episodes=*/100, kNoDeadline);
  EXPECT_FALSE(log.Record(Episode(10, false, true), 0.1));
  EXPECT_TRUE(log.Record(Episode(8, true, false), 0.2));
  EXPECT_FALSE(log.Evaluate(true, 50.0));
  EXPECT_FALSE(log.Record(Episode(7, true, false), 0.3));  // carries the evaluation's length
  EXPECT_TRUE(log.Record(Episode(6, true, false), 0.4));
  EXPECT_TRUE(log.Evaluate(true, 50.1));
  EXPECT_TRUE(log.Done());
  method::MethodResult r;
  log.Finish(&r);
  EXPECT_EQ(Keys(r.extra), (std::set<std::string>{"collision_episodes", "episodes", "evaluations",
                                                  "first_goal_episode", "goal_episodes",
                                                  "longest_stable_run", "train_s"}));
  EXPECT_EQ(r.extra["episodes"], 4);
  EXPECT_EQ(r.extra["goal_episodes"], 3);
  EXPECT_EQ(r.extra["collision_episodes"], 1);
  EXPECT_EQ(r.extra["evaluations"], 2);
  EXPECT_EQ(r.extra["first_goal_episode"], 2);
  ASSERT_EQ(r.learning_curve.size(), 4u);
  EXPECT_FALSE(r.learning_curve[0].greedy_length);
  EXPECT_EQ(r.learning_curve[1].greedy_length, 50.0);
  EXPECT_EQ(r.learning_curve[2].greedy_length, 50.0);
  EXPECT_EQ(r.learning_curve[3].greedy_length, 50.1);
  EXPECT_EQ(r.learning_curve[3].steps, 6);
  EXPECT_EQ(r.convergence_episodes, 2);
  EXPECT_EQ(r.convergence_time_s, 0.2);
  EXPECT_FALSE(r.note.empty());
}

TEST(ContinuousTrainingLog, StopsAtTheEpisodeBudgetAndTheDeadline) {
  ContinuousTrainingLog log({}, /*max_episodes=*/2, kNoDeadline);
  log.Record(Episode(1, false, false), 0.0);
  EXPECT_FALSE(log.Done());
  log.Record(Episode(1, false, false), 0.0);
  EXPECT_TRUE(log.Done());
  const ContinuousTrainingLog late({}, 100, method::Clock::now());
  EXPECT_TRUE(late.Done());
}

TEST(ContinuousTrainingLog, FillsATrainsKeysAndCanKeepNoCurve) {
  ContinuousTrainingLog log({}, 100, kNoDeadline);
  log.Record(Episode(3, true, false), 0.1);
  method::TrainingResult t;
  log.Finish(&t);
  EXPECT_EQ(t.episodes, 1);
  EXPECT_EQ(t.learning_curve.size(), 1u);
  EXPECT_EQ(Keys(t.extra), (std::set<std::string>{"collision_episodes", "goal_episodes"}));

  ContinuousTrainingLog quiet({}, 100, kNoDeadline, /*record_curve=*/false);
  quiet.Record(Episode(3, true, false), 0.1);
  method::MethodResult r;
  quiet.Finish(&r);
  EXPECT_TRUE(r.learning_curve.empty());
  EXPECT_EQ(r.extra["episodes"], 1);
}

}  // namespace
}  // namespace planbench::learners
