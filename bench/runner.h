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
///
/// The runner only runs: the report is written after it, from the records, by its caller
/// (GenerateReport in bench/report.h). Its parts: the child processes (bench/run_child.h) and
/// their pool (bench/run_pool.h), the progress line (bench/progress.h), the shares of `--shard`
/// (bench/shard.h) and the run directory's files (bench/record_file.h).

#include <string>

#include "bench/experiment.h"
#include "bench/progress.h"

namespace planbench::bench {

/// Options of one `planbench run`.
struct RunnerOptions {
  std::string out_dir;
  int jobs = 1;  ///< runs at a time; more than 1 distorts timings (runs share cores and caches)
  bool resume = false;
  double grace_s = 1.0;         ///< fixed part of the margin past the time limit
  double grace_fraction = 0.2;  ///< part of the margin proportional to the time limit
  ProgressStyle progress = ProgressStyle::kAuto;  ///< kAuto: a bar on a terminal, lines otherwise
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

/// Runs what is not yet recorded: the trainings of `train_scenes:` first, then the runs. Writes
/// DIR/experiment.json, DIR/records.jsonl, DIR/runs.log (and DIR/shard.json for a shard), not the
/// report. Throws method::ConfigError for bad options, an unusable DIR, or records already in
/// DIR without `resume`; method::SystemError when fork, pipe, poll or a write fails (the
/// children still running are killed and reaped, the signal handlers restored).
RunnerSummary RunExperiment(const Experiment& experiment, const RunnerOptions& options);

/// Whether this build runs under AddressSanitizer: the memory limit then counts from the
/// address space ASan reserved at startup, and a run past it ends in ASan's out-of-memory report.
bool BuiltWithAddressSanitizer();

}  // namespace planbench::bench
