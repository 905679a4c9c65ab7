#include "bench/report.h"

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench/record_file.h"
#include "method/errors.h"
#include "results/ompl_log.h"
#include "results/report.h"
#include "results/tools.h"

namespace planbench::bench {
namespace {

using method::ConfigError;

/// What the OMPL logs say of this machine and the time they were written.
results::OmplLogOptions MachineLogOptions() {
  results::OmplLogOptions log_options;
  char host[256] = "localhost";
  ::gethostname(host, sizeof host - 1);
  log_options.hostname = host;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  log_options.date = date;
  std::ifstream cpu("/proc/cpuinfo");
  std::string l;
  while (std::getline(cpu, l)) {
    if (l.rfind("model name", 0) == 0) {
      log_options.cpu_info = l + "\n";
      break;
    }
  }
  return log_options;
}

}  // namespace

ReportSummary GenerateReport(const std::string& dir, const results::ExperimentInfo& info,
                             double wall_s) {
  ReportSummary summary;
  const std::string records_path = dir + "/records.jsonl";
  std::string warning;
  std::vector<results::Run> all;
  int line = 0;
  for (const auto& r : ReadRecordFile(records_path, false, &warning)) {
    ++line;
    try {
      all.push_back(results::RunFromJson(r));
    } catch (const std::exception& e) {
      throw ConfigError(records_path, line, e.what());
    }
  }
  const auto runs = results::SelectRuns(info, all);
  summary.records = static_cast<int>(runs.size());

  std::vector<std::string> logs;
  try {
    logs = results::WriteOmplLogs(dir, info, runs, MachineLogOptions());
  } catch (const std::exception& e) {
    throw ConfigError(dir + "/ompl", 0, e.what());
  }
  const auto db = results::BuildDatabase(dir, logs);
  summary.notes.push_back(db.message);

  results::ReportOptions options;
  options.wall_time_s = wall_s;
  options.trainings = results::SelectTrainings(info, all);
  try {
    // Twice: the figures read the tables' CSV files, and the report shows the figures.
    results::WriteReport(dir, info, runs, options);
    const auto figures = results::DrawFigures(dir);
    summary.notes.push_back(figures.message);
    options.figures = figures.files;
    options.notes = summary.notes;
    results::WriteReport(dir, info, runs, options);
  } catch (const std::exception& e) {
    throw ConfigError(dir + "/report.md", 0, e.what());
  }
  if (!warning.empty()) summary.notes.push_back(warning);
  return summary;
}

}  // namespace planbench::bench
