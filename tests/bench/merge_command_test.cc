// `planbench merge DIR... --out DIR` (bench/merge_command.cc): shards of one experiment join into
// the records a single run would have written; different experiments on the same scenes with no
// label in common join into one; anything else is refused with exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "test_support.h"

namespace planbench::bench {
namespace {

using nlohmann::json;
using testing::Lines;
using testing::Planbench;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

using Key = std::tuple<std::string, std::string, uint64_t>;

std::string Experiment(const TempDir& dir, const std::string& name, int seeds) {
  const std::string file = dir.File(name + ".yaml");
  WriteText(file, "format: planbench-experiment/1\nname: m\nseeds: " + std::to_string(seeds) +
                      "\nscenes: [{generate: {seed: 1, num_boxes: 0, num_circles: 0}, name: "
                      "empty}]\nmethods:\n  - {method: test-straight}\n"
                      "  - {method: test-straight, label: bent, set: {detour: 20}}\n");
  return file;
}

std::multiset<Key> Keys(const std::string& dir) {
  std::multiset<Key> keys;
  for (const auto& l : Lines(ReadText(dir + "/records.jsonl"))) {
    const json r = json::parse(l);
    keys.insert(
        {r["label"].get<std::string>(), r["scene"].get<std::string>(), r["seed"].get<uint64_t>()});
  }
  return keys;
}

/// Runs shard K/N of `file` into DIR/shard-K.
std::string Shard(const TempDir& dir, const std::string& file, int k, int n,
                  const std::string& prefix = "shard-") {
  const std::string out = dir.File(prefix + std::to_string(k));
  const auto r = Planbench({"run", file, "--shard", std::to_string(k) + "/" + std::to_string(n),
                            "--out", out, "--no-report"});
  EXPECT_EQ(r.status, 0) << r.err;
  return out;
}

TEST(Merge, ShardsMergeIntoTheRecordsOfOneRunAndItsReport) {
  TempDir dir;
  const std::string file = Experiment(dir, "x", 5);
  std::vector<std::string> args = {"merge"};
  for (int k = 0; k < 3; ++k) args.push_back(Shard(dir, file, k, 3));
  args.insert(args.end(), {"--out", dir.File("merged")});
  const auto merged = Planbench(args);
  ASSERT_EQ(merged.status, 0) << merged.err;
  const auto single = Planbench({"run", file, "--out", dir.File("single"), "--no-report"});
  ASSERT_EQ(single.status, 0) << single.err;
  const auto keys = Keys(dir.File("merged"));
  EXPECT_EQ(keys.size(), 10u);
  EXPECT_EQ(std::set<Key>(keys.begin(), keys.end()).size(), keys.size()) << "a run twice";
  EXPECT_EQ(keys, Keys(dir.File("single")));
  // The records come in the experiment's planned order, as a single run writes them.
  std::vector<std::string> merged_paths, single_paths;
  for (const auto& l : Lines(ReadText(dir.File("merged/records.jsonl"))))
    merged_paths.push_back(json::parse(l)["path"].dump());
  for (const auto& l : Lines(ReadText(dir.File("single/records.jsonl"))))
    single_paths.push_back(json::parse(l)["path"].dump());
  EXPECT_EQ(merged_paths, single_paths);
  EXPECT_NE(ReadText(dir.File("merged/report.md")).find("10 recorded"), std::string::npos);
}

TEST(Merge, ShardsOfDifferentExperimentsAreRefused) {
  TempDir dir;
  const std::string a = Shard(dir, Experiment(dir, "five", 5), 0, 2, "five-");
  const std::string b = Shard(dir, Experiment(dir, "six", 6), 1, 2, "six-");
  const auto r = Planbench({"merge", a, b, "--out", dir.File("merged")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a shard of another experiment"), std::string::npos) << r.err;
  EXPECT_TRUE(ReadText(dir.File("merged/records.jsonl")).empty()) << "nothing written";
}

// An outside agent's directory (planbench.evaluate) beside a `planbench run`: different
// experiments on the same scenes with no label in common join into one, for one report.
TEST(Merge, DifferentExperimentsOnTheSameScenesWithNoLabelInCommonJoinIntoOne) {
  TempDir dir;
  auto experiment = [&](const std::string& name, int seeds, int boxes, const std::string& method) {
    const std::string file = dir.File(name + ".yaml");
    WriteText(file, "format: planbench-experiment/1\nname: " + name +
                        "\nseeds: " + std::to_string(seeds) +
                        "\nscenes: [{generate: {seed: 1, num_boxes: " + std::to_string(boxes) +
                        ", num_circles: 0}, name: empty}]\nmethods:\n  - " + method + "\n");
    const std::string out = dir.File(name);
    const auto r = Planbench({"run", file, "--out", out, "--no-report"});
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
  };
  const std::string a = experiment("a", 2, 0, "{method: test-straight}");
  const std::string b = experiment("b", 3, 0, "{method: test-straight, label: bent}");
  const auto r = Planbench({"merge", a, b, "--out", dir.File("merged"), "--no-report"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto keys = Keys(dir.File("merged"));
  EXPECT_EQ(keys.size(), 5u);
  EXPECT_EQ(keys.count({"bent", "empty", 3}), 1u);
  const json merged = json::parse(ReadText(dir.File("merged/experiment.json")));
  EXPECT_EQ(merged["name"], "a+b");
  EXPECT_EQ(merged["configs"].size(), 2u);
  // Another scene under the same name does not join.
  const std::string c = experiment("c", 2, 1, "{method: test-straight, label: other}");
  const auto bad = Planbench({"merge", a, c, "--out", dir.File("bad")});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("its scenes differ"), std::string::npos) << bad.err;
}

TEST(Merge, OverlappingOrDuplicateRunsAreRefused) {
  TempDir dir;
  const std::string file = Experiment(dir, "x", 4);
  const std::string s0 = Shard(dir, file, 0, 2);
  const std::string s1 = Shard(dir, file, 1, 2);
  // The same shard twice, and a whole run beside a shard of it.
  const auto twice = Planbench({"merge", s0, s0, s1, "--out", dir.File("m1")});
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("overlapping shards"), std::string::npos) << twice.err;
  const auto whole = Planbench({"run", file, "--out", dir.File("whole"), "--no-report"});
  ASSERT_EQ(whole.status, 0);
  const auto overlap = Planbench({"merge", dir.File("whole"), s1, "--out", dir.File("m2")});
  EXPECT_EQ(overlap.status, 2);
  EXPECT_NE(overlap.err.find("here and in"), std::string::npos) << overlap.err;
  // A record written twice into one shard.
  const std::string rec = ReadText(s0 + "/records.jsonl");
  WriteText(s0 + "/records.jsonl", rec + Lines(rec).front() + "\n");
  const auto dup = Planbench({"merge", s0, s1, "--out", dir.File("m3")});
  EXPECT_EQ(dup.status, 2);
  EXPECT_NE(dup.err.find("twice in this shard"), std::string::npos) << dup.err;
}

TEST(Merge, MissingRunsAreRefusedUnlessAllowPartialAndThenTheReportListsThem) {
  TempDir dir;
  const std::string file = Experiment(dir, "x", 4);
  const std::string s0 = Shard(dir, file, 0, 2);
  const auto refused = Planbench({"merge", s0, "--out", dir.File("m1")});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("planned runs are in no shard"), std::string::npos) << refused.err;
  const auto partial = Planbench({"merge", s0, "--out", dir.File("m2"), "--allow-partial"});
  ASSERT_EQ(partial.status, 0) << partial.err;
  const std::string report = ReadText(dir.File("m2/report.md"));
  EXPECT_NE(report.find("4 planned runs have no record yet"), std::string::npos) << report;
  // Every run of the other shard is named.
  for (const auto& l : Lines(ReadText(Shard(dir, file, 1, 2) + "/records.jsonl"))) {
    const json r = json::parse(l);
    const std::string name = "`" + r["label"].get<std::string>() + "` on empty seed " +
                             std::to_string(r["seed"].get<uint64_t>());
    EXPECT_NE(report.find(name), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace planbench::bench
