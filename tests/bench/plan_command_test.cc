// `planbench plan` as a user types it: out-of-range flags, misspelled names, the experiment
// file's key names as flags, and the error policy's exit statuses (issue 8).
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Planbench;
using testing::Records;
using testing::TempDir;
using testing::WriteText;

struct Refusal {
  std::vector<std::string> args;
  std::string message;
};

TEST(PlanCommand, OutOfRangeFlagsAreRefusedWithWhatIsAllowed) {
  const std::vector<Refusal> cases = {
      {{"--seed", "-3"}, "--seed: must be an integer >= 0, not '-3'"},
      {{"--episodes", "0"}, "--episodes: must be an integer >= 1, not '0'"},
      {{"--episodes", "-5"}, "--episodes: must be an integer >= 1, not '-5'"},
      {{"--time-limit", "-1"}, "--time-limit: must be a number of seconds > 0, not '-1'"},
      {{"--time-limit", "nan"}, "must be a number of seconds > 0, not 'nan'"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"plan", "P1", "--method", "astar"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = Planbench(args);
    EXPECT_EQ(r.status, 2) << c.message;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

TEST(PlanCommand, AMisspelledNameGetsTheNearestOneUnderTheMethodsName) {
  auto r = Planbench({"plan", "P1", "--method", "q-learning", "--set", "learning_rat=0.5"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("q-learning: unknown parameter 'learning_rat'; did you mean "
                        "'learning_rate'?",
                        0),
            0u)
      << r.err;
  r = Planbench({"plan", "P1", "--method", "rrt-str"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--method: unknown method 'rrt-str'; did you mean 'rrt-star'?"),
            std::string::npos)
      << r.err;
  // Nothing near: no suggestion, the list.
  r = Planbench({"plan", "P1", "--method", "astar", "--set", "zzzzzzzz=1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(valid: neighbours)"), std::string::npos) << r.err;
}

TEST(PlanCommand, TheBudgetFlagsAlsoGoByTheExperimentKeysNames) {
  const auto r = Planbench({"plan", "P1", "--method", "q-learning", "--time-limit-s", "5",
                            "--max-episodes", "3", "--json", "-"});
  EXPECT_EQ(r.status, 1) << r.err;  // 3 episodes do not converge
  const std::string json_line = r.out.substr(r.out.find('{'));
  const auto record = nlohmann::json::parse(json_line);
  EXPECT_EQ(record["status"], "timeout");
  EXPECT_EQ(record["extra"]["episodes"], 3.0);
}

TEST(PlanCommand, AMethodThatThrowsIsAnInternalErrorWithExitThreeNotBadInput) {
  const auto r = Planbench({"plan", "P1", "--method", "test-crash", "--set", "mode=throw"});
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("planbench plan: internal error: test-crash: thrown on purpose"),
            std::string::npos)
      << r.err;
}

TEST(PlanCommand, ADirectoryGivenAsASceneSaysSo) {
  const auto r = Planbench({"plan", "/tmp", "--method", "astar"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/tmp: is a directory"), std::string::npos) << r.err;
}

// One default per setting: a method whose budget gives no time limit gets its own
// (MethodInfo::default_time_limit_s, `list --params`), from `plan` and from `run` alike, and the
// record says where its limit came from. A given limit, in the file's budget or the entry's, is
// the limit, and the record says so too. (Before, an experiment entry for ddpg without a time
// limit got Budget's 1 s while `plan` gave it 30 s.)
TEST(TimeLimitDefault, PlanAndRunGiveAMethodWithoutATimeLimitItsOwnAndTheRecordSaysSo) {
  const auto plan = Planbench({"plan", "P1", "--method", "ddpg", "--episodes", "1", "--json", "-"});
  const auto planned = nlohmann::json::parse(plan.out.substr(plan.out.find('{')));
  EXPECT_EQ(planned["time_limit_s"], 30.0) << plan.err;
  EXPECT_EQ(planned["time_limit_source"], "method default");
  const auto given = Planbench(
      {"plan", "P1", "--method", "ddpg", "--episodes", "1", "--time-limit", "7", "--json", "-"});
  const auto given_record = nlohmann::json::parse(given.out.substr(given.out.find('{')));
  EXPECT_EQ(given_record["time_limit_s"], 7.0);
  EXPECT_EQ(given_record["time_limit_source"], "budget");

  TempDir dir;
  const std::string file = dir.File("x.yaml");
  WriteText(file,
            "format: planbench-experiment/1\nname: limits\nseeds: 1\nscenes: [P1]\n"
            "budget: {max_episodes: 1}\nmethods:\n"
            "  - {method: ddpg}\n"
            "  - {method: astar}\n"
            "  - {method: ddpg, label: ddpg-given, budget: {time_limit_s: 7}}\n");
  const std::string out = dir.File("out");
  const auto run = Planbench({"run", file, "--out", out, "--no-report"});
  ASSERT_EQ(run.status, 0) << run.err;
  std::map<std::string, nlohmann::json> by_label;
  for (const auto& r : Records(out)) by_label[r["label"]] = r;
  ASSERT_EQ(by_label.size(), 3u);
  EXPECT_EQ(by_label["ddpg"]["time_limit_s"], planned["time_limit_s"]);
  EXPECT_EQ(by_label["ddpg"]["time_limit_source"], "method default");
  EXPECT_EQ(by_label["astar"]["time_limit_s"], 1.0);
  EXPECT_EQ(by_label["astar"]["time_limit_source"], "method default");
  EXPECT_EQ(by_label["ddpg-given"]["time_limit_s"], 7.0);
  EXPECT_EQ(by_label["ddpg-given"]["time_limit_source"], "budget");

  // A time limit in the file's budget is every entry's.
  WriteText(file,
            "format: planbench-experiment/1\nname: limits2\nseeds: 1\nscenes: [P1]\n"
            "budget: {time_limit_s: 2, max_episodes: 1}\nmethods:\n  - {method: ddpg}\n");
  const std::string out2 = dir.File("out2");
  ASSERT_EQ(Planbench({"run", file, "--out", out2, "--no-report"}).status, 0);
  const auto records = Records(out2);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["time_limit_s"], 2.0);
  EXPECT_EQ(records[0]["time_limit_source"], "budget");
}

// The equal-work axis (geometry/check_count.h): a run's checks, at its progress samples and at
// the end of each episode, counted from its query's start, in a child of `run` as in `plan`.
TEST(CollisionChecks, RecordsCountARunsChecksAtEverySampleFromItsQuerysStart) {
  TempDir dir;
  const std::string file = dir.File("x.yaml");
  WriteText(file,
            "format: planbench-experiment/1\nname: checks\nseeds: 2\nscenes: [P1]\n"
            "budget: {time_limit_s: 10}\nmethods:\n"
            "  - {method: rrt-star, budget: {iterations: 3000, time_limit_s: 10}}\n"
            "  - {method: astar}\n"
            "  - {method: q-learning, set: {actions: 8, step: 3}}\n");
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", file, "--out", out, "--no-report"}).status, 0);
  const auto records = Records(out);
  ASSERT_EQ(records.size(), 6u);
  for (const auto& r : records) {
    const std::string what = r["label"].get<std::string>() + " seed " + r["seed"].dump();
    ASSERT_TRUE(r.contains("collision_checks")) << what;
    const double total = r["collision_checks"].get<double>();
    EXPECT_GT(total, 0.0) << what;
    double last = 0.0;
    for (const auto& s : r.value("progress", nlohmann::json::array())) {
      ASSERT_EQ(s.size(), 3u) << what << ": [time, cost, checks]";
      EXPECT_GE(s[2].get<double>(), last) << what;
      last = s[2].get<double>();
    }
    for (const auto& e : r.value("learning_curve", nlohmann::json::array())) {
      ASSERT_EQ(e.size(), 7u) << what;
      EXPECT_GE(e[6].get<double>(), last) << what;
      last = e[6].get<double>();
    }
    EXPECT_LE(last, total) << what << ": no sample counts more than the run";
    if (r["label"] == "rrt-star") {
      EXPECT_FALSE(r["progress"].empty());
    }
    if (r["label"] == "q-learning") {
      EXPECT_FALSE(r["learning_curve"].empty());
    }
  }
  // astar's checks are those of its lattice: the same on every seed and through `plan`.
  const auto plan = Planbench({"plan", "P1", "--method", "astar", "--json", "-"});
  const auto planned = nlohmann::json::parse(plan.out.substr(plan.out.find('{')));
  for (const auto& r : records) {
    if (r["label"] == "astar") {
      EXPECT_EQ(r["collision_checks"], planned["collision_checks"]);
    }
  }
}

}  // namespace
}  // namespace planbench::bench
