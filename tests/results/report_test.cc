#include "results/report.h"

#include <gtest/gtest.h>

#include "fixture.h"

namespace planbench::results {
namespace {

using testing::AddHrlRuns;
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
  EXPECT_EQ(md.find("## Table 1 with hrl-ddpg"), std::string::npos);
  EXPECT_NE(md.find("need its configurations labelled hrl-M1..hrl-M6"), std::string::npos);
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

/// The report of the fixture with hrl-ddpg's runs added (AddHrlRuns), as report.md's text.
std::string HrlReport(int seeds, const std::string& csv = "", std::string* csv_text = nullptr) {
  auto f = MakeFixture(seeds);
  AddHrlRuns(f, seeds);
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  if (csv_text) *csv_text = ReadText(dir.path() + "/" + csv);
  return ReadText(dir.path() + "/report.md");
}

TEST(Report, PutsHrlDdpgsTable1BesideThePapersAndQLearnings) {
  std::string csv;
  const std::string md = HrlReport(10, "table1_hrl.csv", &csv);
  const auto at = md.find(
      "## Table 1 with hrl-ddpg, the paper's agent: the paper beside ours, "
      "scene P1");
  ASSERT_NE(at, std::string::npos);
  const std::string section = md.substr(at, md.find("## Table 2 with hrl-ddpg") - at);
  EXPECT_NE(section.find("are of its DDPG-HRL agent"), std::string::npos);
  // The hrl-M1 row: the paper's conditions and value, hrl-ddpg's cell with its interval (every
  // run converged), then q-learning's M1 cell, where one of ten runs had no path.
  const std::string row = Line(section, "| hrl-M1 |");
  EXPECT_NE(row.find("| 40x40, 4, 1, no | hrl-ddpg | 10/10 | 1.925 | 1.5"), std::string::npos)
      << row;
  EXPECT_NE(row.find("(9/10)"), std::string::npos) << row;
  EXPECT_EQ(row.find("not run"), std::string::npos) << row;
  // Same columns as q-learning's table, each followed by q-learning's.
  EXPECT_NE(section.find("| convergence time, s: paper | hrl-ddpg | q-learning | rounds: paper |"),
            std::string::npos);
  EXPECT_NE(csv.find("M1,P1,convergence_time_s,1.9254,1.5"), std::string::npos) << csv;
  // Table 2: hrl-M6 on the three scenes beside q-learning's M6.
  for (const char* scene : {"P1", "P2", "P3"}) {
    const std::string t2 = Line(md.substr(md.find("## Table 2 with hrl-ddpg")),
                                std::string("| ") + scene + " | hrl-M6 |");
    EXPECT_NE(t2.find("| 10/10 |"), std::string::npos) << t2;
    EXPECT_EQ(t2.find("not run"), std::string::npos) << t2;
  }
}

TEST(Report, SaysWhichHrlDdpgRowsRanWithTheScriptedLowLevel) {
  auto f = MakeFixture(5);
  AddHrlRuns(f, 5);
  for (auto& c : f.info.configs) {
    if (c.label == "hrl-M1" || c.label == "hrl-M6" || c.label == "hrl-ddpg")
      c.params["low_level"] = "scripted";
    if (c.label == "hrl-M2") c.params["low_level"] = "ddpg";
  }
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  EXPECT_NE(md.find("**Low level `scripted`** in hrl-M1, hrl-M6: a geometric turn-then-drive "
                    "controller on exact arcs, the ablation baseline, not the paper's DDPG low "
                    "level"),
            std::string::npos);
  EXPECT_NE(md.find("Here hrl-ddpg ran with `low_level=scripted`"), std::string::npos);
}

TEST(Report, MarksHrlDdpgsTablesNotRunWhenItsLabelsAreMissing) {
  const auto f = MakeFixture(5);
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  const auto at = md.find("## Table 1 with hrl-ddpg");
  ASSERT_NE(at, std::string::npos);
  const std::string t1 = md.substr(at);
  // The fixture asked for hrl-ddpg, which its build lacks.
  EXPECT_NE(t1.find("hrl-ddpg's rows did not run in this experiment (asked for, but hrl-ddpg is "
                    "not in this build)"),
            std::string::npos);
  for (const char* row : {"| hrl-M1 |", "| hrl-M6 |"}) {
    const std::string line = Line(t1, row);
    EXPECT_NE(line.find("| not in this experiment | - | "), std::string::npos) << line;
    EXPECT_NE(line.find("not run"), std::string::npos) << line;
  }
  // q-learning's cells stand beside hrl-ddpg's "not run".
  EXPECT_NE(Line(t1, "| hrl-M2 |").find("| 2.714 | not run | 2.7"), std::string::npos)
      << Line(t1, "| hrl-M2 |");
  const std::string t2 = Line(md.substr(md.find("## Table 2 with hrl-ddpg")), "| P3 | hrl-M6 |");
  EXPECT_NE(t2.find("| not run | 0.1724 | not run |"), std::string::npos) << t2;
}

TEST(Report, TestsClaimsOneToFiveOnHrlDdpgsTable1) {
  const std::string md = HrlReport(10);
  for (const char* id : {"1", "2", "3", "4", "5"}) {
    const std::string line = Line(md, std::string("- **Claim ") + id + " (hrl-ddpg)**");
    EXPECT_NE(line.find("**holds**"), std::string::npos) << line;
    EXPECT_NE(line.find("(scene P1)"), std::string::npos) << line;
  }
  // The same machinery as q-learning's: a timing by its ratio of medians with its interval.
  const std::string c4 = Line(md, "- **Claim 4 (hrl-ddpg)**");
  EXPECT_NE(c4.find("hrl-M5 vs hrl-M1 convergence time 0.5"), std::string::npos) << c4;
  EXPECT_NE(c4.find("(ratio of medians)"), std::string::npos) << c4;
  const std::string c1 = Line(md, "- **Claim 1 (hrl-ddpg)**");
  EXPECT_NE(c1.find("hrl-M2 vs hrl-M1 total corner -5"), std::string::npos) << c1;
  EXPECT_NE(c1.find("(change of means)"), std::string::npos) << c1;
  // q-learning's verdict on claim 4 is still its own (M5 as slow as M1 in the fixture).
  EXPECT_NE(Line(md, "- **Claim 4**").find("**opposite direction"), std::string::npos);
  // Too few runs: not testable, never "does not hold".
  const std::string few = Line(HrlReport(3), "- **Claim 2 (hrl-ddpg)**");
  EXPECT_NE(few.find("**not testable**: too few runs (3 and 3)"), std::string::npos) << few;
}

TEST(Report, GivesClaimSixAVerdictWhenHrlDdpgRanInTheLearnerComparison) {
  const std::string c6 = Line(HrlReport(10), "- **Claim 6**");
  EXPECT_NE(c6.find("**holds**"), std::string::npos) << c6;
  EXPECT_NE(c6.find("hrl-ddpg vs ddqn convergence time"), std::string::npos) << c6;
  EXPECT_NE(c6.find("hrl-ddpg vs ddqn path steps"), std::string::npos) << c6;
}

TEST(Report, ListsDdpgAndHrlDdpgInTheLearnerComparisonWithWhatTheirStepsCount) {
  std::string csv;
  const std::string md = HrlReport(5, "learners.csv", &csv);
  const std::string section = md.substr(md.find("## Figures 8-9"));
  const std::string ddpg = Line(section, "| not in the paper: flat DDPG | ddpg |");
  EXPECT_NE(ddpg.find("| 5/5 |"), std::string::npos) << ddpg;
  const std::string hrl = Line(section, "| DDPG (HRL) | hrl-ddpg |");
  EXPECT_NE(hrl.find("| 5/5 | 40.7 |"), std::string::npos) << hrl;
  EXPECT_EQ(hrl.find("not run"), std::string::npos) << hrl;
  // The note under the table, with the medians of the extra keys of the runs.
  EXPECT_NE(section.find("for hrl-ddpg the high level's decisions (options, one waypoint each) "
                         "of the returned rollout, its control steps in `extra.control_steps` "
                         "(here: median 403 over 5 runs)"),
            std::string::npos);
  EXPECT_NE(section.find("its control steps in `extra.rollout_steps` (here: median 303 over 5 "
                         "runs)"),
            std::string::npos);
  EXPECT_NE(section.find("it excludes the controller's training"), std::string::npos);
  EXPECT_NE(section.find("it is not the paper's DDPG-HRL"), std::string::npos);
  EXPECT_NE(csv.find("not in the paper: flat DDPG,ddpg,P1,path_steps,"), std::string::npos);
  EXPECT_NE(csv.find("DDPG (HRL),hrl-ddpg,P1,path_steps,63,0,"), std::string::npos);
}

}  // namespace
}  // namespace planbench::results
