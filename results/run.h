#pragma once
/// Run records read back for the report (CONTRACTS.md, "Run record"), and the catalogue of the
/// metrics every table prints.

#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "method/method.h"

namespace planbench::results {

/// One metric of the run record, as the report names it.
struct MetricInfo {
  const char* key;    ///< key in the run record ("path_length")
  const char* title;  ///< column title ("path length")
  const char* unit;   ///< unit for the column title ("world units"; "" for counts)
  bool higher_is_better;
};

/// Every metric the report summarises, in column order.
const std::vector<MetricInfo>& Metrics();
/// The catalogue entry of a record key; throws std::out_of_range for an unknown key.
const MetricInfo& Metric(const std::string& key);

/// One run as the report sees it.
struct Run {
  std::string method, label, scene, status, note;
  /// "" for a query run; "training" for a training run (`train_scenes:`), whose scene is the
  /// train set's name and which has train_s and episodes instead of a path.
  std::string kind;
  std::optional<double> train_s;
  std::optional<double> episodes;
  std::optional<double> max_episodes;  ///< the budget's training episodes (every record has it)
  long iterations = 0;                 ///< the budget of work (Budget::iterations; 0: none)
  std::string stopped_by;              ///< which budget ended it: "iterations", "time_limit" or ""
  /// Collision checks the run's Solve made (geometry/check_count.h); none in records written
  /// before they were counted.
  std::optional<double> collision_checks;
  uint64_t seed = 0;
  bool solved = false;
  std::optional<bool> path_valid;  ///< null when the run returned no path
  bool reaches_goal = false;
  geometry::Path path;
  std::map<std::string, std::optional<double>> metrics;  ///< by MetricInfo::key; null = missing
  std::map<std::string, std::string> params;
  std::map<std::string, double> extra;  ///< method-specific numbers (finite ones)
  std::vector<method::ProgressSample> progress;
  std::vector<method::EpisodeSample> learning_curve;

  /// A closed-loop run's (a scene with moving obstacles; CONTRACTS.md): the driven trajectory
  /// [x, y, theta, t] and what was measured along it. Empty or none on a static scene.
  struct TrajectoryPoint {
    geometry::Pose2 pose;
    double t = 0.0;
  };
  std::vector<TrajectoryPoint> trajectory;
  bool closed_loop = false;  ///< the record has a trajectory
  std::optional<double> time_to_goal_s, min_separation, danger_time_s, spl;
  std::optional<double> decision_time_mean_s, decision_time_max_s, decision_overruns;
  std::string collision_obstacle;  ///< "moving 2", "static 4", "bounds"; "" when none
  std::optional<double> collision_t;

  /// The value of a metric, or nullopt when the record has none.
  std::optional<double> Value(const std::string& key) const;
};

/// Reads a run record; throws std::runtime_error naming the bad field.
Run RunFromJson(const nlohmann::json& record);

}  // namespace planbench::results
