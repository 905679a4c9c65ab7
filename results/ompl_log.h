#pragma once
/// OMPL benchmark logs (the format of ompl::tools::Benchmark::saveResultsToStream, read by
/// OMPL's ompl_benchmark_statistics into a Planner Arena database), one log per scene, every
/// configuration of the experiment a "planner", learners included: their extra metrics are typed
/// run properties and their learning curves, like anytime planners' best cost over time, are
/// progress properties. See shared/formats/ompl-benchmark-log.md.

#include <string>
#include <vector>

#include "results/experiment_info.h"
#include "results/run.h"

namespace planbench::results {

/// What the log header says about the machine and the experiment.
struct OmplLogOptions {
  std::string version = "0.1.0";  ///< planbench's version ("planbench version X" line)
  std::string hostname = "localhost";
  std::string date = "unknown";  ///< "Starting at" date
  std::string cpu_info;          ///< optional multi-line block
};

/// The log of one scene.
std::string OmplLog(const ExperimentInfo& info, const std::string& scene,
                    const std::vector<Run>& runs, const OmplLogOptions& options);

/// Writes DIR/ompl/<scene>.log for every scene (creating DIR/ompl) and returns their paths.
/// Throws std::runtime_error when a file cannot be written.
std::vector<std::string> WriteOmplLogs(const std::string& dir, const ExperimentInfo& info,
                                       const std::vector<Run>& runs, const OmplLogOptions& options);

/// A scene or label made safe for a file name (letters, digits, '-', '_', '.'; others '_').
std::string SafeFileName(const std::string& name);

}  // namespace planbench::results
