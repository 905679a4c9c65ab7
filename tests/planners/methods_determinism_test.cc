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
    } else {
      EXPECT_NE(first.value("status", ""), "timeout") << info.name << " ended by the clock";
    }
  }
}

}  // namespace
}  // namespace planbench::planners
