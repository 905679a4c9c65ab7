#include "results/ompl_log.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <map>

#include "fixture.h"
#include "results/tools.h"

namespace planbench::results {
namespace {

using testing::MakeFixture;
using testing::TempDir;

TEST(OmplLog, FollowsTheBenchmarkLogGrammar) {
  const auto f = MakeFixture(3);
  const std::string log = OmplLog(f.info, "P1", f.runs, OmplLogOptions{});
  EXPECT_EQ(
      log.rfind("planbench version 0.1.0\nExperiment fixture-P1\n7 experiment properties\n", 0),
      0u);
  EXPECT_NE(log.find("\n1 enum type\nstatus|Unknown status|Invalid start|"), std::string::npos);
  EXPECT_NE(log.find("\n10 planners\n"), std::string::npos);  // every configuration run on P1
  // A configuration's name carries its method: Planner Arena shows no experiment file.
  EXPECT_NE(log.find("\nq-learning M1\n"), std::string::npos);
  EXPECT_NE(log.find("\nddqn\n"), std::string::npos);
  EXPECT_NE(log.find("\ngeometric_rrt-star\n"), std::string::npos);
  EXPECT_NE(log.find("\nconvergence time REAL\n"), std::string::npos);
  EXPECT_NE(log.find("\ncumulative reward REAL\n"), std::string::npos);
  EXPECT_NE(log.find("\n5 progress properties for each run\ntime REAL\nepisode INTEGER\n"),
            std::string::npos);
  EXPECT_NE(log.find("\n2 progress properties for each run\ntime REAL\nbest cost REAL\n"),
            std::string::npos);
  // Extra keys become column names the database script can add ("order" is an SQL keyword).
  EXPECT_NE(log.find("\ngraph_states REAL\n"), std::string::npos);
  EXPECT_NE(log.find("\nextra_order REAL\n"), std::string::npos);
}

int Count(sqlite3* db, const std::string& sql) {
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK)
      << sql << ": " << sqlite3_errmsg(db);
  int n = -1;
  if (st && sqlite3_step(st) == SQLITE_ROW) n = sqlite3_column_int(st, 0);
  sqlite3_finalize(st);
  return n;
}

TEST(OmplLog, OmplBenchmarkStatisticsBuildsADatabaseWithEveryConfiguration) {
  if (FindProgram("ompl_benchmark_statistics").empty()) {
    GTEST_SKIP() << "ompl_benchmark_statistics (Debian ompl-demos) is not installed";
  }
  const auto f = MakeFixture(4);
  TempDir dir;
  const auto logs = WriteOmplLogs(dir.path(), f.info, f.runs, OmplLogOptions{});
  ASSERT_EQ(logs.size(), 3u);
  const ToolOutcome out = BuildDatabase(dir.path(), logs);
  ASSERT_TRUE(out.ok) << out.message << "\n" << testing::ReadText(dir.path() + "/tools.log");
  sqlite3* db = nullptr;
  ASSERT_EQ(
      sqlite3_open_v2((dir.path() + "/results.db").c_str(), &db, SQLITE_OPEN_READONLY, nullptr),
      SQLITE_OK);
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM experiments"), 3);
  // Every configuration of the experiment is a planner of the database, with all its runs.
  std::map<std::string, int> per_label;
  for (const auto& r : f.info.runs) ++per_label[r.label];
  for (const auto& c : f.info.configs) {
    const std::string prefix = c.family == "learner" ? "" : "geometric_";
    const std::string name = prefix + (c.label == c.method ? c.method : c.method + " " + c.label);
    EXPECT_EQ(
        Count(db,
              "SELECT COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
              "WHERE plannerConfigs.name = '" +
                  name + "'"),
        per_label[c.label])
        << c.label;
  }
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM runs"), static_cast<int>(f.runs.size()));
  // Typed learner columns and NULL for what a run does not have.
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM runs WHERE convergence_time IS NOT NULL"),
            4 * 8 - 1 + 4 * 2 + 4 * 2);  // planners: the time of their first solution
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM runs WHERE solution_length IS NULL"), 1);
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM runs WHERE status = 4"), 1);  // the one timeout
  EXPECT_GT(Count(db, "SELECT COUNT(*) FROM runs WHERE graph_states = 1200"), 0);
  // Learning curves and best cost over time as progress rows.
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM progress WHERE episode_return IS NOT NULL"),
            (4 * 8 + 4 * 2) * 40);
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM progress WHERE best_cost IS NOT NULL"), 4 * 3);
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM enums WHERE name = 'status'"), 10);
  sqlite3_close(db);
}

TEST(OmplLog, TheHeaderGivesTheRealBudgetOfTheRuns) {
  auto f = MakeFixture(2);
  for (auto& c : f.info.configs) {
    c.budget.time_limit_s = 0.5;
    c.budget.memory_limit_mb = 2048;
  }
  std::string log = OmplLog(f.info, "P1", f.runs, OmplLogOptions{});
  EXPECT_NE(log.find("\n0.5 seconds per run\n2048 MB per run\n"), std::string::npos);
  EXPECT_EQ(log.find("budgets differ"), std::string::npos);
  f.info.configs.front().budget.time_limit_s = 5;
  log = OmplLog(f.info, "P1", f.runs, OmplLogOptions{});
  EXPECT_NE(log.find("\n5 seconds per run\n"), std::string::npos);
  EXPECT_NE(log.find("budgets differ between planners: time limit 0.5 to 5 s"), std::string::npos);
}

}  // namespace
}  // namespace planbench::results
