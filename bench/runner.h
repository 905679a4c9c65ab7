#pragma once
/// The experiment runner behind `planbench run` (CONTRACTS.md): every run in its own child
/// process with its limits enforced, as OMPL's Benchmark does with maxTime and maxMem. Wall
/// time: the child is killed (SIGKILL) after time_limit_s x (1 + grace_fraction) + grace_s and
/// recorded as `timeout`. Memory: the child's address space is limited to memory_limit_mb
/// (RLIMIT_AS), so an allocation beyond it fails and the run is recorded as `crash`. A child that
/// dies of a signal, exits without a record or throws is recorded as `crash` with what it said;
/// the experiment goes on. Each record is appended to DIR/records.jsonl and flushed the moment
/// its run ends, so a killed experiment loses nothing that had finished, and `resume` skips the
/// runs recorded there (key: label, scene, seed).

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bench/experiment.h"

namespace planbench::bench {

/// How the runner reports progress.
enum class ProgressStyle { kAuto, kBar, kLines, kQuiet };

/// Options of one `planbench run`.
struct RunnerOptions {
  std::string out_dir;
  int jobs = 1;  ///< runs at a time; more than 1 distorts timings (runs share cores and caches)
  bool resume = false;
  double grace_s = 1.0;         ///< fixed part of the margin past the time limit
  double grace_fraction = 0.2;  ///< part of the margin proportional to the time limit
  ProgressStyle progress = ProgressStyle::kAuto;  ///< kAuto: a bar on a terminal, lines otherwise
  bool report = true;  ///< write the report, OMPL logs, database and figures at the end
  /// `--shard K/N`: run only share K (0-based, as Slurm's SLURM_ARRAY_TASK_ID) of N (ShardRuns).
  int shard = 0;
  int shards = 1;

  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// What a call to RunExperiment did.
struct RunnerSummary {
  int planned = 0;   ///< runs of the experiment
  int skipped = 0;   ///< already in records.jsonl (resume)
  int ran = 0;       ///< run now
  int failures = 0;  ///< of those, crash or timeout
  double wall_s = 0.0;
  bool interrupted = false;  ///< stopped by SIGINT or SIGTERM; the finished runs are recorded
};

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

/// Parses "K/N" (0 <= K < N); throws geometry::ConfigError naming the text.
std::pair<int, int> ParseShard(const std::string& text);

/// Refuses (geometry::ConfigError at the experiment's `train_scenes:`) sharding an experiment
/// that trains: the runs on its test scenes need the policies saved in the same directory.
void RefuseShardedTraining(const Experiment& experiment, int shards);

/// Runs what is not yet recorded (the trainings of `train_scenes:` first, then the runs), then
/// (options.report) writes the report. Throws geometry::ConfigError for bad options, an unusable
/// DIR, or records already in DIR without `resume`; geometry::SystemError when fork, pipe, poll or
/// a write fails (the children still running are killed and reaped, the signal handlers restored).
RunnerSummary RunExperiment(const Experiment& experiment, const RunnerOptions& options);

/// Whether this build runs under AddressSanitizer: the memory limit then counts from the
/// address space ASan reserved at startup, and a run past it ends in ASan's out-of-memory report.
bool BuiltWithAddressSanitizer();

/// What GenerateReport made.
struct ReportSummary {
  int records = 0;                 ///< records of the experiment's runs
  std::vector<std::string> notes;  ///< one line per artefact (database, figures)
};

/// Writes DIR/report.md, DIR/*.csv, DIR/ompl/*.log, DIR/results.db (when OMPL's tool is there)
/// and DIR/figures/ (when Python and matplotlib are there) from DIR/records.jsonl and the
/// experiment. `wall_s` < 0 when unknown. Throws geometry::ConfigError on unreadable records.
ReportSummary GenerateReport(const std::string& dir, const results::ExperimentInfo& info,
                             double wall_s);

/// Reads DIR/experiment.json, written by the runner. Throws geometry::ConfigError.
results::ExperimentInfo ReadExperimentInfo(const std::string& dir);

/// Reads every record of a records.jsonl file, in file order. A final line without its newline
/// (a write cut short by a kill) is dropped, and with `repair` cut from the file; any other
/// malformed line is a geometry::ConfigError naming the line.
std::vector<nlohmann::json> ReadRecordFile(const std::string& path, bool repair,
                                           std::string* warning);

}  // namespace planbench::bench
