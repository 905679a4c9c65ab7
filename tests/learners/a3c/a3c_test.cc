#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "geometry/world.h"
#include "learners/a3c/a3c_agent.h"
#include "learners/a3c/a3c_method.h"
#include "learners/nn/mlp.h"
#include "learners/registry.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "outcome_cases.h"
#include "support/exact_geometry.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

using Loaded = testing::SharedScene;

Loaded Load(const std::string& scene) { return testing::LoadSharedScene(scene); }

std::unique_ptr<method::Method> MakeA3c(
    const std::vector<std::pair<std::string, std::string>>& set = {}) {
  for (const auto& info : LearnerMethods()) {
    if (info.name != "a3c") continue;
    auto m = info.make();
    for (const auto& [k, v] : set) EXPECT_EQ(m->params().Set(k, v), "") << k << "=" << v;
    return m;
  }
  ADD_FAILURE() << "a3c is not registered";
  return nullptr;
}

method::Budget Budget(double seconds, long episodes = 5000) {
  method::Budget b;
  b.time_limit_s = seconds;
  b.max_episodes = episodes;
  return b;
}

// R_2 = 0.5 + 0.9 * 4 = 4.1, R_1 = -2 + 0.9 * 4.1 = 1.69, R_0 = 1 + 0.9 * 1.69 = 2.521; at a
// terminal the bootstrap is 0.
TEST(A3cReturns, TheNStepReturnsDiscountTheRewardsAndTheBootstrappedValue) {
  const double rewards[] = {1.0, -2.0, 0.5};
  double returns[3];
  NStepReturns(rewards, 3, 4.0, 0.9, returns);
  EXPECT_NEAR(returns[2], 4.1, 1e-12);
  EXPECT_NEAR(returns[1], 1.69, 1e-12);
  EXPECT_NEAR(returns[0], 2.521, 1e-12);
  NStepReturns(rewards, 3, 0.0, 0.9, returns);
  EXPECT_NEAR(returns[2], 0.5, 1e-12);
  EXPECT_NEAR(returns[1], -1.55, 1e-12);
  EXPECT_NEAR(returns[0], 1.0 - 0.9 * 1.55, 1e-12);
}

// A segment across episode ends: the first episode ends at a terminal after move 1 (nothing of
// moves 2-3 flows back into it), the second is cut after move 3 at the step cap and bootstraps
// from its V(s') = 10; move 4 starts a third episode, bootstrapped from the segment's V = 4.
TEST(A3cReturns, ASegmentAcrossEpisodeEndsCutsTheReturnAtEachEnd) {
  const double rewards[] = {1.0, -30.0, 0.5, 2.0, 1.0};
  const char ends[] = {0, 1, 0, 1, 0};
  const double end_values[] = {0.0, 0.0, 0.0, 10.0, 0.0};
  double returns[5];
  SegmentReturns(rewards, ends, end_values, 5, 4.0, 0.9, returns);
  EXPECT_NEAR(returns[4], 1.0 + 0.9 * 4.0, 1e-12);
  EXPECT_NEAR(returns[3], 2.0 + 0.9 * 10.0, 1e-12);
  EXPECT_NEAR(returns[2], 0.5 + 0.9 * 11.0, 1e-12);
  EXPECT_NEAR(returns[1], -30.0, 1e-12);
  EXPECT_NEAR(returns[0], 1.0 - 0.9 * 30.0, 1e-12);
  // With no end it is NStepReturns.
  const char none[] = {0, 0, 0, 0, 0};
  double expected[5];
  SegmentReturns(rewards, none, end_values, 5, 4.0, 0.9, returns);
  NStepReturns(rewards, 5, 4.0, 0.9, expected);
  for (int t = 0; t < 5; ++t) EXPECT_EQ(returns[t], expected[t]) << t;
}

