#include "learners/ddpg/hop_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "geometry/errors.h"
#include "geometry/world.h"
#include "maps/scene.h"
#include "support/exact_geometry.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

using geometry::Pose2;
using geometry::Vec2;

using Loaded = testing::SharedScene;

Loaded Load(const std::string& scene) { return testing::LoadSharedScene(scene); }

// A controller whose actor ignores its input and outputs tanh(bias) on both wheels: zero
// weights, the output bias set (every parameter of the last layer's bias is the tail).
std::unique_ptr<DdpgWaypointController> ConstantController(float bias) {
  const HopTrainingOptions defaults;
  const DriveEnvOptions env = defaults.EnvOptions();
  const nn::MlpShape shape{7 + env.rays, defaults.ddpg.hidden, 2};
  HopControllerFile f;
  f.observation = env.ObservationLayout();
  f.actor = shape.ToString();
  f.dt = env.dt;
  f.rays = env.rays;
  f.ray_range = env.ray_range;
  f.hop_scale = defaults.hop_scale;
  f.tolerance = defaults.tolerance;
  f.actor_parameters.assign(shape.num_parameters(), 0.0f);
  f.actor_parameters[shape.num_parameters() - 1] = bias;
  f.actor_parameters[shape.num_parameters() - 2] = bias;
  return std::make_unique<DdpgWaypointController>(f, "test");
}

TEST(HopSampling, HopsStartNearALatticePointAndEndAtACompassOffsetOverAFreeSegment) {
  const Loaded l = Load("P1");
  const HopTrainingOptions options;
  const auto hops = SampleHops(l.problem, options, 200, 5);
  ASSERT_EQ(hops.size(), 200u);
  const double s = l.problem.lattice_spacing;
  int long_hops = 0;
  for (const HopTask& h : hops) {
    // The waypoint is a lattice point; the start lies within the tolerance of the lattice
    // point the offset is counted from.
    const double wi = (h.waypoint.x - l.problem.lattice_origin.x) / s;
    const double wj = (h.waypoint.y - l.problem.lattice_origin.y) / s;
    EXPECT_NEAR(wi, std::round(wi), 1e-9);
    EXPECT_NEAR(wj, std::round(wj), 1e-9);
    const double dx = h.waypoint.x - h.from.x, dy = h.waypoint.y - h.from.y;
    const double ki = std::round(dx / s), kj = std::round(dy / s);
    EXPECT_LE(std::hypot(dx - ki * s, dy - kj * s), options.tolerance + 1e-9);
    const double k = std::max(std::abs(ki), std::abs(kj));
    EXPECT_TRUE(k == 1 || k == 3) << ki << "," << kj;
    EXPECT_TRUE(ki == 0 || kj == 0 || std::abs(ki) == std::abs(kj)) << ki << "," << kj;
    long_hops += k == 3;
    EXPECT_TRUE(testing::ExactSegmentFree(h.from.position(), h.waypoint, l.scene.robot.radius,
                                          l.scene.bounds, l.scene.obstacles));
    EXPECT_EQ(h.max_steps, HopMaxSteps(options, l.problem.robot,
                                       geometry::Distance(h.from.position(), h.waypoint)));
  }
  EXPECT_GT(long_hops, 40);
  EXPECT_LT(long_hops, 160);
}

TEST(DdpgWaypointController, ACollidingArcIsNotDrivenAndTheHopEndsBeforeIt) {
  const auto problem = testing::SmallProblem(geometry::kPi);  // facing the left bound
  const auto forward = ConstantController(10.0f);             // both wheels at full speed
  geometry::Path trace;
  const HopResult r = forward->Drive(problem, problem.start, {20, 5}, 1.0, 20, &trace);
  EXPECT_EQ(r.outcome, HopOutcome::kCollision);
  EXPECT_EQ(r.steps, 0);
  EXPECT_TRUE(trace.empty());
  EXPECT_DOUBLE_EQ(r.end.x, problem.start.x);
  EXPECT_DOUBLE_EQ(r.length, 0.0);
}

