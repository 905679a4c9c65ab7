#include "learners/tabular/q_learning.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "geometry/world.h"
#include "learners/registry.h"
#include "learners/tabular/q_table.h"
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

Loaded Load(const std::string& name) {
  Loaded l;
  l.scene = maps::LoadScene(name.find('/') == std::string::npos
                                ? std::string(PLANBENCH_SHARED_DIR) + "/scenes/" + name + ".yaml"
                                : name + ".yaml");
  l.problem = l.scene.MakeProblem(l.scene.BuildWorld());
  return l;
}

std::unique_ptr<QLearningMethod> Make(const std::vector<std::pair<std::string, std::string>>& set) {
  auto m = std::make_unique<QLearningMethod>();
  for (const auto& [k, v] : set) EXPECT_EQ(m->params().Set(k, v), "") << k << "=" << v;
  return m;
}

method::Budget Budget(long episodes = 5000) {
  method::Budget b;
  b.time_limit_s = 30;
  b.max_episodes = episodes;
  return b;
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
        << "segment " << i << " of " << l.scene.name;
  }
}

const char* const kRows[] = {"M1", "M2", "M3", "M4", "M5", "M6"};

// A default test's learner outcome (outcome_cases.h): its settings, seeds and budget.
const testing::OutcomeCase& Case(const std::string& name) {
  return testing::FindOutcomeCase("q-learning/" + name);
}

TEST(QLearning, IsRegisteredWithTheTableConditionsAsParameters) {
  const auto methods = LearnerMethods();
  ASSERT_FALSE(methods.empty());
  EXPECT_EQ(methods[0].name, "q-learning");
  auto m = methods[0].make();
  for (const char* p : {"actions", "step", "headings", "potential_field", "save", "policy",
                        "exploration", "learning_rate", "discount", "convergence_window"}) {
    EXPECT_TRUE(m->params().Has(p)) << p;
  }
  EXPECT_NE(m->params().Set("actions", "6"), "");
  EXPECT_NE(m->params().Set("potential_field", "maybe"), "");
  EXPECT_TRUE(m->capabilities().learns);
}

// Every Table 1 condition on P1, two fixed seeds: converged, the greedy path reaches the goal
// collision-free, and the result carries the learner's numbers.
TEST(QLearningOutcome, EveryTable1ConditionConvergesOnP1) {
  const Loaded l = Load("P1");
  for (const char* row : kRows) {
    const testing::OutcomeCase& c = Case(std::string(row) + "/P1");
    for (const uint64_t seed : c.seeds) {
      const auto r =
          testing::MakeOutcomeMethod(c)->Solve(l.problem, testing::OutcomeBudget(c), seed);
      ASSERT_EQ(r.status, method::Status::kExact) << row << " seed " << seed << ": " << r.note;
      ExpectValidPath(l, r.path);
      ASSERT_TRUE(r.convergence_episodes.has_value());
      EXPECT_GE(*r.convergence_episodes, 1);
      EXPECT_LE(*r.convergence_time_s, r.planning_time_s);
      EXPECT_EQ(static_cast<long>(r.learning_curve.size()), *r.convergence_episodes + 19);
      EXPECT_LT(*r.cumulative_reward, 0.0);  // costs only, as the paper's returns
    }
  }
}

// Runs a case's seeds on `l` and expects each to converge with a valid path.
void ExpectCaseConverges(const testing::OutcomeCase& c, const Loaded& l) {
  for (const uint64_t seed : c.seeds) {
    const auto r = testing::MakeOutcomeMethod(c)->Solve(l.problem, testing::OutcomeBudget(c), seed);
    ASSERT_EQ(r.status, method::Status::kExact) << c.name << " seed " << seed << ": " << r.note;
    ExpectValidPath(l, r.path);
  }
}

// P2 and P3 with the same conditions: since their corridors were widened (issue 8) every row,
// step 3 included, converges with a valid path.
TEST(QLearningOutcome, EveryTable1ConditionConvergesOnP2AndP3) {
  for (const char* scene : {"P2", "P3"}) {
    const Loaded l = Load(scene);
    for (const char* row : kRows) ExpectCaseConverges(Case(std::string(row) + "/" + scene), l);
  }
}

// Step 3 keeps the robot on the lattice points congruent to the start modulo 3; a corridor one
// point wide off that sub-lattice (the old P2) is proved infeasible for step 3, with no path,
// and step 1 passes it.
TEST(QLearningOutcome, ACorridorOffTheStepThreeSubLatticeIsProvedInfeasible) {
  const Loaded l = Load(std::string(PLANBENCH_TEST_RESOURCES) + "/scenes/sublattice_corridor");
  for (const char* row : kRows) {
    const testing::Settings set = testing::TableRow(row);
    if (set[1].second == "3") {
      const auto r = Make(set)->Solve(l.problem, Budget(), 3);
      EXPECT_EQ(r.status, method::Status::kInfeasible) << row;
      EXPECT_TRUE(r.path.empty());
      continue;
    }
    ExpectCaseConverges(Case(std::string(row) + "/sublattice_corridor"), l);
  }
}