// A hand-set two-action problem: a 2-3-2 actor (double), a segment of three states with their
// actions and advantages. The gradient of the summed entropy-regularised policy loss,
// PolicyLoss's dL/dlogits backpropagated through the network, matches central differences of
// the loss in every parameter; so does dL/dlogits itself against differences in the logits.
TEST(A3cPolicyLoss, TheEntropyRegularisedGradientMatchesCentralDifferences) {
  const double beta = 0.3;
  const double logits[] = {0.7, -0.4};
  double d[2];
  for (int action : {0, 1}) {
    PolicyLoss(logits, 2, action, 1.7, beta, d);
    for (int j = 0; j < 2; ++j) {
      double plus[] = {logits[0], logits[1]}, minus[] = {logits[0], logits[1]}, g[2];
      plus[j] += 1e-6;
      minus[j] -= 1e-6;
      const double numeric =
          (PolicyLoss(plus, 2, action, 1.7, beta, g) - PolicyLoss(minus, 2, action, 1.7, beta, g)) /
          2e-6;
      EXPECT_NEAR(d[j], numeric, 1e-8) << "action " << action << " logit " << j;
    }
  }
  // The loss itself: p = softmax(0.7, -0.4), -log p_0 A - beta H.
  const double p0 = 1.0 / (1.0 + std::exp(-1.1)), p1 = 1.0 - p0;
  const double h = -(p0 * std::log(p0) + p1 * std::log(p1));
  EXPECT_NEAR(PolicyLoss(logits, 2, 0, 1.7, beta, d), -std::log(p0) * 1.7 - beta * h, 1e-12);

  nn::Mlp<double> actor({2, {3}, 2});
  std::mt19937_64 rng(5);
  actor.Initialize(rng);
  nn::MatrixT<double> x(2, 3);
  x << 0.5, -1.0, 0.2, 0.3, 0.8, -0.6;
  const int actions[] = {0, 1, 1};
  const double advantages[] = {1.5, -0.8, 0.4};
  auto loss = [&] {
    const auto& z = actor.Predict(x);
    double sum = 0.0, g[2];
    for (int j = 0; j < 3; ++j) {
      const double zj[] = {z(0, j), z(1, j)};
      sum += PolicyLoss(zj, 2, actions[j], advantages[j], beta, g);
    }
    return sum;
  };
  const auto& z = actor.Forward(x);
  nn::MatrixT<double> dz(2, 3);
  for (int j = 0; j < 3; ++j) {
    const double zj[] = {z(0, j), z(1, j)};
    double g[2];
    PolicyLoss(zj, 2, actions[j], advantages[j], beta, g);
    dz(0, j) = g[0];
    dz(1, j) = g[1];
  }
  actor.Backward(dz);
  const nn::VectorT<double> analytic = actor.gradients();
  for (Eigen::Index i = 0; i < actor.parameters().size(); ++i) {
    const double keep = actor.parameters()(i);
    actor.parameters()(i) = keep + 1e-6;
    const double up = loss();
    actor.parameters()(i) = keep - 1e-6;
    const double down = loss();
    actor.parameters()(i) = keep;
    EXPECT_NEAR(analytic(i), (up - down) / 2e-6, 1e-7) << "parameter " << i;
  }
}

TEST(A3c, IsRegisteredWithTheLatticeLearnersParameterNames) {
  auto m = MakeA3c();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->name(), "a3c");
  EXPECT_TRUE(m->capabilities().learns);
  for (const char* p : {"actions",
                        "step",
                        "headings",
                        "potential_field",
                        "collision_penalty",
                        "discount",
                        "convergence_window",
                        "max_episode_steps",
                        "hidden",
                        "learning_rate",
                        "critic_learning_rate",
                        "n_steps",
                        "entropy_beta",
                        "workers",
                        "exploration_bonus",
                        "optimizer",
                        "rmsprop_decay",
                        "rmsprop_epsilon",
                        "lock_free",
                        "save",
                        "policy"}) {
    EXPECT_TRUE(m->params().Has(p)) << p;
  }
  // The DQN family's conditions (M4, gamma 0.95, penalty 30, cap 200) and two workers.
  const auto v = m->params().Values();
  EXPECT_EQ(v.at("actions"), "4");
  EXPECT_EQ(v.at("step"), "3");
  EXPECT_EQ(v.at("headings"), "8");
  EXPECT_EQ(v.at("discount"), "0.95");
  EXPECT_EQ(v.at("workers"), "2");
  EXPECT_EQ(v.at("optimizer"), "adam");
  EXPECT_EQ(v.at("rmsprop_decay"), "0.99");
  EXPECT_EQ(v.at("lock_free"), "off");
  EXPECT_EQ(m->Validate(), "");
}

TEST(A3c, DeclaresNoParameterItDoesNotUse) {
  // a3c explores by sampling its own policy and has no Q-values to seed.
  auto m = MakeA3c();
  for (const char* p :
       {"exploration", "schedule", "epsilon_start", "epsilon_end", "epsilon_decay",
        "temperature_start", "temperature_end", "temperature_decay", "q_init", "field_init_gain"}) {
    EXPECT_FALSE(m->params().Has(p)) << p;
  }
  EXPECT_NE(m->params().Set("epsilon_start", "0.1").find("unknown parameter"), std::string::npos);
}

