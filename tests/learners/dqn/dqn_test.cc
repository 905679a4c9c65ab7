#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "geometry/world.h"
#include "learners/dqn/dqn_method.h"
#include "learners/registry.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "outcome_cases.h"
#include "support/exact_geometry.h"
#include "support/run_command.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

struct Loaded {
  maps::Scene scene;
  geometry::Problem problem;
};

Loaded LoadP1() {
  Loaded l;
  l.scene = maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  l.problem = l.scene.MakeProblem(l.scene.BuildWorld());
  return l;
}

std::unique_ptr<method::Method> Make(
    const std::string& name, const std::vector<std::pair<std::string, std::string>>& set = {}) {
  for (const auto& info : LearnerMethods()) {
    if (info.name != name) continue;
    auto m = info.make();
    for (const auto& [k, v] : set) EXPECT_EQ(m->params().Set(k, v), "") << k << "=" << v;
    return m;
  }
  ADD_FAILURE() << name << " is not registered";
  return nullptr;
}

method::Budget Budget(long episodes = 3000) {
  method::Budget b;
  b.time_limit_s = 60;
  b.max_episodes = episodes;
  return b;
}

TEST(DqnFamily, IsRegisteredBesideQLearningWithTheSharedParameterNames) {
  std::vector<std::string> names;
  for (const auto& info : LearnerMethods()) {
    names.push_back(info.name);
    EXPECT_FALSE(info.summary.empty()) << info.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"q-learning", "dqn", "ddqn", "pdqn", "a3c", "ddpg",
                                             "hrl-ddpg"}));
  for (const char* name : {"dqn", "ddqn", "pdqn"}) {
    auto m = Make(name);
    EXPECT_EQ(m->name(), name);
    EXPECT_TRUE(m->capabilities().learns);
    for (const char* p :
         {"actions", "step", "headings", "potential_field", "collision_penalty", "discount",
          "epsilon_start", "convergence_window", "hidden", "learning_rate", "batch_size",
          "buffer_size", "target_update", "target_tau", "double_q", "optimizer", "loss"}) {
      EXPECT_TRUE(m->params().Has(p)) << name << " " << p;
    }
    EXPECT_NE(m->params().Set("hidden", "64,x"), "");  // widths, checked when set
    EXPECT_NE(m->params().Set("updates_per_step", "0"), "");
    EXPECT_NE(m->params().Set("optimizer", "rmsprop"), "");
  }
  EXPECT_EQ(Make("dqn")->params().Values().at("double_q"), "off");
  EXPECT_EQ(Make("ddqn")->params().Values().at("double_q"), "on");
  EXPECT_EQ(Make("dqn")->params().Values().at("potential_field"), "off");
  EXPECT_EQ(Make("pdqn")->params().Values().at("potential_field"), "on");
}

// The TD targets by hand: one stored transition, replayed 32 times, MSE (e^2 / 2), so the
// step's loss is (Q(s, a; theta) - y)^2 / 2 with
//   Eq. 23: y = r + gamma max_a' Q(s', a'; theta^-),
//   Eq. 27: y = r + gamma Q(s', argmax_a' Q(s', a'; theta); theta^-),
// and, with the optimism rule on and s' never visited, y = r + gamma max_a' Q0(s', a') = r.
class DqnTargets : public ::testing::Test {
 protected:
  DqnOptions Options(bool double_q, int optimism) {
    DqnOptions o;
    o.hidden = {8};
    o.double_q = double_q;
    o.optimism_visits = optimism;
    o.loss.kind = nn::LossOptions::Kind::kMse;
    o.warmup_steps = 1 << 30;
    o.target_update = 1 << 30;  // hard updates, never within the test
    o.zero_output_init = false;
    o.max_grad_norm = 0.0;
    return o;
  }
  // The MDP holds the one discount: gamma = 0.9.
  static LatticeMdpOptions Discounted() {
    LatticeMdpOptions o;
    o.discount = 0.9;
    return o;
  }

  geometry::Problem problem_ = testing::SmallProblem();
  LatticeMdp mdp_{problem_, Discounted()};
  EpisodeOptions episodes_;
  int s_ = mdp_.start_state();
  int a_ = 1;  // north, from (1, 1) to (1, 2)
  LatticeMdp::Transition tr_ = mdp_.Step(s_, a_);
};

