#include "bench/experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>

#include "method/errors.h"
#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::TempDir;
using testing::WriteText;

// The test-only methods must be listed before the registry is first asked.
const bool kTestMethods = (::setenv("PLANBENCH_TEST_METHODS", "1", 1), true);

std::string Base(const std::string& replace_line_5_to_7 = "") {
  return "format: planbench-experiment/1\n"                              // 1
         "name: bad\n"                                                   // 2
         "seeds: 3\n"                                                    // 3
         "budget: {time_limit_s: 1}\n" +                                 // 4
         (replace_line_5_to_7.empty() ? "scenes: [P1]\n"                 // 5
                                        "methods:\n"                     // 6
                                        "  - {method: test-straight}\n"  // 7
                                      : replace_line_5_to_7);
}

TEST(Experiment, AGeneratedSceneTakesTheGeneratorsMoversAndNamesThemInItsIdentity) {
  ASSERT_TRUE(kTestMethods);
  TempDir dir;
  WriteText(dir.File("x.yaml"),
            Base("scenes:\n"
                 "  - {generate: {seed: 3, num_movers: 3, mover_speed: 5, mover_radius: [2, 4],"
                 " mover_pattern: bounce}, name: G3}\n"
                 "  - {generate: {seed: 3}, name: S3}\n"
                 "methods:\n  - {method: astar}\n"));  // a method that drives in closed loop
  const Experiment x = LoadExperiment(dir.File("x.yaml"));
  ASSERT_EQ(x.scenes.size(), 2u);
  const auto& movers = x.scenes[0].scene.moving;
  ASSERT_EQ(movers.size(), 3u);
  for (const auto& m : movers) {
    EXPECT_FALSE(m.has_waypoints);  // bounce: a constant velocity
    EXPECT_NEAR(std::hypot(m.velocity.x, m.velocity.y), 5.0, 1e-9);
    const double r = std::get<geometry::Circle>(m.shape).r;
    EXPECT_GE(r, 2.0);
    EXPECT_LE(r, 4.0);
  }
  EXPECT_NE(x.scenes[0].identity.find(" num_movers=3 mover_speed=5,5 mover_radius=2,4 "
                                      "mover_pattern=bounce"),
            std::string::npos)
      << x.scenes[0].identity;
  // The same seed without movers: the same static scene, and an identity as before movers.
  EXPECT_TRUE(x.scenes[1].scene.moving.empty());
  EXPECT_EQ(x.scenes[1].scene.obstacles.size(), x.scenes[0].scene.obstacles.size());
  EXPECT_EQ(x.scenes[1].identity.find("mover"), std::string::npos) << x.scenes[1].identity;
}

TEST(Experiment, ReadsScenesMethodsSeedsAndBudgets) {
  ASSERT_TRUE(kTestMethods);
  TempDir dir;
  WriteText(
      dir.File("x.yaml"),
      "format: planbench-experiment/1\n"
      "name: demo\n"
      "seeds: [4, 9]\n"
      "budget: {time_limit_s: 2, memory_limit_mb: 512}\n"
      "scenes: [P1, P2, {generate: {seed: 3, num_boxes: 2, num_circles: 0}, name: R3}]\n"
      "methods:\n"
      "  - {method: test-straight}\n"
      "  - {method: test-straight, label: slow, set: {delay_s: 0.5}, budget: {time_limit_s: 5}}\n");
  const Experiment x = LoadExperiment(dir.File("x.yaml"));
  EXPECT_EQ(x.name, "demo");
  ASSERT_EQ(x.scenes.size(), 3u);
  EXPECT_EQ(x.scenes[2].scene.name, "R3");
  EXPECT_EQ(x.scenes[2].scene.obstacles.size(), 2u);
  ASSERT_EQ(x.methods.size(), 2u);
  EXPECT_EQ(x.methods[0].label, "test-straight");
  EXPECT_EQ(x.methods[0].budget.time_limit_s, 2.0);
  EXPECT_EQ(x.methods[0].budget.memory_limit_mb, 512.0);
  EXPECT_EQ(x.methods[1].label, "slow");
  EXPECT_EQ(x.methods[1].settings, std::vector<std::string>{"delay_s=0.5"});
  EXPECT_EQ(x.methods[1].params.at("delay_s"), "0.5");
  EXPECT_EQ(x.methods[1].budget.time_limit_s, 5.0);       // overridden
  EXPECT_EQ(x.methods[1].budget.memory_limit_mb, 512.0);  // inherited
  EXPECT_EQ(x.runs.size(), 3u * 2u * 2u);
  EXPECT_EQ(x.runs.front().seed, 4u);
  EXPECT_EQ(x.runs.back().seed, 9u);
}

