#include "bench/runner.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "bench/record.h"
#include "bench/record_file.h"
#include "bench/run_pool.h"
#include "bench/shard.h"
#include "method/errors.h"
#include "method/stopwatch.h"
#include "results/experiment_info.h"

namespace planbench::bench {
namespace {

using method::Clock;
using method::ConfigError;
using nlohmann::json;

/// A file descriptor closed when it goes.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

/// The runs of the experiment (of its shard) that records.jsonl does not hold yet (all without
/// `resume`); `existing` receives the records that are there.
std::vector<size_t> RunsToDo(const Experiment& x, const RunnerOptions& options,
                             const std::string& records_path, RunnerSummary* summary,
                             std::vector<json>* existing_out) {
  struct stat st;
  if (!options.resume && ::stat(records_path.c_str(), &st) == 0 && st.st_size > 0) {
    throw ConfigError(records_path, 0,
                      "holds the records of an earlier run: pass --resume to finish that "
                      "experiment, or choose an empty --out");
  }
  std::string warning;
  const auto existing = ReadRecordFile(records_path, options.resume, &warning);
  if (!warning.empty()) std::cerr << "planbench run: " << warning << "\n";
  std::set<RecordKey> done;
  for (const auto& r : existing) {
    if (!IsTrainingRecord(r)) done.insert(KeyOf(r));
  }
  *existing_out = existing;
  std::vector<size_t> todo;
  for (size_t i : ShardRuns(x, options.shard, options.shards)) {
    const auto& r = x.runs[i];
    if (done.count({x.methods[r.method].label, x.scenes[r.scene].scene.name, r.seed})) {
      ++summary->skipped;
    } else {
      todo.push_back(i);
    }
  }
  return todo;
}

/// The trainings that `existing` does not hold; `trained` receives the outcome of those it does
/// (resume never retrains a seed whose training is recorded). A recorded policy whose file is
/// gone is refused rather than silently retrained.
std::vector<size_t> TrainingsToDo(const Experiment& x, const std::vector<json>& existing,
                                  const std::string& records_path,
                                  std::map<size_t, std::string>* trained, RunnerSummary* summary) {
  std::map<RecordKey, std::pair<const json*, int>> recorded;
  int line = 0;
  for (const auto& r : existing) {
    ++line;
    if (IsTrainingRecord(r)) recorded.emplace(KeyOf(r), std::make_pair(&r, line));
  }
  std::vector<size_t> todo;
  for (size_t i = 0; i < x.trainings.size(); ++i) {
    const PlannedTraining& t = x.trainings[i];
    const MethodEntry& m = x.methods[t.method];
    const auto it = recorded.find({m.label, x.train_sets[m.train_set].name, t.seed});
    if (it == recorded.end()) {
      todo.push_back(i);
      continue;
    }
    ++summary->skipped;
    const json& r = *it->second.first;
    const std::string outcome = TrainingOutcome(r);
    if (r.contains("policy_file") && r["policy_file"].is_string() && !outcome.empty()) {
      throw ConfigError(records_path, it->second.second,
                        "the training of " + m.label + " seed " + std::to_string(t.seed) +
                            " is recorded, but " + outcome.substr(4) +
                            ": restore it, or delete that record to train again");
    }
    (*trained)[i] = outcome;
  }
  return todo;
}

/// One collision world per scene, built once in the runner and shared with every child by fork.
std::vector<geometry::Problem> MakeProblems(const std::vector<SceneEntry>& scenes) {
  std::vector<geometry::Problem> problems;
  for (const auto& s : scenes) problems.push_back(s.scene.MakeProblem(s.scene.BuildWorld()));
  return problems;
}

}  // namespace

std::string RunnerOptions::Validate() const {
  if (out_dir.empty()) return "--out must name a directory";
  if (jobs < 1 || jobs > 256) return "--jobs must be in [1, 256]";
  if (!(grace_s >= 0.0) || !std::isfinite(grace_s)) return "grace_s must be >= 0";
  if (grace_s > method::kMaxTimeLimitS) {
    return "--grace must be at most 1e6 s (about 11.6 days; the clock cannot represent much "
           "longer deadlines)";
  }
  if (!(grace_fraction >= 0.0) || !std::isfinite(grace_fraction) || grace_fraction > 100.0)
    return "grace_fraction must be in [0, 100]";
  if (shards < 1 || shards > 100000) return "--shard K/N needs N in [1, 100000]";
  if (shard < 0 || shard >= shards) return "--shard K/N needs 0 <= K < N";
  return "";
}

bool BuiltWithAddressSanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

RunnerSummary RunExperiment(const Experiment& x, const RunnerOptions& options) {
  const std::string bad = options.Validate();
  if (!bad.empty()) throw ConfigError("planbench run", 0, bad);
  RefuseShardedTraining(x, options.shards);
  MakeDirectory(options.out_dir);
  const std::string records_path = options.out_dir + "/records.jsonl";
  RunnerSummary summary;
  CheckShardFile(options.out_dir, options.shard, options.shards);
  std::vector<json> existing;
  const std::vector<size_t> todo = RunsToDo(x, options, records_path, &summary, &existing);
  std::map<size_t, std::string> trained;
  const std::vector<size_t> train_todo =
      TrainingsToDo(x, existing, records_path, &trained, &summary);
  existing.clear();
  summary.planned = static_cast<int>(todo.size() + train_todo.size()) + summary.skipped;
  for (size_t i : train_todo)
    MakeDirectory(options.out_dir + "/policies/" + x.methods[x.trainings[i].method].label);
  WriteShardFile(options.out_dir, options.shard, options.shards);
  WriteFile(options.out_dir + "/experiment.json",
            results::ToJson(MakeExperimentInfo(x)).dump(1) + "\n");

  const std::vector<geometry::Problem> problems = MakeProblems(x.scenes);
  std::vector<std::vector<geometry::Problem>> train_problems;
  for (const auto& set : x.train_sets) train_problems.push_back(MakeProblems(set.scenes));

  const Fd records_fd(
      ::open(records_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));
  if (records_fd.get() < 0)
    throw ConfigError(records_path, 0, std::string("cannot open: ") + std::strerror(errno));
  const Fd log_fd(::open((options.out_dir + "/runs.log").c_str(),
                         O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));

  Progress progress(options.progress, static_cast<int>(todo.size() + train_todo.size()),
                    options.jobs);
  {
    std::vector<std::string> labels;
    for (size_t i : train_todo) labels.push_back(TrainingLabel(x.methods[x.trainings[i].method]));
    for (size_t i : todo) labels.push_back(x.methods[x.runs[i].method].label);
    progress.Start(labels);
  }
  const auto t0 = Clock::now();
  {
    const SignalGuard signals;
    RunPool pool(x, options, problems, train_problems, trained, records_fd.get(), log_fd.get(),
                 records_path, progress, summary);
    // Every training first: the runs on the test scenes load what they saved.
    pool.RunAll(train_todo, /*training=*/true);
    if (!InterruptRequested()) pool.RunAll(todo, /*training=*/false);
  }
  progress.End();
  summary.wall_s = method::SecondsSince(t0);
  return summary;
}

}  // namespace planbench::bench
