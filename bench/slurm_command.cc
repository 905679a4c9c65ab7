// `planbench slurm EXPERIMENT --out DIR --shards N [--partition P] [--time T] [--submit]`
// (CONTRACTS.md): an sbatch array with one `planbench run --shard` task per shard, and a merge
// job that waits for the array (afterok). Slurm schedules; planbench only writes its scripts.
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "bench/commands.h"
#include "bench/experiment.h"
#include "bench/shard.h"
#include "method/errors.h"

namespace planbench::bench {
namespace {

using method::ConfigError;

struct SlurmArgs {
  std::string experiment, out, partition, time, binary;
  int shards = 0;
  bool submit = false;
  bool allow_missing = false;
};

std::string Absolute(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  char cwd[PATH_MAX];
  if (!::getcwd(cwd, sizeof cwd)) throw method::SystemError("getcwd failed");
  return std::string(cwd) + "/" + path;
}

/// A word for a shell script: single-quoted, a quote inside written '\''.
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The running binary, so that the jobs run the planbench that wrote them.
std::string SelfPath() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw method::SystemError("cannot read /proc/self/exe");
  return std::string(buf, static_cast<size_t>(n));
}

void WriteScript(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw method::SystemError(path + ": cannot write the file");
  out.close();
  ::chmod(path.c_str(), 0755);
}

/// Runs a command and returns its stdout (the job id of `sbatch --parsable`), trimmed.
std::string Capture(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw method::SystemError("cannot run " + command);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  if (status != 0 || out.empty()) {
    throw method::SystemError(command + " failed (exit status " + std::to_string(status) +
                              "): is Slurm installed and its controller up?");
  }
  // `--parsable` prints "ID" or "ID;CLUSTER".
  return out.substr(0, out.find(';'));
}

std::string Header(const SlurmArgs& a, const std::string& name, const std::string& log) {
  std::ostringstream s;
  s << "#!/bin/bash\n";
  s << "#SBATCH --job-name=" << name << "\n";
  s << "#SBATCH --output=" << log << "\n";
  // One task, one core: the runner does one run at a time (--jobs 1) so timings stay honest.
  s << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  if (!a.partition.empty()) s << "#SBATCH --partition=" << a.partition << "\n";
  if (!a.time.empty()) s << "#SBATCH --time=" << a.time << "\n";
  return s.str();
}

void Slurm(const SlurmArgs& a) {
  if (a.shards < 1 || a.shards > 10000)
    throw ConfigError("--shards", 0, "must be in [1, 10000], not " + std::to_string(a.shards));
  ExperimentLoadOptions load;
  load.allow_missing_methods = a.allow_missing;
  const Experiment x = LoadExperiment(a.experiment, load);  // refuses a bad file here, not in a job
  RefuseShardedTraining(x, a.shards);
  const std::string out = Absolute(a.out);
  const std::string exp = Absolute(a.experiment);
  const std::string binary = a.binary.empty() ? SelfPath() : Absolute(a.binary);
  const std::string slurm_dir = out + "/slurm";
  for (const std::string& d : {out, slurm_dir}) {
    if (::mkdir(d.c_str(), 0777) != 0 && errno != EEXIST)
      throw ConfigError(d, 0, "cannot create the directory");
  }
  const std::string n = std::to_string(a.shards);
  const std::string missing = a.allow_missing ? " --allow-missing" : "";
  std::ostringstream shards;
  shards << Header(a, "planbench-" + x.name, slurm_dir + "/shard-%a.out");
  shards << "#SBATCH --array=0-" << a.shards - 1 << "\n";
  shards << "# Shard K of " << n << " of " << exp << " (" << x.runs.size()
         << " runs in all): planbench run --shard, --resume so that a requeued task finishes "
            "its share instead of refusing its own records.\n";
  shards << "set -euo pipefail\n";
  shards << "exec " << Quote(binary) << " run " << Quote(exp) << missing
         << " --shard \"$SLURM_ARRAY_TASK_ID/" << n << "\" --out " << Quote(out)
         << "/shard-\"$SLURM_ARRAY_TASK_ID\" --resume --no-report --progress lines\n";
  std::ostringstream merge;
  merge << Header(a, "planbench-" + x.name + "-merge", slurm_dir + "/merge.out");
  merge << "# Runs after every shard ended well (sbatch --dependency=afterok:ARRAY_ID).\n";
  merge << "set -euo pipefail\n";
  merge << "exec " << Quote(binary) << " merge";
  for (int k = 0; k < a.shards; ++k) merge << " " << Quote(out + "/shard-" + std::to_string(k));
  merge << " --out " << Quote(out) << "\n";
  const std::string shards_path = slurm_dir + "/shards.sbatch";
  const std::string merge_path = slurm_dir + "/merge.sbatch";
  WriteScript(shards_path, shards.str());
  WriteScript(merge_path, merge.str());
  std::cout << "planbench slurm: " << x.name << ": " << x.runs.size() << " runs in " << n
            << " shards\n  " << shards_path << "\n  " << merge_path << "\n";
  if (!a.submit) {
    std::cout << "submit with:\n  A=$(sbatch --parsable " << shards_path
              << ")\n  sbatch --dependency=afterok:$A " << merge_path << "\n";
    return;
  }
  const std::string array = Capture("sbatch --parsable " + Quote(shards_path));
  const std::string dep =
      Capture("sbatch --parsable --dependency=afterok:" + array + " " + Quote(merge_path));
  std::cout << "array job " << array << "\nmerge job " << dep << "\n";
}

}  // namespace

void AddSlurmCommand(CLI::App* app) {
  auto args = std::make_shared<SlurmArgs>();
  auto* cmd = app->add_subcommand(
      "slurm",
      "write (and with --submit, submit) an sbatch array of `planbench run --shard` tasks, one a "
      "shard, and a merge job that depends on it (afterok); the merged report lands in DIR. Exit "
      "0, 2 bad input, 3 when sbatch fails");
  cmd->add_option("experiment", args->experiment, "experiment file (planbench-experiment/1)")
      ->required();
  cmd->add_option("--out,-o", args->out,
                  "output directory, on a file system every node sees: DIR/shard-K per shard, "
                  "the merged records and report in DIR")
      ->required();
  cmd->add_option("--shards", args->shards, "number of shards (array tasks)")->required();
  cmd->add_option("--partition", args->partition, "Slurm partition (sbatch --partition)");
  cmd->add_option("--time", args->time,
                  "wall-time limit of each job (sbatch --time, e.g. 2:00:00)");
  cmd->add_option("--binary", args->binary,
                  "planbench binary the jobs run (default: this one; it must be reachable "
                  "from every node)");
  cmd->add_flag("--allow-missing", args->allow_missing,
                "skip configurations whose method is not in this build");
  cmd->add_flag("--submit", args->submit, "submit both jobs and print their ids");
  cmd->callback([args] {
    try {
      Slurm(*args);
      SetExitCode(0);
    } catch (...) {
      SetExitCode(ReportException("slurm"));
    }
  });
}

}  // namespace planbench::bench
