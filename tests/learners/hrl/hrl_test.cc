#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/world.h"
#include "learners/hrl/high_level.h"
#include "learners/hrl/hop_controller.h"
#include "learners/hrl/hrl_method.h"
#include "learners/hrl/option_table.h"
#include "learners/hrl/scripted_controller.h"
#include "learners/registry.h"
#include "maps/generator.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "outcome_cases.h"
#include "support/exact_geometry.h"
#include "support/run_command.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

using Loaded = testing::SharedScene;

Loaded Load(const std::string& scene) { return testing::LoadSharedScene(scene); }

std::unique_ptr<method::Method> MakeHrl(
    const std::vector<std::pair<std::string, std::string>>& set = {}) {
  for (const auto& info : LearnerMethods()) {
    if (info.name != "hrl-ddpg") continue;
    auto m = info.make();
    for (const auto& [k, v] : set) EXPECT_EQ(m->params().Set(k, v), "") << k << "=" << v;
    return m;
  }
  ADD_FAILURE() << "hrl-ddpg is not registered";
  return nullptr;
}

method::Budget Episodes(long episodes) {
  method::Budget b;
  b.time_limit_s = 600;  // far away: the outcome depends on the seed, not on the load
  b.max_episodes = episodes;
  return b;
}

TEST(SmdpBackup, DiscountsTheNextValueByGammaToTheOptionsDuration) {
  const double next[4] = {-3.0, -1.5, -7.0, -2.0};
  // r + gamma^tau max Q(s', .) = -2 + 0.9^2.5 * (-1.5), then half way from Q = -10 to it.
  const double target = -2.0 + std::pow(0.9, 2.5) * -1.5;
  EXPECT_NEAR(SmdpBackup(-10.0, 0.5, -2.0, 0.9, 2.5, next, 4, false), -10.0 + 0.5 * (target + 10.0),
              1e-12);
  // tau = 1 is the one-step Q-learning backup.
  EXPECT_NEAR(SmdpBackup(0.0, 1.0, -2.0, 0.9, 1.0, next, 4, false), -2.0 + 0.9 * -1.5, 1e-12);
  // No bootstrap at a terminal option.
  EXPECT_DOUBLE_EQ(SmdpBackup(-10.0, 1.0, -30.0, 0.9, 3.0, next, 4, true), -30.0);
}

TEST(ScriptedController, TurnsInPlaceThenDrivesExactlyOntoTheWaypoint) {
  const auto problem = testing::SmallProblem();
  const ScriptedWaypointController c(0.5);
  geometry::Path trace;
  // North from (5, 5) heading east: a quarter turn at 2 v / L = 2.5 rad/s (0.63 s: 2 steps),
  // then 15 units at 10 units/s (1.5 s: 3 steps).
  const HopResult hop = c.Drive(problem, problem.start, {5, 20}, 1.0, 100, &trace);
  ASSERT_EQ(hop.outcome, HopOutcome::kArrived);
  EXPECT_EQ(hop.steps, 5);
  EXPECT_NEAR(hop.length, 15.0, 1e-9);
  EXPECT_NEAR(hop.turning, geometry::kPi / 2, 1e-9);
  EXPECT_NEAR(hop.end.x, 5.0, 1e-9);
  EXPECT_NEAR(hop.end.y, 20.0, 1e-9);
  ASSERT_FALSE(trace.empty());
  EXPECT_NEAR(geometry::Distance(trace.back(), hop.end), 0.0, 1e-12);
  geometry::Path path{problem.start};
  path.insert(path.end(), trace.begin(), trace.end());
  EXPECT_EQ(testing::ExactTrajectoryCheck(path, problem.robot.radius, problem.world->bounds(),
                                          problem.world->obstacles()),
            "");
}

