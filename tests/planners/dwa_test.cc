// dwa: the Dynamic Window Approach, on a static scene by itself and among movers in closed loop.
#include "planners/reactive/dwa.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bench/closed_loop.h"
#include "bench/registry.h"
#include "geometry/metrics.h"
#include "geometry/world.h"
#include "maps/scene.h"

namespace planbench::planners {
namespace {

TEST(Dwa, DrivesThroughP2ToTheGoalOnACollisionFreePath) {
  const maps::Scene scene = maps::LoadScene("P2");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  DwaMethod dwa;
  method::Budget budget;
  budget.time_limit_s = 30;
  const auto result = dwa.Solve(problem, budget, 1);
  ASSERT_EQ(result.status, method::Status::kExact) << result.note;
  EXPECT_TRUE(geometry::CheckSolutionPath(problem, result.path).valid());
}

TEST(Dwa, ReachesTheGoalOfD2AmongItsMoversInClosedLoop) {
  const maps::Scene scene = maps::LoadScene("D2");
  const auto world = scene.BuildWorld();
  const auto problem = scene.MakeProblem(world);
  DwaMethod dwa;
  bench::RunSpec spec;
  spec.method = "dwa";
  spec.scene = "D2";
  spec.seed = 1;
  spec.budget.time_limit_s = 60;
  const auto r = bench::RunClosedLoop(dwa, problem, spec, bench::ClosedLoopOptions{});
  ASSERT_EQ(r["status"], "exact") << r.value("note", "");
  std::vector<bench::TrajectoryPoint> trajectory;
  for (const auto& p : r["trajectory"]) trajectory.push_back({{p[0], p[1], p[2]}, p[3]});
  std::string why;
  EXPECT_TRUE(bench::TrajectoryIsFree(*world, scene.robot.wheel_base, trajectory, &why)) << why;
}

TEST(Dwa, TheGeodesicFieldMeasuresAroundTheWallsNotThroughThem) {
  const maps::Scene scene = maps::LoadScene("P1");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  const GoalField field(problem);
  const double straight = geometry::Distance(problem.start.position(), problem.goal);
  EXPECT_GT(field.Distance(problem.start.position()), straight + 20.0);
  geometry::Vec2 carrot;
  ASSERT_TRUE(field.Carrot(problem.start.position(), 3, &carrot));
  EXPECT_NEAR(geometry::Distance(carrot, problem.start.position()), 15.0, 7.5);
}

TEST(Dwa, ItsOptionsRefuseABadWindow) {
  DwaOptions o;
  EXPECT_EQ(o.Validate(), "");
  o.v_samples = 1;
  EXPECT_NE(o.Validate().find("v_samples"), std::string::npos);
  DwaMethod dwa;
  EXPECT_NE(dwa.params().Set("heading", "north"), "");
  EXPECT_EQ(dwa.params().Set("heading", "goal"), "");
  EXPECT_TRUE(dwa.capabilities().acts_step_by_step);
}

}  // namespace
}  // namespace planbench::planners
