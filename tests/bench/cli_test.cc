// What a newcomer types, through the real binary (issue 14): --version and help, a scene that
// is a directory or a mistyped name, `--json -` for jq, plan's per-method default budget, and
// `movingai` without traps.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Planbench;
using testing::TempDir;
using testing::WriteText;

const std::string kMovingAi = std::string(PLANBENCH_SHARED_DIR) + "/data/movingai/";

TEST(Cli, VersionAndHelpWork) {
  const auto version = Planbench({"--version"});
  EXPECT_EQ(version.status, 0) << version.err;
  EXPECT_EQ(version.out, "planbench 0.1.0\n");
  const auto help = Planbench({"help"});
  EXPECT_EQ(help.status, 0) << help.err;
  EXPECT_NE(help.out.find("Usage: planbench [OPTIONS] SUBCOMMAND"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("movingai"), std::string::npos) << help.out;
  const auto plan = Planbench({"help", "plan"});
  EXPECT_EQ(plan.status, 0) << plan.err;
  EXPECT_NE(plan.out.find("Usage: planbench plan [OPTIONS] SCENE"), std::string::npos) << plan.out;
  const auto unknown = Planbench({"help", "frobnicate"});
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("no command 'frobnicate'"), std::string::npos) << unknown.err;
}

TEST(Cli, ADirectoryGivenAsASceneToCheckSaysSo) {
  const auto r = Planbench({"check", "/tmp"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/tmp: is a directory"), std::string::npos) << r.err;
}

TEST(Cli, AnUnknownSceneNameListsTheBuiltInOnes) {
  for (const char* command : {"check", "plan"}) {
    std::vector<std::string> args = {command, "P4"};
    if (std::string(command) == "plan") args.insert(args.end(), {"--method", "astar"});
    const auto r = Planbench(args);
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_NE(r.err.find("P4: no such file, and not a built-in scene (built-in: P1, P2, P3, D1, "
                         "D2, D3, crossing)"),
              std::string::npos)
        << r.err;
  }
}

TEST(Cli, JsonToStdoutWritesOnlyJsonThere) {
  const auto r = Planbench({"plan", "P1", "--method", "astar", "--json", "-"});
  EXPECT_EQ(r.status, 0) << r.err;
  // All of stdout is one JSON document: `| jq` works.
  const auto record = nlohmann::json::parse(r.out);
  EXPECT_EQ(record["method"], "astar");
  EXPECT_NE(r.err.find("astar on P1: exact, solved"), std::string::npos) << r.err;
}

TEST(Cli, PlanUsesTheMethodsDefaultBudgetAndListShowsIt) {
  const auto list = Planbench({"list", "--params"});
  EXPECT_EQ(list.status, 0);
  const std::string dqn = list.out.substr(list.out.find("method dqn "));
  EXPECT_EQ(dqn.find("(default time limit, when no budget gives one: 15 s)"), dqn.find('\n') + 3)
      << dqn;
  const std::string astar = list.out.substr(list.out.find("method astar "));
  EXPECT_NE(astar.find("(default time limit, when no budget gives one: 1 s)"), std::string::npos);
  // One training episode: quick, and the record shows the budget plan gave.
  const auto r = Planbench({"plan", "P1", "--method", "dqn", "--episodes", "1", "--json", "-"});
  ASSERT_FALSE(r.out.empty()) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["time_limit_s"], 15.0);
  const auto given =
      Planbench({"plan", "P1", "--method", "astar", "--time-limit", "2.5", "--json", "-"});
  EXPECT_EQ(nlohmann::json::parse(given.out)["time_limit_s"], 2.5);
}

TEST(Cli, ATimeoutSaysWhichBudgetRanOutAndHowToGiveMore) {
  const auto r = Planbench({"plan", "P1", "--method", "q-learning", "--episodes", "3"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("timeout at the 1 s budget: give more with --time-limit"), std::string::npos)
      << r.out;
}

TEST(MovingAiCommand, DefaultsToAStarAndSpreadsTheLimitOverTheBuckets) {
  const auto r = Planbench({"movingai", kMovingAi + "Berlin_0_256.map",
                            kMovingAi + "Berlin_0_256.map.scen", "--limit", "5", "--verbose"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("astar on "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#0 bucket 0 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#4 bucket 92 "), std::string::npos) << r.out;  // the file's last bucket
  EXPECT_NE(r.out.find("matched 5 of 5"), std::string::npos) << r.out;
}

TEST(MovingAiCommand, RefusesAScenarioOfAnotherMap) {
  const auto r =
      Planbench({"movingai", kMovingAi + "Berlin_0_256.map", kMovingAi + "Denver_1_256.map.scen"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("its problems are for map 'Denver_1_256.map', not Berlin_0_256.map"),
            std::string::npos)
      << r.err;
}

/// An open 10 x 10 map and one problem across it, (1, 1) to (8, 4): 8-connected optimum
/// 3 sqrt(2) + 4 = 8.2426; a straight line is sqrt(58) = 7.6158.
void WriteOpenMap(const TempDir& dir) {
  std::string rows;
  for (int i = 0; i < 10; ++i) rows += "..........\n";
  WriteText(dir.File("open.map"), "type octile\nheight 10\nwidth 10\nmap\n" + rows);
  WriteText(dir.File("open.map.scen"), "version 1\n0\topen.map\t10\t10\t1\t1\t8\t4\t8.24264069\n");
}

TEST(MovingAiCommand, ExitsOneUnlessEveryProblemIsSolvedAndMatched) {
  TempDir dir;
  WriteOpenMap(dir);
  const auto astar = Planbench({"movingai", dir.File("open.map"), dir.File("open.map.scen")});
  EXPECT_EQ(astar.status, 0) << astar.out << astar.err;
  // A wrong optimum in the file: astar cannot match it.
  WriteText(dir.File("wrong.scen"), "version 1\n0\topen.map\t10\t10\t1\t1\t8\t4\t5.0\n");
  const auto wrong = Planbench({"movingai", dir.File("open.map"), dir.File("wrong.scen")});
  EXPECT_EQ(wrong.status, 1) << wrong.out << wrong.err;
  EXPECT_NE(wrong.out.find("matched 0 of 1"), std::string::npos) << wrong.out;
}

TEST(MovingAiCommand, AnAnyAnglePathShorterThanTheGridOptimumIsNoMismatch) {
  TempDir dir;
  WriteOpenMap(dir);
  const auto r = Planbench({"movingai", dir.File("open.map"), dir.File("open.map.scen"), "--method",
                            "theta-star", "--verbose"});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("MISMATCH"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shorter than the 8-connected optimum"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("matched 1 of 1"), std::string::npos) << r.out;
}

TEST(Cli, CheckAndPlanAgreeOnAStartBetweenTheLatticePointsOfARosMap) {
  const std::string map = std::string(PLANBENCH_SHARED_DIR) + "/data/ros/turtlebot3_world.yaml";
  const std::vector<std::string> query = {"--start", "-2,-0.5",        "--goal",
                                          "1.5,0.5", "--robot-radius", "0.105"};
  std::vector<std::string> check = {"check", map};
  check.insert(check.end(), query.begin(), query.end());
  const auto c = Planbench(check);
  EXPECT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("start valid, goal valid"), std::string::npos) << c.out;
  // No valid lattice point lies within half a spacing of this start: astar joins it to the
  // nearest one by a checked straight motion instead of answering invalid_start.
  std::vector<std::string> plan = {"plan", map, "--method", "astar"};
  plan.insert(plan.end(), query.begin(), query.end());
  const auto p = Planbench(plan);
  EXPECT_EQ(p.status, 0) << p.out << p.err;
  EXPECT_NE(p.out.find("exact, solved"), std::string::npos) << p.out;
}

TEST(Cli, AGoalWithoutALatticePointInItsToleranceSaysWhatToChange) {
  const std::string map = std::string(PLANBENCH_SHARED_DIR) + "/data/ros/turtlebot3_world.yaml";
  const auto r =
      Planbench({"plan", map, "--start", "-0.5,0.5", "--goal", "1.6,-0.5", "--method", "astar"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.out.find("invalid_goal"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("try a larger --tolerance or a finer --spacing"), std::string::npos)
      << r.out;
}

TEST(Cli, AnExperimentGivesAMapWithoutAQueryItsStartGoalAndRobot) {
  TempDir dir;
  const std::string map = std::string(PLANBENCH_SHARED_DIR) + "/data/ros/turtlebot3_world.yaml";
  WriteText(dir.File("x.yaml"),
            "format: planbench-experiment/1\nname: ros\nseeds: 1\nscenes:\n"
            "  - {file: " +
                map +
                ", start: [-2, -0.5], goal: [1.5, 0.5], robot: {radius: 0.105}, name: tb3}\n"
                "methods:\n  - {method: astar}\n");
  const auto run = Planbench(
      {"run", dir.File("x.yaml"), "--out", dir.File("out"), "--progress", "quiet", "--no-report"});
  EXPECT_EQ(run.status, 0) << run.out << run.err;
  const auto records = testing::Lines(testing::ReadText(dir.File("out/records.jsonl")));
  ASSERT_EQ(records.size(), 1u);
  const auto record = nlohmann::json::parse(records[0]);
  EXPECT_EQ(record["scene"], "tb3");
  EXPECT_EQ(record["solved"], true) << record["status"];
  // Without its start the entry is refused with its line, before any run.
  WriteText(dir.File("bad.yaml"),
            "format: planbench-experiment/1\nname: ros\nseeds: 1\nscenes:\n"
            "  - {file: " +
                map + ", goal: [1.5, 0.5]}\nmethods:\n  - {method: astar}\n");
  const auto bad = Planbench({"run", dir.File("bad.yaml"), "--out", dir.File("out2")});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("bad.yaml:5"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("start"), std::string::npos) << bad.err;
}

// README, "Adding your own planner": test-straight is that example, registered in the build
// (with PLANBENCH_TEST_METHODS=1); it runs through `plan` and `run` as any method does.
TEST(Cli, TheReadmesExampleMethodRunsThroughPlanAndRun) {
  TempDir dir;
  WriteText(dir.File("open.yaml"),
            "format: planbench-scene/1\nname: open\nbounds: {width: 100, height: 100}\n"
            "robot: {radius: 2, wheel_base: 4, max_wheel_speed: 10}\n"
            "start: {x: 10, y: 10}\ngoal: {x: 90, y: 90, tolerance: 2}\n"
            "lattice: {spacing: 5}\nobstacles: []\n");
  const auto plan = Planbench({"plan", dir.File("open.yaml"), "--method", "test-straight"});
  EXPECT_EQ(plan.status, 0) << plan.out << plan.err;
  EXPECT_NE(plan.out.find("test-straight on open: exact, solved"), std::string::npos) << plan.out;
  WriteText(dir.File("x.yaml"),
            "format: planbench-experiment/1\nname: example\nseeds: 2\n"
            "scenes: [" +
                dir.File("open.yaml") + "]\nmethods:\n  - {method: test-straight}\n");
  const auto run =
      Planbench({"run", dir.File("x.yaml"), "--out", dir.File("out"), "--progress", "quiet"});
  EXPECT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_EQ(testing::Lines(testing::ReadText(dir.File("out/records.jsonl"))).size(), 2u);
  EXPECT_NE(testing::ReadText(dir.File("out/report.md")).find("| test-straight | test-straight |"),
            std::string::npos);
}

}  // namespace
}  // namespace planbench::bench