TEST(ScriptedController, StopsBeforeAnArcThatCollidesAndTimesOutAfterItsSteps) {
  const auto problem = testing::SmallProblem();
  const ScriptedWaypointController c(0.5);
  // Straight through the box [20, 30]^2.
  const HopResult blocked = c.Drive(problem, {10, 25, 0}, {40, 25}, 1.0, 100, nullptr);
  EXPECT_EQ(blocked.outcome, HopOutcome::kCollision);
  EXPECT_TRUE(problem.world->IsValid(blocked.end));
  EXPECT_LT(blocked.end.x, 20.0 - problem.robot.radius);
  const HopResult late = c.Drive(problem, problem.start, {5, 40}, 1.0, 2, nullptr);
  EXPECT_EQ(late.outcome, HopOutcome::kTimeout);
  EXPECT_EQ(late.steps, 2);
}

TEST(HighLevelLearner, AnOptionsDurationIsItsDrivenTimeInStraightLatticeMoves) {
  const auto problem = testing::SmallProblem();
  LatticeMdpOptions o;  // headings 1, actions E, N, W, S, step 1
  const LatticeMdp mdp(problem, o);
  const ScriptedWaypointController c(0.5);
  HighLevelLearner learner(problem, mdp, EpisodeOptions{}, HighLevelOptions{}, c, 1,
                           Clock::now() + std::chrono::hours(1));
  const int s = mdp.start_state();
  // East: 5 units straight at 10 units/s, one 0.5 s step = one straight lattice move.
  const OptionStep east = learner.Execute(s, 0, problem.start, nullptr);
  ASSERT_EQ(east.end, OptionEnd::kArrived);
  EXPECT_DOUBLE_EQ(east.tau, 1.0);
  EXPECT_DOUBLE_EQ(east.reward, mdp.Step(s, 0).reward);
  EXPECT_EQ(east.next, mdp.Step(s, 0).next);
  // North: a quarter turn first (2 steps) and the move (1 step): three moves' time.
  const OptionStep north = learner.Execute(s, 1, problem.start, nullptr);
  ASSERT_EQ(north.end, OptionEnd::kArrived);
  EXPECT_DOUBLE_EQ(north.tau, 3.0);
  // West of the start leaves the bounds: the lattice already knows, nothing is driven.
  const OptionStep west = learner.Execute(s, 2, problem.start, nullptr);
  EXPECT_EQ(west.end, OptionEnd::kLatticeBlocked);
  EXPECT_EQ(west.hop.steps, 0);
  EXPECT_DOUBLE_EQ(west.reward, mdp.Step(s, 2).reward);
}

TEST(HrlDdpgMethod, IsRegisteredKinematicAndDeclaresTheLatticeAndLowLevelParameters) {
  const auto m = MakeHrl();
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->capabilities().kinematic);
  EXPECT_TRUE(m->capabilities().learns);
  for (const char* name :
       {"actions", "step", "headings", "potential_field", "discount", "collision_penalty",
        "learning_rate", "replay_sweeps", "low_level", "controller", "waypoint_tolerance",
        "option_max_steps", "save", "policy"}) {
    EXPECT_TRUE(m->params().Has(name)) << name;
  }
  const auto values = m->params().Values();
  EXPECT_EQ(values.at("actions"), "4");
  EXPECT_EQ(values.at("step"), "3");
  EXPECT_EQ(values.at("headings"), "8");
  EXPECT_EQ(values.at("potential_field"), "off");
  EXPECT_EQ(values.at("low_level"), "ddpg");
  EXPECT_EQ(values.at("controller"), "builtin");
  EXPECT_EQ(m->Validate(), "");
  EXPECT_EQ(m->policy_parameter(), "controller");
}

