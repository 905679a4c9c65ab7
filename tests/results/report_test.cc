#include "results/report.h"

#include <gtest/gtest.h>

#include "fixture.h"

namespace planbench::results {
namespace {

using testing::MakeFixture;
using testing::ReadText;
using testing::TempDir;

std::string Line(const std::string& text, const std::string& start) {
  const auto at = text.find(start);
  if (at == std::string::npos) return "";
  return text.substr(at, text.find('\n', at) - at);
}

TEST(Report, PutsThePapersTablesBesideOursAndCountsMissingValues) {
  const auto f = MakeFixture(10);
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  EXPECT_NE(md.find("## Table 1: the paper beside ours, scene P1"), std::string::npos);
  EXPECT_NE(md.find("## Table 2: the paper beside ours, M6 on three scenes"), std::string::npos);
  // The M1 row: the paper's conditions and convergence time beside ours; one of the ten M1 runs
  // did not solve, so its path metrics are over 9 values and say so.
  const std::string m1 = Line(md.substr(md.find("## Table 1: ")), "| M1 |");
  EXPECT_NE(m1.find("40x40, 4, 1, no"), std::string::npos) << m1;
  EXPECT_NE(m1.find("| 1.925 |"), std::string::npos) << m1;
  EXPECT_NE(m1.find("(9/10)"), std::string::npos) << m1;
  EXPECT_NE(m1.find("| 9/10 |"), std::string::npos) << m1;  // solved
  // Table 2 rows for the three scenes, with our goal as a lattice point.
  EXPECT_NE(Line(md, "| P3 | M6 | (39, 39) | (39, 39) |"), "");
  const std::string summary = ReadText(dir.path() + "/summary.csv");
  EXPECT_NE(summary.find("P1,M1,q-learning,learner,path_length,world units,10,9,1,9,"),
            std::string::npos);
  for (const char* csv :
       {"statuses.csv", "table1.csv", "table2.csv", "learners.csv", "families.csv", "claims.csv"}) {
    EXPECT_FALSE(ReadText(dir.path() + "/" + csv).empty()) << csv;
  }
}

TEST(Report, GivesAVerdictOnEachDirectionalClaim) {
  const auto f = MakeFixture(10);
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  // Claim 1: M2's corner (10.2) is far below M1's (21.7) in every run.
  EXPECT_NE(Line(md, "- **Claim 1**").find("**holds**"), std::string::npos)
      << Line(md, "- **Claim 1**");
  // Claim 4: M5 converges as slowly as M1 in this data set (its noise puts M5 4% above M1).
  const std::string c4 = Line(md, "- **Claim 4**");
  EXPECT_EQ(c4.find("**holds**"), std::string::npos) << c4;
  EXPECT_NE(c4.find("**opposite direction, p = 0.0435**"), std::string::npos) << c4;
  // Claim 6 needs hrl-ddpg and dqn, which are not in this build.
  const std::string c6 = Line(md, "- **Claim 6**");
  EXPECT_NE(c6.find("**not testable**"), std::string::npos) << c6;
  EXPECT_NE(c6.find("hrl-ddpg (method hrl-ddpg not in this build (paper.yaml:30))"),
            std::string::npos)
      << c6;
  EXPECT_NE(c6.find("dqn"), std::string::npos) << c6;
  EXPECT_NE(md.find("**Asked for but not in this build**"), std::string::npos);
  // Sampling against learning on P1: rrt-star (1 s) is faster than the fastest learner (M6,
  // 0.2 s)? No: M6 is faster; the head-to-head line names both.
  EXPECT_NE(md.find("sampling `rrt-star` against learner `M6`"), std::string::npos);
}

TEST(Report, EvaluatesOneTestWithItsEffectAndInterval) {
  const auto f = MakeFixture(8);
  const ReportOptions options;
  const TestResult t =
      EvaluateTest("M1", "M6", "convergence_time_s", -1, "P1", f.runs, f.info, options);
  EXPECT_EQ(t.verdict, Verdict::kHolds);
  EXPECT_EQ(t.n_base, 7);  // one M1 run did not converge
  EXPECT_EQ(t.n_other, 8);
  EXPECT_NEAR(t.change.estimate, (0.17 - 1.9) / 1.9, 0.05);
  EXPECT_LT(t.change.ci.low, t.change.estimate);
  EXPECT_GT(t.change.ci.high, t.change.estimate);
  EXPECT_DOUBLE_EQ(t.test.cliffs_delta, -1.0);
  const TestResult reversed =
      EvaluateTest("M6", "M1", "convergence_time_s", -1, "P1", f.runs, f.info, options);
  EXPECT_EQ(reversed.verdict, Verdict::kOppositeDirection);
  EXPECT_EQ(reversed.why, "the ratio of medians goes against the claim");
  EXPECT_TRUE(reversed.ratio);
  EXPECT_GT(reversed.effect.ci.low, 1.0);
  const TestResult missing =
      EvaluateTest("M1", "hrl-ddpg", "path_steps", -1, "P1", f.runs, f.info, options);
  EXPECT_EQ(missing.verdict, Verdict::kNotTestable);
  ASSERT_EQ(missing.absent.size(), 1u);
}

TEST(Report, ClaimsAreNotTestableWithTooFewRunsForSignificance) {
  // Three seeds, one M1 run unsolved: 3 against 2 values, where the smallest two-sided exact
  // p-value is 2 / C(5, 2) = 0.2, so no data could make the claim hold.
  const auto f = MakeFixture(3);
  const TestResult t =
      EvaluateTest("M1", "M2", "total_corner_rad", -1, "P1", f.runs, f.info, ReportOptions{});
  EXPECT_EQ(t.verdict, Verdict::kNotTestable);
  EXPECT_EQ(t.why, "too few runs (3 and 2) for a Mann-Whitney test to reach p < 0.05");
  EXPECT_LT(t.change.estimate, -0.4);  // the effect is still reported
  // Four against four can reach p = 2 / 70 < 0.05.
  const auto g = MakeFixture(5);
  EXPECT_EQ(EvaluateTest("M1", "M2", "total_corner_rad", -1, "P1", g.runs, g.info, ReportOptions{})
                .verdict,
            Verdict::kHolds);
}

TEST(Report, SaysWhenTheTablesAreNotInTheExperiment) {
  auto f = MakeFixture(3);
  ExperimentInfo planners_only = f.info;
  planners_only.runs.clear();
  std::vector<results::Run> runs;
  for (const auto& r : f.runs) {
    if (r.label == "astar" || r.label == "rrt-star") {
      runs.push_back(r);
      planners_only.runs.push_back({r.label, r.scene, r.seed});
    }
  }
  TempDir dir;
  WriteReport(dir.path(), planners_only, runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  EXPECT_EQ(md.find("## Table 1: "), std::string::npos);
  EXPECT_NE(
      md.find("Not in this experiment: they need the q-learning configurations labelled M1..M6"),
      std::string::npos);
  EXPECT_NE(Line(md, "- **Claim 1**").find("not testable"), std::string::npos);
}

TEST(Report, ATimingIsJudgedOnItsMediansNotOnMeansThatOneSlowRunDominates) {
  auto f = MakeFixture(10);
  // M5 converges in half M1's time in nine runs of ten; one slow run (a loaded machine) lifts
  // M5's mean above M1's.
  for (auto& r : f.runs) {
    if (r.label == "M1" && r.metrics["convergence_time_s"])
      r.metrics["convergence_time_s"] = 1.0 + 0.01 * static_cast<double>(r.seed);
    if (r.label == "M5")
      r.metrics["convergence_time_s"] =
          r.seed == 10 ? 6.0 : 0.5 + 0.01 * static_cast<double>(r.seed);
  }
  const TestResult t =
      EvaluateTest("M1", "M5", "convergence_time_s", -1, "P1", f.runs, f.info, ReportOptions{});
  EXPECT_GT(t.change.estimate, 0.0);  // the means say "slower"
  EXPECT_TRUE(t.ratio);
  EXPECT_NEAR(t.effect.estimate, 0.555 / 1.06, 1e-9);  // medians 0.555 and 1.06
  EXPECT_LT(t.effect.ci.high, 1.0);
  EXPECT_LT(t.test.p, 0.05);
  EXPECT_EQ(t.verdict, Verdict::kHolds);
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string c4 = Line(ReadText(dir.path() + "/report.md"), "- **Claim 4**");
  EXPECT_NE(c4.find("**holds**"), std::string::npos) << c4;
  EXPECT_NE(c4.find("(ratio of medians)"), std::string::npos) << c4;
}

TEST(Report, AVerdictAgainstTheClaimSaysOppositeDirectionWithItsP) {
  auto f = MakeFixture(10);
  for (auto& r : f.runs) {  // M2 turns more than M1: claim 1 reversed
    if (r.label == "M2" && r.metrics["total_corner_rad"])
      r.metrics["total_corner_rad"] = 40.0 + static_cast<double>(r.seed);
  }
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string c1 = Line(ReadText(dir.path() + "/report.md"), "- **Claim 1**");
  EXPECT_NE(c1.find("**opposite direction, p = "), std::string::npos) << c1;
}

TEST(Report, AHugeRelativeChangeIsPrintedAsARatio) {
  auto f = MakeFixture(10);
  for (auto& r : f.runs) {
    if (r.label == "M2" && r.metrics["total_corner_rad"]) r.metrics["total_corner_rad"] = 21700.0;
  }
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string c1 = Line(ReadText(dir.path() + "/report.md"), "- **Claim 1**");
  EXPECT_EQ(c1.find("00.0%"), std::string::npos) << c1;
  EXPECT_NE(c1.find("x ["), std::string::npos) << c1;
}

TEST(Report, SelectsTheFirstRecordOfEachPlannedRun) {
  auto f = MakeFixture(2);
  auto records = f.runs;
  records.push_back(f.runs.front());  // a duplicate
  results::Run stranger = f.runs.front();
  stranger.label = "not-planned";
  records.push_back(stranger);
  EXPECT_EQ(SelectRuns(f.info, records).size(), f.runs.size());
}

}  // namespace
}  // namespace planbench::results
