// The closed-loop simulator: exact steps, collisions named and timed, the goal timed, decisions
// timed, the record's closed-loop fields written and read back.
#include "bench/closed_loop.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "drive_support.h"
#include "geometry/world.h"
#include "maps/scene.h"
#include "results/run.h"

namespace planbench::bench {
namespace {

using geometry::Pose2;
using geometry::Vec2;

/// Drives at fixed wheel speeds, optionally slowly (sleeping before it answers).
class Fixed : public method::Controller {
 public:
  Fixed(geometry::WheelSpeeds u, double sleep_s = 0.0) : u_(u), sleep_s_(sleep_s) {}
  geometry::WheelSpeeds Act(const Pose2&, double) override {
    if (sleep_s_ > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s_));
    return u_;
  }

 private:
  geometry::WheelSpeeds u_;
  double sleep_s_;
};

geometry::Problem Corridor(std::vector<geometry::Obstacle> obstacles,
                           std::vector<geometry::MovingObstacle> movers, Vec2 goal) {
  geometry::Problem p;
  p.world = std::make_shared<geometry::World>(geometry::Bounds{0, 0, 200, 200}, 5.0,
                                              std::move(obstacles), std::move(movers));
  p.robot = {5.0, 8.0, 10.0};
  p.start = {20, 100, 0};
  p.goal = goal;
  p.goal_tolerance = 2.5;
  return p;
}

geometry::MovingObstacle Oncoming() {
  geometry::MovingObstacle m;
  m.shape = geometry::Circle{100, 100, 5};
  m.velocity = {-5, 0};
  return m;
}

TEST(ClosedLoop, ARobotDrivingIntoAMovingDiscReportsWhichMoverAndWhen) {
  geometry::MovingObstacle far;  // mover 1 stands in a corner, far away; mover 2 comes at the robot
  far.shape = geometry::Circle{190, 10, 3};
  const auto problem = Corridor({}, {far, Oncoming()}, {190, 100});
  Fixed straight({10, 10});
  const auto out = Simulate(problem, straight, ClosedLoopOptions{}, 10.0);
  ASSERT_EQ(out.end, ClosedLoopOutcome::End::kCollision);
  EXPECT_EQ(out.collision_obstacle, "moving 2");
  // Centres 80 apart close at 15 units/s until they are 10 apart: t = 70 / 15.
  EXPECT_NEAR(out.collision_t, 70.0 / 15.0, 0.1);
  EXPECT_NEAR(out.collision_t, 70.0 / 15.0, 1e-6);  // bisected to well within a step
  EXPECT_FALSE(out.time_to_goal_s.has_value());
  EXPECT_NEAR(out.trajectory.back().t, out.collision_t, 1e-6);
  EXPECT_LT(out.min_separation, 1e-3);
}

TEST(ClosedLoop, ReachingTheGoalRecordsTheSimulatedTimeToIt) {
  const auto problem = Corridor({}, {}, {60, 100});
  Fixed straight({10, 10});
  const auto out = Simulate(problem, straight, ClosedLoopOptions{}, 10.0);
  ASSERT_EQ(out.end, ClosedLoopOutcome::End::kGoal);
  ASSERT_TRUE(out.time_to_goal_s.has_value());
  // 37.5 units at 10 units/s to the tolerance's edge, found at a quarter step.
  EXPECT_NEAR(*out.time_to_goal_s, 3.75, 0.025 + 1e-9);
  EXPECT_GE(*out.time_to_goal_s, 3.75 - 1e-9);
  EXPECT_EQ(out.decisions, 38);
  for (size_t k = 1; k < out.path.size(); ++k)
    EXPECT_LE(geometry::Distance(out.path[k - 1].position(), out.path[k].position()), 1.0 + 1e-9);
}

TEST(ClosedLoop, StaticObstaclesAndTheBoundsAreNamedByTheirNumber) {
  const auto wall =
      Corridor({geometry::Box{0, 0, 10, 10}, geometry::Box{50, 80, 60, 120}}, {}, {190, 100});
  Fixed straight({10, 10});
  const auto a = Simulate(wall, straight, ClosedLoopOptions{}, 10.0);
  ASSERT_EQ(a.end, ClosedLoopOutcome::End::kCollision);
  EXPECT_EQ(a.collision_obstacle, "static 2");
  EXPECT_NEAR(a.collision_t, 2.5, 1e-6);  // the disc's edge meets x = 50 from x = 25
  Fixed back({-10, -10});
  const auto b = Simulate(Corridor({}, {}, {190, 100}), back, ClosedLoopOptions{}, 10.0);
  ASSERT_EQ(b.end, ClosedLoopOutcome::End::kCollision);
  EXPECT_EQ(b.collision_obstacle, "bounds");
  EXPECT_NEAR(b.collision_t, 1.5, 1e-6);
}

TEST(ClosedLoop, MaxSimTimeEndsARunThatNeverArrives) {
  Fixed still({0, 0});
  ClosedLoopOptions o;
  o.max_sim_time_s = 2.0;
  const auto out = Simulate(Corridor({}, {}, {190, 100}), still, o, 10.0);
  EXPECT_EQ(out.end, ClosedLoopOutcome::End::kSimTimeout);
  EXPECT_NEAR(out.trajectory.back().t, 2.0, 1e-9);
  EXPECT_EQ(out.decisions, 20);
}

TEST(ClosedLoop, SlowDecisionsAreCountedAndCostTimeOnlyInRealtimeMode) {
  ClosedLoopOptions o;
  o.control_dt = 0.01;
  o.max_sim_time_s = 0.05;
  Fixed slow({1, 1}, 0.03);
  const auto apart = Simulate(Corridor({}, {}, {190, 100}), slow, o, 10.0);
  EXPECT_EQ(apart.overruns, apart.decisions);
  EXPECT_GE(apart.decision_max_s, 0.03);
  EXPECT_EQ(apart.trajectory.size(), 6u);  // the start and five steps of 0.01 s
  o.realtime = true;
  const auto realtime = Simulate(Corridor({}, {}, {190, 100}), slow, o, 10.0);
  EXPECT_GT(realtime.overruns, 0);
  // Each overrun drives the last command for the overrun first: more points, same time bound.
  EXPECT_GT(realtime.trajectory.size(), 2u);
  EXPECT_LT(realtime.decisions, apart.decisions);
}

TEST(ClosedLoop, OptionsNameABadKeyOrValue) {
  ClosedLoopOptions o;
  EXPECT_EQ(o.Set("prediction", "current"), "");
  EXPECT_EQ(o.prediction, Prediction::kCurrent);
  EXPECT_NE(o.Set("horizon", "2").find("did you mean horizon_s"), std::string::npos);
  EXPECT_NE(o.Set("control_dt", "fast").find("must be a number"), std::string::npos);
  EXPECT_EQ(o.Set("control_dt", "0"), "");
  EXPECT_NE(o.Validate().find("control_dt"), std::string::npos);
  EXPECT_EQ(ClosedLoopOptions{}.Validate(), "");
}

TEST(ClosedLoop, TheRecordFieldsAreWrittenAndReadBack) {
  const auto problem = Corridor({}, {Oncoming()}, {190, 100});
  Fixed straight({10, 10});
  const auto out = Simulate(problem, straight, ClosedLoopOptions{}, 10.0);
  nlohmann::json record = {{"method", "fixed"},
                           {"scene", "corridor"},
                           {"status", "collision"},
                           {"seed", 1},
                           {"solved", false}};
  AddClosedLoopFields(out, 170.0, false, &record);
  EXPECT_EQ(record["collision"]["obstacle"], "moving 1");
  EXPECT_EQ(record["spl"], 0.0);
  const results::Run run = results::RunFromJson(nlohmann::json::parse(record.dump()));
  ASSERT_TRUE(run.closed_loop);
  const results::ClosedLoop& c = *run.closed_loop;
  ASSERT_EQ(c.trajectory.size(), out.trajectory.size());
  EXPECT_DOUBLE_EQ(c.trajectory.back().t, out.trajectory.back().t);
  EXPECT_EQ(c.collision_obstacle, "moving 1");
  EXPECT_TRUE(c.HitMover());
  EXPECT_DOUBLE_EQ(*c.collision_t, out.collision_t);
  EXPECT_FALSE(c.time_to_goal_s.has_value());
  EXPECT_DOUBLE_EQ(*c.decision_max_s, out.decision_max_s);
  EXPECT_DOUBLE_EQ(*c.min_separation, out.min_separation);
}

TEST(ClosedLoop, TheExactTrajectoryCheckFindsAStepThroughAMover) {
  const auto problem = Corridor({}, {Oncoming()}, {190, 100});
  // A straight drive at 10 units/s that goes on past the contact at t = 70 / 15.
  std::vector<TrajectoryPoint> driven;
  for (int k = 0; k <= 60; ++k) driven.push_back({{20.0 + k, 100, 0}, 0.1 * k});
  std::string why;
  EXPECT_FALSE(TrajectoryIsFree(*problem.world, 8.0, driven, &why));
  EXPECT_NE(why.find("step 47"), std::string::npos) << why;
  driven.resize(40);
  EXPECT_TRUE(TrajectoryIsFree(*problem.world, 8.0, driven, &why)) << why;
}

TEST(ClosedLoop, ALatticeLearnerDrivesItsStaticPlanBlindWithoutReplanning) {
  method::Budget budget;
  budget.time_limit_s = 60;
  const auto r = testing::DriveBuiltIn("D2", "q-learning", {}, budget);
  // Its plan was learned on the static scene, and the drive followed it: no replanning.
  ASSERT_TRUE(r["extra"].contains("static_plan_s")) << r.dump().substr(0, 400);
  EXPECT_GT(r["extra"]["static_plan_length"].get<double>(), 0.0);
  EXPECT_FALSE(r["extra"].contains("replans"));
  ASSERT_TRUE(r["status"] == "exact" || r["status"] == "collision") << r.value("note", "");
  ASSERT_GT(r["trajectory"].size(), 10u);
  std::vector<TrajectoryPoint> driven;
  for (const auto& p : r["trajectory"]) driven.push_back({{p[0], p[1], p[2]}, p[3]});
  const maps::Scene scene = maps::LoadScene("D2");
  std::string why;
  const bool free = TrajectoryIsFree(*scene.BuildWorld(), scene.robot.wheel_base, driven, &why);
  if (r["status"] == "exact") {
    EXPECT_TRUE(free) << why;
    // Following the lattice path at the tracker's pace: at least as long as the plan.
    EXPECT_GE(r["path_length"].get<double>(),
              0.95 * r["extra"]["static_plan_length"].get<double>());
  }
}

TEST(ClosedLoop, ALatticeLearnersFailedStaticPlanIsNotDrivenAndKeepsItsStatus) {
  method::Budget budget;
  budget.time_limit_s = 60;
  budget.max_episodes = 1;  // one episode cannot converge
  const auto r = testing::DriveBuiltIn("D2", "q-learning", {}, budget);
  EXPECT_EQ(r["status"], "timeout") << r.value("note", "");
  EXPECT_FALSE(r["solved"].get<bool>());
  EXPECT_NE(r.value("note", "").find("the static plan it would drive failed"), std::string::npos);
  EXPECT_EQ(r["trajectory"].size(), 1u);
  EXPECT_TRUE(r["collision"].is_null());
}

}  // namespace
}  // namespace planbench::bench