TEST(HrlDdpgMethod, RefusesACombinationThatCannotRunNamingTheParameter) {
  const std::string train =
      MakeHrl({{"low_level", "scripted"}, {"controller", "train"}})->Validate();
  EXPECT_NE(train.find("controller"), std::string::npos) << train;
  const auto m = MakeHrl();
  EXPECT_NE(m->params().Set("waypoint_tolerance", "0"), "");
  EXPECT_NE(m->params().Set("low_level", "pid"), "");
  const std::string missing =
      MakeHrl({{"low_level", "scripted"}, {"policy", ::testing::TempDir() + "/no_such_hrl.txt"}})
          ->Validate();
  EXPECT_NE(missing.find("policy"), std::string::npos) << missing;
  // A controller FILE is read when the parameter is set (Validate has no side effects): a
  // missing one is refused before any run.
  const std::string no_controller =
      MakeHrl()->params().Set("controller", ::testing::TempDir() + "/no_such.controller");
  EXPECT_NE(no_controller.find("controller: "), std::string::npos) << no_controller;
  EXPECT_NE(no_controller.find("no_such.controller"), std::string::npos) << no_controller;
}

// The default low level, the built-in ddpg controller, end to end: an open room with one box
// (the start and goal off the walls), seed 1, an episode budget; every option driven by the
// actor, the trajectory exactly collision-free.
TEST(HrlDdpgOutcome, TheBuiltinDdpgControllerDrivesTheHighLevelsWaypointsToTheGoal) {
  const testing::OutcomeCase& c = testing::FindOutcomeCase("hrl-ddpg/open_room");
  const auto scene =
      maps::LoadScene(std::string(PLANBENCH_TEST_RESOURCES) + "/scenes/" + c.problem + ".yaml");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  const auto r =
      testing::MakeOutcomeMethod(c)->Solve(problem, testing::OutcomeBudget(c), c.seeds.at(0));
  ASSERT_EQ(r.status, method::Status::kExact) << r.note;
  EXPECT_NE(r.note.find("ddpg hop controller"), std::string::npos) << r.note;
  ASSERT_FALSE(r.path.empty());
  EXPECT_TRUE(problem.InGoal(r.path.back()));
  EXPECT_EQ(
      testing::ExactTrajectoryCheck(r.path, scene.robot.radius, scene.bounds, scene.obstacles), "");
  EXPECT_GT(r.extra.at("control_steps"), r.extra.at("path_steps"));
  EXPECT_EQ(r.extra.at("controller_train_s"), 0.0);
}

// One scripted hrl-ddpg run of the case on P1: converged, on an exactly free trajectory.
void ExpectScriptedRunOnP1(const Loaded& l, const testing::OutcomeCase& c, uint64_t seed) {
  SCOPED_TRACE("seed " + std::to_string(seed));
  const auto r = testing::MakeOutcomeMethod(c)->Solve(l.problem, testing::OutcomeBudget(c), seed);
  ASSERT_EQ(r.status, method::Status::kExact) << r.note;
  ASSERT_FALSE(r.path.empty());
  EXPECT_DOUBLE_EQ(r.path.front().x, l.problem.start.x);
  EXPECT_DOUBLE_EQ(r.path.front().y, l.problem.start.y);
  EXPECT_TRUE(l.problem.InGoal(r.path.back()));
  EXPECT_EQ(testing::ExactTrajectoryCheck(r.path, l.scene.robot.radius, l.scene.bounds,
                                          l.scene.obstacles),
            "");
  ASSERT_TRUE(r.convergence_episodes.has_value());
  // P1's shortest option sequence under M4 is 23 moves (learners/README.md).
  EXPECT_GE(r.extra.at("path_steps"), 23.0);
  EXPECT_LE(r.extra.at("path_steps"), 30.0);
  EXPECT_GT(r.extra.at("control_steps"), r.extra.at("path_steps"));
  EXPECT_EQ(r.extra.at("controller_train_s"), 0.0);
  for (const char* key : {"options", "option_collisions", "option_timeouts", "episodes"}) {
    EXPECT_TRUE(r.extra.count(key)) << key;
  }
  EXPECT_FALSE(r.learning_curve.empty());
}

// The fast case of the default tests: P1 with the scripted low level, seeds 1 and 2, an
// episode budget (outcome_cases.h); the driven trajectory passes the FCL-independent exact arc
// check.
TEST(HrlDdpgOutcome, ReachesTheGoalOnP1WithTheScriptedLowLevelOnAnExactlyCollisionFreeTrajectory) {
  const testing::OutcomeCase& c = testing::FindOutcomeCase("hrl-ddpg/scripted/P1");
  const Loaded l = Load(c.problem);
  for (const uint64_t seed : c.seeds) ExpectScriptedRunOnP1(l, c, seed);
}