TEST(QLearningOutcome, M6WithStepOneSolvesP2AndP3) {
  for (const char* scene : {"P2", "P3"}) {
    ExpectCaseConverges(Case(std::string("M6-step1/") + scene), Load(scene));
  }
}

TEST(QLearning, TheSameSeedGivesTheSameRun) {
  const Loaded l = Load("P1");
  auto a = Make(testing::TableRow("M1"))->Solve(l.problem, Budget(), 9);
  auto b = Make(testing::TableRow("M1"))->Solve(l.problem, Budget(), 9);
  EXPECT_EQ(a.convergence_episodes, b.convergence_episodes);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i].x, b.path[i].x);
}

TEST(QLearning, BoltzmannExplorationAlsoConverges) {
  ExpectCaseConverges(Case("boltzmann/P1"), Load("P1"));
}

TEST(QLearning, AnExhaustedBudgetIsATimeoutThatSaysHowFarItGot) {
  const Loaded l = Load("P1");
  auto m = Make(testing::TableRow("M1"));
  const auto r = m->Solve(l.problem, Budget(10), 1);
  EXPECT_EQ(r.status, method::Status::kTimeout);
  EXPECT_FALSE(r.convergence_episodes.has_value());
  EXPECT_EQ(r.learning_curve.size(), 10u);
  EXPECT_NE(r.note.find("not converged after 10 episodes"), std::string::npos) << r.note;
  EXPECT_EQ(r.extra.at("episodes"), 10.0);
  // Whatever it returns reaches the goal; here, after 10 episodes, nothing.
  EXPECT_TRUE(r.path.empty());
}

TEST(QLearning, AWalledOffGoalIsInfeasible) {
  // A wall across the small world at y in [30, 35].
  const auto problem = testing::SmallProblem(0.0, {geometry::Box{0, 30, 50, 35}});
  auto m = Make({});
  const auto r = m->Solve(problem, Budget(), 1);
  EXPECT_EQ(r.status, method::Status::kInfeasible);
  EXPECT_TRUE(r.path.empty());
}

TEST(QTable, SaveAndLoadRoundTripExactly) {
  const std::string file = ::testing::TempDir() + "/qtable_roundtrip.txt";
  QTableFile t;
  t.method = "q-learning";
  t.scene = "P1";
  t.shape = {2, 1, 1, 4, 3};
  t.settings = {{"actions", "4"}, {"reward", "progress"}};
  t.values = {0.1, -1.0 / 3.0, 1e-300, -200.5, 0.0, 2.0, -7.25, 1.0 / 7.0};
  SaveQTable(file, t);
  const QTableFile u = LoadQTable(file, t.shape);
  EXPECT_EQ(u.values, t.values);
  EXPECT_EQ(u.scene, "P1");
  EXPECT_EQ(u.settings.at("reward"), "progress");
  std::remove(file.c_str());
}

TEST(QTable, AWrongShapeIsRefusedNamingBothShapes) {
  const std::string file = ::testing::TempDir() + "/qtable_shape.txt";
  QTableFile t;
  t.shape = {2, 1, 1, 4, 1};
  t.values.assign(8, 0.0);
  SaveQTable(file, t);
  try {
    LoadQTable(file, PolicyShape{2, 1, 8, 4, 1});
    FAIL() << "a wrong shape was accepted";
  } catch (const method::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("headings=1"), std::string::npos) << what;
    EXPECT_NE(what.find("headings=8"), std::string::npos) << what;
  }
  std::remove(file.c_str());
}

TEST(QTable, MalformedFilesAreRefusedWithTheLine) {
  const std::string file = ::testing::TempDir() + "/qtable_bad.txt";
  {
    std::ofstream out(file);
    out << "planbench-qtable/1\nshape 1 1 1 4 1\nvalues 4\n0 1 2\n";
  }
  try {
    LoadQTable(file);
    FAIL();
  } catch (const method::ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
  }
  {
    std::ofstream out(file);
    out << "hello\n";
  }
  EXPECT_THROW(LoadQTable(file), method::ConfigError);
  EXPECT_THROW(LoadQTable(file + ".missing"), method::ConfigError);
  std::remove(file.c_str());
}

