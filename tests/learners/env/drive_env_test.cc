#include "learners/env/drive_env.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/world.h"
#include "learners/env/distance_field.h"
#include "support/exact_geometry.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

using geometry::kPi;
using geometry::Pose2;

TEST(DriveEnv, AFullSpeedStepIsOneLatticeSpacingAlongTheExactArc) {
  const auto problem = testing::SmallProblem();
  DriveEnv env(problem, {});
  const double straight[2] = {1.0, 1.0};
  EXPECT_FALSE(env.Step(straight).done());
  EXPECT_NEAR(env.pose().x, 5.0 + problem.lattice_spacing, 1e-12);
  EXPECT_NEAR(env.pose().y, 5.0, 1e-12);
  const Pose2 before = env.pose();
  const double turn[2] = {0.2, 0.9};
  env.Step(turn);
  const Pose2 expected = geometry::DiffDriveModel(problem.robot.wheel_base)
                             .Propagate(before, {2.0, 9.0}, env.options().dt);
  EXPECT_DOUBLE_EQ(env.pose().x, expected.x);
  EXPECT_DOUBLE_EQ(env.pose().y, expected.y);
  EXPECT_DOUBLE_EQ(env.pose().theta, expected.theta);
}

TEST(DriveEnv, ActionsAreClampedToTheWheelSpeedLimit) {
  const auto problem = testing::SmallProblem();
  DriveEnv env(problem, {});
  const double fast[2] = {5.0, 5.0};
  env.Step(fast);
  EXPECT_NEAR(env.pose().x, 10.0, 1e-12);
}

TEST(DriveEnv, ACollisionFailsTheEpisodeAndTheRobotReturnsToTheStart) {
  const auto problem = testing::SmallProblem(kPi);  // facing the left bound, touching nothing
  DriveEnvOptions options;
  DriveEnv env(problem, options);
  const double forward[2] = {1.0, 1.0};
  const DriveStep step = env.Step(forward);  // x 5 -> 0: the disc leaves the bounds
  EXPECT_EQ(step.outcome, DriveOutcome::kCollision);
  EXPECT_TRUE(step.terminal());
  // From rest to full speed on both wheels: a change of 2 in the normalised speeds.
  EXPECT_DOUBLE_EQ(step.reward, -options.collision_penalty - options.step_cost -
                                    2.0 * options.action_change_cost);
  env.Reset();
  EXPECT_DOUBLE_EQ(env.pose().x, problem.start.x);
  EXPECT_EQ(env.steps(), 0);
}

TEST(DriveEnv, TheSweptArcIsCheckedNotOnlyItsEnd) {
  // A thin wall between start and end of one step: both ends are valid poses.
  auto problem = testing::SmallProblem(0.0, {geometry::Box{9.9, 0, 10.1, 50}});
  problem.start = {6.5, 25, 0};
  problem.goal = {45, 45};
  DriveEnvOptions options;
  options.distance = DistanceKind::kEuclidean;
  options.dt = 2.0;  // 20 units at full speed: from x 6.5 to 26.5
  DriveEnv env(problem, options);
  ASSERT_TRUE(problem.world->IsValid(Pose2{26.5, 25, 0}));
  const double forward[2] = {1.0, 1.0};
  EXPECT_EQ(env.Step(forward).outcome, DriveOutcome::kCollision);
}

TEST(DriveEnv, AnArcThroughTheGoalEndsTheEpisodeAtTheEntry) {
  auto problem = testing::SmallProblem(kPi / 2);
  problem.start = {5, 41, kPi / 2};  // goal (5, 45), tolerance 1: a full step would overshoot
  DriveEnvOptions options;
  DriveEnv env(problem, options);
  geometry::Path trace;
  const double forward[2] = {1.0, 1.0};
  const DriveStep step = env.Step(forward, &trace);
  EXPECT_EQ(step.outcome, DriveOutcome::kGoal);
  EXPECT_TRUE(problem.InGoal(env.pose()));
  EXPECT_NEAR(env.pose().y, 44.0, 1e-9);  // cut where the centre enters the tolerance
  ASSERT_FALSE(trace.empty());
  EXPECT_DOUBLE_EQ(trace.back().y, env.pose().y);
}

TEST(DriveEnv, AnEpisodeIsCutAfterMaxEpisodeStepsWithoutBeingTerminal) {
  const auto problem = testing::SmallProblem();
  DriveEnvOptions options;
  options.max_episode_steps = 3;
  DriveEnv env(problem, options);
  const double stop[2] = {0.0, 0.0};
  EXPECT_FALSE(env.Step(stop).done());
  EXPECT_FALSE(env.Step(stop).done());
  const DriveStep last = env.Step(stop);
  EXPECT_EQ(last.outcome, DriveOutcome::kTimeLimit);
  EXPECT_FALSE(last.terminal());
}

