// Issue 13's determinism: every method in the registry, run twice with the same seed, gives the
// same record, timings aside, in the settings where it is deterministic by design (README,
// "Determinism"): anytime planners stopped at their first solution, learners bounded by
// episodes rather than by the clock.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/record.h"
#include "bench/registry.h"
#include "bench/solve.h"
#include "planner_test_util.h"

namespace planbench::planners {
namespace {

// PRM* grows its roadmap on one thread and looks for a solution on another, so where it stops
// depends on the scheduler, first solution or not.
bool NondeterministicByDesign(const std::string& name) { return name == "prm-star"; }

// The record without what the clock decides: every key ending in _s (planning_time_s,
// setup_s, ...), the anytime progress (polled by time) and the learning curve's times.
nlohmann::json WithoutTimings(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& key = it.key();
      if (key == "progress" || key == "memory_mb" ||
          (key.size() > 2 && key.compare(key.size() - 2, 2, "_s") == 0)) {
        continue;
      }
      if (key == "learning_curve") {
        // Rows [episode, time_s, return, steps, reached_goal]: all but the time.
        nlohmann::json rows = nlohmann::json::array();
        for (nlohmann::json row : it.value()) {
          if (row.is_array() && row.size() > 1) row.erase(1);
          rows.push_back(row);
        }
        out[key] = rows;
        continue;
      }
      out[key] = WithoutTimings(it.value());
    }
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : j) out.push_back(WithoutTimings(v));
    return out;
  }
  return j;
}

TEST(MethodDeterminism, EveryMethodGivesTheSameRecordTwiceWithTheSameSeed) {
  const auto s = testing::Load("P1");
  for (const auto& info : bench::AllMethods()) {
    if (NondeterministicByDesign(info.name)) continue;
    std::vector<std::string> settings;
    method::Budget budget;
    // Generous: a deterministic run must end by its own rule, never by the clock.
    budget.time_limit_s = 30.0;
    {
      const auto probe = info.make();
      if (probe->params().Has("stop_on_first_solution")) {
        settings.push_back("stop_on_first_solution=on");
      }
      if (probe->params().Has("pretrain_epochs")) settings.push_back("pretrain_epochs=20");
      // a3c is deterministic by design with one worker only (two interleave by the scheduler).
      if (probe->params().Has("workers")) settings.push_back("workers=1");
      if (probe->capabilities().learns) budget.max_episodes = 15;
    }
    std::string error;
    auto method = bench::MakeMethod(info.name, settings, &error);
    ASSERT_TRUE(method) << error;
    bench::RunSpec spec;
    spec.method = spec.label = info.name;
    spec.scene = "P1";
    spec.seed = 7;
    spec.budget = budget;
    const nlohmann::json first =
        WithoutTimings(bench::SolveAndRecord(*method, s.problem, spec, false));
    const nlohmann::json second =
        WithoutTimings(bench::SolveAndRecord(*method, s.problem, spec, false));
    EXPECT_EQ(first, second) << info.name << ": "
                             << nlohmann::json::diff(first, second).dump().substr(0, 800);
    if (budget.max_episodes < method::Budget().max_episodes) {
      // A learner: its episode budget, not the clock, ended the training.
      EXPECT_EQ(first["extra"].value("episodes", -1.0), budget.max_episodes) << info.name;
    } else if (first.value("stopped_by", "") != "simulated_time") {
      // (dwa's own loop ends a trapped run on its simulated time, the same on any machine.)
      EXPECT_NE(first.value("status", ""), "timeout") << info.name << " ended by the clock";
    }
  }
}

// Issue 22's budget of work: every planner but PRM* (two threads), run on a budget of iterations
// with a short and a long time limit, gives the same record, timings aside, stopped by the
// iterations; the anytime planners run on (stop_on_first_solution off), so the path is what
// those iterations found, not the first solution.
TEST(MethodDeterminism, APlannerOnABudgetOfIterationsGivesTheSamePathWhateverItsTimeLimit) {
  const auto s = testing::Load("P1");
  for (const auto& info : bench::AllMethods()) {
    if (NondeterministicByDesign(info.name) || info.make()->capabilities().learns) continue;
    const bool grid = info.make()->capabilities().grid_search;
    std::string error;
    auto method = bench::MakeMethod(info.name, {}, &error);
    ASSERT_TRUE(method) << error;
    bench::RunSpec spec;
    spec.method = spec.label = info.name;
    spec.scene = "P1";
    spec.seed = 3;
    // Enough for a grid search to finish (P1: a few hundred expansions), and a few thousand
    // iterations of a sampling planner (about 0.1 s of RRT*).
    spec.budget.iterations = grid ? 100000 : 2000;
    std::vector<nlohmann::json> records;
    for (double limit : {20.0, 60.0}) {
      spec.budget.time_limit_s = limit;
      records.push_back(WithoutTimings(bench::SolveAndRecord(*method, s.problem, spec, false)));
    }
    EXPECT_EQ(records[0], records[1])
        << info.name << ": " << nlohmann::json::diff(records[0], records[1]).dump().substr(0, 800);
    EXPECT_EQ(records[0].value("iterations", 0L), spec.budget.iterations) << info.name;
    if (grid) {
      EXPECT_FALSE(records[0].contains("stopped_by")) << info.name << ": it finished its search";
      EXPECT_EQ(records[0].value("status", ""), "exact") << info.name;
    } else if (info.make()->capabilities().anytime) {
      EXPECT_EQ(records[0].value("stopped_by", ""), "iterations") << info.name;
    }
  }
  // A grid search out of expansions says so; so does a planner whose clock ended it first.
  std::string error;
  auto astar = bench::MakeMethod("astar", {}, &error);
  bench::RunSpec spec;
  spec.method = spec.label = "astar";
  spec.scene = "P1";
  spec.budget.iterations = 10;
  const auto short_of_work = bench::SolveAndRecord(*astar, s.problem, spec, false);
  EXPECT_EQ(short_of_work.value("status", ""), "timeout");
  EXPECT_EQ(short_of_work.value("stopped_by", ""), "iterations");
  auto rrt_star = bench::MakeMethod("rrt-star", {}, &error);
  spec.method = spec.label = "rrt-star";
  spec.budget.iterations = 1000000000;
  spec.budget.time_limit_s = 0.05;
  const auto by_clock = bench::SolveAndRecord(*rrt_star, s.problem, spec, false);
  EXPECT_EQ(by_clock.value("stopped_by", ""), "time_limit") << by_clock.dump().substr(0, 400);
}

}  // namespace
}  // namespace planbench::planners
