#pragma once
/// Equal-budget curves: sampling and learning on one time axis. For every configuration on a
/// scene, the success rate and the median best path length against wall-clock time, on a
/// logarithmic grid from 1 ms to the experiment's largest time limit, read from the records:
/// anytime planners from their progress samples, one-shot planners at their planning time,
/// learners from their learning curve (the greedy rollout's path after each episode). The
/// question it answers: which gives a better path for the same time?

#include <optional>
#include <string>
#include <vector>

#include "results/experiment_info.h"
#include "results/run.h"

namespace planbench::results {

/// How the curves are sampled and read off.
struct BudgetCurveOptions {
  double start_s = 1e-3;           ///< first time of the grid
  int points_per_decade = 10;      ///< grid density (the budget itself is always the last point)
  double success_target = 0.95;    ///< "reaches": at least this success rate ...
  double length_tolerance = 0.05;  ///< ... and a median path within this fraction of the best
};

/// One time of a configuration's curve.
struct BudgetPoint {
  double time_s = 0.0;
  int runs = 0;
  int with_path = 0;          ///< runs that hold a path to the goal at this time
  double success_rate = 0.0;  ///< with_path / runs
  /// Median path length over all runs, a run without a path counting as infinitely long: NaN
  /// until more than half the runs hold a path (a median of the lucky few would flatter).
  double median_length = 0.0;
};

/// One configuration's curve on one scene.
struct BudgetCurve {
  std::string scene, label, method, family;
  std::vector<BudgetPoint> points;
};

/// The length of the best path that `run` holds at `t` seconds after its query, or none.
/// Anytime planners (with progress samples): the best cost of the last sample at or before t;
/// learners (with a learning curve): the greedy length of the last episode at or before t; from
/// the planning time on, every method's returned path (planners: when solved; learners: when
/// it is valid and reaches the goal, converged or not).
std::optional<double> BestLengthAt(const Run& run, double t);

/// The grid: start_s, then points_per_decade a decade, up to and including budget_s.
std::vector<double> BudgetTimes(double budget_s, const BudgetCurveOptions& options);

/// The curves of every configuration with runs, scene by scene in the experiment's order; each
/// on the grid of the experiment's largest time limit, cut at its own limit (its last point).
std::vector<BudgetCurve> BudgetCurves(const ExperimentInfo& info, const std::vector<Run>& runs,
                                      const BudgetCurveOptions& options);

/// Per scene and family, the earliest time a configuration of it reaches the success target
/// with a median path within the tolerance of the scene's best (the shortest median that any
/// configuration holds at its time limit).
struct FamilyReadOff {
  std::string scene, family;
  std::string label;  ///< the configuration that gets there first ("" never)
  std::optional<double> earliest_s;
  double median_length = 0.0;      ///< its median then (NaN when never)
  double best_length = 0.0;        ///< the scene's best median (NaN when none)
  double success_at_budget = 0.0;  ///< the family's best success rate at its time limit
  double median_at_budget = 0.0;   ///< the family's shortest median there (NaN when none)
};

/// Reads the earliest times off the curves.
std::vector<FamilyReadOff> ReadOffFamilies(const std::vector<BudgetCurve>& curves,
                                           const BudgetCurveOptions& options);

/// Writes DIR/budget_curves.csv (every point) and DIR/budget_readoff.csv, and returns the
/// report's section (Markdown) with the read-off table per scene, and the figures
/// `figures/budget_SCENE.png` of `figures` (paths relative to DIR) linked where they exist.
/// Throws std::runtime_error when a file cannot be written.
std::string WriteBudgetSection(const std::string& dir, const ExperimentInfo& info,
                               const std::vector<Run>& runs,
                               const std::vector<std::string>& figures,
                               const BudgetCurveOptions& options = {});

}  // namespace planbench::results
