#include "learners/hrl/hop_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <utility>

#include "geometry/world.h"
#include "learners/registry.h"
#include "maps/generator.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "outcome_cases.h"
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
  const nn::MlpShape shape{env.ObservationSize(), defaults.ddpg.hidden, 2};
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

// A training of 60 hops on generated scenes 1 and 2, judged twice on 20 hops of scene 101.
HopTrainingOptions SmallTraining() {
  HopTrainingOptions o;
  o.train_scene_seeds = {1, 2};
  o.held_out_scene_seeds = {101};
  o.held_out_hops = 20;
  o.max_episodes = 60;
  o.eval_interval = 30;
  return o;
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
  EXPECT_THROW(TrainHopController(o, 1, Clock::now(), ""), method::ConfigError);
}

// A short training run (a fixed budget of hops, not of time): the file it writes loads back
// as the same actor, and files of another layout or shape are refused naming both.
TEST(HopTraining, SavesAControllerThatLoadsBackDrivingTheSameHops) {
  const HopTrainingOptions o = SmallTraining();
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
    } catch (const method::ConfigError& e) {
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

// The seed-based entry point is the problem-based one on the generated scenes: the same actor
// from the same seed; only what the file says it was trained on differs (seeds, or names).
TEST(HopTraining, OnGivenProblemsTrainsTheSameActorAsOnTheirSeedsAndNamesTheScenes) {
  const HopTrainingOptions o = SmallTraining();
  const auto far = DeadlineAfter(Clock::now(), 600.0);
  const HopTrainingResult by_seeds = TrainHopController(o, 3, far, "");
  std::vector<maps::Scene> scenes;
  std::vector<geometry::Problem> problems;
  for (const uint64_t s : o.train_scene_seeds)
    scenes.push_back(maps::GenerateRandomScene(s, o.scenes));
  for (const auto& scene : scenes) problems.push_back(scene.MakeProblem(scene.BuildWorld()));
  const std::string file = ::testing::TempDir() + "hop_given.controller";
  const HopTrainingResult given = TrainHopController({&problems[0], &problems[1]}, o, 3, far, file);
  EXPECT_EQ(given.episodes, by_seeds.episodes);
  EXPECT_EQ(given.env_steps, by_seeds.env_steps);
  EXPECT_DOUBLE_EQ(given.held_out_success, by_seeds.held_out_success);
  EXPECT_EQ(given.controller->file().actor_parameters,
            by_seeds.controller->file().actor_parameters);
  EXPECT_EQ(by_seeds.controller->file().train_scene_seeds, (std::vector<uint64_t>{1, 2}));
  EXPECT_EQ(by_seeds.controller->file().train_scenes, "");
  const auto loaded = LoadHopController(file);
  EXPECT_EQ(loaded->file().train_scenes, "random-1+random-2");
  EXPECT_TRUE(loaded->file().train_scene_seeds.empty());
  EXPECT_NE(loaded->Describe().find("on scenes random-1+random-2"), std::string::npos)
      << loaded->Describe();
  EXPECT_THROW(TrainHopController({}, o, 3, far, ""), method::ConfigError);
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

struct HopCounts {
  int hops = 0, arrived = 0, collided = 0;
};

// The committed controller (experiments/controllers/hrl-ddpg.controller, embedded at build
// time) on a scene it never saw: 300 fixed hops of 1 and 3 spacings in its free space, every
// trace checked exactly, arcs included.
HopCounts DriveBuiltinOn(const std::string& scene) {
  const auto controller = BuiltinHopController();
  const Loaded l = Load(scene);
  const HopTrainingOptions options;
  const auto hops = SampleHops(l.problem, options, 300, 2026);
  EXPECT_EQ(hops.size(), 300u);
  HopCounts c;
  for (const HopTask& h : hops) {
    geometry::Path trace{h.from};
    const HopResult r =
        controller->Drive(l.problem, h.from, h.waypoint, options.tolerance, h.max_steps, &trace);
    ++c.hops;
    c.arrived += r.outcome == HopOutcome::kArrived;
    c.collided += r.outcome == HopOutcome::kCollision;
    if (r.outcome == HopOutcome::kArrived) {
      EXPECT_LE(geometry::Distance(r.end.position(), h.waypoint), options.tolerance + 1e-9);
    }
    EXPECT_EQ(trace.size() > 1, r.steps > 0);
    EXPECT_EQ(testing::ExactTrajectoryCheck(trace, l.scene.robot.radius, l.scene.bounds,
                                            l.scene.obstacles),
              "")
        << scene;
  }
  std::printf("[ builtin  ] %s: %d of %d hops arrived, %d collided\n", scene.c_str(), c.arrived,
              c.hops, c.collided);
  return c;
}

TEST(BuiltinHopController, DrivesHeldOutHopsOnP1AndEveryTraceIsExactlyCollisionFree) {
  EXPECT_NE(BuiltinHopController()->Describe().find("builtin"), std::string::npos);
  // The file's held-out rate (on generated scenes) is >= 99 %; P1, a maze the controller never
  // saw, is held to 95 % (the committed controller: 300 of 300).
  EXPECT_GE(DriveBuiltinOn("P1").arrived, 285);
}

TEST(BuiltinHopController, DrivesHeldOutHopsOnP2AndP3) {
  // The committed controller: 300 of 300 on each.
  EXPECT_GE(DriveBuiltinOn("P2").arrived, 285);
  EXPECT_GE(DriveBuiltinOn("P3").arrived, 285);
}

// The first option of an hrl-ddpg episode starts at the scene's start: on P1-P3 a pose whose
// disc touches two walls, heading along one of them, where any arc that curves toward a wall
// collides. From each, every lattice option of 1 and 3 spacings whose straight segment is free
// (18 in all). Controllers trained without wall-touching starts arrived at none of them: their
// small clockwise drift collides with a wall on the right at once.
TEST(BuiltinHopController, LeavesTheWallTouchingStartsOfP1ToP3) {
  const auto controller = BuiltinHopController();
  const HopTrainingOptions options;
  int options_total = 0, arrived = 0;
  for (const char* name : {"P1", "P2", "P3"}) {
    const Loaded l = Load(name);
    const Pose2 start = l.problem.start;
    for (const int k : {1, 3}) {
      for (const auto& d :
           {std::pair{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}) {
        const Pose2 to{start.x + k * l.problem.lattice_spacing * d.first,
                       start.y + k * l.problem.lattice_spacing * d.second, start.theta};
        if (!l.problem.world->IsValid(to) || !l.problem.world->IsMotionValid(start, to)) continue;
        geometry::Path trace{start};
        const double length = geometry::Distance(start.position(), to.position());
        const HopResult r =
            controller->Drive(l.problem, start, to.position(), options.tolerance,
                              HopMaxSteps(options, l.problem.robot, length), &trace);
        ++options_total;
        arrived += r.outcome == HopOutcome::kArrived;
        EXPECT_EQ(testing::ExactTrajectoryCheck(trace, l.scene.robot.radius, l.scene.bounds,
                                                l.scene.obstacles),
                  "");
        std::printf("[ start    ] %s %+d,%+d x%d steps %ld end %.3f,%.3f: %s\n", name, d.first,
                    d.second, k, r.steps, r.end.x, r.end.y,
                    r.outcome == HopOutcome::kArrived     ? "arrived"
                    : r.outcome == HopOutcome::kCollision ? "collided"
                                                          : "timed out");
      }
    }
  }
  std::printf("[ start    ] %d of %d options arrived\n", arrived, options_total);
  EXPECT_EQ(arrived, options_total);
}

// With this controller as its low level (hrl-ddpg's defaults: controller=builtin), hrl-ddpg
// leaves the wall-touching starts and reaches the goal on P1-P3, seeds 1-2, within an episode
// budget (outcome_cases.h: so the outcome does not depend on the load, and at least twice the
// largest count of seeds 1-30); every trajectory exactly free.
TEST(BuiltinHopController, CarriesHrlDdpgToTheGoalOnP1ToP3) {
  for (const char* name : {"P1", "P2", "P3"}) {
    const Loaded l = Load(name);
    const testing::OutcomeCase& c = testing::FindOutcomeCase(std::string("hrl-ddpg/") + name);
    for (const uint64_t seed : c.seeds) {
      const auto m = testing::MakeOutcomeMethod(c);
      ASSERT_EQ(m->Validate(), "");
      const auto r = m->Solve(l.problem, testing::OutcomeBudget(c), seed);
      ASSERT_EQ(r.status, method::Status::kExact) << name << " seed " << seed << ": " << r.note;
      EXPECT_NE(r.note.find("ddpg hop controller"), std::string::npos) << r.note;
      ASSERT_FALSE(r.path.empty());
      EXPECT_TRUE(l.problem.InGoal(r.path.back()));
      EXPECT_EQ(testing::ExactTrajectoryCheck(r.path, l.scene.robot.radius, l.scene.bounds,
                                              l.scene.obstacles),
                "")
          << name << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace planbench::learners
