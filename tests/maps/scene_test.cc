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

TEST(Scene, ParsesMovingObstaclesOfEveryShapeAndMotion) {
  const Scene s = ParseScene(R"(format: planbench-scene/1
name: moving
bounds: {width: 100, height: 100}
robot: {radius: 2, wheel_base: 4, max_wheel_speed: 5}
start: {x: 10, y: 10}
goal: {x: 90, y: 90}
moving:
  - circle: [50, 50, 3]
    velocity: [2, -1]
  - box: [20, 60, 30, 70]
    velocity: [0, 3]
    bounce: false
  - polygon: [[70, 20], [75, 30], [80, 20]]
    waypoints: [[75, 23.333333333333332], [60, 40], [75, 60]]
    speed: 4
    mode: yoyo
)",
                             "m.yaml");
  ASSERT_EQ(s.moving.size(), 3u);
  EXPECT_TRUE(s.obstacles.empty());
  const auto& a = s.moving[0];
  EXPECT_FALSE(a.has_waypoints);
  EXPECT_TRUE(a.bounce);  // the default
  EXPECT_EQ(a.velocity.y, -1.0);
  EXPECT_FALSE(s.moving[1].bounce);
  EXPECT_TRUE(std::holds_alternative<geometry::Box>(s.moving[1].shape));
  const auto& c = s.moving[2];
  EXPECT_TRUE(c.has_waypoints);
  EXPECT_EQ(c.mode, geometry::MoverMode::kYoyo);
  EXPECT_EQ(c.speed, 4.0);
  EXPECT_EQ(c.waypoints.size(), 3u);
  const auto world = s.BuildWorld();
  EXPECT_TRUE(world->HasMovers());
  EXPECT_NEAR(world->MoverCentre(0, 10).x, 70, 1e-12);
  // A scene without `moving:` reads as the static scene it was.
  EXPECT_TRUE(LoadScene("P1").moving.empty());
}

TEST(Scene, TheDynamicScenesExtendThePapersWithTwoOrThreeMovers) {
  for (const char* n : {"1", "2", "3"}) {
    const Scene d = LoadScene(std::string("D") + n), p = LoadScene(std::string("P") + n);
    EXPECT_EQ(d.name, std::string("D") + n);
    EXPECT_GE(d.moving.size(), 2u);
    EXPECT_LE(d.moving.size(), 3u);
    ASSERT_EQ(d.obstacles.size(), p.obstacles.size());
    EXPECT_EQ(d.start.x, p.start.x);
    EXPECT_EQ(d.goal.y, p.goal.y);
    for (const auto& m : d.moving) {
      // Between a quarter of the robot's top speed and all of it.
      const double v = m.has_waypoints ? m.speed : std::hypot(m.velocity.x, m.velocity.y);
      EXPECT_GE(v, 0.25 * d.robot.max_wheel_speed);
      EXPECT_LE(v, d.robot.max_wheel_speed);
    }
    EXPECT_TRUE(d.BuildWorld()->IsValidAt(d.start, 0.0));
  }
  const auto names = BuiltinSceneNames();
  EXPECT_EQ(names, (std::vector<std::string>{"P1", "P2", "P3", "D1", "D2", "D3", "crossing"}));
}

TEST(Scene, TheGoalIsCheckedAgainstTheStaticWorldOnly) {
  // The mover sits on the goal at t = 0; it will have moved on by the time the robot is there.
  const Scene s = ParseScene(R"(format: planbench-scene/1
name: g
bounds: {width: 100, height: 100}
robot: {radius: 2, wheel_base: 4, max_wheel_speed: 5}
start: {x: 10, y: 10}
goal: {x: 90, y: 90}
moving:
  - circle: [90, 90, 3]
    velocity: [-3, 0]
)",
                             "g.yaml");
  EXPECT_EQ(s.moving.size(), 1u);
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
