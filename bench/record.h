#pragma once
/// The run record of CONTRACTS.md: one JSON object per run, metrics computed from the path.

#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/closed_loop_options.h"
#include "geometry/problem.h"
#include "method/method.h"

namespace planbench::bench {

/// What identifies a run.
struct RunSpec {
  std::string method;
  std::string label;  ///< the experiment's name for this configuration (default: method)
  std::string scene;
  uint64_t seed = 0;
  method::Budget budget;
  std::map<std::string, std::string> params;
  /// No budget gave a time limit: budget.time_limit_s is the method's default (DefaultTimeLimit).
  bool time_limit_default = false;
  /// How a run on a scene with moving obstacles is driven (unused on a static scene).
  ClosedLoopOptions closed_loop;
};

/// Builds the record. The path is checked here, independently of the method: `solved` is true
/// only for an exact status whose path starts at the start, ends in the goal region and is
/// collision-free; the checks are recorded as `path_valid` and `reaches_goal`.
nlohmann::json MakeRecord(const RunSpec& spec, const method::MethodResult& result,
                          const geometry::Problem& problem);

struct ClosedLoopOutcome;

/// Adds the closed-loop fields of CONTRACTS.md to a run's record: trajectory [[x, y, theta, t]],
/// time_to_goal_s, collision ({obstacle, t} or null), min_separation, danger_time_s,
/// decision_time_s {mean, max}, decision_overruns, and spl (success weighted by `optimum`, the
/// static optimum's length, over the driven length; null without an optimum).
void AddClosedLoopFields(const ClosedLoopOutcome& outcome, const std::optional<double>& optimum,
                         bool solved, nlohmann::json* record);

/// A record for a run that produced no result (crash, killed by a limit).
nlohmann::json MakeFailureRecord(const RunSpec& spec, method::Status status, double wall_s,
                                 const std::string& note);

/// The record of a training run (an experiment's `train_scenes:`): the run record's keys that
/// identify it (`scene` is the train set's name), with `"kind": "training"`, `solved` false (it
/// answers no query), `train_s`, `episodes`, `learning_curve`, `extra`, `train_scenes` (their
/// names) and `policy_file` (null when nothing was saved). Readers of query records skip it.
nlohmann::json MakeTrainingRecord(const RunSpec& spec, const method::TrainingResult& result,
                                  const std::vector<std::string>& train_scenes,
                                  const std::string& policy_file);

/// A training record for a training that returned nothing (crash, killed by a limit).
nlohmann::json MakeTrainingFailureRecord(const RunSpec& spec, method::Status status, double wall_s,
                                         const std::vector<std::string>& train_scenes,
                                         const std::string& note);

/// Whether a record is a training run's (`"kind": "training"`), not a query's.
bool IsTrainingRecord(const nlohmann::json& record);

}  // namespace planbench::bench