TEST(QLearning, ASavedPolicyReplaysItsPathWithoutTraining) {
  const Loaded l = Load("P1");
  const std::string file = ::testing::TempDir() + "/qtable_policy.txt";
  const testing::OutcomeCase& c = Case("M6/P1");
  const auto a = testing::MakeOutcomeMethod(c, {{"save", file}})
                     ->Solve(l.problem, testing::OutcomeBudget(c), c.seeds.at(0));
  ASSERT_EQ(a.status, method::Status::kExact) << a.note;
  const auto b = testing::MakeOutcomeMethod(c, {{"policy", file}})->Solve(l.problem, Budget(), 2);
  ASSERT_EQ(b.status, method::Status::kExact) << b.note;
  EXPECT_TRUE(b.learning_curve.empty());
  EXPECT_NE(b.note.find("policy loaded"), std::string::npos);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
  // The same table under another action set has another shape: refused.
  auto wrong = Make({{"step", "3"}, {"headings", "1"}, {"policy", file}});
  EXPECT_THROW(wrong->Solve(l.problem, Budget(), 1), method::ConfigError);
  std::remove(file.c_str());
}

TEST(QLearningCli, AWrongShapePolicyExitsWithStatusTwo) {
  const std::string file = ::testing::TempDir() + "/qtable_cli.txt";
  const std::string bin = PLANBENCH_BINARY;
  const std::string log = ::testing::TempDir() + "/qtable_cli.log";
  ASSERT_EQ(std::system((bin + " plan P1 --method q-learning --set step=3 --save " + file + " > " +
                         log + " 2>&1")
                            .c_str()),
            0);
  const int status = std::system(
      (bin + " plan P1 --method q-learning --set step=1 --policy " + file + " > " + log + " 2>&1")
          .c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("step=3"), std::string::npos) << text;
  EXPECT_NE(text.find("step=1"), std::string::npos) << text;
  std::remove(file.c_str());
  std::remove(log.c_str());
}

// A combination that cannot run, or would silently run without what it asks for, is refused
// by Validate (the registry calls it once the parameters are set), naming the parameters.
TEST(QLearning, ACombinationThatCannotRunIsRefusedByValidateNamingTheParameters) {
  EXPECT_EQ(Make({})->Validate(), "");
  EXPECT_EQ(Make({{"potential_field", "reward+init"}})->Validate(), "");
  const std::string no_field = Make({{"potential_field", "on"},
                                     {"field_attractive_gain", "0"},
                                     {"field_repulsive_gain", "0"}})
                                   ->Validate();
  EXPECT_NE(no_field.find("field_attractive_gain"), std::string::npos) << no_field;
  const std::string no_init =
      Make({{"potential_field", "init"}, {"field_init_gain", "0"}})->Validate();
  EXPECT_NE(no_init.find("field_init_gain"), std::string::npos) << no_init;
  const std::string missing =
      Make({{"policy", ::testing::TempDir() + "/no_such_table.txt"}})->Validate();
  EXPECT_NE(missing.find("policy: "), std::string::npos) << missing;
  EXPECT_NE(missing.find("cannot open the Q-table file"), std::string::npos) << missing;
}

TEST(QLearning, AMalformedPolicyHeaderIsRefusedByValidateWithItsLine) {
  const std::string file = ::testing::TempDir() + "/qtable_bad_header.txt";
  {
    std::ofstream out(file);
    out << "planbench-qtable/1\nshape 2 1 1 4 1\nvalues 7\n";
  }
  const std::string why = Make({{"policy", file}})->Validate();
  EXPECT_NE(why.find(file + ":3: values expects the table size 8"), std::string::npos) << why;
  {
    std::ofstream out(file);
    out << "planbench-qnet/1\n";  // a network is not a table
  }
  EXPECT_NE(Make({{"policy", file}})->Validate().find("not a Q-table"), std::string::npos);
  std::remove(file.c_str());
}

TEST(QLearning, AValueOutOfItsRangeIsRefusedWhenSetWithTheRange) {
  auto m = Make({});
  EXPECT_NE(m->params().Set("learning_rate", "0").find("must be in (0, 1]"), std::string::npos);
  EXPECT_NE(m->params().Set("step", "0").find("must be in [1, 20]"), std::string::npos);
  EXPECT_NE(m->params().Set("epsilon_decay", "0").find("must be > 0"), std::string::npos);
  EXPECT_EQ(m->params().Values().at("learning_rate"), "1") << "a refused value changes nothing";
}

// Through the real binary: exit status 2 and the parameter's name, before any training.
TEST(QLearningCli, ABadConfigurationExitsWithStatusTwoNamingTheParameter) {
  const std::string bin = PLANBENCH_BINARY;
  const std::vector<std::pair<std::string, std::string>> kCases = {
      {"--set potential_field=on --set field_attractive_gain=0 --set field_repulsive_gain=0",
       "field_attractive_gain"},
      {"--set potential_field=reward --set field_reward_gain=0", "field_reward_gain"},
      {"--set learning_rate=0", "must be in (0, 1]"},
      {"--policy " + ::testing::TempDir() + "/no_such_table.txt", "policy: "},
  };
  for (const auto& [set, named] : kCases) {
    const auto r = planbench::testing::RunCommand(bin + " plan P1 --method q-learning " + set);
    EXPECT_EQ(r.exit_code, 2) << set << ": " << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << set << ": " << r.output;
  }
}

}  // namespace
}  // namespace planbench::learners
