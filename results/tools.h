#pragma once
/// The external programs the report uses: OMPL's ompl_benchmark_statistics (Debian ompl-demos)
/// for the Planner Arena database, and Python with matplotlib for the figures. Both are optional
/// at run time: when one is missing the report says so instead of failing the experiment.

#include <string>
#include <vector>

namespace planbench::results {

/// What running an external step came to.
struct ToolOutcome {
  bool available = false;          ///< the program was found
  bool ok = false;                 ///< it ran and exited with status 0
  std::string message;             ///< one line for the report
  std::vector<std::string> files;  ///< what it wrote, relative to DIR
};

/// Full path of an executable on PATH (or the path itself when it contains '/' and is
/// executable); "" when not found.
std::string FindProgram(const std::string& name);

/// Runs argv (no shell), stdout and stderr appended to `log_file`; returns the exit status,
/// 128 + signal when killed, or -1 when it could not be started.
int RunProgram(const std::vector<std::string>& argv, const std::string& log_file);

/// Builds DIR/results.db from the logs with ompl_benchmark_statistics (found on PATH, or
/// the PLANBENCH_OMPL_STATISTICS environment variable), replacing an older database.
ToolOutcome BuildDatabase(const std::string& dir, const std::vector<std::string>& logs);

/// Draws DIR/figures/*.png with results/figures.py (PLANBENCH_FIGURES_SCRIPT overrides the
/// path) run by /usr/bin/python3 (PLANBENCH_PYTHON overrides it) from DIR/experiment.json and
/// DIR/records.jsonl.
ToolOutcome DrawFigures(const std::string& dir);

/// The figure script: $PLANBENCH_FIGURES_SCRIPT, else PREFIX/share/planbench/figures.py beside
/// an installed binary (PREFIX/bin), else the source tree's results/figures.py.
std::string FiguresScript();

}  // namespace planbench::results
