// `planbench run EXPERIMENT.yaml --out DIR` and `planbench report DIR` (CONTRACTS.md).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <tuple>

#include "bench/commands.h"
#include "bench/experiment.h"
#include "bench/record_file.h"
#include "bench/report.h"
#include "bench/runner.h"
#include "bench/shard.h"
#include "method/errors.h"

namespace planbench::bench {
namespace {

struct RunArgs {
  std::string experiment;
  RunnerOptions runner;
  bool allow_missing = false;
  std::string progress = "auto";
  bool no_report = false;
  std::string shard;
};

}  // namespace

void AddRunCommand(CLI::App* app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app->add_subcommand(
      "run",
      "run an experiment: every run isolated in a child process with its time and memory limits; "
      "records appended to DIR/records.jsonl as each run ends; then the report (report.md, *.csv), "
      "OMPL logs (ompl/*.log, results.db) and figures. Exit 0 done, 2 bad input, 3 a failure of "
      "the "
      "machine (fork, pipe, disk), 130 interrupted");
  cmd->add_option("experiment", args->experiment, "experiment file (planbench-experiment/1)")
      ->required();
  cmd->add_option("--out,-o", args->runner.out_dir, "output directory")->required();
  cmd->add_option("--jobs,-j", args->runner.jobs,
                  "runs at a time (default 1). Parallel runs share cores, caches and memory "
                  "bandwidth and so distort timings: keep 1 for numbers you report");
  cmd->add_flag(
      "--resume", args->runner.resume,
      "skip the runs already in DIR/records.jsonl (key: label, scene, seed) and finish the rest");
  cmd->add_flag("--allow-missing", args->allow_missing,
                "skip configurations whose method is not in this build instead of refusing the "
                "file; the report lists them and the claims that need them");
  cmd->add_option(
      "--grace", args->runner.grace_s,
      "seconds past time_limit_s x 1.2 before a run is killed as a timeout (default 1)");
  cmd->add_option("--progress", args->progress,
                  "auto (a bar on a terminal, lines otherwise), bar, lines or quiet")
      ->check(CLI::IsMember({"auto", "bar", "lines", "quiet"}));
  cmd->add_option("--shard", args->shard,
                  "K/N: run only share K (0 <= K < N) of the experiment's runs, balanced by "
                  "expected cost; each shard needs its own --out, `planbench merge` joins them");
  cmd->add_flag("--no-report", args->no_report,
                "only run; `planbench report DIR` writes the report later");
  cmd->callback([args] {
    try {
      ExperimentLoadOptions load;
      load.allow_missing_methods = args->allow_missing;
      const Experiment x = LoadExperiment(args->experiment, load);
      for (const auto& m : x.missing) {
        std::cerr << "planbench run: " << m.where << ": skipping " << m.label << ": method '"
                  << m.method << "' is not in this build\n";
      }
      RunnerOptions options = args->runner;
      options.progress = args->progress == "bar"     ? ProgressStyle::kBar
                         : args->progress == "lines" ? ProgressStyle::kLines
                         : args->progress == "quiet" ? ProgressStyle::kQuiet
                                                     : ProgressStyle::kAuto;
      if (!args->shard.empty()) std::tie(options.shard, options.shards) = ParseShard(args->shard);
      const RunnerSummary s = RunExperiment(x, options);
      // The runner only runs; the report is made from what it recorded, as `planbench report`
      // makes it, with the wall time that only this run knows.
      if (!s.interrupted && !args->no_report)
        GenerateReport(options.out_dir, MakeExperimentInfo(x), s.wall_s);
      std::cout << "planbench run: " << x.name << ": " << s.planned << " runs, " << s.ran
                << " run now, " << s.skipped << " already recorded, " << s.failures
                << " crashed or timed out, " << s.wall_s << " s\n";
      if (s.interrupted) {
        std::cout << "planbench run: interrupted; the finished runs are in " << options.out_dir
                  << "/records.jsonl: --resume finishes the experiment\n";
        SetExitCode(130);
        return;
      }
      if (!args->no_report)
        std::cout << "planbench run: report in " << options.out_dir << "/report.md\n";
      SetExitCode(0);
    } catch (...) {
      SetExitCode(ReportException("run"));
    }
  });
}

void AddReportCommand(CLI::App* app) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = app->add_subcommand(
      "report",
      "rewrite the report, OMPL logs, database and figures of a `planbench run` output directory");
  cmd->add_option("dir", *dir, "the --out directory of planbench run")->required();
  cmd->callback([dir] {
    try {
      const auto info = ReadExperimentInfo(*dir);
      const ReportSummary s = GenerateReport(*dir, info, -1.0);
      std::cout << "planbench report: " << s.records << " records; report in " << *dir
                << "/report.md\n";
      for (const auto& n : s.notes) std::cout << "  " << n << "\n";
      SetExitCode(0);
    } catch (...) {
      SetExitCode(ReportException("report"));
    }
  });
}

}  // namespace planbench::bench