TEST(A3c, WhatA3cCannotUseIsRefusedByValidateNamingTheParameter) {
  struct Case {
    std::vector<std::pair<std::string, std::string>> set;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{{"potential_field", "on"}}, "potential_field"},
      {{{"save", "a.txt"}, {"policy", "b.txt"}}, "save and policy"},
  };
  for (const auto& c : cases) {
    auto m = MakeA3c(c.set);
    const std::string bad = m->Validate();
    EXPECT_NE(bad.find(c.says), std::string::npos) << bad;
  }
  EXPECT_EQ(MakeA3c({{"potential_field", "reward"}})->Validate(), "");
  auto m = MakeA3c();
  EXPECT_NE(m->params().Set("workers", "0"), "");
  EXPECT_NE(m->params().Set("n_steps", "0"), "");
  EXPECT_NE(m->params().Set("entropy_beta", "-1"), "");
  EXPECT_NE(m->params().Set("optimizer", "sgd").find("rmsprop"), std::string::npos);
  EXPECT_NE(m->params().Set("rmsprop_decay", "1"), "");
  EXPECT_NE(m->params().Set("rmsprop_epsilon", "0"), "");
  EXPECT_NE(m->params().Set("lock_free", "maybe"), "");
  EXPECT_EQ(m->params().Set("optimizer", "rmsprop"), "");
  EXPECT_EQ(m->params().Set("lock_free", "true"), "");
  EXPECT_EQ(m->Validate(), "");
}

void ExpectValidPath(const Loaded& l, const geometry::Path& path) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front().x, l.problem.start.x);
  EXPECT_EQ(path.front().y, l.problem.start.y);
  EXPECT_LE(std::hypot(path.back().x - l.problem.goal.x, path.back().y - l.problem.goal.y),
            l.problem.goal_tolerance + 1e-9);
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_TRUE(testing::ExactSegmentFree(path[i].position(), path[i + 1].position(),
                                          l.scene.robot.radius, l.scene.bounds, l.scene.obstacles))
        << "segment " << i;
  }
}

// The fast case of the default tests: P1, one worker (deterministic), seed 2; by the shared
// rule, a collision-free path to the goal. a3c's convergence count has a long tail (seeds 1-30
// in the Release build: median 1077, largest 3369 since segments run on across episode ends;
// before, seeds 1-100 reached 4922), so its budget (outcome_cases.h) is 10000 episodes: with
// 4000, another build's floating-point path left seed 2 unconverged.
TEST(A3cOutcome, OneWorkerConvergesOnP1WithACollisionFreePath) {
  const testing::OutcomeCase& c = testing::FindOutcomeCase("a3c/P1");
  const Loaded l = Load(c.problem);
  for (const uint64_t seed : c.seeds) {
    const auto r = testing::MakeOutcomeMethod(c)->Solve(l.problem, testing::OutcomeBudget(c), seed);
    ASSERT_EQ(r.status, method::Status::kExact) << "seed " << seed << ": " << r.note;
    ExpectValidPath(l, r.path);
    ASSERT_TRUE(r.convergence_episodes.has_value());
    EXPECT_EQ(static_cast<long>(r.learning_curve.size()), *r.convergence_episodes + 19);
    EXPECT_LE(*r.convergence_time_s, r.planning_time_s);
    EXPECT_NE(r.note.find("converged at episode"), std::string::npos) << r.note;
    EXPECT_GT(r.extra.at("updates"), 0.0);
    EXPECT_EQ(r.extra.at("greedy_moves"), static_cast<double>(r.path.size() - 1));
  }
}

// workers=1 and a fixed seed: two runs give the same record, timings aside.
TEST(A3c, OneWorkerAndTheSameSeedGiveTheSameRun) {
  const Loaded l = Load("P1");
  auto run = [&](uint64_t seed) {
    return MakeA3c({{"workers", "1"}})->Solve(l.problem, Budget(60, 150), seed);
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.learning_curve.size(), 150u);
  ASSERT_EQ(a.learning_curve.size(), b.learning_curve.size());
  for (size_t i = 0; i < a.learning_curve.size(); ++i) {
    EXPECT_EQ(a.learning_curve[i].return_, b.learning_curve[i].return_) << "episode " << i;
    EXPECT_EQ(a.learning_curve[i].steps, b.learning_curve[i].steps) << "episode " << i;
  }
  EXPECT_EQ(a.cumulative_reward, b.cumulative_reward);
  EXPECT_EQ(a.extra.at("env_steps"), b.extra.at("env_steps"));
  EXPECT_EQ(a.status, b.status);
  bool differs = false;
  for (size_t i = 0; !differs && i < a.learning_curve.size(); ++i) {
    differs = a.learning_curve[i].return_ != c.learning_curve[i].return_;
  }
  EXPECT_TRUE(differs) << "another seed gave the same run";
  // Lock-free with one worker: no other writer, so just as deterministic.
  auto free_run = [&] {
    return MakeA3c({{"workers", "1"}, {"lock_free", "true"}})->Solve(l.problem, Budget(60, 150), 7);
  };
  const auto d = free_run(), e = free_run();
  ASSERT_EQ(d.learning_curve.size(), e.learning_curve.size());
  for (size_t i = 0; i < d.learning_curve.size(); ++i) {
    EXPECT_EQ(d.learning_curve[i].return_, e.learning_curve[i].return_) << "episode " << i;
  }
  EXPECT_EQ(d.extra.at("env_steps"), e.extra.at("env_steps"));
}