TEST(DriveEnv, TheTraceHasPointsAtMostOneUnitApartAndTheArcsAreExact) {
  const auto problem = testing::SmallProblem();
  DriveEnv env(problem, {});
  geometry::Path path{env.pose()};
  const double actions[][2] = {{1, 1}, {0.3, 1}, {1, 0.6}, {-0.5, 0.5}, {1, 1}, {-1, -0.8}};
  for (const auto& a : actions) ASSERT_FALSE(env.Step(a, &path).done());
  EXPECT_DOUBLE_EQ(path.back().x, env.pose().x);
  EXPECT_GT(path.size(), 20u);
  EXPECT_EQ(testing::ExactTrajectoryCheck(path, problem.robot.radius, problem.world->bounds(),
                                          problem.world->obstacles()),
            "");
}

TEST(DriveEnv, TheObservationHoldsDistanceBearingHeadingErrorWheelsAndRays) {
  const auto problem = testing::SmallProblem();
  DriveEnvOptions options;
  options.distance = DistanceKind::kEuclidean;
  DriveEnv env(problem, options);
  ASSERT_EQ(env.observation_size(), 23);
  std::vector<float> obs(env.observation_size());
  env.Observe(obs.data());
  EXPECT_NEAR(obs[0], 40.0 / std::hypot(50.0, 50.0), 1e-6);  // goal 40 units north
  EXPECT_NEAR(obs[1], 1.0, 1e-6);                            // bearing +90 deg: sin 1, cos 0
  EXPECT_NEAR(obs[2], 0.0, 1e-6);
  EXPECT_NEAR(obs[3], 1.0, 1e-6);  // Euclidean descent = the bearing
  EXPECT_EQ(obs[5], 0.0f);
  for (int k = 0; k < options.rays; ++k) {
    const double angle = 2 * kPi * k / options.rays;
    EXPECT_FLOAT_EQ(obs[7 + k],
                    problem.world->RayCast({5, 5}, angle, options.ray_range) / options.ray_range);
  }
  const double a[2] = {0.5, -0.25};
  env.Step(a);
  env.Observe(obs.data());
  EXPECT_FLOAT_EQ(obs[5], 0.5f);
  EXPECT_FLOAT_EQ(obs[6], -0.25f);
  EXPECT_EQ(env.ObservationLayout(),
            "distance:euclidean,bearing:2,heading_error:2,wheels:2,rays:16@50");
}

// The options own the observation's size; the environment and every network and file check ask
// them.
TEST(DriveEnv, TheOptionsOwnTheObservationSize) {
  DriveEnvOptions options;
  EXPECT_EQ(options.ObservationSize(), DriveEnvOptions::kObservationHead + 16);
  EXPECT_EQ(DriveEnvOptions::kObservationHead, 7);
  options.rays = 5;
  const auto problem = testing::SmallProblem();
  options.distance = DistanceKind::kEuclidean;
  EXPECT_EQ(DriveEnv(problem, options).observation_size(), 12);
}

TEST(DriveEnv, TheProgressRewardTelescopes) {
  // Potential-based: the rewards of a collision-free trajectory sum to the decrease of D
  // (in lattice spacings) minus the step costs, whatever the route (the smoothness terms off).
  const auto problem = testing::SmallProblem();
  DriveEnvOptions options;
  options.action_change_cost = 0.0;
  DriveEnv env(problem, options);
  const double d0 = env.distance().At(problem.start.position());
  double sum = 0.0;
  const double actions[][2] = {{1, 1}, {0.2, 1}, {1, 1}, {1, 0.7}, {1, 1}};
  for (const auto& a : actions) sum += env.Step(a).reward;
  const double d1 = env.distance().At(env.pose().position());
  EXPECT_NEAR(sum, (d0 - d1) / problem.lattice_spacing - 5 * options.step_cost, 1e-9);
}

TEST(DriveEnv, ChangingTheWheelSpeedsCostsAndHoldingThemDoesNot) {
  const auto problem = testing::SmallProblem();
  DriveEnvOptions options;
  options.action_change_cost = 0.5;
  options.distance = DistanceKind::kEuclidean;
  DriveEnv env(problem, options);
  const double turn[2] = {0.4, 0.8};
  env.Step(turn);  // from rest: |0.4| + |0.8|
  const geometry::Vec2 p = env.pose().position();
  const double held = env.Step(turn).reward;
  const double progress = (geometry::Distance(p, problem.goal) -
                           geometry::Distance(env.pose().position(), problem.goal)) /
                          problem.lattice_spacing;
  EXPECT_NEAR(held, progress - options.step_cost, 1e-12);  // the same speeds again: no cost
  const geometry::Vec2 q = env.pose().position();
  const double other[2] = {0.8, 0.4};
  const double changed = env.Step(other).reward;
  const double progress2 = (geometry::Distance(q, problem.goal) -
                            geometry::Distance(env.pose().position(), problem.goal)) /
                           problem.lattice_spacing;
  EXPECT_NEAR(changed, progress2 - options.step_cost - 0.5 * (0.4 + 0.4), 1e-12);
}

