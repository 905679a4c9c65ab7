// `planbench compare BASE NEW` (bench/compare_command.cc): a method made worse on purpose is a
// regression (exit 1), an unchanged rerun is not (exit 0), and a timing only fails with --timings.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Planbench;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

/// Runs test-straight with `set` under the label `line`, 6 seeds, into DIR/NAME.
std::string RunWith(const TempDir& dir, const std::string& name, const std::string& set) {
  const std::string file = dir.File(name + ".yaml");
  WriteText(file,
            "format: planbench-experiment/1\nname: c\nseeds: 6\nscenes: [{generate: {seed: 1, "
            "num_boxes: 0, num_circles: 0}, name: empty}]\nmethods:\n"
            "  - {method: test-straight, label: line, set: {" +
                set + "}}\n  - {method: astar}\n");
  const std::string out = dir.File(name);
  const auto r = Planbench({"run", file, "--out", out, "--no-report"});
  EXPECT_EQ(r.status, 0) << r.err;
  return out;
}

TEST(Compare, AnUnchangedRerunPasses) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  const std::string again = RunWith(dir, "again", "");
  const auto r = Planbench({"compare", base, again, "--markdown", dir.File("c.md")});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("**PASS**: 0 regressions"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| empty | line | path_length |"), std::string::npos) << r.out;
  EXPECT_EQ(ReadText(dir.File("c.md")), r.out);
}

TEST(Compare, AMethodMadeWorseOnPurposeIsARegression) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  const std::string worse = RunWith(dir, "worse", "detour: 30");
  const auto r = Planbench({"compare", base, worse});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("**FAIL**"), std::string::npos) << r.out;
  const size_t row = r.out.find("| empty | line | path_length |");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row, r.out.find('\n', row) - row);
  EXPECT_NE(line.find("**regression**: significantly higher"), std::string::npos) << line;
  EXPECT_NE(line.find("| 1 |"), std::string::npos) << "Cliff's delta 1: " << line;
  EXPECT_EQ(r.out.find("| empty | astar | path_length | 1"), std::string::npos)
      << "the unchanged method is not flagged";
  // Reversed, the same change is an improvement, not a regression.
  EXPECT_EQ(Planbench({"compare", worse, base}).status, 0);
}

TEST(Compare, ASuccessRateDropIsARegressionUnlessWithinTheAllowedDrop) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  const std::string fewer = RunWith(dir, "fewer", "unsolved_seeds: 2");  // seed 1 fails
  const auto r = Planbench({"compare", base, fewer});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("| empty | line | success rate |"), std::string::npos);
  EXPECT_NE(r.out.find("success rate fell"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 6/6 | 5/6 |"), std::string::npos) << r.out;
  EXPECT_EQ(Planbench({"compare", base, fewer, "--max-success-drop", "0.2"}).status, 0);
}

/// Rewrites every record of `label` in DIR/records.jsonl with `edit`.
template <class Edit>
void EditRecords(const std::string& dir, const std::string& label, Edit edit) {
  std::istringstream in(ReadText(dir + "/records.jsonl"));
  std::string line, out;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    if (j["label"] == label) edit(j);
    out += j.dump() + "\n";
  }
  WriteText(dir + "/records.jsonl", out);
}

/// Gives every record of `label` two progress samples, as an anytime planner's records have.
void MarkAnytime(const std::string& dir, const std::string& label) {
  EditRecords(dir, label, [](nlohmann::json& j) {
    j["progress"] = {{0.01, 500.0}, {0.02, 400.0}};
  });
}

/// A copy of `base` into DIR/NAME whose records of `label` stopped at their time limit unsolved.
std::string TimedOutCopy(const TempDir& dir, const std::string& base, const std::string& name,
                         const std::string& label) {
  const std::string out = dir.File(name);
  std::filesystem::create_directories(out);
  std::filesystem::copy(
      base, out,
      std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  EditRecords(out, label, [](nlohmann::json& j) {
    j["status"] = "timeout";
    j["solved"] = false;
    j["path"] = nlohmann::json::array();
  });
  return out;
}

/// Runs the line with a delay past its time limit into DIR/late: every seed a timeout. astar
/// keeps its default budget, as in RunWith: on a loaded machine (a sanitizer build beside other
/// work) a 50 ms limit, which the runner counts from fork, can stop even astar on an empty scene.
std::string RunLate(const TempDir& dir) {
  const std::string file = dir.File("late.yaml");
  WriteText(file,
            "format: planbench-experiment/1\nname: c\nseeds: 6\nscenes: [{generate: {seed: 1, "
            "num_boxes: 0, num_circles: 0}, name: empty}]\n"
            "methods:\n  - {method: test-straight, label: line, set: {delay_s: 0.5}, "
            "budget: {time_limit_s: 0.05}}\n"
            "  - {method: astar}\n");
  EXPECT_EQ(
      Planbench({"run", file, "--out", dir.File("late"), "--no-report", "--grace", "0"}).status, 0);
  return dir.File("late");
}

TEST(Compare, SeedsAnIteratingPlannerLostToTheTimeLimitAreATimingRegressionNotAFailure) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  // An anytime planner on a machine too slow for its time limit: killed as timeouts.
  const std::string late = RunLate(dir);
  MarkAnytime(base, "line");
  MarkAnytime(late, "line");
  const auto r = Planbench({"compare", base, late});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("**timing regression**: success rate fell (6 seeds now stop at their time "
                       "limit)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(Planbench({"compare", base, late, "--timings"}).status, 1);
}

TEST(Compare, AMethodThatDoesNotIterateAndNowTimesOutHasRegressed) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  // test-straight answers at once, as a grid search or rrt-connect would: its timeouts are not
  // the machine's doing.
  const auto r = Planbench({"compare", base, RunLate(dir)});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("**regression**: success rate fell (6 seeds now time out"),
            std::string::npos)
      << r.out;
  // astar timing out on every seed (a search that loops for ever) fails too.
  const auto astar = Planbench({"compare", base, TimedOutCopy(dir, base, "astar-late", "astar")});
  EXPECT_EQ(astar.status, 1) << astar.out;
  EXPECT_NE(astar.out.find("| empty | astar | success rate |"), std::string::npos) << astar.out;
}