// Two workers: every recorded episode of either is in the curve once, in time order, and the
// total is the budget's; the environment steps of the curve are those the workers counted
// (less the episodes cut short by the stop, which are not recorded).
TEST(A3c, TwoWorkersRecordEveryEpisodeOnceInTimeOrder) {
  const Loaded l = Load("P1");
  const auto r = MakeA3c({{"workers", "2"}})->Solve(l.problem, Budget(60, 300), 3);
  EXPECT_EQ(r.status, method::Status::kTimeout);
  ASSERT_EQ(r.learning_curve.size(), 300u);
  EXPECT_EQ(r.extra.at("episodes"), 300.0);
  double steps = 0.0;
  for (size_t i = 0; i < r.learning_curve.size(); ++i) {
    EXPECT_EQ(r.learning_curve[i].episode, static_cast<long>(i) + 1);
    if (i > 0) {
      EXPECT_GE(r.learning_curve[i].time_s, r.learning_curve[i - 1].time_s);
    }
    steps += r.learning_curve[i].steps;
  }
  EXPECT_EQ(r.extra.at("total_steps"), steps);
  EXPECT_LE(steps, r.extra.at("env_steps"));
  EXPECT_EQ(r.extra.at("workers"), 2.0);
}

// The options of the shared networks: RMSProp instead of Adam, and Hogwild's lock-free steps,
// each with two workers (the threads ThreadSanitizer checks: scripts/test --sanitize thread)
// record every episode once, and an update follows every n_steps (5) moves, not every episode:
// a worker's moves are 5 an update plus those of the segment the stop cut short.
TEST(A3c, AdamAndLockFreeWorkersTrainAndRecordEveryEpisodeOnce) {
  const Loaded l = Load("P1");
  for (const auto& set : std::vector<std::vector<std::pair<std::string, std::string>>>{
           {{"optimizer", "rmsprop"}},
           {{"lock_free", "true"}},
           {{"lock_free", "true"}, {"optimizer", "rmsprop"}}}) {
    auto m = MakeA3c(set);
    m->params().Set("workers", "2");
    const auto r = m->Solve(l.problem, Budget(60, 300), 5);
    ASSERT_EQ(r.learning_curve.size(), 300u) << set.back().first;
    for (size_t i = 0; i < r.learning_curve.size(); ++i) {
      EXPECT_EQ(r.learning_curve[i].episode, static_cast<long>(i) + 1);
    }
    EXPECT_GT(r.extra.at("updates"), 0.0);
    EXPECT_GE(r.extra.at("env_steps"), 5.0 * r.extra.at("updates"));
    EXPECT_LT(r.extra.at("env_steps"), 5.0 * r.extra.at("updates") + 2 * 5);
  }
}

// Saved, then replayed without training: the same greedy path. A file of another shape is
// refused naming both shapes.
TEST(A3c, ASavedActorReplaysItsPathAndAnotherShapeIsRefused) {
  const testing::OutcomeCase& c = testing::FindOutcomeCase("a3c/small-M1");
  const auto problem = testing::LoadOutcomeProblem(c.problem);
  const std::string path = ::testing::TempDir() + "/a3c_policy.txt";
  const auto a = testing::MakeOutcomeMethod(c, {{"save", path}})
                     ->Solve(problem, testing::OutcomeBudget(c), c.seeds.at(0));
  ASSERT_EQ(a.status, method::Status::kExact) << a.note;
  const auto b = testing::MakeOutcomeMethod(c, {{"policy", path}})->Solve(problem, Budget(60), 4);
  ASSERT_EQ(b.status, method::Status::kExact) << b.note;
  EXPECT_TRUE(b.learning_curve.empty());
  EXPECT_NE(b.note.find("policy loaded"), std::string::npos) << b.note;
  EXPECT_EQ(a.cumulative_reward, b.cumulative_reward);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
  auto wrong = MakeA3c({{"step", "1"}, {"headings", "8"}, {"hidden", "16,16"}, {"policy", path}});
  try {
    wrong->Solve(problem, Budget(60), 1);
    ADD_FAILURE() << "a network of another shape was accepted";
  } catch (const method::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("headings=1"), std::string::npos) << what;
    EXPECT_NE(what.find("headings=8"), std::string::npos) << what;
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace planbench::learners
