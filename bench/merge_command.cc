// `planbench merge DIR... --out DIR` (CONTRACTS.md): the shards of one experiment, joined into
// one run directory and its report.
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/commands.h"
#include "bench/record_file.h"
#include "bench/report.h"
#include "method/errors.h"
#include "results/experiment_info.h"

namespace planbench::bench {
namespace {

using method::ConfigError;
using nlohmann::json;

/// A hash of a resolved experiment (DIR/experiment.json without the file's path): 16 hex digits,
/// equal for the shards of one experiment on any machine.
std::string ExperimentHash(const json& experiment) {
  json j = experiment;
  // Where the file was read from is no part of what it resolved to: shards started from two
  // checkouts of one repository still merge.
  if (j.is_object()) j.erase("file");
  uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bits: the same on every machine and build
  for (const unsigned char c : j.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

using Key = std::tuple<std::string, std::string, uint64_t>;

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool allow_partial = false;
  bool no_report = false;
};

std::string KeyText(const Key& k) {
  return "(" + std::get<0>(k) + ", " + std::get<1>(k) + ", seed " + std::to_string(std::get<2>(k)) +
         ")";
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// DIR/experiment.json, parsed; ConfigError when it is not there.
json ReadExperimentJson(const std::string& dir) {
  const std::string path = dir + "/experiment.json";
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "cannot open file (is this the --out of a planbench run?)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw ConfigError(path, 0, std::string("malformed: ") + e.what());
  }
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw method::SystemError(path + ": cannot write the file");
}

/// The scenes of a resolved experiment without what each file said of itself (`source`: a
/// built-in name, or the path it was read from): the same scenes, wherever they were read.
json SceneGeometry(const json& experiment) {
  json scenes = experiment.value("scenes", json::array());
  for (auto& s : scenes) {
    if (s.is_object()) s.erase("source");
  }
  return scenes;
}

/// Where the directories hold different experiments: joins them into one when they ran on the
/// same scenes and share no label (an outside agent's planbench.evaluate beside a `planbench
/// run`), so that one report compares them; `reference` and `info` become the joined
/// experiment. Returns false when every directory is a shard of one experiment; throws the
/// "another experiment" ConfigError when they cannot be joined.
bool CombineExperiments(const std::vector<std::string>& dirs, json* reference,
                        results::ExperimentInfo* info) {
  std::set<std::string> hashes{ExperimentHash(*reference)};
  std::set<std::string> labels;
  for (const auto& c : info->configs) labels.insert(c.label);
  bool combined = false;
  for (const auto& dir : dirs) {
    const json other = ReadExperimentJson(dir);
    const std::string hash = ExperimentHash(other);
    if (!hashes.insert(hash).second) continue;
    auto refuse = [&](const std::string& why) {
      return ConfigError(dir + "/experiment.json", 0,
                         "a shard of another experiment: its resolved experiment hashes to " +
                             hash + ", that of " + dirs.front() + " to " +
                             ExperimentHash(ReadExperimentJson(dirs.front())) + ", and " + why +
                             " (shards must come from the same experiment file, scenes and "
                             "methods; different experiments join only on the same scenes "
                             "with no label in common)");
    };
    if (SceneGeometry(other) != SceneGeometry(*reference)) {
      throw refuse("its scenes differ");
    }
    const results::ExperimentInfo more = ReadExperimentInfo(dir);
    for (const auto& c : more.configs) {
      if (!labels.insert(c.label).second) throw refuse("both have label '" + c.label + "'");
    }
    info->name += "+" + more.name;
    info->configs.insert(info->configs.end(), more.configs.begin(), more.configs.end());
    info->missing.insert(info->missing.end(), more.missing.begin(), more.missing.end());
    info->runs.insert(info->runs.end(), more.runs.begin(), more.runs.end());
    info->train_sets.insert(info->train_sets.end(), more.train_sets.begin(), more.train_sets.end());
    info->trainings.insert(info->trainings.end(), more.trainings.begin(), more.trainings.end());
    combined = true;
  }
  if (combined) *reference = results::ToJson(*info);
  return combined;
}

/// Joins the shards into `args.out`; returns the number of records merged.
int Merge(const MergeArgs& args) {
  if (args.dirs.empty())
    throw ConfigError("planbench merge", 0, "name at least one shard directory");
  for (const auto& d : args.dirs) {
    if (d == args.out) throw ConfigError(d, 0, "--out must not be one of the shards it merges");
  }
  json reference = ReadExperimentJson(args.dirs.front());
  const std::string reference_hash = ExperimentHash(reference);
  results::ExperimentInfo info = ReadExperimentInfo(args.dirs.front());
  const bool combined = CombineExperiments(args.dirs, &reference, &info);
  std::set<Key> planned;
  for (const auto& r : info.runs) planned.insert({r.label, r.scene, r.seed});

  std::map<Key, std::string> where;  // each run's shard
  std::map<Key, json> records;
  std::string logs;
  for (const auto& dir : args.dirs) {
    const std::string hash = ExperimentHash(ReadExperimentJson(dir));
    if (!combined && hash != reference_hash) {
      throw ConfigError(dir + "/experiment.json", 0,
                        "a shard of another experiment: its resolved experiment hashes to " + hash +
                            ", that of " + args.dirs.front() + " to " + reference_hash +
                            " (shards must come from the same experiment file, scenes and "
                            "methods)");
    }
    std::string warning;
    const auto rows = ReadRecordFile(dir + "/records.jsonl", false, &warning);
    if (!warning.empty()) std::cerr << "planbench merge: " << warning << "\n";
    for (const auto& r : rows) {
      const Key k{r.at("label").get<std::string>(), r.at("scene").get<std::string>(),
                  r.at("seed").get<uint64_t>()};
      if (!planned.count(k)) {
        throw ConfigError(dir + "/records.jsonl", 0,
                          "holds " + KeyText(k) + ", which the experiment does not plan");
      }
      const auto [it, fresh] = where.emplace(k, dir);
      if (!fresh) {
        throw ConfigError(
            dir + "/records.jsonl", 0,
            KeyText(k) + " is recorded " +
                (it->second == dir ? "twice in this shard" : "here and in " + it->second) +
                ": overlapping shards (each run must come from exactly one)");
      }
      records.emplace(k, r);
    }
    const std::string log = ReadAll(dir + "/runs.log");
    if (!log.empty()) logs += "==== shard " + dir + "\n" + log;
  }

  std::vector<Key> missing;
  for (const auto& r : info.runs) {
    const Key k{r.label, r.scene, r.seed};
    if (!records.count(k)) missing.push_back(k);
  }
  if (!missing.empty() && !args.allow_partial) {
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 5; ++i)
      list += (i ? ", " : "") + KeyText(missing[i]);
    if (missing.size() > 5) list += ", ...";
    throw ConfigError("planbench merge", 0,
                      std::to_string(missing.size()) + " of " + std::to_string(info.runs.size()) +
                          " planned runs are in no shard: " + list +
                          " (a shard still running or lost? --allow-partial merges what is there "
                          "and the report lists what is missing)");
  }

  struct stat st;
  const std::string records_path = args.out + "/records.jsonl";
  if (::stat(records_path.c_str(), &st) == 0 && st.st_size > 0) {
    throw ConfigError(records_path, 0, "already holds records: merge into an empty --out");
  }
  if (::mkdir(args.out.c_str(), 0777) != 0 && errno != EEXIST)
    throw ConfigError(args.out, 0, "cannot create the directory");
  WriteText(args.out + "/experiment.json", reference.dump(1) + "\n");
  // In the experiment's planned order, so that a merge reads like a single-machine run.
  std::string text;
  for (const auto& r : info.runs) {
    const auto it = records.find({r.label, r.scene, r.seed});
    if (it != records.end()) text += it->second.dump() + "\n";
  }
  WriteText(records_path, text);
  if (!logs.empty()) WriteText(args.out + "/runs.log", logs);
  for (const auto& k : missing) std::cerr << "planbench merge: missing " << KeyText(k) << "\n";
  if (!args.no_report) GenerateReport(args.out, info, -1.0);
  return static_cast<int>(records.size());
}

}  // namespace

void AddMergeCommand(CLI::App* app) {
  auto args = std::make_shared<MergeArgs>();
  auto* cmd = app->add_subcommand(
      "merge",
      "merge the --out directories of `planbench run --shard` into one run directory and write "
      "its report; directories of different experiments on the same scenes with no label in "
      "common (planbench run, Python's planbench.evaluate) join into one. Exit 0 merged, 2 "
      "when the shards are of different experiments that cannot join, overlap, or miss runs "
      "(without --allow-partial)");
  cmd->add_option("dirs", args->dirs, "shard directories")->required();
  cmd->add_option("--out,-o", args->out, "output directory")->required();
  cmd->add_flag("--allow-partial", args->allow_partial,
                "merge even when planned runs are in no shard; the report lists them");
  cmd->add_flag("--no-report", args->no_report, "only merge the records");
  cmd->callback([args] {
    try {
      const int n = Merge(*args);
      std::cout << "planbench merge: " << n << " records from " << args->dirs.size()
                << " shards into " << args->out << "/records.jsonl"
                << (args->no_report ? "" : "; report in " + args->out + "/report.md") << "\n";
      SetExitCode(0);
    } catch (...) {
      SetExitCode(ReportException("merge"));
    }
  });
}

}  // namespace planbench::bench
