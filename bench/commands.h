#pragma once
/// The planbench sub-commands.

#include <string>

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace planbench::bench {

/// Adds every sub-command to the application; the chosen one runs from its parse callback.
void RegisterCommands(CLI::App* app);

/// `planbench list [--params]`: every method and built-in scene (bench/list_command.cc).
void AddListCommand(CLI::App* app);
/// `planbench check SCENE`: a scene's one-line summary (bench/check_command.cc).
void AddCheckCommand(CLI::App* app);
/// `planbench plan SCENE --method M`: one run of one method (bench/plan_command.cc).
void AddPlanCommand(CLI::App* app);
/// `planbench run EXPERIMENT.yaml --out DIR` (bench/run_command.cc).
void AddRunCommand(CLI::App* app);
/// `planbench report DIR`: the report of a run directory, again (bench/run_command.cc).
void AddReportCommand(CLI::App* app);
/// `planbench verify DIR`: the invariants CI checks on a run directory (bench/verify_command.cc).
void AddVerifyCommand(CLI::App* app);
/// `planbench movingai MAP SCEN --method M [--limit N]` (bench/movingai_command.cc).
void AddMovingAiCommand(CLI::App* app);
/// `planbench merge DIR... --out DIR`: shards into one run directory (bench/merge_command.cc).
void AddMergeCommand(CLI::App* app);
/// `planbench slurm EXPERIMENT --out DIR --shards N`: a Slurm array of shards and a dependent
/// merge (bench/slurm_command.cc).
void AddSlurmCommand(CLI::App* app);
/// `planbench compare BASE_DIR NEW_DIR`: regressions between two run directories
/// (bench/compare_command.cc).
void AddCompareCommand(CLI::App* app);

/// `planbench train-controller --out FILE [--seed N] [--time-limit S]`: hrl-ddpg's hop
/// controller (bench/train_controller_command.cc).
void AddTrainControllerCommand(CLI::App* app);

/// CLI11's check of a --time-limit flag: a finite number of seconds > 0, at most
/// method::kMaxTimeLimitS, checked on the text before CLI11 converts it.
CLI::Validator PositiveSeconds();

/// Exit status of the command that ran (0 done/solved, 1 not solved, 2 bad input, 3 a failure
/// of the machine or an internal error).
int ExitCode();
/// Inside a catch block: prints the exception being handled under the command's name and
/// returns its exit status by the error policy (ConfigError 2; SystemError, bad_alloc and any
/// other exception 3).
int ReportException(const std::string& command);
/// Sets the exit status (for commands defined in their own files).
void SetExitCode(int code);

}  // namespace planbench::bench