TEST_F(DqnTargets, DqnAndDoubleDqnTargetsAreEquations23And27) {
  ASSERT_EQ(tr_.outcome, LatticeMdp::kMoved);
  bool discriminated = false;
  for (uint64_t seed = 1; seed < 50 && !discriminated; ++seed) {
    double expected[2], loss[2];
    for (int double_q = 0; double_q < 2; ++double_q) {
      DqnAgent agent(problem_, mdp_, episodes_, Options(double_q == 1, 0), 1);
      std::mt19937_64 rng(seed);
      agent.target().Initialize(rng);  // theta^- different from theta
      DqnAgent::Network online = agent.online(), target = agent.target();
      const auto qs = online.Predict(agent.features().Of(s_));
      const auto qo = online.Predict(agent.features().Of(tr_.next));
      const auto qt = target.Predict(agent.features().Of(tr_.next));
      Eigen::Index chosen;
      qo.col(0).maxCoeff(&chosen);
      const double bootstrap = double_q ? qt(chosen, 0) : qt.col(0).maxCoeff();
      const double y = tr_.reward + 0.9 * bootstrap;
      expected[double_q] = 0.5 * (qs(a_, 0) - y) * (qs(a_, 0) - y);
      agent.Remember(
          {s_, tr_.next, static_cast<float>(tr_.reward), static_cast<uint8_t>(a_), false});
      loss[double_q] = agent.TrainStep();
      EXPECT_NEAR(loss[double_q], expected[double_q], 1e-5 * (1.0 + expected[double_q]))
          << (double_q ? "Eq. 27" : "Eq. 23") << " seed " << seed;
    }
    discriminated = std::abs(expected[0] - expected[1]) > 1e-3;
  }
  EXPECT_TRUE(discriminated) << "no seed made the two targets differ";
}

TEST_F(DqnTargets, AnUnknownNextStateBootstrapsFromItsInitialValues) {
  DqnAgent agent(problem_, mdp_, episodes_, Options(false, 1), 1);
  DqnAgent::Network online = agent.online();
  const double q = online.Predict(agent.features().Of(s_))(a_, 0);
  agent.Remember({s_, tr_.next, static_cast<float>(tr_.reward), static_cast<uint8_t>(a_), false});
  EXPECT_TRUE(agent.Unknown(tr_.next, 0));
  EXPECT_FALSE(agent.Unknown(s_, a_));
  const double y = tr_.reward;  // + 0.9 * max Q0(s', .) = 0
  EXPECT_NEAR(agent.TrainStep(), 0.5 * (q - y) * (q - y), 1e-5);
}

// With optimism_margin m an unknown pair is worth min(Q0, Q(s', a'; theta^-) + m).
TEST_F(DqnTargets, AMarginCapsTheOptimismAtTheNetworksEstimate) {
  DqnOptions o = Options(false, 1);
  o.optimism_margin = 0.05;
  DqnAgent agent(problem_, mdp_, episodes_, o, 1);
  std::mt19937_64 rng(5);
  agent.target().Initialize(rng);
  DqnAgent::Network online = agent.online(), target = agent.target();
  const double q = online.Predict(agent.features().Of(s_))(a_, 0);
  const auto qt = target.Predict(agent.features().Of(tr_.next));
  double best = -1e300;
  bool capped = false;
  for (int a = 0; a < mdp_.num_actions(); ++a) {
    best = std::max(best, std::min(0.0, qt(a, 0) + 0.05));
    capped = capped || qt(a, 0) + 0.05 < 0.0;
  }
  ASSERT_TRUE(capped) << "the test needs an estimate below Q0 - m";
  const double y = tr_.reward + 0.9 * best;
  agent.Remember({s_, tr_.next, static_cast<float>(tr_.reward), static_cast<uint8_t>(a_), false});
  EXPECT_NEAR(agent.TrainStep(), 0.5 * (q - y) * (q - y), 1e-5);
}

