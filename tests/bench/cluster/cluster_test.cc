// The cluster test (ctest label `cluster`): `planbench slurm --submit` on a real Slurm, the
// single-node cluster of scripts/slurm-local. A 3-shard array of experiments/ci.yaml and its
// merge must give every planned (label, scene, seed) exactly once, and for the deterministic
// methods the very paths of a single-machine run. Without a cluster that answers it is skipped,
// saying why: a skip is never a pass.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "support/run_command.h"

namespace planbench {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using testing::RunCommand;
using Key = std::tuple<std::string, std::string, uint64_t>;

const std::string kRoot = PLANBENCH_SOURCE_DIR;
const std::string kBinary = PLANBENCH_BINARY;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<json> Records(const std::string& dir) {
  std::vector<json> out;
  std::ifstream in(dir + "/records.jsonl");
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(json::parse(line));
  return out;
}

TEST(Cluster, AThreeShardSlurmArrayOfTheCiExperimentEqualsASingleMachineRun) {
  auto status = RunCommand(kRoot + "/scripts/slurm-local status");
  while (!status.output.empty() && status.output.back() == '\n') status.output.pop_back();
  if (status.exit_code != 0) {
    GTEST_SKIP() << "no Slurm cluster answers (" << status.output
                 << "): start the single-node one with `scripts/slurm-local up` (as root), then "
                    "`ctest --test-dir build -L cluster`";
  }
  char tmpl[] = "/tmp/planbench-cluster-XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  // The jobs inherit this environment (sbatch --export=ALL): no figures or database, which the
  // check does not read.
  ::setenv("PLANBENCH_FIGURES_SCRIPT", "/nonexistent/figures.py", 1);
  ::setenv("PLANBENCH_OMPL_STATISTICS", "/nonexistent/ompl_benchmark_statistics", 1);
  const std::string exp = kRoot + "/experiments/ci.yaml";

  auto t0 = Clock::now();
  const auto single = RunCommand(kBinary + " run " + exp + " --out " + dir +
                                 "/single --jobs 2 --no-report --progress quiet");
  ASSERT_EQ(single.exit_code, 0) << single.output;
  std::cout << "single machine (2 at a time): " << Since(t0) << " s\n";

  t0 = Clock::now();
  const auto submit =
      RunCommand(kBinary + " slurm " + exp + " --out " + dir + "/cluster --shards 3 --submit");
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(submit.output, m, std::regex("array job ([0-9]+)\\s+merge job ([0-9]+)")))
      << submit.output;
  const std::string array = m[1], merge = m[2];
  const auto give_up = Clock::now() + std::chrono::minutes(20);
  while (Clock::now() < give_up) {
    const auto q = RunCommand("squeue -h -j " + array + "," + merge);
    if (q.exit_code == 0 && q.output.find_first_not_of(" \n") == std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  // No accounting on the single node: the finished job's state is in scontrol (MinJobAge).
  const auto state = RunCommand("scontrol show job " + merge);
  EXPECT_NE(state.output.find("JobState=COMPLETED"), std::string::npos)
      << state.output << "\nshard logs in " << dir << "/cluster/slurm";
  std::cout << "slurm array of 3 shards and merge: " << Since(t0) << " s\n";

  std::ifstream info_file(dir + "/cluster/experiment.json");
  ASSERT_TRUE(info_file) << "the merge wrote nothing";
  const json info = json::parse(info_file);
  std::set<std::string> deterministic;  // grid search and learners: no time in their answer
  for (const auto& c : info["configs"]) {
    const std::string family = c["family"];
    if (family == "grid" || family == "learner") deterministic.insert(c["label"]);
  }
  std::map<Key, int> count;
  for (const auto& r : info["runs"])
    count[{r[0].get<std::string>(), r[1].get<std::string>(), r[2].get<uint64_t>()}] = 0;
  std::map<Key, json> merged;
  for (const auto& r : Records(dir + "/cluster")) {
    const Key k{r["label"].get<std::string>(), r["scene"].get<std::string>(),
                r["seed"].get<uint64_t>()};
    ASSERT_TRUE(count.count(k)) << "unplanned run " << r["label"] << " " << r["seed"];
    ++count[k];
    merged[k] = r;
  }
  for (const auto& [k, n] : count)
    EXPECT_EQ(n, 1) << std::get<0>(k) << " on " << std::get<1>(k) << " seed " << std::get<2>(k);

  int compared = 0, timed = 0;
  for (const auto& r : Records(dir + "/single")) {
    const Key k{r["label"].get<std::string>(), r["scene"].get<std::string>(),
                r["seed"].get<uint64_t>()};
    if (!deterministic.count(std::get<0>(k)) || !merged.count(k)) continue;
    const json& c = merged[k];
    // A learner stopped by its time limit trained for as long as the machine allowed.
    if (r["status"] == "timeout" || c["status"] == "timeout") {
      ++timed;
      continue;
    }
    EXPECT_EQ(r["status"], c["status"]) << std::get<0>(k) << " on " << std::get<1>(k);
    EXPECT_EQ(r["path"], c["path"])
        << std::get<0>(k) << " on " << std::get<1>(k) << " seed " << std::get<2>(k);
    ++compared;
  }
  std::cout << compared << " deterministic runs compared path for path, " << timed
            << " left out (stopped by their time limit)\n";
  EXPECT_GE(compared, 30) << "astar and theta-star alone have 30 runs";
  if (!HasFailure()) RunCommand("rm -rf '" + dir + "'");
}

}  // namespace
}  // namespace planbench