TEST(DdpgWaypointController, AStandingActorTimesOutAfterMaxStepsAndArrivesWhereItStarts) {
  const auto problem = testing::SmallProblem();
  const auto still = ConstantController(0.0f);
  const HopResult r = still->Drive(problem, problem.start, {15, 5}, 1.0, 7, nullptr);
  EXPECT_EQ(r.outcome, HopOutcome::kTimeout);
  EXPECT_EQ(r.steps, 7);
  EXPECT_DOUBLE_EQ(r.length, 0.0);
  const HopResult here = still->Drive(problem, problem.start, {5.5, 5}, 1.0, 7, nullptr);
  EXPECT_EQ(here.outcome, HopOutcome::kArrived);
  EXPECT_EQ(here.steps, 0);
}

TEST(DdpgWaypointController, DrivingStraightArrivesAndTheTraceIsOneUnitApartEndingAtTheEnd) {
  const auto problem = testing::SmallProblem();  // start (5, 5) heading +x
  const auto forward = ConstantController(10.0f);
  geometry::Path trace;
  const HopResult r = forward->Drive(problem, problem.start, {15, 5}, 1.0, 10, &trace);
  EXPECT_EQ(r.outcome, HopOutcome::kArrived);
  EXPECT_EQ(r.steps, 2);  // 5 units a step, the second cut where it enters the tolerance
  EXPECT_NEAR(r.end.x, 14.0, 1e-6);
  EXPECT_NEAR(r.length, 9.0, 1e-6);
  ASSERT_FALSE(trace.empty());
  EXPECT_DOUBLE_EQ(trace.back().x, r.end.x);
  geometry::Path full{problem.start};
  full.insert(full.end(), trace.begin(), trace.end());
  EXPECT_EQ(testing::ExactTrajectoryCheck(full, problem.robot.radius, problem.world->bounds(),
                                          problem.world->obstacles()),
            "");
}

TEST(HopTraining, RefusesBadOptionsNamingTheField) {
  HopTrainingOptions o;
  o.hop_spacings = {};
  EXPECT_NE(o.Validate().find("hop_spacings"), std::string::npos);
  o = HopTrainingOptions{};
  o.held_out_scene_seeds = {3};
  EXPECT_NE(o.Validate().find("also a training seed"), std::string::npos);
  o = HopTrainingOptions{};
  o.success_threshold = 1.5;
  EXPECT_NE(o.Validate().find("success_threshold"), std::string::npos);
  o = HopTrainingOptions{};
  o.ddpg.env.field_use = DriveFieldUse::kReward;
  EXPECT_NE(o.Validate().find("potential_field"), std::string::npos);
  EXPECT_THROW(TrainHopController(o, 1, Clock::now(), ""), geometry::ConfigError);
}

// A short training run (a fixed budget of hops, not of time): the file it writes loads back
// as the same actor, and files of another layout or shape are refused naming both.
TEST(HopTraining, SavesAControllerThatLoadsBackDrivingTheSameHops) {
  HopTrainingOptions o;
  o.train_scene_seeds = {1, 2};
  o.held_out_scene_seeds = {101};
  o.held_out_hops = 20;
  o.max_episodes = 60;
  o.eval_interval = 30;
  const std::string file = ::testing::TempDir() + "hop.controller";
  const auto far = DeadlineAfter(Clock::now(), 600.0);
  const HopTrainingResult r = TrainHopController(o, 3, far, file);
  EXPECT_EQ(r.episodes, 60);
  EXPECT_EQ(r.evaluations, 2);
  EXPECT_EQ(r.held_out_hops, 20);
  ASSERT_NE(r.controller, nullptr);
  const auto loaded = LoadHopController(file);
  EXPECT_EQ(loaded->file().train_scene_seeds, (std::vector<uint64_t>{1, 2}));
  EXPECT_EQ(loaded->file().episodes, 60);
  EXPECT_DOUBLE_EQ(loaded->file().held_out_success, r.held_out_success);
  EXPECT_EQ(loaded->file().actor_parameters, r.controller->file().actor_parameters);
  EXPECT_NE(loaded->Describe().find(file), std::string::npos);
  const Loaded p1 = Load("P1");
  for (const HopTask& h : SampleHops(p1.problem, o, 10, 9)) {
    geometry::Path a, b;
    const HopResult ra = r.controller->Drive(p1.problem, h.from, h.waypoint, 1.25, 20, &a);
    const HopResult rb = loaded->Drive(p1.problem, h.from, h.waypoint, 1.25, 20, &b);
    EXPECT_EQ(ra.outcome, rb.outcome);
    EXPECT_EQ(ra.steps, rb.steps);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].x, b[i].x);
  }

  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  auto refused = [&](const std::string& from, const std::string& to) {
    std::string changed = text.str();
    const size_t at = changed.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    changed.replace(at, from.size(), to);
    const std::string other = ::testing::TempDir() + "hop_other.controller";
    std::ofstream(other) << changed;
    std::string what;
    try {
      LoadHopController(other);
    } catch (const geometry::ConfigError& e) {
      EXPECT_EQ(e.file(), other);
      EXPECT_GT(e.line(), 1);
      what = e.what();
    }
    std::remove(other.c_str());
    return what;
  };
  const std::string shape = refused("actor 23-64-64-2", "actor 23-32-32-2");
  EXPECT_NE(shape.find("23-32-32-2"), std::string::npos) << shape;
  EXPECT_NE(shape.find("23-64-64-2"), std::string::npos) << shape;
  const std::string layout = refused("rays:16@50", "rays:8@50");
  EXPECT_NE(layout.find("rays:8@50"), std::string::npos) << layout;
  EXPECT_NE(layout.find("rays:16@50"), std::string::npos) << layout;
  EXPECT_NE(refused("actor_parameters 5826", "actor_parameters 5825").find("5826"),
            std::string::npos);
  std::remove(file.c_str());
}