TEST(Experiment, IncludesComposeTablesAndTheOuterSeedsWin) {
  TempDir dir;
  WriteText(dir.File("a.yaml"),
            "format: planbench-experiment/1\nname: a\nseeds: 30\nbudget: {time_limit_s: 3}\n"
            "scenes: [P1]\nmethods:\n  - {method: test-straight, label: M1}\n"
            "  - {method: test-straight, label: M6, set: {delay_s: 0}}\n");
  WriteText(dir.File("b.yaml"),
            "format: planbench-experiment/1\nname: b\nseeds: 30\nbudget: {time_limit_s: 3}\n"
            "scenes: [P1, P2, P3]\nmethods:\n  - {method: test-straight, label: M6, set: {delay_s: "
            "0}}\n");
  WriteText(dir.File("all.yaml"),
            "format: planbench-experiment/1\nname: all\nseeds: 2\ninclude: [a.yaml, b.yaml]\n"
            "scenes: [P2]\nmethods:\n  - {method: test-hang, budget: {time_limit_s: 0.5}}\n");
  const Experiment x = LoadExperiment(dir.File("all.yaml"));
  EXPECT_EQ(x.name, "all");
  EXPECT_EQ(x.scenes.size(), 3u);
  ASSERT_EQ(x.methods.size(), 3u);
  EXPECT_EQ(x.methods[1].label, "M6");
  EXPECT_EQ(x.methods[1].budget.time_limit_s, 3.0);  // the included file's budget
  // a: M1, M6 on P1; b: M6 on P1 (the same runs), P2, P3; all: test-hang on P2; 2 seeds each.
  EXPECT_EQ(x.runs.size(), (2u + 2u + 1u) * 2u);
  const auto info = MakeExperimentInfo(x);
  EXPECT_EQ(info.runs.size(), x.runs.size());
  EXPECT_EQ(info.Config("test-hang")->family, "test");
}

TEST(Experiment, UnknownMethodsAreRefusedAllAtOnceOrSkippedWhenAllowed) {
  TempDir dir;
  const std::string file = dir.File("x.yaml");
  WriteText(
      file,
      Base("scenes: [P1]\nmethods:\n  - {method: no-such-learner}\n  - {method: test-straight}\n"
           "  - {method: rrt-starr, label: R}\n"));
  try {
    LoadExperiment(file);
    FAIL() << "unknown methods were accepted";
  } catch (const method::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(what.find(file + ":7: unknown method 'no-such-learner'"), std::string::npos) << what;
    EXPECT_NE(what.find(file + ":9: unknown method 'rrt-starr'"), std::string::npos) << what;
    EXPECT_NE(what.find("test-straight"), std::string::npos)
        << "the valid names are listed: " << what;
  }
  ExperimentLoadOptions allow;
  allow.allow_missing_methods = true;
  const Experiment x = LoadExperiment(file, allow);
  ASSERT_EQ(x.missing.size(), 2u);
  EXPECT_EQ(x.missing[0].method, "no-such-learner");
  EXPECT_EQ(x.missing[1].label, "R");
  EXPECT_EQ(x.missing[1].where, file + ":9");
  EXPECT_EQ(x.methods.size(), 1u);
  EXPECT_EQ(x.runs.size(), 3u);
}

