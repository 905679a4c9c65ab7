// The replanning executor: a planner driven among movers through the Method interface.
#include "bench/replanner.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bench/closed_loop.h"
#include "bench/registry.h"
#include "drive_support.h"
#include "geometry/world.h"
#include "maps/scene.h"

namespace planbench::bench {
namespace {

using testing::DriveBuiltIn;

std::vector<TrajectoryPoint> Trajectory(const nlohmann::json& r) {
  std::vector<TrajectoryPoint> out;
  for (const auto& p : r["trajectory"]) out.push_back({{p[0], p[1], p[2]}, p[3]});
  return out;
}

TEST(Replanner, AStarReachesTheGoalOfTheCrossingAndOfD2FreeOfEveryObstacle) {
  for (const char* name : {"crossing", "D2"}) {
    const auto r = DriveBuiltIn(name, "astar");
    ASSERT_EQ(r["status"], "exact") << name << ": " << r.value("note", "");
    EXPECT_TRUE(r["solved"].get<bool>());
    const maps::Scene scene = maps::LoadScene(name);
    std::string why;
    EXPECT_TRUE(TrajectoryIsFree(*scene.BuildWorld(), scene.robot.wheel_base, Trajectory(r), &why))
        << name << ": " << why;
    EXPECT_GT(r["extra"]["replans"].get<double>(), 1.0);  // it planned again on the way
    EXPECT_GT(r["time_to_goal_s"].get<double>(), 0.0);
    EXPECT_LE(r["spl"].get<double>(), 1.0);
    EXPECT_GT(r["spl"].get<double>(), 0.5);
  }
}

TEST(Replanner, ASeededRunOfADeterministicPlannerGivesTheSameTrajectory) {
  const auto a = DriveBuiltIn("crossing", "astar");
  const auto b = DriveBuiltIn("crossing", "astar");
  EXPECT_EQ(a["trajectory"], b["trajectory"]);
}

TEST(Replanner, TheOptionsAreRecordedWithTheRun) {
  ClosedLoopOptions o;
  o.prediction = Prediction::kCurrent;
  const auto r = DriveBuiltIn("crossing", "astar", o);
  EXPECT_EQ(r["params"]["closed_loop.prediction"], "current");
  EXPECT_EQ(r["params"]["closed_loop.control_dt"], "0.1");
}

}  // namespace
}  // namespace planbench::bench
