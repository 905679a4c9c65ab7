#pragma once
/// What every section of the report reads and writes (results/report/sections.h): the
/// experiment, its runs by scene and label, the options, report.md's text and the CSV that two
/// sections share; and the questions about runs and configurations that several sections ask.

#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "results/experiment_info.h"
#include "results/report.h"
#include "results/report_format.h"
#include "results/run.h"

namespace planbench::results::report {

/// Some runs of one scene and label.
using Group = std::vector<const Run*>;

/// Runs by (scene, label).
class Index {
 public:
  explicit Index(const std::vector<Run>& runs);
  /// The runs of `label` on `scene`; empty when there are none.
  const Group& Find(const std::string& scene, const std::string& label) const;

 private:
  std::map<std::pair<std::string, std::string>, Group> groups_;
};

/// The report being written: each section appends to `md` and writes its own CSVs beside it.
struct ReportContext {
  /// Creates DIR/claims.csv, which the Figures 8-9 statements and the claims both fill.
  ReportContext(const std::string& dir, const ExperimentInfo& info, const std::vector<Run>& runs,
                const ReportOptions& options);

  const std::string& dir;
  const ExperimentInfo& info;
  const std::vector<Run>& runs;
  const ReportOptions& options;
  const Index index;
  Csv claims_csv;         ///< the Figures 8-9 statements and the directional claims share it
  std::ostringstream md;  ///< report.md so far
};

/// Each run's value of `key` (nullopt where it has none).
std::vector<std::optional<double>> Values(const Group& group, const std::string& key);
/// The values of `key` of the runs that have one.
std::vector<double> Present(const Group& group, const std::string& key);
/// The values of `key` of the solved runs that have one.
std::vector<double> SolvedValues(const Group& g, const std::string& key);
/// How many runs solved.
int Successes(const Group& group);
/// Whether a query run collided: its returned path collides, or the method says that its
/// rollout does (ddpg's note "... rollout collides"; extra `rollout_collided` > 0). The
/// generalisation and amortised sections both count these beside success: a fast answer that
/// collides is not a win.
bool Collided(const Run& r);

/// Labels of the experiment that have planned runs on a scene, in configuration order.
std::vector<const ConfigInfo*> ConfigsOn(const ExperimentInfo& info, const std::string& scene);
/// How many runs of `label` the experiment planned on `scene`.
int Planned(const ExperimentInfo& info, const std::string& scene, const std::string& label);
/// "method key=value ... [smooth]": what a configuration runs.
std::string Settings(const ConfigInfo& c);
/// Why a label has no runs: missing from this build or not asked for.
std::string Absence(const ExperimentInfo& info, const std::string& label);
/// "solved/runs", with the planned count when runs are missing and why none solved.
std::string SolvedCell(const ExperimentInfo& info, const Group& g, const std::string& scene,
                       const std::string& label);
/// The scene's goal as a lattice point "(i, j)".
std::string LatticePoint(const geometry::SceneSpec& s);
/// Whether the configuration `label` is hrl-ddpg with its scripted low level (the ablation).
bool ScriptedLowLevel(const ExperimentInfo& info, const std::string& label);

/// Whether the figure `file` (relative to DIR) was drawn.
bool HasFigure(const ReportOptions& options, const std::string& file);
/// The training records of a label.
std::vector<const Run*> TrainingsOf(const ReportOptions& options, const std::string& label);

}  // namespace planbench::results::report
