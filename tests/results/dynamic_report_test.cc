#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "dynamic_fixture.h"
#include "results/report.h"

namespace planbench::results {
namespace {

using testing::MakeDynamicFixture;
using testing::ReadText;
using testing::TempDir;

std::string Line(const std::string& text, const std::string& start, size_t from = 0) {
  const auto at = text.find(start, from);
  if (at == std::string::npos) return "";
  return text.substr(at, text.find('\n', at) - at);
}

TEST(DynamicRecord, ReadsTheClosedLoopFieldsOfTheContract) {
  const results::Run r = RunFromJson(testing::DynamicRecord("astar", "astar", "D9", 2, "moving"));
  ASSERT_TRUE(r.closed_loop);
  EXPECT_EQ(r.closed_loop->trajectory.size(), 41u);
  EXPECT_DOUBLE_EQ(r.closed_loop->trajectory.back().t, 4.0);
  EXPECT_EQ(r.closed_loop->collision_obstacle, "moving 1");
  EXPECT_DOUBLE_EQ(*r.closed_loop->collision_t, 2.5);
  EXPECT_TRUE(r.closed_loop->HitMover());
  EXPECT_FALSE(r.closed_loop->HitStatic());
  EXPECT_FALSE(r.closed_loop->time_to_goal_s);
  EXPECT_DOUBLE_EQ(*r.closed_loop->decision_max_s, 0.02);
  EXPECT_DOUBLE_EQ(*r.closed_loop->spl, 0.0);
  // A static run has none.
  nlohmann::json plain = testing::DynamicRecord("astar", "astar", "D9", 2, "goal");
  plain.erase("trajectory");
  EXPECT_FALSE(RunFromJson(plain).closed_loop);
}

TEST(DynamicReport, CountsCollisionsWithMoversAndStaticObstaclesApart) {
  const auto f = MakeDynamicFixture();
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  const auto section = md.find("## Moving obstacles");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(md.find("the fastest at 0.50 times the robot's top speed"), std::string::npos);
  // astar on D9: 3 of 4 with Wilson's interval, one mover hit, no static hit, no timeout.
  const std::string astar = Line(md, "| astar |", section);
  EXPECT_NE(astar.find("| 3/4 [30%, 95%] | 1 | 0 | 0 |"), std::string::npos) << astar;
  const std::string ddpg = Line(md, "| ddpg |", section);
  EXPECT_NE(ddpg.find("| 0/4 [0%, 49%] | 0 | 2 | 2 |"), std::string::npos) << ddpg;
  const std::string csv = ReadText(dir.path() + "/dynamic.csv");
  EXPECT_NE(csv.find("D9,0.5,astar,astar,grid,4,3,1,0,0,0,4,4,4,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("D8,1,ddpg,ddpg,learner,4,0,0,2,2,0,,,,0,0,0,"), std::string::npos) << csv;
  // The least separation is astar's collision (0); the largest decision is seed 4's 40 ms.
  EXPECT_NE(astar.find("| 0 (median 3.5) |"), std::string::npos) << astar;
  EXPECT_NE(astar.find("| 2 / 40 |"), std::string::npos) << astar;
}

TEST(DynamicReport, NamesTheBestFamilyAtEachMoverSpeedWithItsInterval) {
  const auto f = MakeDynamicFixture();
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  // At each speed dwa's 4/4 leads astar's 3/4, but four seeds do not separate them.
  const std::string half = Line(md, "| 0.50 | D9 |");
  EXPECT_NE(half.find("| reactive | dwa | 4/4 [51%, 100%] | not separated from grid (astar, "
                      "3/4 [30%, 95%]) |"),
            std::string::npos)
      << half;
  EXPECT_NE(Line(md, "| 1.00 | D8 |"), "");
  const std::string speed = ReadText(dir.path() + "/dynamic_speed.csv");
  EXPECT_NE(speed.find("0.5,D9,dwa,dwa,reactive,4,4,"), std::string::npos) << speed;
  EXPECT_NE(speed.find("1,D8,ddpg,ddpg,learner,4,0,0,"), std::string::npos) << speed;
}

TEST(DynamicReport, NamesNoBestFamilyWhereNoConfigurationReachesTheGoal) {
  auto f = MakeDynamicFixture();
  f.runs.clear();
  for (auto& r : f.records) {
    if (r["scene"] == "D8")
      r = testing::DynamicRecord(r["label"], r["method"], "D8", r["seed"], "timeout");
    f.runs.push_back(RunFromJson(r));
  }
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  EXPECT_NE(Line(md, "| 1.00 | D8 |").find("| none | - | no configuration reached the goal |"),
            std::string::npos)
      << Line(md, "| 1.00 | D8 |");
}

TEST(DynamicReport, WritesTheMoversDisplacementsAndOneSeedsTrajectoriesForTheFigures) {
  const auto f = MakeDynamicFixture();
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const auto data = nlohmann::json::parse(ReadText(dir.path() + "/dynamic_figures.json"));
  ASSERT_EQ(data.size(), 2u);
  const auto& d9 = data[0];
  EXPECT_EQ(d9["scene"], "D9");
  EXPECT_EQ(d9["seed"], 1);
  EXPECT_EQ(d9["runs"].size(), 3u);
  EXPECT_EQ(d9["times"].size(), 41u);  // every control step of the 4 s drives
  // The disc moves at 5 units/s along x: 2 units at t = 0.4 s; the box at 2.5 along y.
  EXPECT_NEAR(d9["movers"][0]["offsets"][4][0].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(d9["movers"][1]["offsets"][4][1].get<double>(), 1.0, 1e-9);
}

TEST(DynamicReport, TheStaticComparisonsLeaveTheClosedLoopDrivesOut) {
  // A drive's planning_time_s is the whole drive's wall time: not a query within a budget.
  const auto f = MakeDynamicFixture();
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  const std::string md = ReadText(dir.path() + "/report.md");
  EXPECT_EQ(md.find("## Equal budgets"), std::string::npos);
  EXPECT_NE(md.find("Every scene of this experiment has moving obstacles: its closed-loop drives "
                    "are compared in the Moving obstacles section"),
            std::string::npos);
  EXPECT_EQ(ReadText(dir.path() + "/budget_curves.csv").find("D9"), std::string::npos);
}

TEST(DynamicReport, AStaticExperimentHasNoMovingObstaclesSection) {
  const auto f = testing::MakeFixture(3);
  TempDir dir;
  WriteReport(dir.path(), f.info, f.runs, ReportOptions{});
  EXPECT_EQ(ReadText(dir.path() + "/report.md").find("Moving obstacles"), std::string::npos);
  EXPECT_EQ(ReadText(dir.path() + "/dynamic.csv"), "");
}

}  // namespace
}  // namespace planbench::results