// The greedy rollout values an untried pair at Q0, as q-learning's table does: with q_init 5
// above every output of the (random) network, the first move is the lowest-index untried one.
TEST(DqnGreedy, UntriedPairsAreWorthTheirInitialValueInTheGreedyRollout) {
  const auto problem = testing::SmallProblem();
  LatticeMdpOptions mdp_options;
  mdp_options.q_init = 5.0;
  const LatticeMdp mdp(problem, mdp_options);
  DqnOptions o;
  o.hidden = {8};
  o.zero_output_init = false;
  o.eval_tau = 0.0;
  DqnAgent agent(problem, mdp, EpisodeOptions{}, o, 1);
  const int s = mdp.start_state();
  EXPECT_EQ(agent.GreedyRollout().states.at(1), mdp.Step(s, 0).next);  // east, untried
  const auto east = mdp.Step(s, 0);
  agent.Remember({s, east.next, static_cast<float>(east.reward), 0, false});
  EXPECT_EQ(agent.GreedyRollout().states.at(1), mdp.Step(s, 1).next);  // north, still untried
  o.greedy_optimism = false;  // the network alone: its own argmax at the start
  DqnAgent plain(problem, mdp, EpisodeOptions{}, o, 1);
  double q[kMaxActions];
  plain.QValues(s, q);
  const int best = ArgMax(q, mdp.num_actions());
  const Rollout& r = plain.GreedyRollout();
  if (mdp.Step(s, best).outcome == LatticeMdp::kCollision) {
    EXPECT_TRUE(r.collided);
  } else {
    EXPECT_EQ(r.states.at(1), mdp.Step(s, best).next);
  }
}

TEST_F(DqnTargets, ATerminalTransitionDoesNotBootstrap) {
  const int into_wall = 3;  // south from (1, 1): off the valid lattice
  const LatticeMdp::Transition t = mdp_.Step(s_, into_wall);
  ASSERT_EQ(t.outcome, LatticeMdp::kCollision);
  DqnAgent agent(problem_, mdp_, episodes_, Options(false, 0), 1);
  DqnAgent::Network online = agent.online();
  const double q = online.Predict(agent.features().Of(s_))(into_wall, 0);
  agent.Remember({s_, s_, static_cast<float>(t.reward), static_cast<uint8_t>(into_wall), true});
  EXPECT_NEAR(agent.TrainStep(), 0.5 * (q - t.reward) * (q - t.reward),
              1e-5 * (q - t.reward) * (q - t.reward));
}

// The paper's BPNN reading of the field's "initial Q-value": the network fitted, full batch,
// to the field-seeded Q0 of every reachable state. The fit improves with epochs and the target
// network starts as the fitted one.
TEST_F(DqnTargets, PretrainingFitsTheFieldSeededInitialValues) {
  LatticeMdpOptions o;
  o.field_use.init = true;
  const LatticeMdp mdp(problem_, o);
  DqnOptions options = Options(false, 1);
  options.hidden = {16, 16};
  options.optimizer.learning_rate = 0.01;
  DqnAgent agent(problem_, mdp, episodes_, options, 3);
  const double first = agent.Pretrain(1, 0.0);
  const double later = agent.Pretrain(300, 0.0);
  EXPECT_LT(later, 0.5 * first);
  EXPECT_EQ(agent.online().parameters(), agent.target().parameters());
}

// The returned path starts at the start, ends in the goal region, and every segment is free by
// the exact, FCL-independent distance check.
void ExpectValidPath(const Loaded& l, const geometry::Path& path) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_NEAR(geometry::Distance(path.front(), l.problem.start), 0.0, 1e-9);
  EXPECT_TRUE(l.problem.InGoal(path.back()));
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_TRUE(testing::ExactSegmentFree(path[i].position(), path[i + 1].position(),
                                          l.scene.robot.radius, l.scene.bounds, l.scene.obstacles))
        << "segment " << i;
  }
}

// Each of the three learns P1 with its defaults and a fixed seed: converged by the shared rule,
// a collision-free path to the goal, the learner's numbers filled as q-learning fills them. The
// budget is that of outcome_cases.h (at least twice the largest count of seeds 1-30).
TEST(DqnFamilyOutcome, EachConvergesOnP1WithACollisionFreePath) {
  const Loaded l = LoadP1();
  for (const char* name : {"dqn", "ddqn", "pdqn"}) {
    const testing::OutcomeCase& c = testing::FindOutcomeCase(std::string(name) + "/P1");
    for (const uint64_t seed : c.seeds) {
      const auto r =
          testing::MakeOutcomeMethod(c)->Solve(l.problem, testing::OutcomeBudget(c), seed);
      ASSERT_EQ(r.status, method::Status::kExact) << name << ": " << r.note;
      ExpectValidPath(l, r.path);
      ASSERT_TRUE(r.convergence_episodes.has_value());
      EXPECT_GE(*r.convergence_episodes, 1);
      EXPECT_LE(*r.convergence_time_s, r.planning_time_s);
      EXPECT_EQ(static_cast<long>(r.learning_curve.size()), *r.convergence_episodes + 19) << name;
      ASSERT_TRUE(r.cumulative_reward.has_value());
      EXPECT_LT(*r.cumulative_reward, 0.0) << name;
      EXPECT_NE(r.note.find("converged at episode"), std::string::npos) << r.note;
      EXPECT_GT(r.extra.at("gradient_steps"), 0.0);
      EXPECT_EQ(r.extra.at("greedy_moves"), static_cast<double>(r.path.size() - 1));
    }
  }
}

