// The built-in dynamic scenes (D1-D3, crossing) as a user meets them: `check` prints their
// movers, `plan` and `run` drive them in closed loop (refusing a method that cannot), and their
// movers cross the routes the planners take in the static scenes they extend.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "geometry/world.h"
#include "maps/scene.h"
#include "support/run_command.h"

namespace planbench::bench {
namespace {

using testing::RunCommand;

const std::string kBin = PLANBENCH_BINARY;

TEST(MovingScenes, CheckPrintsEachMoversShapeMotionAndSpeed) {
  const auto r = RunCommand(kBin + " check D1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("D1: bounds [0, 200] x [0, 200], 5 obstacles, 3 moving obstacles, "
                          "start valid, goal valid"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("  moving 1: circle r 5 at (70, 8), waypoints x2 at speed 5, yoyo\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("  moving 2: circle r 6 at (100, 72), velocity (-7, 0), speed 7, "
                          "bouncing\n"),
            std::string::npos)
      << r.output;
  const auto crossing = RunCommand(kBin + " check crossing");
  EXPECT_EQ(crossing.exit_code, 0) << crossing.output;
  EXPECT_NE(crossing.output.find("0 obstacles, 5 moving obstacles"), std::string::npos)
      << crossing.output;
}

TEST(MovingScenes, PlanDrivesThemInClosedLoopAndRefusesAMethodThatCannotDrive) {
  const auto r = RunCommand(kBin + " plan crossing --method astar --json -");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"trajectory\":[["), std::string::npos) << r.output.substr(0, 300);
  EXPECT_NE(r.output.find("\"time_to_goal_s\":"), std::string::npos);
  // ddpg, a continuous learner, does not drive among movers yet (the lattice learners drive
  // their static plan blind).
  for (const char* scene : {"D1", "D2", "D3", "crossing"}) {
    const auto q = RunCommand(kBin + " plan " + scene + " --method ddpg");
    EXPECT_EQ(q.exit_code, 2) << q.output;
    EXPECT_NE(q.output.find("ddpg cannot drive in closed loop"), std::string::npos) << q.output;
    EXPECT_NE(q.output.find("the methods that can are astar, theta-star, rrt,"), std::string::npos)
        << q.output;
    EXPECT_NE(q.output.find("dwa"), std::string::npos) << q.output;
    EXPECT_NE(q.output.find("q-learning"), std::string::npos) << q.output;
  }
  const std::string dir = ::testing::TempDir() + "moving_run";
  std::ofstream(dir + ".yaml") << "format: planbench-experiment/1\nname: moving\nseeds: 1\n"
                                  "scenes: [P1, D2]\n"
                                  "methods:\n  - {method: ddpg}\n";
  const auto run = RunCommand(kBin + " run " + dir + ".yaml --out " + dir);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("which scene 'D2' needs for its moving obstacles"), std::string::npos)
      << run.output;
  const auto bad = RunCommand(kBin + " plan D2 --method astar --closed-loop horizon=2");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("did you mean horizon_s"), std::string::npos) << bad.output;
}

// Every mover sweeps over A*'s route in the static twin within a minute: a robot waiting at some
// point of that route would be hit.
TEST(MovingScenes, EveryMoverCrossesTheAStarRouteOfTheStaticScene) {
  for (const char* name : {"1", "2", "3"}) {
    const std::string json = ::testing::TempDir() + "astar_P" + name + ".json";
    const auto r = RunCommand(kBin + " plan P" + name + " --method astar --json " + json);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto path = nlohmann::json::parse(std::ifstream(json))["path"];
    ASSERT_GE(path.size(), 2u);
    const maps::Scene d = maps::LoadScene(std::string("D") + name);
    ASSERT_GE(d.moving.size(), 2u);
    for (size_t i = 0; i < d.moving.size(); ++i) {
      const geometry::World one(d.bounds, d.robot.radius, {}, {d.moving[i]});
      bool crosses = false;
      for (size_t k = 0; k + 1 < path.size() && !crosses; ++k) {
        const geometry::Vec2 a{path[k][0], path[k][1]}, b{path[k + 1][0], path[k + 1][1]};
        for (int j = 0; j <= 10 && !crosses; ++j) {
          const geometry::Pose2 p{a.x + j * (b.x - a.x) / 10, a.y + j * (b.y - a.y) / 10, 0};
          crosses = !one.IsMotionValidAt(p, 0, p, 60);
        }
      }
      EXPECT_TRUE(crosses) << "D" << name << " mover " << i + 1;
    }
  }
}

TEST(MovingScenes, TheCrossingDiscsConvergeThroughTheMiddle) {
  const maps::Scene s = maps::LoadScene("crossing");
  ASSERT_EQ(s.moving.size(), 5u);
  const auto world = s.BuildWorld();
  for (int i = 0; i < 5; ++i) {
    const geometry::Vec2 c = world->MoverCentre(i, 70.0 / 6.0);
    EXPECT_NEAR(c.x, 100, 0.01);
    EXPECT_NEAR(c.y, 100, 0.01);
    EXPECT_DOUBLE_EQ(s.moving[i].speed, 6);  // 0.6 x the robot's top speed
  }
  EXPECT_TRUE(world->IsValidAt(s.start, 0));
}

}  // namespace
}  // namespace planbench::bench
