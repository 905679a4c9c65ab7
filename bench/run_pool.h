#pragma once
/// The parent side of `planbench run`: the pool of child processes, one a run (or a training),
/// `jobs` at a time, each killed at its deadline and recorded the moment it ends
/// (bench/runner.h says what the limits and records are).

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "bench/experiment.h"
#include "bench/progress.h"
#include "bench/runner.h"
#include "geometry/problem.h"

struct rusage;

namespace planbench::bench {

/// Installs the runner's SIGINT/SIGTERM handler and puts the old ones back when it goes, on
/// every way out (an exception included). Clears InterruptRequested().
class SignalGuard {
 public:
  SignalGuard();
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_int_ = {}, old_term_ = {};
};

/// Whether SIGINT or SIGTERM came since the last SignalGuard was installed.
bool InterruptRequested();

/// How the progress names a configuration's trainings.
std::string TrainingLabel(const MethodEntry& m);

/// "" when a training record says it saved a policy that is there to load; else why not.
std::string TrainingOutcome(const nlohmann::json& record);

/// A run in flight: a query run (index into x.runs) or a training (index into x.trainings).
struct Child {
  pid_t pid = -1;
  size_t run = 0;
  bool training = false;
  int record_fd = -1, output_fd = -1;
  std::string record, output;
  std::chrono::steady_clock::time_point start, deadline;
  bool timed_out = false;
};

/// The runs of one `planbench run` in flight: launching children, waiting for their output,
/// exits and deadlines, and recording each as it ends. Whatever way it is left (an interrupt,
/// an exception), the destructor kills and reaps the children still running.
class RunPool {
 public:
  /// Every reference must outlive the pool. `trained` (training index -> "" saved, or why not)
  /// says which runs can load their policy, and receives the trainings run here. Records go to
  /// `records_fd` (named `records_path` in errors), children's output to `log_fd` (-1: nowhere).
  RunPool(const Experiment& x, const RunnerOptions& options,
          const std::vector<geometry::Problem>& problems,
          const std::vector<std::vector<geometry::Problem>>& train_problems,
          std::map<size_t, std::string>& trained, int records_fd, int log_fd,
          const std::string& records_path, Progress& progress, RunnerSummary& summary);
  ~RunPool();
  RunPool(const RunPool&) = delete;
  RunPool& operator=(const RunPool&) = delete;

  /// Runs `todo` (indices into x.runs, or into x.trainings), `options.jobs` at a time, until
  /// done or interrupted (then summary.interrupted). Throws method::SystemError when fork,
  /// pipe, poll or a write fails.
  void RunAll(const std::vector<size_t>& todo, bool training);

 private:
  std::string Untrained(size_t index) const;
  void RecordUntrained(size_t index);
  void Append(const nlohmann::json& record);
  void Launch(size_t index, bool training);
  void WaitForEvents();
  void CollectFinished();
  void Record(const Child& c, int status, const struct rusage& usage);
  void KillAll();

  const Experiment& x_;
  const RunnerOptions& options_;
  const std::vector<geometry::Problem>& problems_;
  const std::vector<std::vector<geometry::Problem>>& train_problems_;
  std::map<size_t, std::string>& trained_;  ///< training index -> "" saved, or why not
  const int records_fd_, log_fd_;
  const std::string& records_path_;
  Progress& progress_;
  RunnerSummary& summary_;
  const pid_t parent_;
  std::vector<Child> active_;
};

}  // namespace planbench::bench
