#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "ddpg_transfer.h"
#include "geometry/world.h"
#include "learners/ddpg/ddpg_agent.h"
#include "learners/ddpg/ddpg_file.h"
#include "learners/ddpg/ddpg_method.h"
#include "learners/registry.h"
#include "maps/generator.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "outcome_cases.h"
#include "support/exact_geometry.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

using Matrix = nn::MatrixT<double>;

TEST(DdpgActorGradient, MatchesCentralDifferencesThroughTheCritic) {
  std::mt19937_64 rng(3);
  const int obs = 5;
  nn::Mlp<double> actor({obs, {8, 6}, 2});
  nn::Mlp<double> critic({obs + 2, {7, 5}, 1});
  actor.Initialize(rng);
  critic.Initialize(rng);
  Matrix states(obs, 4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Eigen::Index i = 0; i < states.size(); ++i) states.data()[i] = u(rng);
  ActorObjectiveGradient<double>(actor, critic, states);
  const Eigen::VectorXd analytic = actor.gradients();
  double worst = 0.0;
  for (Eigen::Index i = 0; i < actor.parameters().size(); ++i) {
    const double keep = actor.parameters()[i], h = 1e-6;
    actor.parameters()[i] = keep + h;
    const double plus = ActorObjectiveGradient<double>(actor, critic, states);
    actor.parameters()[i] = keep - h;
    const double minus = ActorObjectiveGradient<double>(actor, critic, states);
    actor.parameters()[i] = keep;
    const double numeric = (plus - minus) / (2 * h);
    worst = std::max(worst, std::abs(numeric - analytic[i]) / std::max(1e-3, std::abs(numeric)));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(analytic.norm(), 1e-6);  // not trivially zero
}

std::unique_ptr<method::Method> MakeDdpg(const std::vector<std::string>& settings) {
  auto m = std::make_unique<DdpgMethod>();
  for (const auto& kv : settings) {
    const auto eq = kv.find('=');
    const std::string bad = m->params().Set(kv.substr(0, eq), kv.substr(eq + 1));
    EXPECT_EQ(bad, "") << kv;
  }
  return m;
}

TEST(DdpgMethod, IsRegisteredKinematicAndDeclaresItsParameters) {
  bool found = false;
  for (const auto& info : LearnerMethods()) {
    if (info.name != "ddpg") continue;
    found = true;
    const auto m = info.make();
    EXPECT_TRUE(m->capabilities().kinematic);
    EXPECT_TRUE(m->capabilities().learns);
    for (const char* name :
         {"dt", "rays", "ray_range", "distance", "potential_field", "field_attractive_gain",
          "field_repulsive_gain", "field_repulsive_range", "field_reward_gain", "twin_critics",
          "target_smoothing", "policy_delay", "noise", "target_tau", "convergence_tolerance",
          "eval_interval", "save", "policy", "hidden"}) {
      EXPECT_TRUE(m->params().Has(name)) << name;
    }
    EXPECT_EQ(m->Validate(), "");
  }
  EXPECT_TRUE(found);
}

TEST(DdpgMethod, RefusesBadValuesAndCombinations) {
  DdpgMethod m;
  EXPECT_NE(m.params().Set("noise", "pink"), "");
  EXPECT_NE(m.params().Set("hidden", "64,x"), "");
  EXPECT_NE(m.params().Set("convergence_tolerance", "1.5"), "");
  EXPECT_EQ(m.params().Set("save", "/tmp/a"), "");
  EXPECT_EQ(m.params().Set("policy", "/tmp/b"), "");
  EXPECT_NE(m.Validate().find("save and policy"), std::string::npos);
}

method::Budget SmallBudget(long episodes) {
  method::Budget b;
  b.time_limit_s = 600;
  b.max_episodes = episodes;
  return b;
}

TEST(DdpgMethod, ASavedActorDrivesTheSameRolloutWithoutTrainingAndOtherShapesAreRefused) {
  const auto problem = testing::SmallProblem();
  const std::string file = ::testing::TempDir() + "ddpg_policy.txt";
  auto trainer = MakeDdpg({"save=" + file, "warmup_steps=100", "hidden=16,16"});
  const auto trained = trainer->Solve(problem, SmallBudget(10), 1);
  ASSERT_TRUE(trained.cumulative_reward.has_value());

  auto player = MakeDdpg({"policy=" + file, "hidden=16,16"});
  ASSERT_EQ(player->Validate(), "");
  const auto replay = player->Solve(problem, SmallBudget(10), 99);
  EXPECT_NE(replay.note.find("no training"), std::string::npos);
  EXPECT_TRUE(replay.learning_curve.empty());
  EXPECT_DOUBLE_EQ(*replay.cumulative_reward, *trained.cumulative_reward);
  EXPECT_EQ(replay.extra.at("rollout_steps"), trained.extra.at("rollout_steps"));

  // Another network shape, another observation layout: refused before any run, naming both.
  auto wider = MakeDdpg({"policy=" + file, "hidden=32,32"});
  const std::string bad_shape = wider->Validate();
  EXPECT_NE(bad_shape.find("23-16-16-2"), std::string::npos) << bad_shape;
  EXPECT_NE(bad_shape.find("23-32-32-2"), std::string::npos) << bad_shape;
  auto fewer_rays = MakeDdpg({"policy=" + file, "hidden=16,16", "rays=8"});
  const std::string bad_layout = fewer_rays->Validate();
  EXPECT_NE(bad_layout.find("rays:16@50"), std::string::npos) << bad_layout;
  EXPECT_NE(bad_layout.find("rays:8@50"), std::string::npos) << bad_layout;
  // The loader itself throws ConfigError with the file and line.
  DdpgFile expected;
  expected.observation = "distance:geodesic,bearing:2,heading_error:2,wheels:2,rays:8@50";
  try {
    LoadDdpgFile(file, expected);
    ADD_FAILURE() << "no ConfigError";
  } catch (const method::ConfigError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_GT(e.line(), 0);
  }
  std::remove(file.c_str());
}

TEST(DdpgMethod, ATruncatedPolicyFileIsRefused) {
  const std::string file = ::testing::TempDir() + "ddpg_truncated.txt";
  std::ofstream(file) << "planbench-ddpg/1\nmethod ddpg\n";
  auto m = MakeDdpg({"policy=" + file});
  EXPECT_NE(m->Validate().find("end of file"), std::string::npos);
  std::remove(file.c_str());
}

// The fast learning case of the default tests: an open 50 x 50 room with one box, start and
// goal on either side of it. Fixed seed, asserted outcome; the budget is episodes (the time
// limit is far away), so the outcome does not depend on the machine's load, and it is that of
// outcome_cases.h (at least twice the largest count of seeds 1-30). ~1.5 s.
TEST(DdpgMethod, LearnsToDriveAroundABoxAndItsTrajectoryIsExactlyCollisionFree) {
  const testing::OutcomeCase& c = testing::FindOutcomeCase("ddpg/small");
  const auto problem = testing::LoadOutcomeProblem(c.problem);
  const auto r =
      testing::MakeOutcomeMethod(c)->Solve(problem, testing::OutcomeBudget(c), c.seeds.at(0));
  ASSERT_EQ(r.status, method::Status::kExact) << r.note;
  ASSERT_FALSE(r.path.empty());
  EXPECT_DOUBLE_EQ(r.path.front().x, problem.start.x);
  EXPECT_TRUE(problem.InGoal(r.path.back()));
  EXPECT_EQ(testing::ExactTrajectoryCheck(r.path, problem.robot.radius, problem.world->bounds(),
                                          problem.world->obstacles()),
            "");
  ASSERT_TRUE(r.convergence_episodes.has_value());
  EXPECT_FALSE(r.learning_curve.empty());
}

TEST(DdpgMethod, TransfersAndRefusesToTrainWithoutProblems) {
  auto m = MakeDdpg({});
  EXPECT_TRUE(m->capabilities().transfers);
  EXPECT_EQ(m->policy_parameter(), "policy");
  const auto r = m->Train({}, SmallBudget(10), 1, "");
  EXPECT_EQ(r.status, method::Status::kInfeasible);
  EXPECT_NE(r.note.find("nothing saved"), std::string::npos);
}

// Train on two generated scenes for a fixed budget of episodes (fast: the outcome on the
// held-out scene is not asserted here, ddpg_slow_test.cc measures it), then drive the saved
// policy unchanged on a third it never saw: it runs, and its trajectory is exactly free.
TEST(DdpgMethod, TrainsOnSeveralScenesAndItsPolicyRunsUnchangedOnAHeldOutScene) {
  const testing::Generated a(1), b(2), held_out(4);
  const std::string file = ::testing::TempDir() + "ddpg_multi.txt";
  auto trainer = MakeDdpg({});
  method::Budget budget;
  budget.time_limit_s = 600;
  budget.max_episodes = 200;
  const auto trained = trainer->Train({&a.problem, &b.problem}, budget, 1, file);
  ASSERT_TRUE(trained.status == method::Status::kExact ||
              trained.status == method::Status::kTimeout)
      << trained.note;
  ASSERT_TRUE(trained.episodes.has_value());
  EXPECT_LE(*trained.episodes, 200);
  EXPECT_EQ(static_cast<long>(trained.learning_curve.size()), *trained.episodes);
  EXPECT_EQ(trained.extra.at("problems"), 2.0);
  EXPECT_NE(trained.note.find("random-1+random-2"), std::string::npos) << trained.note;

  auto player = MakeDdpg({"policy=" + file});
  ASSERT_EQ(player->Validate(), "");
  const auto r = player->Solve(held_out.problem, SmallBudget(1), 5);
  EXPECT_TRUE(r.learning_curve.empty());
  EXPECT_TRUE(r.status == method::Status::kExact || r.status == method::Status::kApproximate);
  EXPECT_NE(r.note.find("trained on scene 'train:random-1+random-2'"), std::string::npos) << r.note;
  const DriveRollout rollout = testing::RolloutOfPolicy(file, held_out.problem);
  EXPECT_EQ(rollout.reached_goal, r.status == method::Status::kExact);
  EXPECT_EQ(testing::ExactTrajectoryCheck(rollout.path, held_out.problem.robot.radius,
                                          held_out.problem.world->bounds(),
                                          held_out.problem.world->obstacles()),
            "");
  std::remove(file.c_str());
}

}  // namespace
}  // namespace planbench::learners
