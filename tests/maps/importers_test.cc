// MovingAI and ROS map_server maps, checked against the files themselves.
#include <gtest/gtest.h>

#include <fstream>

#include "geometry/world.h"
#include "maps/grid.h"
#include "maps/movingai.h"
#include "maps/ros_map.h"
#include "maps/scene.h"
#include "method/errors.h"

namespace planbench::maps {
namespace {

const std::string kShared = PLANBENCH_SHARED_DIR;
const std::string kBerlin = kShared + "/data/movingai/Berlin_0_256.map";
const std::string kTurtle = kShared + "/data/ros/turtlebot3_world.yaml";

std::vector<std::string> FileRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> rows;
  for (int i = 0; std::getline(in, line); ++i) {
    if (i >= 4) rows.push_back(line);
  }
  return rows;
}

TEST(MovingAi, BerlinLoadsWithItsBlockedCellsInPlace) {
  const GridMap grid = LoadMovingAiMap(kBerlin);
  EXPECT_EQ(grid.width, 256);
  EXPECT_EQ(grid.height, 256);
  const auto rows = FileRows(kBerlin);
  ASSERT_EQ(rows.size(), 256u);
  for (int row : {0, 1, 17, 100, 128, 200, 255}) {
    for (int x = 0; x < 256; ++x) {
      const bool blocked_in_file = rows[row][x] == '@' || rows[row][x] == 'T';
      ASSERT_EQ(grid.Blocked(x, row), blocked_in_file) << "row " << row << " col " << x;
    }
  }
  // Row 0 of the file: 86 free cells, then 11 blocked ones.
  EXPECT_FALSE(grid.Blocked(85, 0));
  EXPECT_TRUE(grid.Blocked(86, 0));
  EXPECT_TRUE(grid.Blocked(96, 0));
  EXPECT_FALSE(grid.Blocked(97, 0));
}

TEST(MovingAi, SceneWorldMatchesTheGridCellByCell) {
  const Scene s = LoadScene(kBerlin);
  const GridMap grid = LoadMovingAiMap(kBerlin);
  const auto world = s.BuildWorld();
  // A small disc at a cell centre collides exactly when the cell is blocked.
  const geometry::World probe(s.bounds, 0.25, s.obstacles);
  for (int row = 0; row < 256; row += 3) {
    for (int x = 0; x < 256; x += 5) {
      const auto c = MovingAiCellCentre(x, row, 256);
      ASSERT_EQ(probe.IsValid(c), !grid.Blocked(x, row)) << x << "," << row;
    }
  }
  EXPECT_LT(s.obstacles.size(), 3000u);  // merged, not one box per blocked cell
}

TEST(MovingAi, ScenariosLoad) {
  const auto problems = LoadMovingAiScenarios(kBerlin + ".scen");
  ASSERT_EQ(problems.size(), 930u);
  EXPECT_EQ(problems[0].start_x, 248);
  EXPECT_EQ(problems[0].start_y, 165);
  EXPECT_EQ(problems[0].goal_x, 249);
  EXPECT_DOUBLE_EQ(problems[0].optimal_length, 2.0);
  EXPECT_EQ(LoadMovingAiScenarios(kShared + "/data/movingai/Denver_1_256.map.scen").size(), 830u);
}

TEST(MovingAi, SceneTakesItsQueryFromTheScenario) {
  LoadOptions o;
  o.scenario_index = 1;  // 153 86 -> 156 86
  const Scene s = LoadScene(kBerlin, o);
  EXPECT_DOUBLE_EQ(s.start.x, 153.5);
  EXPECT_DOUBLE_EQ(s.start.y, 256 - 1 - 86 + 0.5);
  EXPECT_DOUBLE_EQ(s.goal.x, 156.5);
  o.scenario_index = 5000;
  EXPECT_THROW(LoadScene(kBerlin, o), method::ConfigError);
}

TEST(RosMap, TurtleBot3LoadsWithItsGeometry) {
  const RosMapInfo info = LoadRosMapInfo(kTurtle);
  EXPECT_DOUBLE_EQ(info.resolution, 0.05);
  EXPECT_DOUBLE_EQ(info.origin.x, -10.0);
  EXPECT_DOUBLE_EQ(info.origin.y, -10.0);
  const GridMap grid = LoadRosGrid(info, false);
  EXPECT_EQ(grid.width, 384);
  EXPECT_EQ(grid.height, 384);
  const Scene s = LoadScene(kTurtle);
  EXPECT_FALSE(s.has_query);
  EXPECT_DOUBLE_EQ(s.bounds.x_min, -10.0);
  EXPECT_NEAR(s.bounds.x_max, 9.2, 1e-12);
  EXPECT_DOUBLE_EQ(s.robot.radius, 0.105);
}

TEST(RosMap, InsideTheHexagonIsValidOutsideIsNot) {
  const Scene s = LoadScene(kTurtle);
  const auto world = s.BuildWorld();
  EXPECT_TRUE(world->IsValid(geometry::Vec2{-0.5, 0.5}));  // between the pillars
  EXPECT_TRUE(world->IsValid(geometry::Vec2{1.6, -0.5}));
  EXPECT_FALSE(world->IsValid(geometry::Vec2{0.0, 0.0}));   // the middle pillar
  EXPECT_FALSE(world->IsValid(geometry::Vec2{-2.8, 2.2}));  // outside the hexagon: unknown
  EXPECT_FALSE(world->IsValid(geometry::Vec2{-5.0, -5.0}));
  EXPECT_FALSE(world->IsValid(geometry::Vec2{0.0, 2.55}));  // on the wall
  LoadOptions free;
  free.unknown_is_free = true;
  const auto open = LoadScene(kTurtle, free).BuildWorld();
  EXPECT_TRUE(open->IsValid(geometry::Vec2{-5.0, -5.0}));  // unknown counted as free on request
  EXPECT_FALSE(open->IsValid(geometry::Vec2{0.0, 0.0}));
}

TEST(RosMap, QueryFromOptionsIsChecked) {
  LoadOptions o;
  o.start = geometry::Pose2{-0.5, 0.5, 0.0};
  o.goal = geometry::Vec2{1.6, -0.5};
  const Scene s = LoadScene(kTurtle, o);
  EXPECT_TRUE(s.has_query);
  o.goal = geometry::Vec2{-6.0, 0.0};
  EXPECT_THROW(LoadScene(kTurtle, o), method::ConfigError);
}

TEST(Grid, MergingCoversExactlyTheOccupiedCells) {
  GridMap g;
  g.width = 5;
  g.height = 4;
  g.blocked = {1, 1, 0, 1, 1,  //
               1, 1, 0, 0, 1,  //
               0, 0, 0, 0, 1,  //
               1, 0, 1, 1, 1};
  const auto boxes = MergeOccupiedCells(g, 2.0, {10.0, 20.0});
  double area = 0;
  for (const auto& b : boxes) area += (b.x_max - b.x_min) * (b.y_max - b.y_min);
  EXPECT_DOUBLE_EQ(area, 12 * 4.0);  // 12 occupied cells of 2 x 2
  EXPECT_LE(boxes.size(), 5u);
  // Cell (0, row 0) is the top-left: world [10, 12] x [26, 28].
  const geometry::World w({10, 20, 20, 28}, 0.1, {boxes.begin(), boxes.end()});
  for (int row = 0; row < 4; ++row) {
    for (int x = 0; x < 5; ++x) {
      const geometry::Vec2 c{10 + 2 * x + 1.0, 20 + 2 * (3 - row) + 1.0};
      EXPECT_EQ(w.IsValid(c), !g.Blocked(x, row)) << x << "," << row;
    }
  }
}

}  // namespace
}  // namespace planbench::maps