TEST(Compare, ALearnerThatSpentItsEpisodesHasRegressedButNotOneTheClockStopped) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  const auto as_learner = [](long episodes) {
    return [episodes](nlohmann::json& j) {
      j["method"] = "q-learning";
      j["max_episodes"] = 5000;
      j["extra"]["episodes"] = episodes;
    };
  };
  EditRecords(base, "line", as_learner(200));
  const std::string spent = TimedOutCopy(dir, base, "spent", "line");
  EditRecords(spent, "line", as_learner(5000));
  const auto r = Planbench({"compare", base, spent});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("**regression**: success rate fell (6 seeds now time out"),
            std::string::npos)
      << r.out;
  const std::string stopped = TimedOutCopy(dir, base, "stopped", "line");
  EditRecords(stopped, "line", as_learner(1200));
  const auto c = Planbench({"compare", base, stopped});
  EXPECT_EQ(c.status, 0) << c.out;
  EXPECT_NE(c.out.find("**timing regression**: success rate fell (6 seeds now stop"),
            std::string::npos)
      << c.out;
}

TEST(Compare, ATimingRegressionIsFlaggedButFailsOnlyWithTimings) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  const std::string slow = RunWith(dir, "slow", "delay_s: 0.05");
  const auto r = Planbench({"compare", base, slow});
  EXPECT_EQ(r.status, 0) << r.out;
  const size_t row = r.out.find("| empty | line | planning_time_s |");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row, r.out.find('\n', row) - row);
  EXPECT_NE(line.find("**timing regression**"), std::string::npos) << line;
  EXPECT_NE(r.out.find("**PASS**: 0 regressions"), std::string::npos) << r.out;
  EXPECT_EQ(Planbench({"compare", base, slow, "--timings"}).status, 1);
}

TEST(Compare, AnAnytimePlannersLongerPathIsATimingRegressionNotAFailure) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  const std::string worse = RunWith(dir, "worse", "detour: 30");
  MarkAnytime(base, "line");
  MarkAnytime(worse, "line");
  const auto r = Planbench({"compare", base, worse});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  const size_t row = r.out.find("| empty | line | path_length |");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string text = r.out.substr(row, r.out.find('\n', row) - row);
  EXPECT_NE(text.find("**timing regression**: significantly higher (an anytime planner"),
            std::string::npos)
      << text;
  EXPECT_EQ(Planbench({"compare", base, worse, "--timings"}).status, 1);
}

TEST(Compare, OnOneBudgetOfWorkAnAnytimePlannersLongerPathIsARegression) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  const std::string worse = RunWith(dir, "worse", "detour: 30");
  const auto on_work = [](const char* stopped_by) {
    return [stopped_by](nlohmann::json& j) {
      j["progress"] = {{0.01, 500.0}, {0.02, 400.0}};
      j["iterations"] = 2000;
      j["stopped_by"] = stopped_by;
    };
  };
  EditRecords(base, "line", on_work("iterations"));
  EditRecords(worse, "line", on_work("iterations"));
  // The same iterations on any machine: a longer path is the planner's, not the load's.
  const auto r = Planbench({"compare", base, worse});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const size_t row = r.out.find("| empty | line | path_length |");
  ASSERT_NE(row, std::string::npos) << r.out;
  EXPECT_NE(
      r.out.substr(row, r.out.find('\n', row) - row).find("**regression**: significantly higher"),
      std::string::npos)
      << r.out;
  // So is what a planner whose threads race finds on its budget of work (prm-star's roadmap
  // grows on one thread while another looks for a path).
  const auto as_prm_star = [](nlohmann::json& j) { j["method"] = "prm-star"; };
  EditRecords(base, "line", as_prm_star);
  EditRecords(worse, "line", as_prm_star);
  EXPECT_EQ(Planbench({"compare", base, worse}).status, 0);
  // A run that its safety net, the clock, ended is the machine's again.
  EditRecords(base, "line", [](nlohmann::json& j) { j["method"] = "line"; });
  EditRecords(worse, "line", [](nlohmann::json& j) { j["method"] = "line"; });
  EditRecords(worse, "line", on_work("time_limit"));
  EXPECT_EQ(Planbench({"compare", base, worse}).status, 0);
}

TEST(Compare, BadInputExitsTwo) {
  TempDir dir;
  const std::string base = RunWith(dir, "base", "");
  EXPECT_EQ(Planbench({"compare", base, dir.File("nowhere")}).status, 2);
  EXPECT_EQ(Planbench({"compare", base, base, "--alpha", "0"}).status, 2);
}

}  // namespace
}  // namespace planbench::bench