TEST(DistanceField, TheGeodesicGoesAroundWallsAndNeverUndercutsTheEuclidean) {
  // A wall from the left bound to x = 35 between start and goal.
  const auto problem = testing::SmallProblem(0.0, {geometry::Box{0, 20, 35, 25}});
  const DistanceField geodesic(problem, DistanceKind::kGeodesic);
  const DistanceField euclid(problem, DistanceKind::kEuclidean);
  const geometry::Vec2 below{10, 10};
  // Around the wall's end at x = 35 (+ the robot radius): about 2 * 26 + 25, not 35.
  EXPECT_GT(geodesic.At(below), 60.0);
  EXPECT_NEAR(euclid.At(below), std::hypot(5.0, 35.0), 1e-12);
  // At the lattice points (between them the interpolation renormalises over the corners that
  // are states, which can undercut near a wall).
  for (double x = 5; x <= 45; x += 5) {
    for (double y = 5; y <= 45; y += 5) {
      if (!problem.world->IsValid(geometry::Vec2{x, y})) continue;
      EXPECT_GE(geodesic.At({x, y}) + 1e-9, euclid.At({x, y})) << x << "," << y;
    }
  }
  // Below the wall the descent points toward the wall's open end (east), not at the goal.
  EXPECT_LT(std::abs(geodesic.DescentDirection(below)), kPi / 3);
  const DistanceField margin(problem, DistanceKind::kGeodesic, 5.0);
  EXPECT_GE(margin.At(below), geodesic.At(below));
}

TEST(DriveEnv, SetEpisodeStartsAtItsPoseAndEndsWithinItsToleranceOfItsGoal) {
  const auto problem = testing::SmallProblem();
  DriveEnvOptions options;
  options.distance = DistanceKind::kEuclidean;
  options.distance_scale = 15.0;
  DriveEnv env(problem, options);
  env.SetEpisode({10, 40, 0.0}, {20, 40}, 1.0, 3);
  EXPECT_DOUBLE_EQ(env.pose().x, 10.0);
  float obs[23];
  env.Observe(obs);
  EXPECT_FLOAT_EQ(obs[0], 10.0f / 15.0f);  // the fixed scale, not the bounds diagonal
  EXPECT_NEAR(obs[2], 1.0f, 1e-6);         // the waypoint straight ahead
  const double straight[2] = {1.0, 1.0};
  EXPECT_EQ(env.Step(straight).outcome, DriveOutcome::kMoving);
  const DriveStep second = env.Step(straight);
  EXPECT_EQ(second.outcome, DriveOutcome::kGoal);  // cut where it enters the tolerance
  EXPECT_NEAR(env.pose().x, 19.0, 1e-6);
  EXPECT_NEAR(second.length, 4.0, 1e-6);
  // The collision rule's return goes to the episode's start, not the problem's.
  env.Reset();
  EXPECT_DOUBLE_EQ(env.pose().y, 40.0);
  // Its own step limit.
  const double still[2] = {0.0, 0.0};
  env.Step(still);
  env.Step(still);
  EXPECT_EQ(env.Step(still).outcome, DriveOutcome::kTimeLimit);
}

TEST(DriveEnv, AnotherGoalNeedsEuclideanDistanceAndAFixedScaleIsInTheLayout) {
  const auto problem = testing::SmallProblem();
  DriveEnv geodesic(problem, {});
  EXPECT_THROW(geodesic.SetEpisode(problem.start, {20, 40}, 1.0, 10), std::invalid_argument);
  geodesic.SetEpisode({10, 5, 0.0}, problem.goal, 1.0, 10);  // the problem's goal is fine
  DriveEnvOptions scaled;
  scaled.distance = DistanceKind::kEuclidean;
  EXPECT_EQ(scaled.ObservationLayout(),
            "distance:euclidean,bearing:2,heading_error:2,wheels:2,rays:16@50");
  scaled.distance_scale = 15;
  EXPECT_EQ(scaled.ObservationLayout(),
            "distance:euclidean/15,bearing:2,heading_error:2,wheels:2,rays:16@50");
}

TEST(DriveEnvOptions, ValidateNamesTheBadField) {
  DriveEnvOptions o;
  EXPECT_EQ(o.Validate(), "");
  o.dt = 0;
  EXPECT_NE(o.Validate().find("dt"), std::string::npos);
  o = {};
  o.discount = 1.0;
  EXPECT_NE(o.Validate().find("discount"), std::string::npos);
  o = {};
  o.distance_scale = -1.0;
  EXPECT_NE(o.Validate().find("distance_scale"), std::string::npos);
}

}  // namespace
}  // namespace planbench::learners
