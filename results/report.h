#pragma once
/// The experiment report: DIR/report.md and the same tables as DIR/*.csv (CONTRACTS.md,
/// "Experiment output"). Per scene and configuration, every metric's mean, sd, median, 95%
/// bootstrap interval and value count; the paper's Table 1 and Table 2 beside ours; the Figures
/// 8-9 comparisons of the learners; sampling planners against learners on each scene; and a
/// verdict on each directional claim of the paper, with Mann-Whitney U tests and Cliff's delta.

#include <string>
#include <vector>

#include "results/experiment_info.h"
#include "results/run.h"
#include "results/stats.h"

namespace planbench::results {

/// What the report says beyond the records: the artefacts the runner made.
struct ReportOptions {
  StatsOptions stats;
  double alpha = 0.05;               ///< significance level of the verdicts
  std::vector<std::string> figures;  ///< figure files, relative to DIR
  std::vector<std::string> notes;    ///< lines for the "Files" section (database, figures, ...)
  double wall_time_s = -1.0;         ///< time the experiment took (negative: unknown)
  /// The training runs' records (train_scenes), apart from the query runs (SelectTrainings).
  std::vector<Run> trainings;

  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// A verdict on one test or claim. A claim that could not be tested is never "does not hold":
/// too few runs say nothing either way.
enum class Verdict { kHolds, kOppositeDirection, kNoSignificantDifference, kNotTestable };
/// "holds", "opposite direction", "no significant difference", "not testable".
const char* ToString(Verdict v);

/// Whether a metric is a timing (its key ends in "_s"): timings are judged on the ratio of
/// medians, since a few slow runs on a loaded machine dominate a mean of milliseconds.
bool IsTiming(const std::string& metric);

/// The evaluation of one paper::Test on our runs.
struct TestResult {
  std::string base, other, metric, scene;
  Verdict verdict = Verdict::kNotTestable;
  std::string why;                  ///< missing labels, reversed direction, not significant, ...
  std::vector<std::string> absent;  ///< "label (why)" for each label without runs here
  int n_base = 0, n_other = 0;
  RelativeChange change;  ///< of the means, printed for every metric
  /// The effect the verdict is judged on: for a timing the ratio of medians (no change: 1),
  /// else the relative change of the means (no change: 0). The verdict holds only when its
  /// interval excludes no change on the claimed side.
  Effect effect;
  bool ratio = false;  ///< effect is a ratio of medians
  MannWhitney test;
};

/// Evaluates one test on the runs of `scene` (n_base, n_other: runs with a value).
TestResult EvaluateTest(const std::string& base, const std::string& other,
                        const std::string& metric, int expected_sign, const std::string& scene,
                        const std::vector<Run>& runs, const ExperimentInfo& info,
                        const ReportOptions& options);

/// The runs of the report: those of the experiment's planned runs, first record per run.
std::vector<Run> SelectRuns(const ExperimentInfo& info, const std::vector<Run>& records);

/// The training runs of the report: those of the experiment's planned trainings, first record
/// per training.
std::vector<Run> SelectTrainings(const ExperimentInfo& info, const std::vector<Run>& records);

/// Writes DIR/report.md and DIR/summary.csv, statuses.csv, table1.csv, table2.csv,
/// table1_hrl.csv, table2_hrl.csv, learners.csv, families.csv, claims.csv. Throws
/// std::runtime_error when a file cannot be written.
void WriteReport(const std::string& dir, const ExperimentInfo& info, const std::vector<Run>& runs,
                 const ReportOptions& options);

/// The scene the Table 1 rows (M1..M6) ran on: P1 when they ran there, else the first scene
/// with an M row; "" when no M row ran.
std::string Table1Scene(const ExperimentInfo& info);
/// The scene of hrl-ddpg's Table 1 rows (hrl-M1..hrl-M6), chosen as Table1Scene chooses.
std::string HrlTable1Scene(const ExperimentInfo& info);
/// The scene of the learner comparison: P1 when a paper learner ran there, else the first one
/// with a paper learner; "" when none ran.
std::string LearnerScene(const ExperimentInfo& info);

}  // namespace planbench::results