TEST(HrlDdpgPolicy, ASavedHighLevelTablePlansWithoutTrainingAndIsRefusedElsewhere) {
  const testing::OutcomeCase& c = testing::FindOutcomeCase("hrl-ddpg/scripted/P1");
  const Loaded p1 = Load(c.problem);
  const std::string file = ::testing::TempDir() + "/hrl_table.txt";
  const auto trained = testing::MakeOutcomeMethod(c, {{"save", file}})
                           ->Solve(p1.problem, testing::OutcomeBudget(c), c.seeds.back());
  ASSERT_EQ(trained.status, method::Status::kExact) << trained.note;
  auto replay = MakeHrl({{"low_level", "scripted"}, {"policy", file}});
  ASSERT_EQ(replay->Validate(), "");
  const auto r = replay->Solve(p1.problem, Episodes(3000), 9);
  EXPECT_EQ(r.status, method::Status::kExact) << r.note;
  EXPECT_EQ(r.extra.at("episodes"), 0.0);
  EXPECT_EQ(r.extra.at("options"), 0.0);
  EXPECT_NE(r.note.find("no training"), std::string::npos) << r.note;
  EXPECT_EQ(r.path.size(), trained.path.size());
  EXPECT_EQ(r.extra.at("path_steps"), trained.extra.at("path_steps"));
  // Another scene: refused, naming both.
  const Loaded p2 = Load("P2");
  try {
    replay->Solve(p2.problem, Episodes(10), 1);
    ADD_FAILURE() << "no ConfigError for another scene";
  } catch (const method::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'P1'"), std::string::npos) << what;
    EXPECT_NE(what.find("'P2'"), std::string::npos) << what;
  }
  // Another shape: refused, naming both.
  try {
    MakeHrl({{"low_level", "scripted"}, {"policy", file}, {"step", "1"}})
        ->Solve(p1.problem, Episodes(10), 1);
    ADD_FAILURE() << "no ConfigError for another shape";
  } catch (const method::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step=3"), std::string::npos) << what;
    EXPECT_NE(what.find("step=1"), std::string::npos) << what;
  }
  std::remove(file.c_str());
}

