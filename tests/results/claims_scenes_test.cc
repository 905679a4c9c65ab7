// The report's "Claims across scenes" section (results/report/claims_scenes.cc).

#include <gtest/gtest.h>

#include <algorithm>

#include "fixture.h"
#include "results/report.h"

namespace planbench::results {
namespace {

using testing::Config;
using testing::Fixture;
using testing::MakeFixture;
using testing::Means;
using testing::PaperScene;
using testing::ReadText;
using testing::RecordMaker;
using testing::TempDir;

std::string Line(const std::string& text, const std::string& start) {
  const auto at = text.find(start);
  if (at == std::string::npos) return "";
  return text.substr(at, text.find('\n', at) - at);
}

/// The text of report.md's section `title`, up to the next section.
std::string Section(const std::string& md, const std::string& title) {
  const auto at = md.find(title);
  if (at == std::string::npos) return "";
  const auto end = md.find("\n## ", at + 1);
  return md.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

/// q-learning's rows M1..M6 on P1, P2 and P3: the means follow claims 1-5 on P1; on P2 M2
/// turns more than M1 (claim 1 against its claim); on P3 only three seeds ran (no verdict
/// can reach p < 0.05). M5 converges faster than M1 everywhere, so claim 4 holds on P1 and P2.
Fixture ThreeScenes() {
  Fixture f;
  f.info.name = "claims-scenes";
  f.info.file = "claims-scenes.yaml";
  f.info.scenes = {PaperScene("P1"), PaperScene("P2"), PaperScene("P3")};
  const std::vector<std::pair<std::string, Means>> rows = {
      {"M1", {2.0, 1.9, 680, 190, 21.7, -40}},  {"M2", {2.8, 2.7, 630, 165, 10.2, -38}},
      {"M3", {0.9, 0.85, 275, 170, 5.7, -30}},  {"M4", {1.5, 1.4, 340, 165, 4.6, -31}},
      {"M5", {1.0, 0.95, 560, 190, 21.8, -39}}, {"M6", {0.2, 0.17, 155, 160, 4.5, -20}}};
  for (const auto& [label, m] : rows)
    f.info.configs.push_back(Config(label, "q-learning", "learner"));
  RecordMaker maker(f, 5);
  for (const char* scene : {"P1", "P2", "P3"}) {
    const int seeds = std::string(scene) == "P3" ? 3 : 10;
    for (int seed = 1; seed <= seeds; ++seed) {
      for (auto [label, m] : rows) {
        if (std::string(scene) == "P2" && label == "M2") m.corner = 30.0;
        maker.Add(label, "q-learning", scene, seed, m, true, false, true);
      }
    }
  }
  return f;
}

TEST(ClaimsAcrossScenes, GivesEachClaimsVerdictPerSceneAndCountsTheScenesWhereItHolds) {
  const Fixture f = ThreeScenes();
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string section =
      Section(ReadText(dir.path() + "/report.md"), "## Claims across scenes");
  ASSERT_FALSE(section.empty());
  EXPECT_NE(section.find("### q-learning (M1..M6) on 3 scenes"), std::string::npos) << section;
  // hrl-ddpg's rows did not run: no table of it.
  EXPECT_EQ(section.find("### hrl-ddpg"), std::string::npos) << section;
  EXPECT_NE(section.find("| claim | text | P1 | P2 | P3 | holds on |"), std::string::npos);
  // Claim 1 holds on P1, goes against the claim on P2, and cannot be tested on P3.
  const std::string c1 = Line(section, "| 1 |");
  EXPECT_NE(c1.find("| holds | opposite | n/t | 1 of 2 |"), std::string::npos) << c1;
  EXPECT_NE(Line(section, "- **Claim 1, q-learning**")
                .find("holds on 1 of 2 scenes tested, opposite on 1 (P2), not testable on 1."),
            std::string::npos)
      << Line(section, "- **Claim 1, q-learning**");
  // Claims 2-5 follow their direction on both scenes with ten seeds.
  for (const char* id : {"| 2 |", "| 3 |", "| 4 |", "| 5 |"}) {
    EXPECT_NE(Line(section, id).find("| holds | holds | n/t | 2 of 2 |"), std::string::npos)
        << Line(section, id);
  }
  // Every test of every claim on every scene is a row of claims_scenes.csv: claims 1-4 have one
  // test, claim 5 two, on three scenes; plus the header.
  const std::string csv = ReadText(dir.path() + "/claims_scenes.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6 * 3);
  EXPECT_NE(csv.find(",P2,M1,M2,total_corner_rad,-1,"), std::string::npos);
}

TEST(ClaimsAcrossScenes, LeavesTheP1ClaimsSectionAsItWasWithOtherScenesBeside) {
  const Fixture all = ThreeScenes();
  Fixture p1 = all;
  p1.info.runs.clear();
  p1.runs.clear();
  for (const auto& r : all.runs) {
    if (r.scene != "P1") continue;
    p1.runs.push_back(r);
    p1.info.runs.push_back({r.label, r.scene, r.seed});
  }
  TempDir a, b;
  WriteReport(a.path(), all.info, all.runs, ReportOptions{});
  WriteReport(b.path(), p1.info, p1.runs, ReportOptions{});
  const std::string title = "## The paper's directional claims";
  const std::string with = Section(ReadText(a.path() + "/report.md"), title);
  ASSERT_FALSE(with.empty());
  EXPECT_EQ(with, Section(ReadText(b.path() + "/report.md"), title));
  EXPECT_NE(Line(with, "- **Claim 1**").find("(scene P1)"), std::string::npos);
}

TEST(ClaimsAcrossScenes, IsNotInAReportWhoseTableOneRowsRanOnOneSceneOnly) {
  // The main job's shape: M1..M6 on P1, M6 alone on P2 and P3 (Table 2).
  const auto f = MakeFixture(5);
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  EXPECT_EQ(md.find("## Claims across scenes"), std::string::npos);
  EXPECT_NE(md.find("## The paper's directional claims"), std::string::npos);
  EXPECT_TRUE(ReadText(dir.path() + "/claims_scenes.csv").empty());
}

}  // namespace
}  // namespace planbench::results
