// Issue 13's wrong answer: a grid method proves only that its own grid has no path, so it must
// search a grid that contains the scene's lattice points and say "no path at this resolution".
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/registry.h"
#include "method/method.h"
#include "planner_test_util.h"

namespace planbench::planners {
namespace {

using testing::ExactlyCollisionFree;

// A wall across the world with a gap 10.2 wide for a disc of diameter 10, centred on the scene
// lattice's column x = 100: only centres within 0.1 of that line pass, so a grid offset from the
// scene lattice (Theta*'s cell centres at 98.75 and 101.25) has no point in the gap.
constexpr const char* kGapScene = R"(format: planbench-scene/1
name: gap
bounds: {width: 200, height: 200}
robot: {radius: 5, wheel_base: 8, max_wheel_speed: 10}
start: {x: 100, y: 20, theta: 0}
goal: {x: 100, y: 180, tolerance: 2.5}
lattice: {spacing: 5}
obstacles:
  - box: [0, 95, 94.9, 105]
  - box: [105.1, 95, 200, 105]
)";

testing::LoadedScene LoadGap() {
  testing::LoadedScene s;
  s.scene = maps::ParseScene(kGapScene, "gap.yaml");
  s.world = s.scene.BuildWorld();
  s.problem = s.scene.MakeProblem(s.world);
  return s;
}

struct GridCase {
  std::string method;
  std::vector<std::string> settings;
};

// The grid searches in every setting that changes their grid.
std::vector<GridCase> GridSearches() {
  return {{"astar", {}},
          {"astar", {"neighbours=4"}},
          {"theta-star", {}},
          {"theta-star", {"resolution=1"}},
          {"theta-star", {"resolution=3"}},
          {"theta-star", {"resolution=4"}}};
}

std::string Describe(const GridCase& c) {
  std::string d = c.method;
  for (const auto& s : c.settings) d += " " + s;
  return d;
}

TEST(GridGap, EveryGridSearchPassesAGapAlignedWithTheSceneLattice) {
  const auto s = LoadGap();
  for (const GridCase& c : GridSearches()) {
    std::string error;
    auto method = bench::MakeMethod(c.method, c.settings, &error);
    ASSERT_TRUE(method) << error;
    const auto r = method->Solve(s.problem, {}, 1);
    EXPECT_EQ(r.status, method::Status::kExact) << Describe(c) << ": " << r.note;
    EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path)) << Describe(c);
  }
}

TEST(GridGap, AnUnreachableGoalIsNoPathAtThisResolutionNotAProof) {
  const auto s = testing::LoadEnclosed();
  for (const GridCase& c : GridSearches()) {
    std::string error;
    auto method = bench::MakeMethod(c.method, c.settings, &error);
    ASSERT_TRUE(method) << error;
    const auto r = method->Solve(s.problem, {}, 1);
    EXPECT_EQ(r.status, method::Status::kInfeasible) << Describe(c);
    EXPECT_NE(r.note.find("no path at this resolution"), std::string::npos)
        << Describe(c) << ": " << r.note;
  }
}

TEST(GridGap, TheLatticeLearnersDoNotCallTheGapInfeasible) {
  // Their `infeasible` comes from the MDP's reachability, which the gap's lattice column keeps.
  const auto s = LoadGap();
  for (const char* name : {"q-learning", "dqn"}) {
    std::string error;
    auto method = bench::MakeMethod(name, {}, &error);
    ASSERT_TRUE(method) << error;
    method::Budget budget;
    budget.time_limit_s = 0.05;
    budget.max_episodes = 5;
    const auto r = method->Solve(s.problem, budget, 1);
    EXPECT_NE(r.status, method::Status::kInfeasible) << name << ": " << r.note;
    EXPECT_NE(r.status, method::Status::kInvalidStart) << name << ": " << r.note;
    EXPECT_NE(r.status, method::Status::kInvalidGoal) << name << ": " << r.note;
  }
}

}  // namespace
}  // namespace planbench::planners