// Method::Train (an experiment's train_scenes), the fast case: the low level trains on hops in
// the free space of two generated scenes (the generator's defaults, 200 x 200) for an episode
// budget of 1000 hops, far short of the held-out threshold (HrlDdpgSlow trains one to it), and
// is saved anyway as a controller file that `controller=FILE` loads and drives: every trace of
// its hops on a third scene passes the exact arc check.
TEST(HrlDdpgTrain, SavesWhatABudgetOfHopsTrainedAsAControllerFileThatControllerFileDrives) {
  std::vector<maps::Scene> scenes;
  std::vector<geometry::Problem> problems;
  for (const uint64_t seed : {1, 2, 3}) scenes.push_back(maps::GenerateRandomScene(seed, {}));
  for (const auto& scene : scenes) problems.push_back(scene.MakeProblem(scene.BuildWorld()));
  auto trainer = MakeHrl();
  EXPECT_TRUE(trainer->capabilities().transfers);
  EXPECT_EQ(trainer->policy_parameter(), "controller");
  const std::string file = ::testing::TempDir() + "/hrl_trained.controller";
  const long kHops = 1000;
  const auto trained = trainer->Train({&problems[0], &problems[1]}, Episodes(kHops), 1, file);
  ASSERT_EQ(trained.status, method::Status::kTimeout) << trained.note;
  EXPECT_EQ(trained.episodes, kHops);
  EXPECT_GT(trained.train_s, 0.0);
  EXPECT_EQ(trained.extra.at("evaluations"), 2.0);  // every 500 hops
  EXPECT_EQ(trained.extra.at("held_out_hops"), 500.0);
  EXPECT_LT(trained.extra.at("held_out_success"), 0.99);
  EXPECT_NE(trained.note.find("threshold not reached"), std::string::npos) << trained.note;

  const auto loaded = LoadHopController(file);
  EXPECT_EQ(loaded->file().train_scenes, "random-1+random-2");
  EXPECT_EQ(loaded->file().episodes, kHops);
  EXPECT_DOUBLE_EQ(loaded->file().held_out_success, trained.extra.at("held_out_success"));
  const HopTrainingOptions hops;
  for (const HopTask& h : SampleHops(problems[2], hops, 20, 7)) {
    geometry::Path trace{h.from};
    loaded->Drive(problems[2], h.from, h.waypoint, hops.tolerance, h.max_steps, &trace);
    EXPECT_EQ(testing::ExactTrajectoryCheck(trace, scenes[2].robot.radius, scenes[2].bounds,
                                            scenes[2].obstacles),
              "");
  }
  const auto room =
      maps::LoadScene(std::string(PLANBENCH_TEST_RESOURCES) + "/scenes/open_room.yaml");
  auto player = MakeHrl({{"controller", file}});
  ASSERT_EQ(player->Validate(), "");
  const auto r = player->Solve(room.MakeProblem(room.BuildWorld()), Episodes(20), 1);
  EXPECT_NE(r.note.find("from " + file), std::string::npos) << r.note;
  EXPECT_EQ(r.extra.at("controller_train_s"), 0.0);
  EXPECT_EQ(r.extra.at("episodes"), 20.0);
  std::remove(file.c_str());

  // The scripted low level has nothing learned to carry over.
  auto scripted = MakeHrl({{"low_level", "scripted"}});
  EXPECT_FALSE(scripted->capabilities().transfers);
  const auto refused = scripted->Train({&problems[0]}, Episodes(10), 1, file);
  EXPECT_EQ(refused.status, method::Status::kInfeasible);
  EXPECT_NE(refused.note.find("nothing saved"), std::string::npos) << refused.note;
  EXPECT_FALSE(std::ifstream(file).good());
}

// Through the command line: the record's path_steps are the options (not the trajectory's
// points), and a table saved on P1 is refused on P2 with exit 2, naming both scenes.
TEST(HrlDdpgCli, RecordsItsOptionsAsPathStepsAndRefusesATableOfAnotherSceneWithExitTwo) {
  const std::string bin = PLANBENCH_BINARY;
  const std::string table = ::testing::TempDir() + "/hrl_cli_table.txt";
  const std::string json = ::testing::TempDir() + "/hrl_cli.json";
  const auto saved = testing::RunCommand(bin +
                                         " plan P1 --method hrl-ddpg --set low_level=scripted "
                                         "--seed 1 --save " +
                                         table + " --json " + json);
  ASSERT_EQ(saved.exit_code, 0) << saved.output;
  std::ifstream in(json);
  const std::string record((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The options, not the trajectory's points: P1's shortest option sequence under M4 is 23
  // (learners/README.md); how close to it a run converges depends on the build's floating-point
  // path, as in the in-process test above.
  const auto j = nlohmann::json::parse(record);
  ASSERT_TRUE(j.at("path_steps").is_number()) << record.substr(0, 400);
  const double steps = j.at("path_steps").get<double>();
  EXPECT_GE(steps, 23.0) << record.substr(0, 400);
  EXPECT_LE(steps, 30.0) << record.substr(0, 400);
  EXPECT_EQ(steps, j.at("extra").at("path_steps").get<double>());
  EXPECT_LT(steps + 1, static_cast<double>(j.at("path").size()));
  const auto refused = testing::RunCommand(bin +
                                           " plan P2 --method hrl-ddpg --set "
                                           "low_level=scripted --policy " +
                                           table);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("'P1'"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("'P2'"), std::string::npos) << refused.output;
  std::remove(table.c_str());
  std::remove(json.c_str());
}

}  // namespace
}  // namespace planbench::learners