struct Malformed {
  const char* name;
  std::string text;
  int line;
  const char* says;
};

class MalformedExperiment : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedExperiment, IsRefusedWithFileAndLineBeforeAnyRun) {
  const Malformed& m = GetParam();
  TempDir dir;
  const std::string file = dir.File(std::string(m.name) + ".yaml");
  WriteText(file, m.text);
  WriteText(dir.File("self.yaml"),
            "format: planbench-experiment/1\nname: s\nseeds: 1\ninclude: [self.yaml]\n");
  WriteText(dir.File("other.yaml"),
            "format: planbench-experiment/1\nname: o\nseeds: 1\nscenes: [P1]\n"
            "methods: [{method: test-hang, label: X}]\n");
  try {
    LoadExperiment(file);
    FAIL() << m.name << " was accepted";
  } catch (const method::ConfigError& e) {
    EXPECT_EQ(e.line(), m.line) << e.what();
    EXPECT_NE(std::string(e.what()).find(m.says), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(e.file() + ":" + std::to_string(m.line) + ": ", 0), 0u)
        << e.what();
  }
  // The command line says the same with exit status 2, and runs nothing.
  const auto r = testing::Planbench({"run", file, "--out", dir.File("out")});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(":" + std::to_string(m.line) + ": "), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(dir.File("out/records.jsonl")).good());
}

const std::string kHead = "format: planbench-experiment/1\nname: bad\n";
const std::string kTail = "scenes: [P1]\nmethods:\n  - {method: test-straight}\n";

