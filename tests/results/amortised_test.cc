// The report's "Amortised planning" section (results/report/amortised.cc).

#include <gtest/gtest.h>

#include "fixture.h"
#include "results/report.h"

namespace planbench::results {
namespace {

using testing::Config;
using testing::Fixture;
using testing::PaperScene;
using testing::ReadText;
using testing::RecordMaker;
using testing::TempDir;

/// Three held-out queries P1-P3 answered by a policy trained across scenes (ddpg-amortised:
/// 0.01 s a query; on P3 two of its four rollouts collide), rrt-star's first solutions (0.5 s)
/// and astar (0.02 s) beside; hrl-ddpg with its built-in controller on P1 only (2 s a query).
/// Two trainings of ddpg-amortised, 9.8 s and 10.2 s. Every time is set exactly, so that the
/// break-even count is known: ceil(10 / (0.5 - 0.01)) = 21.
struct AmortisedFixture {
  Fixture f;
  ReportOptions options;
};

AmortisedFixture MakeAmortised() {
  AmortisedFixture a;
  Fixture& f = a.f;
  f.info.name = "amortised";
  f.info.file = "amortised.yaml";
  f.info.scenes = {PaperScene("P1"), PaperScene("P2"), PaperScene("P3")};
  f.info.configs.push_back(Config("ddpg-amortised", "ddpg", "learner"));
  f.info.configs.back().train_set = "amortised-ddpg-train";
  f.info.configs.back().policy_parameter = "policy";
  f.info.configs.push_back(Config("hrl-ddpg", "hrl-ddpg", "learner"));
  f.info.configs.back().policy_parameter = "controller";
  f.info.configs.back().params["controller"] = "builtin";
  f.info.configs.push_back(Config("rrt-star", "rrt-star", "sampling"));
  f.info.configs.push_back(Config("astar", "astar", "grid"));
  RecordMaker maker(f, 3);
  for (const char* scene : {"P1", "P2", "P3"}) {
    for (int seed = 1; seed <= 4; ++seed) {
      const bool collides = std::string(scene) == "P3" && seed <= 2;
      maker.Add("ddpg-amortised", "ddpg", scene, seed, {0.01, 0, 0, 200, 5, -10}, true, false,
                !collides);
      if (collides) f.runs.back().note = "the loaded actor's rollout collides";
      maker.Add("rrt-star", "rrt-star", scene, seed, {0.5, 0, 0, 210, 3, 0}, false, false, true);
      maker.Add("astar", "astar", scene, seed, {0.02, 0, 0, 190, 2, 0}, false, false, true);
      if (std::string(scene) == "P1")
        maker.Add("hrl-ddpg", "hrl-ddpg", scene, seed, {2.0, 1.0, 100, 200, 9, -5}, true, false,
                  true);
    }
  }
  // Exact times in place of the fixture's noisy ones.
  for (auto& r : f.runs) {
    const double t = r.label == "ddpg-amortised" ? 0.01
                     : r.label == "rrt-star"     ? 0.5
                     : r.label == "astar"        ? 0.02
                                                 : 2.0;
    r.metrics["planning_time_s"] = t;
    if (r.label == "rrt-star") r.metrics["convergence_time_s"] = t;
  }
  for (double train_s : {9.8, 10.2}) {
    Run t;
    t.label = "ddpg-amortised";
    t.method = "ddpg";
    t.scene = "amortised-ddpg-train";
    t.kind = "training";
    t.status = "exact";
    t.train_s = train_s;
    a.options.trainings.push_back(t);
  }
  return a;
}

std::string Line(const std::string& text, const std::string& start) {
  const auto at = text.find(start);
  if (at == std::string::npos) return "";
  return text.substr(at, text.find('\n', at) - at);
}

TEST(AmortisedPlanning, GroupsTheConfigurationsByTheirQuerySet) {
  const auto a = MakeAmortised();
  TempDir dir;
  WriteReport(dir.path(), a.f.info, a.f.runs, a.options);
  const std::string md = ReadText(dir.path() + "/report.md");
  const auto three = md.find("### 3 queries (P1, P2, P3)\n");
  const auto one = md.find("### 1 query (P1)\n");
  ASSERT_NE(three, std::string::npos) << md;
  ASSERT_NE(one, std::string::npos) << md;
  // Each configuration's line under its own set: ddpg's under the three queries, hrl-ddpg's
  // under P1.
  const auto ddpg = md.find("- **ddpg-amortised**");
  const auto hrl = md.find("- **hrl-ddpg** (");
  EXPECT_GT(ddpg, three);
  EXPECT_LT(ddpg, one);
  EXPECT_GT(hrl, one);
  EXPECT_NE(Line(md, "- **hrl-ddpg** (")
                .find("controller=builtin): solved 4 of 4 runs (1 of 1 "
                      "queries)"),
            std::string::npos)
      << Line(md, "- **hrl-ddpg** (");
}

TEST(AmortisedPlanning, GivesSuccessCollisionsBothRatiosAndTheBreakEvenCount) {
  const auto a = MakeAmortised();
  TempDir dir;
  WriteReport(dir.path(), a.f.info, a.f.runs, a.options);
  const std::string line = Line(ReadText(dir.path() + "/report.md"), "- **ddpg-amortised**");
  EXPECT_NE(line.find("trained on amortised-ddpg-train): solved 10 of 12 runs (3 of 3 "
                      "queries), 2 colliding; median query time 0.01 s over the solved runs"),
            std::string::npos)
      << line;
  // 0.01 / 0.5 on every query, and 0.01 / 0.02 against astar.
  EXPECT_NE(line.find("first solution median ratio **0.02 [0.02, 0.02] over 3 queries**"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("against `astar` median ratio 0.5 [0.5, 0.5] over 3 queries"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("its training, apart: median 10 s over 2 seeds; break-even against "
                      "`rrt-star`: 21 queries."),
            std::string::npos)
      << line;
  const std::string csv = ReadText(dir.path() + "/amortised.csv");
  EXPECT_NE(csv.find("ddpg-amortised,rrt-star,\"3 queries (P1, P2, P3)\",P3,4,2,2,0.01,0.01,4,4,"
                     "0.5,0.02,4,4,0.02,0.5\n"),
            std::string::npos)
      << csv;
}

TEST(AmortisedPlanning, SaysAPolicySlowerThanAFreshSearchNeverBreaksEven) {
  auto a = MakeAmortised();
  for (auto& r : a.f.runs) {
    if (r.label == "ddpg-amortised") r.metrics["planning_time_s"] = 0.8;
  }
  TempDir dir;
  WriteReport(dir.path(), a.f.info, a.f.runs, a.options);
  const std::string line = Line(ReadText(dir.path() + "/report.md"), "- **ddpg-amortised**");
  EXPECT_NE(line.find("break-even against `rrt-star`: never (a query takes longer than "
                      "rrt-star's first solution)."),
            std::string::npos)
      << line;
}

}  // namespace
}  // namespace planbench::results
