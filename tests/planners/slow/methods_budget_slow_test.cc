// Issue 13's budgets: every method in the registry, on MovingAI's Berlin_0_256 (a 256 x 256
// map, where building full lattice tables alone took seconds) with a 0.2 s budget, returns
// within 0.3 s a problem: each method checks its own deadline, the runner's kill is not needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include "bench/registry.h"
#include "geometry/world.h"
#include "maps/movingai.h"
#include "maps/scene.h"

namespace planbench::planners {
namespace {

constexpr double kBudgetS = 0.2;
constexpr double kSlackS = 0.1;  // the stated slack: at most half the budget again

TEST(MethodBudgets, EveryMethodReturnsWithinItsBudgetPlusSlackOnBerlin) {
  std::map<std::string, double> longest_s;  // per method, over the problems: printed
  const std::string map = std::string(PLANBENCH_SHARED_DIR) + "/data/movingai/Berlin_0_256.map";
  for (const int scenario : {100, 500, 900}) {
    maps::LoadOptions options;
    options.scenario_file = map + ".scen";
    options.scenario_index = scenario;
    const maps::Scene scene = maps::LoadMovingAiScene(map, options);
    const auto world = scene.BuildWorld();
    const geometry::Problem problem = scene.MakeProblem(world);
    method::Budget budget;
    budget.time_limit_s = kBudgetS;
    for (const auto& info : bench::AllMethods()) {
      auto method = info.make();
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = method->Solve(problem, budget, 1);
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      longest_s[info.name] = std::max(longest_s[info.name], wall_s);
      EXPECT_LE(wall_s, kBudgetS + kSlackS) << info.name << " on scenario " << scenario << ": "
                                            << method::ToString(r.status) << ", " << r.note;
      EXPECT_LE(r.planning_time_s, kBudgetS + kSlackS) << info.name << " on scenario " << scenario;
    }
  }
  for (const auto& [name, s] : longest_s) std::printf("%-18s longest %.3f s\n", name.c_str(), s);
}

}  // namespace
}  // namespace planbench::planners
