#pragma once
/// `planbench run --shard K/N` (CONTRACTS.md): which runs of an experiment each of N independent
/// runs does, and the DIR/shard.json that keeps a shard's directory to its share.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "bench/experiment.h"

namespace planbench::bench {

/// The expected seconds of one run of a configuration, for balancing shards: an anytime planner
/// or a learner may spend its whole time limit; a one-shot planner mostly returns early (a
/// tenth of it), and every run pays the child process's start (10 ms).
double ExpectedRunCost(const MethodEntry& method);

/// The runs of shard `shard` of `shards` (indices into x.runs, in file order): the runs sorted by
/// expected cost, longest first (file order among equals), each given to the shard with the least
/// expected cost so far (the lowest index among equals), after Graham's LPT rule. Deterministic:
/// the same experiment and N give every shard the same share on any machine, so N independent
/// `--shard K/N` runs cover each run exactly once.
std::vector<size_t> ShardRuns(const Experiment& x, int shard, int shards);

/// Parses "K/N" (0 <= K < N); throws method::ConfigError naming the text.
std::pair<int, int> ParseShard(const std::string& text);

/// Refuses (method::ConfigError at the experiment's `train_scenes:`) sharding an experiment
/// that trains: the runs on its test scenes need the policies saved in the same directory.
void RefuseShardedTraining(const Experiment& experiment, int shards);

/// A shard's directory says which shard it holds (DIR/shard.json): resuming it as another shard,
/// or as the whole experiment, would mix shares. Throws method::ConfigError when `out_dir`
/// holds another share (or a malformed shard.json); a directory without one passes.
void CheckShardFile(const std::string& out_dir, int shard, int shards);

/// Writes DIR/shard.json for shard `shard` of `shards` (nothing when not sharded).
void WriteShardFile(const std::string& out_dir, int shard, int shards);

}  // namespace planbench::bench