TEST(DqnFamily, TheSameSeedGivesTheSameRun) {
  const Loaded l = LoadP1();
  auto a = Make("pdqn")->Solve(l.problem, Budget(60), 7);
  auto b = Make("pdqn")->Solve(l.problem, Budget(60), 7);
  ASSERT_EQ(a.learning_curve.size(), b.learning_curve.size());
  for (size_t i = 0; i < a.learning_curve.size(); ++i) {
    EXPECT_EQ(a.learning_curve[i].return_, b.learning_curve[i].return_) << "episode " << i;
    EXPECT_EQ(a.learning_curve[i].steps, b.learning_curve[i].steps);
  }
  EXPECT_EQ(a.cumulative_reward, b.cumulative_reward);
  EXPECT_EQ(a.path.size(), b.path.size());
  auto c = Make("pdqn")->Solve(l.problem, Budget(60), 8);
  bool differs = c.learning_curve.size() != a.learning_curve.size();
  for (size_t i = 0; !differs && i < a.learning_curve.size(); ++i) {
    differs = a.learning_curve[i].return_ != c.learning_curve[i].return_;
  }
  EXPECT_TRUE(differs) << "another seed gave the same run";
}

TEST(DqnFamily, AnExhaustedBudgetIsATimeoutThatSaysHowFarItGot) {
  const Loaded l = LoadP1();
  const auto r = Make("dqn")->Solve(l.problem, Budget(5), 1);
  EXPECT_EQ(r.status, method::Status::kTimeout);
  EXPECT_FALSE(r.convergence_episodes.has_value());
  EXPECT_EQ(r.learning_curve.size(), 5u);
  EXPECT_NE(r.note.find("not converged after 5 episodes"), std::string::npos) << r.note;
  // Five episodes do not find P1's goal (the first goal comes after 40 or more), so no path.
  EXPECT_TRUE(r.path.empty());
  EXPECT_NE(r.note.find("does not reach the goal"), std::string::npos) << r.note;
}

TEST(DqnFamily, AWalledOffGoalIsInfeasibleWithoutTraining) {
  const auto problem = testing::SmallProblem(0.0, {geometry::Box{0, 30, 50, 35}});
  const auto r = Make("ddqn", {{"step", "1"}, {"headings", "1"}})->Solve(problem, Budget(), 1);
  EXPECT_EQ(r.status, method::Status::kInfeasible);
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(r.learning_curve.empty());
}

// A combination that cannot run (or would silently not do what it says) is refused by
// Validate, which the registry calls once the parameters are set, before anything runs; the
// message names the parameters.
TEST(DqnFamily, ACombinationThatCannotRunIsRefusedByValidateNamingTheParameters) {
  const std::vector<std::pair<std::vector<std::pair<std::string, std::string>>, std::string>>
      kCases = {
          {{{"batch_size", "64"}, {"buffer_size", "32"}}, "buffer_size"},
          {{{"headings", "1"},
            {"feature_position", "off"},
            {"feature_rays", "off"},
            {"feature_clearance", "off"}},
           "feature_heading"},
          {{{"adaptive_lr", "on"}}, "optimizer=sgd"},
          {{{"optimism_visits", "0"}, {"optimism_margin", "0.5"}}, "optimism_visits"},
          {{{"save", "a.qnet"}, {"policy", "b.qnet"}}, "policy"},
          {{{"policy", ::testing::TempDir() + "/no_such_network.qnet"}}, "cannot open"},
          {{{"potential_field", "reward"}, {"field_reward_gain", "0"}}, "field_reward_gain"},
      };
  for (const char* name : {"dqn", "ddqn", "pdqn"}) {
    EXPECT_EQ(Make(name)->Validate(), "") << name << ": the defaults must be valid";
    for (const auto& [set, named] : kCases) {
      const std::string why = Make(name, set)->Validate();
      EXPECT_NE(why.find(named), std::string::npos) << name << ": '" << why << "'";
    }
  }
}

