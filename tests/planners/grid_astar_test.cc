#include "planners/grid/grid_astar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "maps/movingai.h"

namespace planbench::planners {
namespace {

maps::GridMap Grid(const std::vector<std::string>& rows) {
  maps::GridMap g;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows[0].size());
  for (const auto& r : rows) {
    for (char c : r) g.blocked.push_back(c == '@' ? 1 : 0);
  }
  return g;
}

TEST(GridAStar, MatchesOptimalLengthOnAllBerlinProblems) {
  const std::string dir = std::string(PLANBENCH_SHARED_DIR) + "/data/movingai/";
  const auto grid = maps::LoadMovingAiMap(dir + "Berlin_0_256.map");
  const auto problems = maps::LoadMovingAiScenarios(dir + "Berlin_0_256.map.scen");
  ASSERT_EQ(problems.size(), 930u);
  GridAStar search(grid);
  int matched = 0;
  for (const auto& p : problems) {
    const auto r = search.Search(p.start_x, p.start_y, p.goal_x, p.goal_y);
    ASSERT_TRUE(r.found) << "bucket " << p.bucket << " (" << p.start_x << "," << p.start_y << ")";
    EXPECT_NEAR(r.length, p.optimal_length, 1e-4);
    matched += std::abs(r.length - p.optimal_length) <= 1e-4;
  }
  EXPECT_EQ(matched, 930);
}

TEST(GridAStar, DiagonalNeedsBothSideCellsFree) {
  // (x, row), row 0 the top row: from (0, 0) to (1, 1) diagonally.
  const auto open = Grid({"..", ".."});
  GridAStar search_open(open);
  const auto r = search_open.Search(0, 0, 1, 1);
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.length, std::sqrt(2.0));
  EXPECT_EQ(r.cells.size(), 2u);
  for (const auto& rows : {std::vector<std::string>{"..", "@."}, {".@", ".."}}) {
    const auto g = Grid(rows);
    GridAStar search(g);
    const auto around = search.Search(0, 0, 1, 1);
    ASSERT_TRUE(around.found);
    EXPECT_DOUBLE_EQ(around.length, 2.0) << rows[0] << "/" << rows[1];
  }
}

TEST(GridAStar, PathIsContiguousFromStartToGoal) {
  const auto g = Grid({".....", ".@@@.", ".@...", ".@.@@", "....."});
  GridAStar search(g);
  const auto r = search.Search(2, 2, 4, 0);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.cells.front(), std::make_pair(2, 2));
  EXPECT_EQ(r.cells.back(), std::make_pair(4, 0));
  double length = 0.0;
  for (size_t i = 1; i < r.cells.size(); ++i) {
    const int dx = std::abs(r.cells[i].first - r.cells[i - 1].first);
    const int dy = std::abs(r.cells[i].second - r.cells[i - 1].second);
    ASSERT_LE(std::max(dx, dy), 1);
    EXPECT_TRUE(g.Free(r.cells[i].first, r.cells[i].second));
    length += (dx + dy == 2) ? std::sqrt(2.0) : 1.0;
  }
  EXPECT_NEAR(length, r.length, 1e-12);
}

TEST(GridAStar, UnreachableOrBlockedEndsAreNotFound) {
  const auto g = Grid({"..@..", "..@..", "..@.."});
  GridAStar search(g);
  EXPECT_FALSE(search.Search(0, 0, 4, 0).found);
  EXPECT_FALSE(search.Search(0, 0, 2, 0).found);  // the goal is a wall
  EXPECT_TRUE(search.Search(0, 0, 1, 2).found);   // buffers are reset between searches
}

}  // namespace
}  // namespace planbench::planners
