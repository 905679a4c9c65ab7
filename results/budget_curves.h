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

/// One time (or, on an equal-work curve, one count of collision checks) of a configuration's
/// curve.
struct BudgetPoint {
  double time_s = 0.0;  ///< the time; on an equal-work curve 0, and `checks` holds the axis
  double checks = 0.0;  ///< on an equal-work curve: collision checks since the query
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
  bool work = false;  ///< against collision checks (WorkCurves), not time
};

/// The length of the best path that `run` holds at `t` seconds after its query, or none.
/// Anytime planners (with progress samples): the best cost of the last sample at or before t;
/// learners (with a learning curve): the greedy length of the last episode at or before t; from
/// the planning time on, every method's returned path (planners: when solved; learners: when
/// it is valid and reaches the goal, converged or not).
std::optional<double> BestLengthAt(const Run& run, double t);

/// The length of the best path that `run` holds once it has made `checks` collision checks
/// since its query (geometry/check_count.h): BestLengthAt on the axis of work, from the
/// checks counted at each progress sample and each episode; from the run's total
/// (Run::collision_checks) on, its returned path. None also for a run whose record has no
/// counts (written before they were counted).
std::optional<double> BestLengthAtWork(const Run& run, double checks);

/// The equal-work curves: BudgetCurves against collision checks instead of time, on a grid of
/// points_per_decade a decade from 10 checks to the most that any run made; each ends at the
/// most that one of its own runs made (its returned paths hold from there on). Configurations
/// with a run that has no counts are left out.
std::vector<BudgetCurve> WorkCurves(const ExperimentInfo& info, const std::vector<Run>& runs,
                                    const BudgetCurveOptions& options);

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

/// Reads the earliest times off the curves (off equal-work curves: the fewest checks, in
/// earliest_s).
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

/// Writes DIR/budget_work_curves.csv (WorkCurves' points) and returns the report's equal-work
/// section with its read-off table per scene and the figures `figures/budget_work_SCENE.png`
/// linked where they exist; "" (and a CSV with its header only) when no run counted its checks.
/// Throws std::runtime_error when the file cannot be written.
std::string WriteWorkSection(const std::string& dir, const ExperimentInfo& info,
                             const std::vector<Run>& runs, const std::vector<std::string>& figures,
                             const BudgetCurveOptions& options = {});

}  // namespace planbench::results
