#pragma once
/// The outputs that `planbench run`, `planbench merge` and `planbench report` write from a run
/// directory's records once its runs are done (CONTRACTS.md): the report, its tables, the OMPL
/// logs and database, and the figures. The runner only runs; its caller writes these after it.

#include <string>
#include <vector>

#include "results/experiment_info.h"

namespace planbench::bench {

/// What GenerateReport made.
struct ReportSummary {
  int records = 0;                 ///< records of the experiment's runs
  std::vector<std::string> notes;  ///< one line per artefact (database, figures)
};

/// Writes DIR/report.md, DIR/*.csv, DIR/ompl/*.log, DIR/results.db (when OMPL's tool is there)
/// and DIR/figures/ (when Python and matplotlib are there) from DIR/records.jsonl and the
/// experiment. `wall_s` < 0 when unknown. Throws method::ConfigError on unreadable records.
ReportSummary GenerateReport(const std::string& dir, const results::ExperimentInfo& info,
                             double wall_s);

}  // namespace planbench::bench
