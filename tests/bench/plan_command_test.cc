// `planbench plan` as a user types it: out-of-range flags, misspelled names, the experiment
// file's key names as flags, and the error policy's exit statuses (issue 8).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Planbench;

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

}  // namespace
}  // namespace planbench::bench
