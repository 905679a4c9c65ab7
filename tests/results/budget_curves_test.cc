#include "results/budget_curves.h"

#include <gtest/gtest.h>

#include <cmath>

namespace planbench::results {
namespace {

results::Run Base(const std::string& label, uint64_t seed, double planning_s,
                  std::optional<double> length) {
  results::Run r;
  r.method = label;
  r.label = label;
  r.scene = "S";
  r.seed = seed;
  r.solved = length.has_value();
  r.reaches_goal = length.has_value();
  if (length) r.path_valid = true;
  r.metrics["planning_time_s"] = planning_s;
  r.metrics["path_length"] = length;
  return r;
}

TEST(BudgetCurves, AnAnytimePlannerHoldsItsBestProgressCostBeforeItReturns) {
  results::Run r = Base("rrt-star", 1, 1.0, 90.0);
  r.progress = {{0.01, 120.0, std::nullopt}, {0.1, 100.0, std::nullopt}, {0.5, 95.0, std::nullopt}};
  EXPECT_FALSE(BestLengthAt(r, 0.005).has_value());
  EXPECT_DOUBLE_EQ(*BestLengthAt(r, 0.05), 120.0);
  EXPECT_DOUBLE_EQ(*BestLengthAt(r, 0.7), 95.0);
  EXPECT_DOUBLE_EQ(*BestLengthAt(r, 1.0), 90.0);  // the returned (simplified) path
}

TEST(BudgetCurves, AOneShotPlannerHasItsPathFromItsPlanningTimeOn) {
  const results::Run r = Base("astar", 1, 0.02, 80.0);
  EXPECT_FALSE(BestLengthAt(r, 0.019).has_value());
  EXPECT_DOUBLE_EQ(*BestLengthAt(r, 0.02), 80.0);
  EXPECT_FALSE(BestLengthAt(Base("rrt", 1, 0.02, std::nullopt), 5.0).has_value());
}

TEST(BudgetCurves, ALearnerHoldsItsGreedyPathEpisodeByEpisode) {
  results::Run r = Base("q", 1, 1.0, 70.0);
  r.learning_curve = {{1, 0.1, -5, 10, false, std::nullopt, std::nullopt},
                      {2, 0.2, -5, 10, true, 90.0, std::nullopt},
                      {3, 0.3, -5, 10, false, std::nullopt, std::nullopt},
                      {4, 0.4, -5, 10, true, 70.0, std::nullopt}};
  EXPECT_FALSE(BestLengthAt(r, 0.15).has_value());
  EXPECT_DOUBLE_EQ(*BestLengthAt(r, 0.25), 90.0);
  EXPECT_FALSE(BestLengthAt(r, 0.35).has_value()) << "the greedy policy lost the goal again";
  EXPECT_DOUBLE_EQ(*BestLengthAt(r, 0.5), 70.0);
}

TEST(BudgetCurves, TheGridRunsFromOneMillisecondToTheBudgetOnALogAxis) {
  const auto t = BudgetTimes(1.0, {});
  ASSERT_EQ(t.size(), 31u);
  EXPECT_DOUBLE_EQ(t.front(), 1e-3);
  EXPECT_DOUBLE_EQ(t.back(), 1.0);
  EXPECT_NEAR(t[10], 1e-2, 1e-12);
}

TEST(BudgetCurves, TheMedianWaitsForMoreThanHalfTheRunsAndTheReadOffNamesTheFirstFamily) {
  ExperimentInfo info;
  info.scenes.resize(1);
  info.scenes[0].name = "S";
  ConfigInfo grid;
  grid.label = grid.method = "astar";
  grid.family = "grid";
  grid.budget.time_limit_s = 1.0;
  ConfigInfo sampling;
  sampling.label = sampling.method = "rrt";
  sampling.family = "sampling";
  sampling.budget.time_limit_s = 1.0;
  info.configs = {grid, sampling};
  std::vector<results::Run> runs;
  for (uint64_t s = 1; s <= 4; ++s) runs.push_back(Base("astar", s, 0.005, 104.0));
  // rrt: shorter paths, but one of four runs never solves and the rest take 0.1 s.
  for (uint64_t s = 1; s <= 3; ++s) runs.push_back(Base("rrt", s, 0.1, 100.0));
  runs.push_back(Base("rrt", 4, 1.0, std::nullopt));
  const auto curves = BudgetCurves(info, runs, {});
  ASSERT_EQ(curves.size(), 2u);
  const auto& rrt = curves[1];
  for (const auto& p : rrt.points) {
    if (p.time_s < 0.1) {
      EXPECT_EQ(p.with_path, 0);
      EXPECT_TRUE(std::isnan(p.median_length));
    } else {
      EXPECT_EQ(p.with_path, 3);
      EXPECT_DOUBLE_EQ(p.success_rate, 0.75);
      EXPECT_DOUBLE_EQ(p.median_length, 100.0);
    }
  }
  const auto readoff = ReadOffFamilies(curves, {});
  ASSERT_EQ(readoff.size(), 2u);
  EXPECT_EQ(readoff[0].family, "grid");
  EXPECT_DOUBLE_EQ(readoff[0].best_length, 100.0);
  ASSERT_TRUE(readoff[0].earliest_s.has_value()) << "104 is within 5% of 100";
  EXPECT_NEAR(*readoff[0].earliest_s, std::pow(10.0, -2.3), 1e-12);  // first grid time >= 5 ms
  EXPECT_EQ(readoff[1].family, "sampling");
  EXPECT_FALSE(readoff[1].earliest_s.has_value()) << "75% success never reaches 95%";
  EXPECT_DOUBLE_EQ(readoff[1].success_at_budget, 0.75);
  EXPECT_DOUBLE_EQ(readoff[1].median_at_budget, 100.0);
}

TEST(WorkCurves, APlannerHoldsItsBestCostFromTheChecksOfEachSampleAndItsPathFromItsTotal) {
  results::Run r = Base("rrt-star", 1, 1.0, 90.0);
  r.collision_checks = 5000;
  r.progress = {{0.01, 120.0, 300.0}, {0.1, 100.0, 1200.0}, {0.5, 95.0, 4000.0}};
  EXPECT_FALSE(BestLengthAtWork(r, 299).has_value());
  EXPECT_DOUBLE_EQ(*BestLengthAtWork(r, 300), 120.0);
  EXPECT_DOUBLE_EQ(*BestLengthAtWork(r, 4999), 95.0);
  EXPECT_DOUBLE_EQ(*BestLengthAtWork(r, 5000), 90.0);  // the returned path
  r.collision_checks.reset();  // a record from before the checks were counted
  EXPECT_FALSE(BestLengthAtWork(r, 1e9).has_value());
}

TEST(WorkCurves, ALearnerHoldsItsGreedyPathFromTheChecksAtEachEpisodesEnd) {
  results::Run r = Base("q", 1, 1.0, 70.0);
  r.collision_checks = 12000;
  // The lattice's moves checked before the first episode, then no check while it learns.
  r.learning_curve = {{1, 0.1, -5, 10, false, std::nullopt, 11000.0},
                      {2, 0.2, -5, 10, true, 90.0, 11000.0},
                      {3, 0.3, -5, 10, true, 70.0, 11000.0}};
  EXPECT_FALSE(BestLengthAtWork(r, 10999).has_value());
  EXPECT_DOUBLE_EQ(*BestLengthAtWork(r, 11000), 70.0) << "every episode at the same count";
  EXPECT_DOUBLE_EQ(*BestLengthAtWork(r, 12000), 70.0);
}

TEST(WorkCurves, RunOnAGridOfChecksAndLeaveOutConfigurationsWithoutCounts) {
  ExperimentInfo info;
  info.scenes.resize(1);
  info.scenes[0].name = "S";
  ConfigInfo grid;
  grid.label = grid.method = "astar";
  grid.family = "grid";
  grid.budget.time_limit_s = 1.0;
  ConfigInfo sampling = grid;
  sampling.label = sampling.method = "rrt";
  sampling.family = "sampling";
  info.configs = {grid, sampling};
  std::vector<results::Run> runs;
  for (uint64_t s = 1; s <= 4; ++s) {
    runs.push_back(Base("astar", s, 0.005, 104.0));
    runs.back().collision_checks = 2000;
    runs.push_back(Base("rrt", s, 0.1, 100.0));  // no counts
  }
  const auto curves = WorkCurves(info, runs, {});
  ASSERT_EQ(curves.size(), 1u) << "rrt's records have no counts";
  const auto& astar = curves[0];
  EXPECT_TRUE(astar.work);
  ASSERT_GE(astar.points.size(), 2u);
  EXPECT_DOUBLE_EQ(astar.points.front().checks, 10.0);
  EXPECT_EQ(astar.points.front().with_path, 0);
  EXPECT_DOUBLE_EQ(astar.points.back().checks, 2000.0);
  EXPECT_EQ(astar.points.back().with_path, 4);
  const auto readoff = ReadOffFamilies(curves, {});
  ASSERT_EQ(readoff.size(), 1u);
  ASSERT_TRUE(readoff[0].earliest_s.has_value());
  EXPECT_DOUBLE_EQ(*readoff[0].earliest_s, 2000.0) << "on a work curve: the fewest checks";
}

}  // namespace
}  // namespace planbench::results
