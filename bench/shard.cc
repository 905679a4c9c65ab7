#include "bench/shard.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench/record_file.h"
#include "method/errors.h"

namespace planbench::bench {

using method::ConfigError;
using nlohmann::json;

double ExpectedRunCost(const MethodEntry& method) {
  const double limit = method.budget.time_limit_s;
  const bool whole = method.capabilities.anytime || method.capabilities.learns;
  return 0.01 + (whole ? limit : 0.1 * limit);
}

std::vector<size_t> ShardRuns(const Experiment& x, int shard, int shards) {
  std::vector<size_t> order(x.runs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<double> cost(x.runs.size());
  for (size_t i = 0; i < cost.size(); ++i) cost[i] = ExpectedRunCost(x.methods[x.runs[i].method]);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return cost[a] > cost[b]; });
  std::vector<double> load(static_cast<size_t>(std::max(1, shards)), 0.0);
  std::vector<size_t> mine;
  for (size_t i : order) {
    const size_t k = static_cast<size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[k] += cost[i];
    if (static_cast<int>(k) == shard) mine.push_back(i);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

std::pair<int, int> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() < 7 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash != std::string::npos) {
    const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
    if (digits(k) && digits(n)) {
      const int kk = std::stoi(k), nn = std::stoi(n);
      if (nn >= 1 && kk < nn) return {kk, nn};
    }
  }
  throw ConfigError(
      "--shard", 0,
      "must be K/N with 0 <= K < N (K counts from 0, as SLURM_ARRAY_TASK_ID), not '" + text + "'");
}

void RefuseShardedTraining(const Experiment& x, int shards) {
  if (shards <= 1 || x.trainings.empty()) return;
  const std::string& where = x.train_sets.front().where;
  const auto colon = where.rfind(':');
  throw ConfigError(where.substr(0, colon), std::stoi(where.substr(colon + 1)),
                    "train_scenes cannot be sharded (--shard, planbench slurm): a run on a test "
                    "scene needs the policy its training saved in the same --out; run this "
                    "experiment without shards");
}

void CheckShardFile(const std::string& out_dir, int shard, int shards) {
  const std::string path = out_dir + "/shard.json";
  std::ifstream in(path);
  if (!in) return;
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw ConfigError(path, 0, std::string("malformed: ") + e.what());
  }
  const int k = j.value("shard", -1), n = j.value("shards", -1);
  if (k != shard || n != shards) {
    throw ConfigError(path, 0,
                      "this directory holds shard " + std::to_string(k) + "/" + std::to_string(n) +
                          ", not " + std::to_string(shard) + "/" + std::to_string(shards) +
                          ": give each shard its own --out");
  }
}

void WriteShardFile(const std::string& out_dir, int shard, int shards) {
  if (shards <= 1) return;
  WriteFile(out_dir + "/shard.json", json{{"shard", shard}, {"shards", shards}}.dump() + "\n");
}

}  // namespace planbench::bench
