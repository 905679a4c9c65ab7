// The planners through the planbench binary: exit statuses, refused configurations, --smooth,
// and `movingai`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/registry.h"
#include "planner_test_util.h"
#include "support/run_command.h"

namespace {

struct Outcome {
  int exit_code;
  std::string out;
};

Outcome Planbench(const std::string& args) {
  const std::string cmd = std::string(PLANBENCH_BINARY) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  Outcome run{-1, ""};
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) run.out += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string LastLine(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  const auto start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - start);
}

TEST(PlanbenchPlan, AnEnclosedGoalExitsOneWithNoPath) {
  const std::string file = ::testing::TempDir() + "/enclosed.yaml";
  std::ofstream(file) << planbench::testing::kEnclosedGoalScene;
  for (const char* method : {"astar", "theta-star", "rrt-star", "rrt-connect", "sst"}) {
    const Outcome run =
        Planbench("plan " + file + " --method " + method + " --time-limit 0.2 --json -");
    EXPECT_EQ(run.exit_code, 1) << method << ": " << run.out;
    const auto record = nlohmann::json::parse(LastLine(run.out));
    EXPECT_FALSE(record["solved"].get<bool>()) << method;
    EXPECT_TRUE(record["status"] == "infeasible" || record["status"] == "timeout")
        << method << ": " << record["status"];
    EXPECT_TRUE(record["path"].empty()) << method;
  }
}

TEST(PlanbenchPlan, SmoothRecordsTheSmoothedPathAndTheSmoothersOutcome) {
  const Outcome run = Planbench("plan P1 --method rrt-star --time-limit 0.3 --smooth --json -");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto record = nlohmann::json::parse(LastLine(run.out));
  EXPECT_TRUE(record["solved"].get<bool>());
  EXPECT_TRUE(record["path_valid"].get<bool>());
  EXPECT_EQ(record["params"]["smooth"], "true");
  EXPECT_NE(record["note"].get<std::string>().find("smoother:"), std::string::npos);
  EXPECT_EQ(record["extra"]["smoothing_fell_back"], 0.0);
}

TEST(PlanbenchPlan, UnknownPlannerParameterIsExitTwo) {
  const Outcome run = Planbench("plan P1 --method rrt-star --set no_such=1");
  EXPECT_EQ(run.exit_code, 2);
}

// For every planner a configuration it cannot run: a bad combination where the planner has
// one, else a bad single value; `parameter` is the one the message must name.
struct Refused {
  const char* method;
  std::vector<std::string> settings;
  const char* parameter;
};

const std::vector<Refused>& RefusedConfigurations() {
  static const std::vector<Refused> kRefused = {
      {"astar", {"neighbours=6"}, "neighbours"},
      {"theta-star", {"resolution=17"}, "resolution"},
      {"rrt", {"goal_bias=1.5"}, "goal_bias"},
      {"rrt-connect", {"range=-1"}, "range"},
      {"rrt-star", {"rewire_factor=0"}, "rewire_factor"},
      {"informed-rrt-star", {"goal_bias=-0.1"}, "goal_bias"},
      {"prm-star", {"stop_on_first_solution=2"}, "stop_on_first_solution"},
      {"bit-star", {"samples_per_batch=0"}, "samples_per_batch"},
      {"abit-star", {"rewire_factor=-1"}, "rewire_factor"},
      {"fmt", {"num_samples=0"}, "num_samples"},
      {"sst", {"min_steps=5", "max_steps=2"}, "max_steps"},
      {"krrt", {"min_steps=3", "max_steps=1"}, "min_steps"},
      {"krrt", {"step=1e-17"}, "step"},
      {"krrt", {"control_samples=1000000000"}, "control_samples"},
      {"abit-star", {"samples_per_batch=2000000000"}, "samples_per_batch"},
  };
  return kRefused;
}

TEST(PlanbenchPlan, EveryPlannerRefusesABadConfigurationWithExitTwoNamingTheParameter) {
  for (const auto& bad : RefusedConfigurations()) {
    std::string error;
    EXPECT_EQ(planbench::bench::MakeMethod(bad.method, bad.settings, &error), nullptr)
        << bad.method;
    EXPECT_EQ(error.rfind(std::string(bad.method) + ": ", 0), 0u) << error;
    EXPECT_NE(error.find(bad.parameter), std::string::npos) << bad.method << ": " << error;
    std::string args = std::string("plan P1 --method ") + bad.method;
    for (const auto& kv : bad.settings) args += " --set " + kv;
    const auto run = planbench::testing::RunCommand(std::string(PLANBENCH_BINARY) + " " + args);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.output;
    EXPECT_NE(run.output.find(error), std::string::npos) << args << ": " << run.output;
  }
}

TEST(PlanbenchPlan, SstWithMaxStepsBelowMinStepsIsRefusedBeforeItRunsNotACrashRecord) {
  const Outcome run =
      Planbench("plan P1 --method sst --set min_steps=5 --set max_steps=2 --json -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");  // no run, so no record (a crash record would be a line of JSON)
  const auto both = planbench::testing::RunCommand(
      std::string(PLANBENCH_BINARY) + " plan P1 --method sst --set min_steps=5 --set max_steps=2");
  EXPECT_NE(both.output.find("max_steps (2) must be >= min_steps (5)"), std::string::npos)
      << both.output;
  EXPECT_EQ(both.output.find("crash"), std::string::npos) << both.output;
}

TEST(PlanbenchMovingAi, LastLineCountsTheMatchedProblems) {
  const std::string dir = std::string(PLANBENCH_SHARED_DIR) + "/data/movingai/";
  const Outcome run = Planbench("movingai " + dir + "Berlin_0_256.map " + dir +
                                "Berlin_0_256.map.scen --method astar --limit 50");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(LastLine(run.out), "matched 50 of 50");
  const Outcome verbose = Planbench("movingai " + dir + "Berlin_0_256.map " + dir +
                                    "Berlin_0_256.map.scen --method astar --limit 3 --verbose");
  EXPECT_EQ(LastLine(verbose.out), "matched 3 of 3");
  EXPECT_NE(verbose.out.find("#2 bucket"), std::string::npos);
}

TEST(PlanbenchMovingAi, BadInputIsExitTwo) {
  const std::string dir = std::string(PLANBENCH_SHARED_DIR) + "/data/movingai/";
  EXPECT_EQ(Planbench("movingai " + dir + "Berlin_0_256.map " + dir +
                      "Berlin_0_256.map.scen --method astar --set neighbours=4")
                .exit_code,
            2);
  EXPECT_EQ(
      Planbench("movingai " + dir + "nope.map " + dir + "Berlin_0_256.map.scen --method astar")
          .exit_code,
      2);
}

}  // namespace
