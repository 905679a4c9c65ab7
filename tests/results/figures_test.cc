#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "dynamic_fixture.h"
#include "fixture.h"
#include "results/report.h"
#include "results/tools.h"

namespace planbench::results {
namespace {

using testing::MakeFixture;
using testing::TempDir;

bool Exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && st.st_size > 1000;
}

TEST(Figures, DrawsPathsLearningCurvesMetricsAndTheTables) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with matplotlib (Debian python3-matplotlib) is not installed";
  }
  const auto f = MakeFixture(3);
  TempDir dir;
  testing::WriteRunDirectory(dir.path(), f);
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});  // the tables the figures read
  const ToolOutcome out = DrawFigures(dir.path());
  ASSERT_TRUE(out.ok) << out.message << "\n" << testing::ReadText(dir.path() + "/tools.log");
  for (const char* name : {"paths_P1.png", "paths_P2.png", "learning_P1.png", "metrics_P1.png",
                           "table1.png", "learners.png"}) {
    EXPECT_TRUE(Exists(dir.path() + "/figures/" + name)) << name;
  }
  // Paths, learning curves and metrics on each scene, rrt-star's best cost on P1, two tables,
  // and the equal-budget curves on each scene.
  EXPECT_TRUE(Exists(dir.path() + "/figures/budget_P1.png"));
  EXPECT_EQ(out.files.size(), 3u * 3u + 1u + 2u + 3u);
}

TEST(Figures, DrawsTable1AndTheLearnersWithHrlDdpgAndDdpg) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with matplotlib (Debian python3-matplotlib) is not installed";
  }
  auto f = MakeFixture(3);
  testing::AddHrlRuns(f, 3);
  TempDir dir;
  testing::WriteRunDirectory(dir.path(), f);
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  // The figures read hrl-ddpg's rows from table1_hrl.csv and ddpg's from learners.csv.
  EXPECT_NE(testing::ReadText(dir.path() + "/table1_hrl.csv").find("M6,P1,total_corner_rad,"),
            std::string::npos);
  EXPECT_NE(testing::ReadText(dir.path() + "/learners.csv").find(",ddpg,P1,path_steps,"),
            std::string::npos);
  const ToolOutcome out = DrawFigures(dir.path());
  ASSERT_TRUE(out.ok) << out.message << "\n" << testing::ReadText(dir.path() + "/tools.log");
  for (const char* name : {"table1.png", "learners.png"}) {
    EXPECT_TRUE(Exists(dir.path() + "/figures/" + name)) << name;
  }
}

TEST(Figures, DrawsHeldOutSuccessAgainstTheNumberOfTrainingScenes) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with matplotlib (Debian python3-matplotlib) is not installed";
  }
  // ddpg trained on 3 and on 6 scenes (two train sets), tested on P1-P3 beside astar: the
  // figure's two points of one line and astar's horizontal reference.
  testing::Fixture f;
  f.info.name = "curve";
  f.info.file = "curve.yaml";
  f.info.scenes = {testing::PaperScene("P1"), testing::PaperScene("P2"), testing::PaperScene("P3")};
  f.info.train_sets = {{"curve-3-train", {"g1", "g2", "g3"}, {}},
                       {"curve-6-train", {"g1", "g2", "g3", "g4", "g5", "g6"}, {}}};
  for (const char* n : {"3", "6"}) {
    f.info.configs.push_back(testing::Config(std::string("ddpg-") + n, "ddpg", "learner"));
    f.info.configs.back().train_set = std::string("curve-") + n + "-train";
  }
  f.info.configs.push_back(testing::Config("astar", "astar", "grid"));
  testing::RecordMaker maker(f, 9);
  for (const char* scene : {"P1", "P2", "P3"}) {
    for (int seed = 1; seed <= 3; ++seed) {
      const bool hard = std::string(scene) == "P3";
      maker.Add("ddpg-3", "ddpg", scene, seed, {0.01, 0, 0, 200, 5, -10}, true, false, !hard);
      maker.Add("ddpg-6", "ddpg", scene, seed, {0.01, 0, 0, 200, 5, -10}, true, false,
                !hard || seed == 1);
      maker.Add("astar", "astar", scene, seed, {0.02, 0, 0, 190, 2, 0}, false, false, true);
    }
  }
  TempDir dir;
  testing::WriteRunDirectory(dir.path(), f);
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const ToolOutcome out = DrawFigures(dir.path());
  ASSERT_TRUE(out.ok) << out.message << "\n" << testing::ReadText(dir.path() + "/tools.log");
  EXPECT_TRUE(Exists(dir.path() + "/figures/generalisation.png"));
}

TEST(Figures, ExperimentInfoRoundTripsThroughJson) {
  const auto f = MakeFixture(2);
  const ExperimentInfo back = ExperimentInfoFromJson(ToJson(f.info));
  EXPECT_EQ(ToJson(back), ToJson(f.info));
  ASSERT_EQ(back.scenes.size(), 3u);
  EXPECT_EQ(back.scenes[0].obstacles.size(), 5u);
  EXPECT_EQ(back.Config("rrt-star")->anytime, true);
  EXPECT_EQ(back.missing.size(), 2u);
}

TEST(Figures, DrawsTheDynamicTrajectoriesTheirAnimationAndTheRatesAgainstMoverSpeed) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, PIL' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with matplotlib and Pillow (Debian python3-matplotlib, "
                    "python3-pil) is not installed";
  }
  const auto f = testing::MakeDynamicFixture();
  TempDir dir;
  testing::WriteRunDirectory(dir.path(), f);
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const ToolOutcome out = DrawFigures(dir.path());
  ASSERT_TRUE(out.ok) << out.message << "\n" << testing::ReadText(dir.path() + "/tools.log");
  for (const char* name : {"dynamic_traj_D9.png", "dynamic_traj_D8.png", "dynamic_D9.gif",
                           "dynamic_D8.gif", "dynamic_rates.png"}) {
    EXPECT_TRUE(Exists(dir.path() + "/figures/" + name)) << name;
  }
  // The report links them once it knows they are there.
  ReportOptions options;
  options.figures = out.files;
  WriteReport(dir.path(), f.info, f.runs, options);
  const std::string md = testing::ReadText(dir.path() + "/report.md");
  EXPECT_NE(md.find("![dynamic_traj_D9](figures/dynamic_traj_D9.png)"), std::string::npos);
  EXPECT_NE(md.find("[figures/dynamic_D8.gif](figures/dynamic_D8.gif)"), std::string::npos);
  EXPECT_NE(md.find("(figures/dynamic_rates.png)"), std::string::npos);
}

}  // namespace
}  // namespace planbench::results
