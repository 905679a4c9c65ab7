#include "maps/scene.h"

#include <gtest/gtest.h>

#include "geometry/world.h"
#include "method/errors.h"

namespace planbench::maps {
namespace {

const std::string kShared = PLANBENCH_SHARED_DIR;

TEST(Scene, PaperScenesLoadWithValidStartAndGoal) {
  for (const char* name : {"P1", "P2", "P3"}) {
    const Scene s = LoadScene(kShared + "/scenes/" + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.obstacles.size(), 5u);
    EXPECT_DOUBLE_EQ(s.bounds.width(), 200.0);
    EXPECT_DOUBLE_EQ(s.robot.radius, 5.0);
    EXPECT_DOUBLE_EQ(s.lattice_spacing, 5.0);
    const auto world = s.BuildWorld();
    EXPECT_TRUE(world->IsValid(s.start));
    EXPECT_TRUE(world->IsValid(s.goal));
  }
  const Scene p3 = LoadScene("P3");
  EXPECT_NEAR(p3.start.theta, geometry::kPi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(p3.goal.x, 195.0);
}

TEST(Scene, ParsesEveryObstacleTypeAndDefaults) {
  const Scene s = ParseScene(R"(format: planbench-scene/1
name: mixed
bounds: {width: 50, height: 40}
robot: {radius: 1, wheel_base: 2, max_wheel_speed: 3}
start: {x: 2, y: 2}
goal: {x: 45, y: 35}
obstacles:
  - box: [10, 10, 20, 20]
  - circle: [30, 10, 4]
  - polygon: [[30, 30], [35, 25], [25, 25]]
)",
                             "mixed.yaml");
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<geometry::Box>(s.obstacles[0]));
  EXPECT_TRUE(std::holds_alternative<geometry::Circle>(s.obstacles[1]));
  const auto& poly = std::get<geometry::Polygon>(s.obstacles[2]);
  // Given clockwise, stored counter-clockwise: positive signed area.
  double area2 = 0;
  for (size_t i = 0; i < 3; ++i) {
    const auto& a = poly.vertices[i];
    const auto& b = poly.vertices[(i + 1) % 3];
    area2 += a.x * b.y - b.x * a.y;
  }
  EXPECT_DOUBLE_EQ(area2, 50.0);
  EXPECT_DOUBLE_EQ(s.start.theta, 0.0);
  EXPECT_DOUBLE_EQ(s.lattice_spacing, 1.0);  // default: the robot radius
  EXPECT_DOUBLE_EQ(s.goal_tolerance, 0.5);   // default: half a lattice spacing
}

TEST(Scene, ErrorsNameFileAndLine) {
  try {
    ParseScene(
        "format: planbench-scene/1\nname: x\nbounds: {width: 10, height: 10}\n"
        "robot: {radius: 1, wheel_base: 1, max_wheel_speed: 1}\nstart: {x: 2, y: 2}\n"
        "goal: {x: 8, y: 8}\nobstacles:\n  - box: [1, 2]\n",
        "f.yaml");
    FAIL() << "accepted a box with two numbers";
  } catch (const method::ConfigError& e) {
    EXPECT_EQ(e.line(), 8);
    EXPECT_NE(std::string(e.what()).find("f.yaml:8: obstacle 1 box"), std::string::npos)
        << e.what();
  }
}

TEST(Scene, ProblemCarriesTheQuery) {
  const Scene s = LoadScene("P1");
  const auto problem = s.MakeProblem(s.BuildWorld());
  EXPECT_EQ(problem.scene_name, "P1");
  EXPECT_DOUBLE_EQ(problem.goal.y, 195.0);
  EXPECT_DOUBLE_EQ(problem.goal_tolerance, 2.5);
  EXPECT_TRUE(problem.InGoal({5, 194, 0}));
}

}  // namespace
}  // namespace planbench::maps
