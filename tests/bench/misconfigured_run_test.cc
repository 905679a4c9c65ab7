// For every method in the registry: a bad combination of parameters in an experiment file is
// refused by `planbench run` with FILE:LINE of the method's entry, before any run, with no
// record written (issue 8). `plan`'s side of it is tested per method in tests/planners and
// tests/learners.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/registry.h"
#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Planbench;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

// A combination each method's Validate (or one parameter's check) refuses, and a word its
// message must contain.
struct Misconfiguration {
  std::map<std::string, std::string> set;
  std::string names;
};

const std::map<std::string, Misconfiguration>& Misconfigurations() {
  static const std::map<std::string, Misconfiguration> kBad = {
      {"astar", {{{"neighbours", "6"}}, "neighbours"}},
      {"theta-star", {{{"resolution", "17"}}, "resolution"}},
      {"rrt", {{{"goal_bias", "1.5"}}, "goal_bias"}},
      {"rrt-connect", {{{"range", "-1"}}, "range"}},
      {"rrt-star", {{{"rewire_factor", "0"}}, "rewire_factor"}},
      {"informed-rrt-star", {{{"goal_bias", "-0.1"}}, "goal_bias"}},
      {"prm-star", {{{"stop_on_first_solution", "2"}}, "stop_on_first_solution"}},
      {"bit-star", {{{"samples_per_batch", "0"}}, "samples_per_batch"}},
      {"abit-star", {{{"rewire_factor", "-1"}}, "rewire_factor"}},
      {"fmt", {{{"num_samples", "0"}}, "num_samples"}},
      {"sst", {{{"min_steps", "5"}, {"max_steps", "2"}}, "max_steps"}},
      {"krrt", {{{"min_steps", "3"}, {"max_steps", "1"}}, "min_steps"}},
      {"dwa", {{{"v_samples", "1"}}, "v_samples"}},
      {"q-learning",
       {{{"potential_field", "reward"}, {"field_reward_gain", "0"}}, "field_reward_gain"}},
      {"dqn", {{{"batch_size", "64"}, {"buffer_size", "32"}}, "buffer_size"}},
      {"ddqn", {{{"optimism_margin", "1"}, {"optimism_visits", "0"}}, "optimism_visits"}},
      {"pdqn", {{{"hidden", "64,,3"}}, "hidden"}},
      {"ddpg", {{{"batch_size", "64"}, {"buffer_size", "32"}}, "buffer_size"}},
      {"a3c", {{{"potential_field", "init"}}, "potential_field"}},
      {"hrl-ddpg", {{{"low_level", "scripted"}, {"controller", "train"}}, "controller"}},
  };
  return kBad;
}

TEST(MisconfiguredRun, EveryMethodsBadCombinationIsRefusedWithFileAndLineBeforeAnyRun) {
  std::set<std::string> covered;
  for (const auto& info : AllMethods()) {
    if (info.name.rfind("test-", 0) == 0) continue;
    const auto it = Misconfigurations().find(info.name);
    ASSERT_NE(it, Misconfigurations().end())
        << info.name << " has no misconfiguration in this test: add one";
    covered.insert(info.name);
    std::string set;
    for (const auto& [k, v] : it->second.set)
      set += (set.empty() ? "" : ", ") + k + ": \"" + v + "\"";
    TempDir dir;
    const std::string file = dir.File("x.yaml");
    WriteText(file,
              "format: planbench-experiment/1\n"  // 1
              "name: misconfigured\n"             // 2
              "seeds: 2\n"                        // 3
              "scenes: [P1]\n"                    // 4
              "methods:\n"                        // 5
              "  - {method: astar}\n"             // 6
              "  - {method: " +
                  info.name + ", label: bad, set: {" + set + "}}\n");  // 7
    const auto r = Planbench({"run", file, "--out", dir.File("out")});
    EXPECT_EQ(r.status, 2) << info.name << ": " << r.err;
    EXPECT_NE(r.err.find(file + ":7: " + info.name + ": "), std::string::npos)
        << info.name << ": " << r.err;
    EXPECT_NE(r.err.find(it->second.names), std::string::npos) << info.name << ": " << r.err;
    EXPECT_TRUE(ReadText(dir.File("out/records.jsonl")).empty()) << info.name;
  }
  EXPECT_GE(covered.size(), 17u);
}

// A policy file saved for another lattice (Method::CheckProblem): q-learning's table of P1
// (40 x 40) loaded on a generated 300 x 300 scene (60 x 60) is refused by `run` with FILE:LINE
// of the entry, before any run, where it used to be a crash record from Solve.
TEST(MisconfiguredRun, APolicyFileOfAnotherLatticeIsRefusedWithFileAndLineBeforeAnyRun) {
  TempDir dir;
  const std::string policy = dir.File("p1.qtable");
  const auto saved = Planbench({"plan", "P1", "--method", "q-learning", "--save", policy});
  ASSERT_EQ(saved.status, 0) << saved.err;
  const std::string file = dir.File("x.yaml");
  WriteText(file,
            "format: planbench-experiment/1\n"                      // 1
            "name: other-lattice\n"                                 // 2
            "seeds: 1\n"                                            // 3
            "scenes:\n"                                             // 4
            "  - {generate: {seed: 1, width: 300, height: 300}}\n"  // 5
            "methods:\n"                                            // 6
            "  - {method: astar}\n"                                 // 7
            "  - {method: q-learning, label: loaded, set: {policy: \"" +
                policy + "\"}}\n");  // 8
  const auto r = Planbench({"run", file, "--out", dir.File("out")});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(file + ":8: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nx=40 ny=40"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nx=60 ny=60"), std::string::npos) << r.err;
  EXPECT_TRUE(ReadText(dir.File("out/records.jsonl")).empty());
  // The same entry on P1 itself runs.
  WriteText(file,
            "format: planbench-experiment/1\nname: same-lattice\nseeds: 1\nscenes: [P1]\n"
            "methods:\n  - {method: q-learning, label: loaded, set: {policy: \"" +
                policy + "\"}}\n");
  const auto ok = Planbench({"run", file, "--out", dir.File("out2")});
  EXPECT_EQ(ok.status, 0) << ok.err;
}

}  // namespace
}  // namespace planbench::bench
