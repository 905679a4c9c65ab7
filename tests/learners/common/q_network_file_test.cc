#include "learners/common/q_network_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "learners/registry.h"
#include "method/errors.h"
#include "outcome_cases.h"
#include "test_world.h"

namespace planbench::learners {
namespace {

QNetworkFile Example() {
  QNetworkFile f;
  f.method = "dqn";
  f.scene = "P1";
  f.shape = {40, 40, 8, 4, 3};
  f.network = "3-2-1";
  f.features = "x,y,clearance";
  f.settings = {{"hidden", "2"}, {"step", "3"}};
  f.parameters = {0.1f,   -1.0f / 3.0f, 1e-30f, -200.5f, 0.0f, 2.0f,
                  -7.25f, 1.0f / 7.0f,  3.0f,   4.0f,    5.0f};
  return f;
}

TEST(QNetworkFile, SaveAndLoadRoundTripExactly) {
  const std::string path = ::testing::TempDir() + "/qnet_roundtrip.txt";
  const QNetworkFile f = Example();
  SaveQNetwork(path, f);
  const QNetworkFile g = LoadQNetwork(path, f);
  EXPECT_EQ(g.parameters, f.parameters);
  EXPECT_EQ(g.scene, "P1");
  EXPECT_EQ(g.settings.at("step"), "3");
  std::remove(path.c_str());
}

TEST(QNetworkFile, AnotherShapeNetworkOrFeatureSetIsRefusedNamingBoth) {
  const std::string path = ::testing::TempDir() + "/qnet_shape.txt";
  SaveQNetwork(path, Example());
  QNetworkFile wrong = Example();
  wrong.network = "3-4-1";
  try {
    LoadQNetwork(path, wrong);
    FAIL() << "another network was accepted";
  } catch (const method::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("3-2-1"), std::string::npos) << what;
    EXPECT_NE(what.find("3-4-1"), std::string::npos) << what;
  }
  wrong = Example();
  wrong.shape.headings = 1;
  EXPECT_THROW(LoadQNetwork(path, wrong), method::ConfigError);
  wrong = Example();
  wrong.features = "x,y";
  EXPECT_THROW(LoadQNetwork(path, wrong), method::ConfigError);
  std::remove(path.c_str());
}

TEST(QNetworkFile, MalformedFilesAreRefusedWithTheLine) {
  const std::string path = ::testing::TempDir() + "/qnet_bad.txt";
  {
    std::ofstream out(path);
    out << "planbench-qnet/1\nshape 1 1 1 4 1\nnetwork 1-4\nparameters 8\n0 1\n";
  }
  try {
    LoadQNetwork(path);
    FAIL();
  } catch (const method::ConfigError& e) {
    EXPECT_EQ(e.line(), 5);  // the end of file after it
  }
  {
    std::ofstream out(path);
    out << "planbench-qtable/1\n";
  }
  EXPECT_THROW(LoadQNetwork(path), method::ConfigError);
  EXPECT_THROW(LoadQNetwork(path + ".missing"), method::ConfigError);
  std::remove(path.c_str());
}

std::unique_ptr<method::Method> Make(const std::string& name,
                                     const std::vector<std::pair<std::string, std::string>>& set) {
  for (const auto& info : LearnerMethods()) {
    if (info.name != name) continue;
    auto m = info.make();
    for (const auto& [k, v] : set) EXPECT_EQ(m->params().Set(k, v), "") << k << "=" << v;
    return m;
  }
  return nullptr;
}

// Trained on the small world, saved, and replayed without training: the same greedy path. The
// same file under another action set has another shape: refused.
TEST(QNetworkFile, ASavedNetworkReplaysItsPathWithoutTraining) {
  const testing::OutcomeCase& c = testing::FindOutcomeCase("ddqn/small-M1");
  const auto problem = testing::LoadOutcomeProblem(c.problem);
  const std::string path = ::testing::TempDir() + "/qnet_policy.txt";
  const auto a = testing::MakeOutcomeMethod(c, {{"save", path}})
                     ->Solve(problem, testing::OutcomeBudget(c), c.seeds.at(0));
  ASSERT_EQ(a.status, method::Status::kExact) << a.note;
  method::Budget budget;
  budget.time_limit_s = 30;
  const auto b = testing::MakeOutcomeMethod(c, {{"policy", path}})->Solve(problem, budget, 4);
  ASSERT_EQ(b.status, method::Status::kExact) << b.note;
  EXPECT_TRUE(b.learning_curve.empty());
  EXPECT_NE(b.note.find("policy loaded"), std::string::npos) << b.note;
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
  auto wrong = Make("ddqn", {{"step", "1"}, {"headings", "8"}, {"policy", path}});
  EXPECT_THROW(wrong->Solve(problem, budget, 1), method::ConfigError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace planbench::learners