TEST(DqnFamily, AMalformedPolicyHeaderIsRefusedByValidateWithItsLine) {
  const std::string path = ::testing::TempDir() + "/qnet_bad_header.txt";
  {
    std::ofstream out(path);
    out << "planbench-qnet/1\nshape 40 40 8 4 3\nparameters 12\n";
  }
  const std::string why = Make("dqn", {{"policy", path}})->Validate();
  EXPECT_NE(why.find(path + ":3: 'parameters' before 'network'"), std::string::npos) << why;
  std::remove(path.c_str());
}

// A value that is wrong whatever the others are is refused when set, with its allowed range.
TEST(DqnFamily, AValueOutOfItsRangeIsRefusedWhenSetWithTheRange) {
  for (const char* name : {"dqn", "ddqn", "pdqn"}) {
    auto m = Make(name);
    const std::string hidden = m->params().Set("hidden", "64,,3");
    EXPECT_NE(hidden.find("'hidden'"), std::string::npos) << hidden;
    EXPECT_NE(m->params().Set("hidden", "64,5000"), "");
    EXPECT_EQ(m->params().Values().at("hidden"), "64,64") << "a refused value changes nothing";
    EXPECT_NE(m->params().Set("learning_rate", "0").find("must be > 0"), std::string::npos);
    EXPECT_NE(m->params().Set("target_tau", "0").find("must be in (0, 1]"), std::string::npos);
    EXPECT_NE(m->params().Set("momentum", "1").find("must be in [0, 1)"), std::string::npos);
    EXPECT_EQ(m->params().Set("hidden", "32, 16"), "");
    EXPECT_EQ(m->params().Values().at("hidden"), "32,16");
    EXPECT_EQ(m->params().Set("optimizer", "sgd"), "");
    EXPECT_EQ(m->params().Values().at("optimizer"), "sgd");
    EXPECT_EQ(m->params().Set("loss", "mse"), "");
    EXPECT_EQ(m->params().Values().at("loss"), "mse");
  }
}

// Through the real binary: a bad combination or value exits with status 2 and says which
// parameter, before any training.
TEST(DqnFamilyCli, ABadConfigurationExitsWithStatusTwoNamingTheParameter) {
  const std::string bin = PLANBENCH_BINARY;
  const std::vector<std::pair<std::string, std::string>> kCases = {
      {"--set batch_size=64 --set buffer_size=32", "buffer_size (32)"},
      {"--set hidden=64,,3", "parameter 'hidden'"},
      {"--set learning_rate=0", "must be > 0"},
      {"--set adaptive_lr=on", "adaptive_lr"},
  };
  for (const char* name : {"dqn", "ddqn", "pdqn"}) {
    for (const auto& [set, named] : kCases) {
      const auto r = planbench::testing::RunCommand(bin + " plan P1 --method " + name + " " + set);
      EXPECT_EQ(r.exit_code, 2) << name << " " << set << ": " << r.output;
      EXPECT_NE(r.output.find(named), std::string::npos) << name << " " << set << ": " << r.output;
    }
  }
}

// The small world end to end with step 1 and no headings (M1's conditions), all three.
TEST(DqnFamilyOutcome, TheSmallWorldIsLearnedUnderM1Conditions) {
  for (const char* name : {"dqn", "ddqn", "pdqn"}) {
    const testing::OutcomeCase& c = testing::FindOutcomeCase(std::string(name) + "/small-M1");
    const auto problem = testing::LoadOutcomeProblem(c.problem);
    for (const uint64_t seed : c.seeds) {
      const auto r = testing::MakeOutcomeMethod(c)->Solve(problem, testing::OutcomeBudget(c), seed);
      ASSERT_EQ(r.status, method::Status::kExact) << name << ": " << r.note;
      ASSERT_FALSE(r.path.empty());
      EXPECT_TRUE(problem.InGoal(r.path.back()));
      for (size_t i = 0; i + 1 < r.path.size(); ++i) {
        EXPECT_TRUE(problem.world->IsMotionValid(r.path[i], r.path[i + 1]));
      }
    }
  }
}

}  // namespace
}  // namespace planbench::learners
