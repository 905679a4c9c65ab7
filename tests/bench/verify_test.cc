// `planbench verify DIR`: the invariants CI checks on a run directory.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace planbench::bench {
namespace {

using nlohmann::json;
using testing::Lines;
using testing::Planbench;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

const char* kEmptyScene = "{generate: {seed: 1, num_boxes: 0, num_circles: 0}, name: empty}";

void WriteRecords(const std::string& path, const std::vector<json>& records) {
  std::string text;
  for (const auto& r : records) text += r.dump() + "\n";
  WriteText(path, text);
}

std::vector<json> ReadRecords(const std::string& path) {
  std::vector<json> out;
  for (const auto& l : Lines(ReadText(path))) out.push_back(json::parse(l));
  return out;
}

bool Says(const testing::Result& r, const std::string& what) {
  return r.out.find(what) != std::string::npos;
}

TEST(Verify, PassesOnAGoodRunAndNamesEveryBrokenInvariant) {
  TempDir dir;
  std::string methods;
  for (int m = 1; m <= 6; ++m)
    methods += "  - {method: test-straight, label: M" + std::to_string(m) + "}\n";
  WriteText(dir.File("x.yaml"),
            std::string("format: planbench-experiment/1\nname: tables\nseeds: 2\n") + "scenes: [" +
                kEmptyScene + ", P1]\nmethods:\n" + methods);
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", dir.File("x.yaml"), "--out", out}).status, 0);
  const auto good = Planbench({"verify", out});
  EXPECT_EQ(good.status, 0) << good.out << good.err;
  EXPECT_TRUE(Says(good, "every check passed")) << good.out;

  auto records = ReadRecords(out + "/records.jsonl");
  ASSERT_EQ(records.size(), 24u);
  size_t solved = 0, unsolved = 0;
  while (!records[solved]["solved"].get<bool>()) ++solved;
  while (records[unsolved]["solved"].get<bool>()) ++unsolved;
  // A P1 run that claims the straight line, which crosses the box [0, 40, 120, 55].
  ASSERT_EQ(records[unsolved]["scene"], "P1");
  records[unsolved]["path"] = {{5, 5, 0}, {5, 195, 0}};
  records[unsolved]["solved"] = true;
  records[unsolved]["reaches_goal"] = true;
  // A solved run without its path.
  records[solved]["path"] = json::array();
  // A method that said exact but whose path was rejected.
  size_t other = solved + 1;
  while (!records[other]["solved"].get<bool>()) ++other;
  records[other]["solved"] = false;
  records[other]["path_valid"] = false;
  // One run recorded twice, another not at all.
  records.push_back(records[3]);
  const json dropped = records[4];
  records.erase(records.begin() + 4);
  WriteRecords(out + "/records.jsonl", records);
  // The report without its Table 1.
  std::string report = ReadText(out + "/report.md");
  report.replace(report.find("## Table 1: "), 12, "## Table one ");
  WriteText(out + "/report.md", report);

  const auto bad = Planbench({"verify", out});
  EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
  EXPECT_TRUE(Says(bad, "the path collides (re-checked against the scene)")) << bad.out;
  EXPECT_TRUE(Says(bad, "solved without a path")) << bad.out;
  EXPECT_TRUE(Says(bad, "path_valid is false")) << bad.out;
  EXPECT_TRUE(Says(bad, "status exact, but the path was rejected")) << bad.out;
  EXPECT_TRUE(Says(bad, "recorded twice")) << bad.out;
  EXPECT_TRUE(Says(bad, dropped["label"].get<std::string>() + " on " +
                            dropped["scene"].get<std::string>() + " seed " +
                            std::to_string(dropped["seed"].get<int>()) + ": not recorded"))
      << bad.out;
  EXPECT_TRUE(Says(bad, "no Table 1 of the paper beside ours")) << bad.out;
  const size_t line = unsolved > 4 ? unsolved : unsolved + 1;  // one record above it was dropped
  EXPECT_TRUE(
      Says(bad, "records.jsonl:" + std::to_string(line) + ": M1 on P1 seed 1: the path collides"))
      << "violations name their line: " << bad.out;
}

TEST(Verify, RequiresHrlDdpgsTable1WhenItsRowsRan) {
  TempDir dir;
  WriteText(dir.File("x.yaml"),
            std::string("format: planbench-experiment/1\nname: hrl\nseeds: 1\n") + "scenes: [" +
                kEmptyScene + "]\nmethods:\n  - {method: test-straight, label: hrl-M1}\n");
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", dir.File("x.yaml"), "--out", out}).status, 0);
  const auto good = Planbench({"verify", out});
  EXPECT_EQ(good.status, 0) << good.out << good.err;
  std::string report = ReadText(out + "/report.md");
  report.replace(report.find("## Table 1 with hrl-ddpg"), 24, "## Table one with hrl");
  WriteText(out + "/report.md", report);
  const auto bad = Planbench({"verify", out});
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(Says(bad, "no Table 1 with hrl-ddpg")) << bad.out;
}

TEST(Verify, ChecksAStarLengthsAgainstTheLatticeOptimum) {
  TempDir dir;
  WriteText(dir.File("x.yaml"),
            std::string("format: planbench-experiment/1\nname: grid\nseeds: 2\n") + "scenes: [" +
                kEmptyScene + "]\nmethods:\n  - {method: test-straight}\n");
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", dir.File("x.yaml"), "--out", out}).status, 0);
  auto records = ReadRecords(out + "/records.jsonl");
  ASSERT_EQ(records.size(), 2u);
  // As if A* had planned them: seed 1 the diagonal, 38 diagonal lattice moves (the optimum,
  // 190 sqrt 2); seed 2 along the bounds, 380 world units.
  for (auto& r : records) {
    r["method"] = "astar";
    r["params"] = {{"neighbours", "8"}};
    if (r["seed"] == 2) r["path"] = {{5, 5, 0}, {195, 5, 0}, {195, 195, 1.5707963267948966}};
  }
  WriteRecords(out + "/records.jsonl", records);
  const auto r = Planbench({"verify", out});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_TRUE(Says(r,
                   "test-straight on empty seed 2: A* path length 380 is off the 8-connected "
                   "lattice optimum 268.70"))
      << r.out;
  EXPECT_FALSE(Says(r, "seed 1")) << r.out;
  // With 4 neighbours the optimum is 76 axis moves, 380: the path along the bounds is optimal and
  // the diagonal (which no 4-neighbour search returns) is off.
  for (auto& rec : records) rec["params"] = {{"neighbours", "4"}};
  WriteRecords(out + "/records.jsonl", records);
  const auto four = Planbench({"verify", out});
  EXPECT_TRUE(Says(four, "seed 1: A* path length 268.70")) << four.out;
  EXPECT_TRUE(Says(four, "off the 4-connected lattice optimum 380")) << four.out;
  EXPECT_FALSE(Says(four, "seed 2")) << four.out;
}

TEST(Verify, RequiresTheTablesCiAsksForAndRefusesADirectoryWithoutARun) {
  TempDir dir;
  WriteText(dir.File("x.yaml"),
            std::string("format: planbench-experiment/1\nname: grid\nseeds: 1\n") + "scenes: [" +
                kEmptyScene + "]\nmethods:\n  - {method: test-straight}\n");
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", dir.File("x.yaml"), "--out", out}).status, 0);
  EXPECT_EQ(Planbench({"verify", out}).status, 0);
  const auto r = Planbench({"verify", out, "--require", "table1", "--require", "table2"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(Says(r, "no Table 1 of the paper")) << r.out;
  EXPECT_TRUE(Says(r, "no Table 2 of the paper")) << r.out;
  const auto none = Planbench({"verify", dir.File("nothing")});
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("experiment.json"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace planbench::bench
