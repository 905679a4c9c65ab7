#pragma once
/// The planbench sub-commands.

#include <string>

namespace CLI {
class App;
}

namespace planbench::bench {

/// Adds every sub-command to the application; the chosen one runs from its parse callback.
void RegisterCommands(CLI::App* app);

/// `planbench run EXPERIMENT.yaml --out DIR` (bench/run_command.cc).
void AddRunCommand(CLI::App* app);
/// `planbench report DIR`: the report of a run directory, again (bench/run_command.cc).
void AddReportCommand(CLI::App* app);
/// `planbench verify DIR`: the invariants CI checks on a run directory (bench/verify_command.cc).
void AddVerifyCommand(CLI::App* app);
/// `planbench movingai MAP SCEN --method M [--limit N]` (bench/movingai_command.cc).
void AddMovingAiCommand(CLI::App* app);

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