INSTANTIATE_TEST_SUITE_P(
    Experiment, MalformedExperiment,
    ::testing::Values(
        Malformed{"no_format", "name: bad\nseeds: 3\n" + kTail, 1, "missing key 'format'"},
        Malformed{"wrong_format", "format: planbench-experiment/2\nname: bad\nseeds: 3\n" + kTail,
                  1, "format must be planbench-experiment/1"},
        Malformed{"zero_seeds", kHead + "seeds: 0\n" + kTail, 3, "seeds must be >= 1"},
        Malformed{"repeated_seed", kHead + "seeds: [1, 2, 1]\n" + kTail, 3, "listed twice"},
        Malformed{"fractional_seeds", kHead + "seeds: 2.5\n" + kTail, 3, "must be an integer"},
        Malformed{"misspelt_key", kHead + "seeds: 3\nsenes: [P1]\n" + kTail, 4,
                  "unknown key 'senes'"},
        Malformed{"negative_time",
                  Base().replace(Base().find("time_limit_s: 1"), 15, "time_limit_s: -1"), 4,
                  "must be > 0"},
        Malformed{"unknown_budget_key", kHead + "seeds: 3\nbudget: {max_time: 3}\n" + kTail, 4,
                  "unknown key 'max_time'"},
        Malformed{"missing_scene_file",
                  Base("scenes: [P1, nowhere.yaml]\nmethods:\n  - {method: test-straight}\n"), 5,
                  "scene 'nowhere.yaml'"},
        Malformed{
            "unknown_method",
            Base("scenes: [P1]\nmethods:\n  - {method: test-straight}\n  - {method: rrt-starr}\n"),
            8, "unknown method 'rrt-starr'"},
        Malformed{"bad_setting",
                  Base("scenes: [P1]\nmethods:\n  - {method: test-straight, set: {delay_s: -1}}\n"),
                  7, "delay_s"},
        Malformed{"unknown_parameter",
                  Base("scenes: [P1]\nmethods:\n\n  - {method: test-straight, set: {speed: 3}}\n"),
                  8, "speed"},
        Malformed{"label_twice",
                  Base("scenes: [P1]\nmethods:\n  - {method: test-straight, label: A}\n  - "
                       "{method: test-hang, label: A}\n"),
                  8, "listed twice"},
        Malformed{"unsafe_label",
                  Base("scenes: [P1]\nmethods:\n  - {method: test-straight, label: a/b}\n"), 7,
                  "label 'a/b'"},
        Malformed{"unclosed_flow", Base("scenes: [P1]\nmethods:\n  - {method: test-straight\n"), 8,
                  "malformed YAML"},
        Malformed{"generator_key",
                  Base("scenes: [{generate: {seed: 1, boxes: 3}}]\nmethods:\n  - {method: "
                       "test-straight}\n"),
                  5, "unknown key 'boxes'"},
        Malformed{"mover_pattern",
                  Base("scenes: [{generate: {seed: 1, num_movers: 2, mover_pattern: orbit}}]\n"
                       "methods:\n  - {method: test-straight}\n"),
                  5, "mover_pattern must be line or bounce, not 'orbit'"},
        Malformed{"mover_speed_range",
                  Base("scenes: [{generate: {seed: 1, num_movers: 2, mover_speed: [8, 2]}}]\n"
                       "methods:\n  - {method: test-straight}\n"),
                  5, "generate.mover_speed: low must not exceed high"},
        Malformed{"smooth_not_bool",
                  Base("scenes: [P1]\nmethods:\n  - {method: test-straight, smooth: yes}\n"), 7,
                  "true or false"},
        Malformed{"empty_scenes", Base("scenes: []\nmethods:\n  - {method: test-straight}\n"), 5,
                  "non-empty list"},
        Malformed{"method_not_a_map", Base("scenes: [P1]\nmethods:\n  - test-straight\n"), 7,
                  "must be a mapping"},
        Malformed{"scenes_without_methods", kHead + "seeds: 3\nscenes: [P1]\n", 1,
                  "missing key 'methods'"},
        Malformed{"missing_include", kHead + "seeds: 3\ninclude:\n  - table9.yaml\n", 5,
                  "cannot open included file"},
        Malformed{"include_cycle", kHead + "seeds: 3\ninclude: [self.yaml]\n", 4, "include cycle"},
        Malformed{"label_conflict_across_files",
                  kHead + "seeds: 3\ninclude: [other.yaml]\nscenes: [P1]\nmethods:\n  - {method: "
                          "test-straight, label: X}\n",
                  7, "already names a different configuration"}),
    [](const ::testing::TestParamInfo<Malformed>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace planbench::bench

namespace planbench::bench {
namespace {

// The experiment files of the repository stay loadable as the methods arrive: every key and
// value is valid, and the only configurations skipped are methods that other branches add.
TEST(Experiment, TheRepositorysExperimentsAreValid) {
  const std::string dir = std::string(PLANBENCH_TEST_RESOURCES) + "/../../experiments/";
  const std::set<std::string> coming = {
      "astar",    "theta-star", "rrt",      "rrt-connect", "rrt-star", "informed-rrt-star",
      "prm-star", "bit-star",   "sst",      "dqn",         "ddqn",     "pdqn",
      "a3c",      "ddpg",       "hrl-ddpg", "q-learning"};
  ExperimentLoadOptions allow;
  allow.allow_missing_methods = true;
  for (const char* name : {"paper.yaml", "ci.yaml"}) {
    const Experiment x = LoadExperiment(dir + name, allow);
    for (const auto& m : x.missing)
      EXPECT_TRUE(coming.count(m.method)) << name << ": " << m.where << " " << m.method;
    std::set<std::string> labels;
    for (const auto& m : x.methods) labels.insert(m.label);
    for (const auto& m : x.missing) labels.insert(m.label);
    for (const char* row : {"M1", "M2", "M3", "M4", "M5", "M6"}) {
      EXPECT_TRUE(labels.count(row)) << name << " lacks the Table 1 row " << row;
    }
  }
}

}  // namespace
}  // namespace planbench::bench
