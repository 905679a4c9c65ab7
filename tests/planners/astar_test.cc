#include "planners/grid/astar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>

#include "maps/lattice.h"
#include "planner_test_util.h"

namespace planbench::planners {
namespace {

using testing::ExactlyCollisionFree;
using testing::Load;

// Plain Dijkstra over the same move graph: no heuristic, so it checks that A*'s is admissible.
double DijkstraCost(const maps::Lattice& lattice, int start, int neighbours) {
  std::vector<double> d(lattice.num_cells(), std::numeric_limits<double>::infinity());
  using E = std::pair<double, int>;
  std::priority_queue<E, std::vector<E>, std::greater<E>> q;
  d[start] = 0.0;
  q.push({0.0, start});
  while (!q.empty()) {
    const auto [du, u] = q.top();
    q.pop();
    if (du > d[u]) continue;
    if (lattice.IsGoal(u)) return du;
    for (int dir = 0; dir < 8; dir += (neighbours == 8 ? 1 : 2)) {
      const int v = lattice.Move(u, dir);
      if (v == maps::Lattice::kBlocked) continue;
      const double w = lattice.spacing() * (dir % 2 == 0 ? 1.0 : std::sqrt(2.0));
      if (du + w < d[v]) {
        d[v] = du + w;
        q.push({d[v], v});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(LatticeAStar, CostEqualsDijkstraOnThePaperScenes) {
  for (const char* name : {"P1", "P2", "P3"}) {
    const auto s = Load(name);
    const maps::Lattice lattice(s.problem, {1});
    for (int k : {4, 8}) {
      const auto r = LatticeAStarSearch(lattice, lattice.start_cell(), AStarOptions{k});
      ASSERT_TRUE(r.found) << name;
      EXPECT_NEAR(r.cost, DijkstraCost(lattice, lattice.start_cell(), k), 1e-9) << name << " " << k;
    }
  }
}

TEST(LatticeAStar, EightNeighboursAreNeverLongerThanFour) {
  const auto s = Load("P1");
  const maps::Lattice lattice(s.problem, {1});
  const auto four = LatticeAStarSearch(lattice, lattice.start_cell(), AStarOptions{4});
  const auto eight = LatticeAStarSearch(lattice, lattice.start_cell(), AStarOptions{8});
  ASSERT_TRUE(four.found && eight.found);
  EXPECT_LT(eight.cost, four.cost);
  EXPECT_LT(eight.expanded, 1600);
}

TEST(AStarMethod, SolvesThePaperScenesWithExactlyCollisionFreeLatticePaths) {
  for (const char* name : {"P1", "P2", "P3"}) {
    const auto s = Load(name);
    for (const char* k : {"4", "8"}) {
      AStarMethod astar;
      ASSERT_EQ(astar.params().Set("neighbours", k), "");
      const auto r = astar.Solve(s.problem, {}, 1);
      ASSERT_EQ(r.status, method::Status::kExact) << name;
      EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path)) << name;
      // Every segment is one lattice move: 5 or 5 sqrt(2) long, axis-aligned with 4 neighbours.
      for (size_t i = 1; i < r.path.size(); ++i) {
        const double dx = std::abs(r.path[i].x - r.path[i - 1].x);
        const double dy = std::abs(r.path[i].y - r.path[i - 1].y);
        EXPECT_TRUE((dx == 5.0 && dy == 0.0) || (dx == 0.0 && dy == 5.0) ||
                    (std::string(k) == "8" && dx == 5.0 && dy == 5.0))
            << name << " segment " << i;
      }
    }
  }
}

TEST(AStarMethod, RejectsOtherNeighbourCounts) {
  AStarMethod astar;
  EXPECT_NE(astar.params().Set("neighbours", "6"), "");
  EXPECT_EQ(astar.params().Values().at("neighbours"), "8");
  EXPECT_EQ(astar.Validate(), "");
  EXPECT_EQ(AStarOptions{6}.Validate(), "neighbours must be 4 or 8");
}

TEST(AStarMethod, EnclosedGoalIsInfeasibleWithNoPath) {
  const auto s = testing::LoadEnclosed();
  AStarMethod astar;
  const auto r = astar.Solve(s.problem, method::Budget{10.0}, 1);  // room to exhaust the lattice
  EXPECT_EQ(r.status, method::Status::kInfeasible);
  EXPECT_TRUE(r.path.empty());
}

}  // namespace
}  // namespace planbench::planners