// Drive keeps its state on the stack: two threads sharing one controller drive the same hops
// as one thread does.
TEST(DdpgWaypointController, SeveralThreadsSharingOneControllerDriveTheSameHops) {
  const auto controller = BuiltinHopController();
  const Loaded p1 = Load("P1");
  const auto hops = SampleHops(p1.problem, HopTrainingOptions{}, 40, 11);
  auto drive_all = [&](std::vector<HopResult>* out) {
    for (const HopTask& h : hops) {
      out->push_back(controller->Drive(p1.problem, h.from, h.waypoint, 1.25, h.max_steps, nullptr));
    }
  };
  std::vector<HopResult> alone, a, b;
  drive_all(&alone);
  std::thread ta(drive_all, &a), tb(drive_all, &b);
  ta.join();
  tb.join();
  ASSERT_EQ(a.size(), alone.size());
  ASSERT_EQ(b.size(), alone.size());
  for (size_t i = 0; i < alone.size(); ++i) {
    EXPECT_EQ(a[i].steps, alone[i].steps);
    EXPECT_EQ(b[i].steps, alone[i].steps);
    EXPECT_EQ(a[i].end.x, alone[i].end.x);
    EXPECT_EQ(b[i].end.y, alone[i].end.y);
  }
}

// The committed controller (experiments/controllers/hrl-ddpg.controller, embedded at build
// time) on a scene it never saw: 300 fixed hops of 1 and 3 spacings in P1's free space.
TEST(BuiltinHopController, DrivesHeldOutHopsOnP1AndEveryTraceIsExactlyCollisionFree) {
  const auto controller = BuiltinHopController();
  EXPECT_NE(controller->Describe().find("builtin"), std::string::npos);
  const Loaded p1 = Load("P1");
  const HopTrainingOptions options;
  const auto hops = SampleHops(p1.problem, options, 300, 2026);
  ASSERT_EQ(hops.size(), 300u);
  int arrived = 0, collided = 0;
  for (const HopTask& h : hops) {
    geometry::Path trace{h.from};
    const HopResult r =
        controller->Drive(p1.problem, h.from, h.waypoint, options.tolerance, h.max_steps, &trace);
    arrived += r.outcome == HopOutcome::kArrived;
    collided += r.outcome == HopOutcome::kCollision;
    if (r.outcome == HopOutcome::kArrived) {
      EXPECT_LE(geometry::Distance(r.end.position(), h.waypoint), options.tolerance + 1e-9);
    }
    EXPECT_EQ(trace.size() > 1, r.steps > 0);
    EXPECT_EQ(testing::ExactTrajectoryCheck(trace, p1.scene.robot.radius, p1.scene.bounds,
                                            p1.scene.obstacles),
              "");
  }
  // The file's held-out rate (on generated scenes) is >= 99 %; P1, a maze the controller never
  // saw, is held to 95 % (the committed controller: 297 of 300).
  EXPECT_GE(arrived, 285) << "collided " << collided;
  std::printf("[ builtin  ] P1: %d of %zu hops arrived, %d collided\n", arrived, hops.size(),
              collided);
}

}  // namespace
}  // namespace planbench::learners
