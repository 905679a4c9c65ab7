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

/// What the record of a closed-loop run adds (CONTRACTS.md: a run on a scene with moving
/// obstacles): the driven trajectory with its times and how the drive went.
struct ClosedLoop {
  struct Sample {
    double x = 0, y = 0, theta = 0, t = 0;
  };
  std::vector<Sample> trajectory;         ///< every control step
  std::optional<double> time_to_goal_s;   ///< simulated; null when the goal was not reached
  std::string collision_obstacle;         ///< "moving 2", "static 4", "bounds"; "" for none
  std::optional<double> collision_t;      ///< when it touched
  std::optional<double> min_separation;   ///< least distance to a moving obstacle's edge
  double danger_time_s = 0.0;             ///< simulated time within safety_distance of one
  std::optional<double> decision_mean_s;  ///< wall time a method took to choose a control
  std::optional<double> decision_max_s;
  std::optional<double> decisions, decision_overruns;  ///< overruns: decisions over control_dt
  std::optional<double> spl;  ///< success weighted by the static optimum over the driven length

  /// Whether the robot touched a moving obstacle ("moving N").
  bool HitMover() const { return collision_obstacle.rfind("moving", 0) == 0; }
  /// Whether it touched a static obstacle or left the bounds.
  bool HitStatic() const { return !collision_obstacle.empty() && !HitMover(); }
};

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
  /// Present for a run driven in closed loop (its record has a `trajectory`).
  std::optional<ClosedLoop> closed_loop;

  /// The value of a metric, or nullopt when the record has none.
  std::optional<double> Value(const std::string& key) const;
};

/// Reads a run record; throws std::runtime_error naming the bad field.
Run RunFromJson(const nlohmann::json& record);

}  // namespace planbench::results
