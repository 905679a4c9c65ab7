// Issue 22: on a budget of iterations, a planner's record does not depend on the machine's load.
// The CI experiment's planners (P1-P3, two seeds) run twice through `planbench run`, once on a
// quiet machine and once beside two threads that keep every core busy; paths and metrics must
// be the same. PRM* is left out: its roadmap grows on a thread of its own, so where it stops
// depends on the scheduler whatever the budget (README, "Budgets and determinism").
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Planbench;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

using Key = std::tuple<std::string, std::string, uint64_t>;

// What a run computed, by (scene, label, seed): everything but the timings.
std::map<Key, nlohmann::json> Computed(const std::string& dir) {
  std::map<Key, nlohmann::json> out;
  std::istringstream in(ReadText(dir + "/records.jsonl"));
  std::string line;
  while (std::getline(in, line)) {
    const auto r = nlohmann::json::parse(line);
    nlohmann::json kept;
    for (const char* key : {"status", "solved", "path", "path_length", "path_steps",
                            "total_corner_rad", "min_clearance", "stopped_by"}) {
      if (r.contains(key)) kept[key] = r[key];
    }
    out[{r["scene"], r["label"], r["seed"]}] = kept;
  }
  return out;
}

TEST(WorkBudget, APlannersPathsAreTheSameOnAQuietAndOnALoadedMachine) {
  TempDir dir;
  const std::string file = dir.File("work.yaml");
  WriteText(file,
            "format: planbench-experiment/1\nname: work\nseeds: 2\n"
            "budget: {time_limit_s: 60, iterations: 1500}\nscenes: [P1, P2, P3]\nmethods:\n"
            "  - {method: astar}\n  - {method: theta-star}\n  - {method: rrt}\n"
            "  - {method: rrt-star}\n  - {method: informed-rrt-star}\n  - {method: bit-star}\n"
            "  - {method: sst}\n");
  ASSERT_EQ(Planbench({"run", file, "--out", dir.File("quiet"), "--no-report"}).status, 0);
  std::atomic<bool> stop{false};
  std::vector<std::thread> load;
  for (unsigned i = 0; i < std::max(2u, std::thread::hardware_concurrency()); ++i) {
    load.emplace_back([&stop] {
      volatile double x = 1.0;
      while (!stop.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
    });
  }
  const int loaded_status =
      Planbench({"run", file, "--out", dir.File("loaded"), "--no-report", "--jobs", "2"}).status;
  stop = true;
  for (auto& t : load) t.join();
  ASSERT_EQ(loaded_status, 0);
  const auto quiet = Computed(dir.File("quiet")), loaded = Computed(dir.File("loaded"));
  ASSERT_EQ(quiet.size(), 42u);
  ASSERT_EQ(loaded.size(), quiet.size());
  int stopped_by_work = 0;
  for (const auto& [key, q] : quiet) {
    const auto& l = loaded.at(key);
    EXPECT_EQ(q, l) << std::get<1>(key) << " on " << std::get<0>(key) << " seed "
                    << std::get<2>(key) << ": " << nlohmann::json::diff(q, l).dump();
    stopped_by_work += q.value("stopped_by", "") == "iterations";
  }
  // The anytime planners ran their 1500 iterations, not the clock (3 planners x 3 scenes x 2).
  EXPECT_GE(stopped_by_work, 18);
}

}  // namespace
}  // namespace planbench::bench
