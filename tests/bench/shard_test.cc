// `planbench run --shard K/N`: the runner's deterministic, cost-balanced shares (bench/shard.cc).
#include "bench/shard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "bench/experiment.h"
#include "method/errors.h"
#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Lines;
using testing::Planbench;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

Experiment Mixed(const TempDir& dir) {
  const std::string file = dir.File("mixed.yaml");
  WriteText(file,
            "format: planbench-experiment/1\nname: mixed\nseeds: 7\n"
            "budget: {time_limit_s: 2}\nscenes: [P1, P2]\nmethods:\n"
            "  - {method: astar}\n  - {method: rrt-star}\n  - {method: q-learning}\n"
            "  - {method: rrt, budget: {time_limit_s: 0.5}}\n");
  return LoadExperiment(file);
}

TEST(Shards, EveryRunIsInExactlyOneShardAndTheSharesAreTheSameEveryTime) {
  TempDir dir;
  const Experiment x = Mixed(dir);
  for (int n : {1, 2, 3, 5, 100}) {
    std::vector<int> owner(x.runs.size(), -1);
    for (int k = 0; k < n; ++k) {
      const auto share = ShardRuns(x, k, n);
      EXPECT_EQ(share, ShardRuns(x, k, n));
      EXPECT_TRUE(std::is_sorted(share.begin(), share.end())) << "file order within a shard";
      for (size_t i : share) {
        EXPECT_EQ(owner[i], -1) << "run " << i << " in shards " << owner[i] << " and " << k;
        owner[i] = k;
      }
    }
    EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0) << n << " shards miss a run";
  }
}

TEST(Shards, SharesAreBalancedByExpectedCostNotByCount) {
  TempDir dir;
  const Experiment x = Mixed(dir);
  double max_cost = 0.0;
  for (const auto& r : x.runs) max_cost = std::max(max_cost, ExpectedRunCost(x.methods[r.method]));
  // An anytime planner spends its budget, a one-shot planner a little of it.
  EXPECT_GT(ExpectedRunCost(x.methods[1]), 5 * ExpectedRunCost(x.methods[0]));
  for (int n : {2, 3, 4}) {
    std::vector<double> load;
    for (int k = 0; k < n; ++k) {
      double c = 0.0;
      for (size_t i : ShardRuns(x, k, n)) c += ExpectedRunCost(x.methods[x.runs[i].method]);
      load.push_back(c);
    }
    const auto [lo, hi] = std::minmax_element(load.begin(), load.end());
    EXPECT_LE(*hi - *lo, max_cost + 1e-9) << n << " shards: LPT keeps them within one run";
  }
}

TEST(Shards, TheShardFlagIsCheckedAndAShardDirectoryKeepsItsShard) {
  EXPECT_EQ(ParseShard("0/3"), std::make_pair(0, 3));
  EXPECT_EQ(ParseShard("2/3"), std::make_pair(2, 3));
  for (const char* bad : {"3/3", "1", "-1/3", "1/0", "a/b", "1/3/4", ""})
    EXPECT_THROW(ParseShard(bad), method::ConfigError) << bad;

  TempDir dir;
  const std::string file = dir.File("x.yaml");
  WriteText(
      file,
      "format: planbench-experiment/1\nname: x\nseeds: 6\nscenes: [{generate: {seed: 1, "
      "num_boxes: 0, num_circles: 0}, name: empty}]\nmethods:\n  - {method: test-straight}\n");
  const std::string out = dir.File("s1");
  const auto r = Planbench({"run", file, "--shard", "1/3", "--out", out, "--no-report"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Lines(ReadText(out + "/records.jsonl")).size(), 2u);
  EXPECT_NE(ReadText(out + "/shard.json").find("\"shards\":3"), std::string::npos);
  const auto again = Planbench({"run", file, "--shard", "1/3", "--out", out, "--resume"});
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("0 run now, 2 already recorded"), std::string::npos) << again.out;
  const auto other = Planbench({"run", file, "--shard", "2/3", "--out", out, "--resume"});
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("holds shard 1/3"), std::string::npos) << other.err;
  const auto whole = Planbench({"run", file, "--out", out, "--resume"});
  EXPECT_EQ(whole.status, 2) << "resuming a shard as the whole experiment mixes shares";
  const auto flag = Planbench({"run", file, "--shard", "3/3", "--out", dir.File("s3")});
  EXPECT_EQ(flag.status, 2);
  EXPECT_NE(flag.err.find("K/N"), std::string::npos) << flag.err;
}

}  // namespace
}  // namespace planbench::bench
